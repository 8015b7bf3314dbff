// How far the encoder's rebuild of the levels has got, for the levels' codings that follow it on other
// threads (codec/encoder.cc), and the coding slots that keep a core for the rebuild.
#ifndef DRACO_IWAVELET_CODEC_REBUILD_PROGRESS_H_
#define DRACO_IWAVELET_CODEC_REBUILD_PROGRESS_H_

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <mutex>

namespace draco_iwavelet {

class RebuildProgress {
 public:
  // While the rebuild runs, the codings share threads - 1 cores (at least one), so that the rebuild, on
  // which every coding waits, has a core of its own: three threads on two cores gave it two thirds of
  // one, and the codings of dragon_vrip's second finest level waited for it with a core idle. Each
  // coding holds a slot while it works on a level; the rebuild's end opens them all.
  explicit RebuildProgress(int threads) : coding_slots_(std::max(1, threads - 1)) {}

  // The rebuild has made `items` items (finished: it has ended, early when it failed).
  void Publish(size_t items, bool finished) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ready_ = items;
      done_ = finished;
    }
    changed_.notify_all();
  }
  // Waits until `items` are made (true) or the rebuild has ended without them (false).
  bool WaitFor(size_t items) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return ready_ >= items || done_; });
    return ready_ >= items;
  }
  bool Has(size_t items) {
    std::lock_guard<std::mutex> lock(mutex_);
    return ready_ >= items;
  }
  size_t ready() {
    std::lock_guard<std::mutex> lock(mutex_);
    return ready_;
  }

  // A coding slot for the scope of one level's work.
  class Slot {
   public:
    explicit Slot(RebuildProgress *progress) : progress_(progress) {
      std::unique_lock<std::mutex> lock(progress_->mutex_);
      progress_->changed_.wait(lock,
                               [&] { return progress_->done_ || progress_->busy_slots_ < progress_->coding_slots_; });
      ++progress_->busy_slots_;
    }
    Slot(const Slot &) = delete;
    Slot &operator=(const Slot &) = delete;
    ~Slot() {
      {
        std::lock_guard<std::mutex> lock(progress_->mutex_);
        --progress_->busy_slots_;
      }
      progress_->changed_.notify_all();
    }

   private:
    RebuildProgress *progress_;
  };

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  size_t ready_ = 0;
  bool done_ = false;
  const int coding_slots_;
  int busy_slots_ = 0;
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_REBUILD_PROGRESS_H_
