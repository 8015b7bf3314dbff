// The encoder's threads: a task on the calling thread with two others beside it, for the rebuild of the
// levels and the levels' codings with each predictor (codec/encoder.cc).
#ifndef DRACO_IWAVELET_CODEC_RUN_ALONGSIDE_H_
#define DRACO_IWAVELET_CODEC_RUN_ALONGSIDE_H_

#include <atomic>
#include <new>
#include <system_error>
#include <thread>

namespace draco_iwavelet {

// Runs main_task on the calling thread and a and b on two new ones when threads > 1; else, or for a task
// no thread can be started for, main_task, a and b one after the other here. A task that waits for
// main_task must also stop waiting when main_task ends early or throws (main_task's to signal). An
// allocation failure on a new thread is caught there and reported through *out_of_memory instead of
// ending the process.
template <class Main, class A, class B>
void RunAlongside(int threads, Main main_task, A a, B b, bool *out_of_memory) {
  std::atomic<bool> failed_allocation{false};
  const auto guarded = [&failed_allocation](auto task) {
    return [&failed_allocation, task] {
      try {
        task();
      } catch (const std::bad_alloc &) {
        failed_allocation = true;
      }
    };
  };
  std::thread thread_a, thread_b;
  if (threads > 1) {
    try {
      thread_a = std::thread(guarded(a));
      thread_b = std::thread(guarded(b));
    } catch (const std::system_error &) {
      // No thread to be had: what did not start runs here.
    }
  }
  const auto join = [&] {
    if (thread_a.joinable()) thread_a.join();
    if (thread_b.joinable()) thread_b.join();
  };
  try {
    main_task();
    if (!thread_a.joinable()) guarded(a)();
    if (!thread_b.joinable()) guarded(b)();
  } catch (...) {
    join();
    throw;
  }
  join();
  *out_of_memory = failed_allocation;
}

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_RUN_ALONGSIDE_H_
