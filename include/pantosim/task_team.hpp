#pragma once
/// \file
/// TaskTeam: a fixed team of threads for the parallel parts of one FE run's step
/// (docs/fe-model.md, "Threads"). The step's parallel parts take a few microseconds each, so
/// the helpers wait for work by spinning (then, after about a millisecond without work, by
/// blocking), not by a condition variable whose wake-up would cost as much as the work.

#include <atomic>
#include <limits>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <pthread.h>
#endif

namespace pantosim {

class TaskTeam {
 public:
  /// A team of `size` members (>= 1): the calling thread and size - 1 helper threads, which
  /// live until the team is destroyed. On Linux each member is bound to its own CPU of the
  /// caller's set meanwhile (task_team.cpp); destroy the team on the thread that made it, which
  /// gets its own CPU set back when the last of its teams goes.
  explicit TaskTeam(int size);
  ~TaskTeam();
  TaskTeam(const TaskTeam&) = delete;
  TaskTeam& operator=(const TaskTeam&) = delete;

  int size() const { return static_cast<int>(helpers_.size()) + 1; }
  /// The CPUs the calling thread may run on (on Linux its affinity set, the one it had before
  /// its teams bound it; elsewhere the hardware's threads; at least 1).
  static int available_cpus();
  /// Teams with helper threads made so far by this process (for tests and diagnostics).
  static long made();
  /// Whether `team` (may be null) can give each of `parts` parts (more than one) a member of its
  /// own: the condition for sharing a step's groups of lanes.
  static bool shares(const TaskTeam* team, int parts) {
    return parts > 1 && team != nullptr && team->size() >= parts;
  }

  /// One step of a spin-wait (the processor's pause hint), for members that wait for each other
  /// inside a task.
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }

  /// task(context, i) for every member i < size() at once, member 0 on the calling thread;
  /// returns when all are done. Calls do not overlap (one thread drives the team). Tasks must
  /// not throw.
  void run(void (*task)(void*, int), void* context);
  /// The same with a callable f(i) (called as const).
  template <class F>
  void run(const F& f) {
    run([](void* c, int i) { (*static_cast<const F*>(c))(i); },
        const_cast<void*>(static_cast<const void*>(&f)));
  }

 private:
  void serve(int member);

  // The words the members spin on each have a cache line of their own (and nothing else of the
  // process shares them): a write to a neighbour while a member spins would move the line back
  // and forth between the cores at every write.
  alignas(64) std::atomic<unsigned> generation_{0};  ///< one more per run(); 0 = no work yet
  void (*task_)(void*, int) = nullptr;               ///< written before generation_ moves
  void* context_ = nullptr;
  std::atomic<bool> stop_{false};
  alignas(64) std::atomic<int> pending_{0};  ///< helpers still on the current task
  alignas(64) std::vector<std::thread> helpers_;
#if defined(__linux__)
  pthread_t owner_{};     ///< the thread that made the team (bound to a CPU while it lives)
  bool counted_ = false;  ///< counted in that thread's teams
#endif
};

/// Whether the coming step of a run uses its TaskTeam. Whether a team pays depends on the state
/// of the machine; on a virtual machine that changes within seconds, and the same two-thread
/// step was measured at 0.6 and at 1.4 times the one-thread step (bench/README.md). The
/// results are the same bit for bit either way (the solver's groups of lanes are solved alike
/// on one thread), so in the adaptive mode the run times a stretch of steps each way now and
/// then and takes the faster way for the steps in between. Driven by one thread: use_team()
/// before a step, record() after it with the step's wall time when timed() said it is wanted.
class TeamChoice {
 public:
  enum class Mode {
    adaptive,   ///< measure both ways now and then and use the faster
    always,     ///< every step with the team
    never,      ///< every step on the calling thread
    alternate,  ///< with and without by turns (tests: a switch at every step)
  };
  /// Steps of a measured stretch that are not timed (the caches and the helper settle), steps
  /// timed, and steps between two measurements.
  static constexpr int kSettle = 4;
  static constexpr int kTimed = 16;
  static constexpr long kBetween = 1024;

  explicit TeamChoice(Mode mode = Mode::adaptive) : mode_(mode) {}
  Mode mode() const { return mode_; }
  /// Whether the coming step uses the team.
  bool use_team() const;
  /// Whether record() wants the coming step's wall time.
  bool timed() const {
    return mode_ == Mode::adaptive && phase_ != Phase::between && count_ >= kSettle;
  }
  /// After each step: its wall time in seconds (read only when timed() was true before it).
  void record(double seconds);
  /// The medians of the last measurement, in seconds per step (NaN before the first).
  double team_time() const { return team_time_; }
  double alone_time() const { return alone_time_; }

 private:
  enum class Phase { with_team, alone, between };
  Mode mode_;
  Phase phase_ = Phase::with_team;
  long count_ = 0;  ///< steps done in this phase
  bool use_ = true;
  double samples_[kTimed] = {};
  double team_time_ = std::numeric_limits<double>::quiet_NaN();
  double alone_time_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace pantosim
