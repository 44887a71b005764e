#pragma once
/// \file
/// TaskTeam: a fixed team of threads for the parallel parts of one FE run's step
/// (docs/fe-model.md, "Threads"). The step's parallel parts take a few microseconds each, so
/// the helpers wait for work by spinning (then, after about a millisecond without work, by
/// blocking), not by a condition variable whose wake-up would cost as much as the work.

#include <atomic>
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

}  // namespace pantosim
