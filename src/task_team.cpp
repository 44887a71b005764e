// TaskTeam (task_team.hpp).
#include "pantosim/task_team.hpp"

#include <algorithm>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

namespace pantosim {
namespace {

// Spins before a helper blocks, or the caller yields: about a millisecond of `pause` (the FE
// step's serial part between two parallel ones takes tens of microseconds).
constexpr int kSpins = 1 << 15;

std::atomic<long> g_made{0};  // TaskTeam::made()

}  // namespace

#if defined(__linux__)
// The calling threads' binding (below): teams alive on this thread, whether it is bound, to
// which CPU, and its CPU set before.
thread_local int t_teams = 0;
thread_local bool t_bound = false;
thread_local int t_cpu = -1;
thread_local cpu_set_t t_saved;
#endif

// Linux: each member on its own CPU of the caller's set while a team lives. Threads that spin
// for each other must not share a CPU: they would take turns by whole time slices, and the
// scheduler was seen to leave a new thread on its creator's CPU (and the creator on its
// helper's) for seconds. The calling thread stays bound while any team it made lives (a run's
// data may be replaced by the next run's before it is destroyed) and gets its own set back
// when the last is destroyed. Nothing is bound when the set has fewer CPUs than the team has
// members.
TaskTeam::TaskTeam(int size) {
  for (int i = 1; i < size; ++i) helpers_.emplace_back([this, i] { serve(i); });
  if (!helpers_.empty()) g_made.fetch_add(1, std::memory_order_relaxed);
#if defined(__linux__)
  if (helpers_.empty()) return;
  owner_ = pthread_self();
  counted_ = true;
  ++t_teams;
  if (!t_bound) {
    CPU_ZERO(&t_saved);
    if (pthread_getaffinity_np(owner_, sizeof(t_saved), &t_saved) != 0) return;
  }
  const int current = t_bound ? t_cpu : sched_getcpu();
  if (current < 0 || !CPU_ISSET(current, &t_saved)) return;
  std::vector<int> others;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &t_saved) && cpu != current) others.push_back(cpu);
  }
  if (others.size() < helpers_.size()) return;
  const auto bind = [](pthread_t thread, int cpu) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    pthread_setaffinity_np(thread, sizeof(one), &one);
  };
  if (!t_bound) {
    bind(owner_, current);
    t_bound = true;
    t_cpu = current;
  }
  for (size_t i = 0; i < helpers_.size(); ++i) bind(helpers_[i].native_handle(), others[i]);
#endif
}

TaskTeam::~TaskTeam() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : helpers_) t.join();
#if defined(__linux__)
  if (counted_ && pthread_equal(owner_, pthread_self()) && --t_teams == 0 && t_bound) {
    pthread_setaffinity_np(owner_, sizeof(t_saved), &t_saved);
    t_bound = false;
  }
#endif
}

void TaskTeam::serve(int member) {
  unsigned seen = 0;
  for (;;) {
    unsigned now = generation_.load(std::memory_order_acquire);
    for (int spin = 0; now == seen; ++spin) {
      if (spin < kSpins) {
        TaskTeam::relax();
      } else {
        generation_.wait(seen, std::memory_order_acquire);
      }
      now = generation_.load(std::memory_order_acquire);
    }
    seen = now;
    if (stop_.load(std::memory_order_relaxed)) return;
    task_(context_, member);
    pending_.fetch_sub(1, std::memory_order_release);
  }
}

void TaskTeam::run(void (*task)(void*, int), void* context) {
  if (helpers_.empty()) {
    task(context, 0);
    return;
  }
  task_ = task;
  context_ = context;
  pending_.store(static_cast<int>(helpers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  task(context, 0);
  for (int spin = 0; pending_.load(std::memory_order_acquire) != 0; ++spin) {
    if (spin < kSpins) {
      TaskTeam::relax();
    } else {
      std::this_thread::yield();
    }
  }
}

long TaskTeam::made() { return g_made.load(std::memory_order_relaxed); }

int TaskTeam::available_cpus() {
#if defined(__linux__)
  // While this thread's teams bind it to one CPU, the set it had before.
  if (t_bound) return std::max(1, CPU_COUNT(&t_saved));
  cpu_set_t set;
  CPU_ZERO(&set);
  if (pthread_getaffinity_np(pthread_self(), sizeof(set), &set) == 0)
    return std::max(1, CPU_COUNT(&set));
#endif
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

bool TeamChoice::use_team() const {
  switch (mode_) {
    case Mode::always:
      return true;
    case Mode::never:
      return false;
    case Mode::alternate:
      return count_ % 2 == 0;
    case Mode::adaptive:
      break;
  }
  if (phase_ == Phase::between) return use_;
  return phase_ == Phase::with_team;
}

void TeamChoice::record(double seconds) {
  if (mode_ != Mode::adaptive) {
    ++count_;
    return;
  }
  if (phase_ == Phase::between) {
    if (++count_ >= kBetween) {
      phase_ = Phase::with_team;
      count_ = 0;
    }
    return;
  }
  if (count_ >= kSettle) samples_[count_ - kSettle] = seconds;
  if (++count_ < kSettle + kTimed) return;
  // The median: a step that iterated on its droppers, or the first after a window move, does
  // not decide.
  std::nth_element(samples_, samples_ + kTimed / 2, samples_ + kTimed);
  const double median = samples_[kTimed / 2];
  count_ = 0;
  if (phase_ == Phase::with_team) {
    team_time_ = median;
    phase_ = Phase::alone;
  } else {
    alone_time_ = median;
    use_ = team_time_ < alone_time_;
    phase_ = Phase::between;
  }
}

}  // namespace pantosim
