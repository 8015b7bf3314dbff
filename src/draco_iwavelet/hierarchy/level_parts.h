// A large level cut into parts that inverse subdivision coarsens independently, side by side on several
// threads (on one thread parts are no faster than the whole level: their smaller working sets gained
// nothing measurable).
//
// The parts are made by recursive bisection at the median of the faces' centroids (of the guide
// positions, the medians of a fixed sample of the faces; without positions, runs of consecutive faces),
// along the longest extent of the faces in hand, or on odd phases the second longest, so that
// consecutive levels are cut in different places. A vertex with
// faces in more than one part lies on a cut: it is *frozen*. Each part is a corner table of its own (its
// cut vertices are boundary vertices of it; a vertex whose fan the cut crosses several times becomes one
// part vertex per piece of fan). Inverse subdivision keeps frozen vertices as coarse corners and makes no
// edge between two frozen vertices (neither by a swap nor as a split coarse edge): then every edge that a
// part's coarse faces or swaps make has a vertex whose whole fan lies in that part, the cuts stay fine
// edges of both sides, and the union of the parts' coarse faces is a valid coarse level whose subdivision
// is the level (inverse_subdivision.cc, InverseSubdivideInParts).
#ifndef DRACO_IWAVELET_HIERARCHY_LEVEL_PARTS_H_
#define DRACO_IWAVELET_HIERARCHY_LEVEL_PARTS_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

struct LevelPart {
  // The part's faces with the level's corner order (part face k's corner i is level corner
  // 3 face[k] + i), over part vertices numbered in the order of the level vertices they stand for.
  CornerTable mesh;
  std::vector<FaceIndex> face;      // the level face of each part face, increasing
  std::vector<VertexIndex> vertex;  // the level vertex of each part vertex
  std::vector<uint8_t> frozen;      // per part vertex: 1 on a cut
};

// Percent of the vertices with faces that are irregular: of a valence other than 6 inside, 4 on a
// boundary. Cuts cost a semi-regular level dearly: the greedy 4:1 growth tiles such a level in one
// coherent piece, which parts tile each in its own phase, so the seams stay unmerged (an icosphere of
// 1.3M faces in parts of 2^17: 205,460 -> 441,368 bytes at qp 12), while it costs an irregular one, whose
// tiling is a patchwork anyway, little (dragon_vrip, 79 % irregular: +0.26 %; mc_gyroid_ball, 77 %:
// +0.87 %). A semi-regular level coarsens fast whole (the icosphere: 0.13 us a face, the irregular ones
// 0.7-1.2), so inverse subdivision cuts only levels with at least kMinIrregularPercentForParts: a level
// with the connectivity of a subdivision (the new vertices of valence 6, about three in four) has at most
// a quarter of its vertices irregular; scans and marching cubes or tetrahedra have 35-80 %.
uint32_t IrregularVertexPercent(const CornerTable &level);
constexpr uint32_t kMinIrregularPercentForParts = 30;

// The number of parts a level of `num_faces` faces is cut into: the least power of two that leaves at
// most max_part_faces faces a part on average (1 when max_part_faces is 0). Cut at sampled medians, the
// parts of a large level come out within a few per cent of the average.
uint32_t NumLevelParts(uint32_t num_faces, uint32_t max_part_faces);

// A level cut into NumLevelParts parts, every face into exactly one. positions: one per level vertex, or
// null. The parts depend only on the level, the positions, max_part_faces and the parity of phase. The
// level must outlive the partition and stay unchanged until every part is taken.
class LevelPartition {
 public:
  LevelPartition(const CornerTable &level, uint32_t max_part_faces,
                 const std::vector<std::array<int32_t, 3>> *positions, uint32_t phase);
  uint32_t num_parts() const { return static_cast<uint32_t>(faces_.size()); }
  // Part p, made on demand; each part once. Different parts may be taken on different threads at once.
  LevelPart TakePart(uint32_t p);

 private:
  const CornerTable &level_;
  std::vector<uint32_t> part_of_, local_face_;  // per level face: its part, its index there
  std::vector<uint8_t> cut_;                    // per level vertex
  std::vector<uint32_t> vertex_in_part_;        // per uncut level vertex: its part vertex
  std::vector<uint32_t> corner_vertex_;         // per level corner at a cut vertex: its part vertex
  std::vector<std::vector<FaceIndex>> faces_;   // per part
  std::vector<std::vector<VertexIndex>> vertices_;
  std::vector<std::vector<uint8_t>> frozen_;
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_HIERARCHY_LEVEL_PARTS_H_
