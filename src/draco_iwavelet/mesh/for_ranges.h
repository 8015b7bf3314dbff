// Running a loop's ranges on several threads, for the linear passes over large meshes (corner tables,
// the parts of a large level). Deterministic: each range's work depends only on its bounds, never on
// which thread runs it or when.
#ifndef DRACO_IWAVELET_MESH_FOR_RANGES_H_
#define DRACO_IWAVELET_MESH_FOR_RANGES_H_

#include <cstdint>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace draco_iwavelet {

// How many ranges a linear pass over n items takes on up to `threads` threads: one below
// kParallelRangeItems (a thread costs more than it saves there), else the threads, at most
// kMaxRangeParts (a pass may keep per-range arrays as long as the mesh).
constexpr uint32_t kParallelRangeItems = 1u << 17;
constexpr int kMaxRangeParts = 8;
inline int RangeParts(uint32_t n, int threads) {
  if (n < kParallelRangeItems) return 1;
  return threads < 1 ? 1 : threads > kMaxRangeParts ? kMaxRangeParts : threads;
}

// fn(begin, end, part) for `parts` consecutive ranges of [0, n), on as many threads (the calling thread
// takes the first; a range no thread can be started for runs here too). An exception on a helper comes
// back here.
template <class Fn>
inline void ForRanges(uint32_t n, int parts, const Fn &fn) {
  const auto bound = [&](int p) {
    return static_cast<uint32_t>(uint64_t{n} * static_cast<uint32_t>(p) / static_cast<uint32_t>(parts));
  };
  if (parts <= 1) {
    fn(0u, n, 0);
    return;
  }
  std::vector<std::exception_ptr> failures(parts);
  const auto run = [&](int p) {
    try {
      fn(bound(p), bound(p + 1), p);
    } catch (...) {
      failures[p] = std::current_exception();
    }
  };
  std::vector<std::thread> helpers;
  int started = 1;
  for (int p = 1; p < parts; ++p, ++started) {
    try {
      helpers.emplace_back(run, p);
    } catch (const std::system_error &) {
      break;
    }
  }
  run(0);
  for (int p = started; p < parts; ++p) run(p);
  for (std::thread &helper : helpers) helper.join();
  for (const std::exception_ptr &failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_MESH_FOR_RANGES_H_
