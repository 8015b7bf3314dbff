#include "draco_iwavelet/codec/coarse_level_search.h"

#include "draco_iwavelet/codec/base_encoder.h"

namespace draco_iwavelet {

// The faces of level k of `h` in input indices (k = number of levels: the input, `finest`).
static std::vector<Face> LevelFaces(const Hierarchy &h, size_t k, const CornerTable &finest) {
  if (k == h.levels.size()) return finest.Faces();
  std::vector<Face> faces;
  faces.reserve(h.levels[k].faces.size());
  for (const CoarseFace &cf : h.levels[k].faces) faces.push_back(cf.corner);
  return faces;
}

// The hierarchy without its coarsest `k` levels: level k becomes the base.
Hierarchy WithoutCoarsestLevels(const Hierarchy &h, size_t k, const CornerTable &finest) {
  Hierarchy t;
  t.num_vertices = h.num_vertices;
  t.stop_reason = h.stop_reason;
  t.base_faces = LevelFaces(h, k, finest);
  t.levels.assign(h.levels.begin() + k, h.levels.end());
  return t;
}

// Coarse levels whose code costs more than Draco's base coding of the next level (small levels of many
// components or small patches, where the base stream codes vertices cheaper than the wavelet levels) are
// better left out. Returns the number of coarsest levels to drop: the k that minimises the base estimate
// of level k plus the level bytes of the stream as it is, searched coarse to fine until the cost has
// risen twice in a row (it rises as soon as the levels pay for themselves).
draco::StatusOr<size_t> CoarseLevelsToDrop(const Hierarchy &h, const CornerTable &finest,
                                           const std::vector<IntPosition> &values, int compression_level, int low_bits,
                                           size_t header_bytes, size_t total_bytes, const std::vector<size_t> &prefix) {
  if (prefix.size() != h.levels.size() + 1 || h.levels.empty()) return size_t{0};
  const size_t total = total_bytes;
  size_t best = total, best_k = 0;
  int rises = 0;
  for (size_t k = 1; k <= h.levels.size() && rises < 2; ++k) {
    DRACO_ASSIGN_OR_RETURN(const size_t base,
                           BaseBytesEstimate(LevelFaces(h, k, finest), values, compression_level, low_bits));
    const size_t cost = header_bytes + base + (total - prefix[k]);
    if (cost < best) {
      best = cost;
      best_k = k;
      rises = 0;
    } else {
      ++rises;
    }
  }
  return best_k;
}

}  // namespace draco_iwavelet
