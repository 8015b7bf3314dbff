// The irregular subdivision hierarchy M^0 (base) ... M^J (input): repeated inverse subdivision down to a
// base mesh, and its inverse, the rebuild from the base by forward subdivision in the order a decoder
// sees the levels.
#ifndef DRACO_IWAVELET_HIERARCHY_HIERARCHY_H_
#define DRACO_IWAVELET_HIERARCHY_HIERARCHY_H_

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/hierarchy/inverse_subdivision.h"
#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

struct HierarchyOptions {
  InverseSubdivisionOptions level;
  // Stop after this many levels (0: no limit but the mesh's own).
  int max_levels = 0;
  // Stop at a level that would remove fewer than this fraction of the faces (and always at one that
  // removes none). The default builds as deep as the merge goes; the encoder stops sooner
  // (CodecHierarchyOptions in codec/encoder.h).
  double min_merged_fraction = 0.005;
  // A level of at most stall_retry_max_faces faces that removes too few is tried again up to this many
  // times before the hierarchy stops: first with the swap-based removal
  // (InverseSubdivisionOptions::remove_by_swaps), then also in other visiting orders.
  uint32_t stall_retries = 4;
  uint32_t stall_retry_max_faces = 4096;
};

struct Hierarchy {
  uint32_t num_vertices = 0;     // of the input; every level uses the input's vertex indices
  std::vector<Face> base_faces;  // M^0
  // levels[j] takes M^j to M^{j+1}; the last one gives the input.
  std::vector<LevelCode> levels;
  std::string stop_reason;  // why no coarser level was built
};

// Builds the hierarchy of a mesh. Stops when a level would remove too few faces, when options.max_levels
// is reached, or when a level cannot be built (the reason is kept in stop_reason; the levels built so far
// stay valid).
// With positions (the input's, quantized; ignored unless one per input vertex), the choices connectivity
// leaves open follow the geometry (InverseSubdivide).
Hierarchy BuildHierarchy(const CornerTable &input, const HierarchyOptions &options,
                         const std::vector<IntPosition> *positions = nullptr);

// One level as a decoder rebuilds it: vertices numbered as forward subdivision numbers them.
struct RebuiltLevel {
  int level = 0;  // 0 is the base
  CornerTable mesh;
  std::vector<VertexIndex> input_vertex;  // input vertex of each vertex of mesh
  std::vector<uint8_t> codes;             // S^level in mesh's face order (empty for the finest level)
  // How this level came from the one below (empty for the base): its new vertices, numbered from
  // first_new_vertex, and their parents; the swaps undone on the mesh as subdivision made it, by round
  // (round r as vertex pairs of this numbering; the last round is undone first).
  uint32_t first_new_vertex = 0;
  std::vector<std::array<VertexIndex, 2>> parents;
  // Of the level below, as Subdivide made them (SubdivisionResult::parent_corners and edge_vertex): the
  // corner of each new vertex's coarse edge, and the new vertex on the edge of each coarse corner.
  std::vector<CornerIndex> parent_corners;
  std::vector<VertexIndex> edge_vertex;
  std::vector<std::vector<std::array<VertexIndex, 2>>> swap_rounds;
  // The same swaps as the corners they were undone at (CornerTable::Swap's argument), each on the mesh as
  // its round found it: from the subdivided mesh, Swap of these corners round by round, the last round
  // first, gives `mesh` with no lookups, and from `mesh` CornerTable::Unswap of them in the reverse order
  // gives the subdivided mesh back (EncodeUndoneLevelSwaps).
  std::vector<std::vector<CornerIndex>> swap_corners;
};

// The base in the numbering RebuildLevels uses by default: vertices in order of first use.
RebuiltLevel BaseInFirstUseOrder(const Hierarchy &hierarchy);

// Undoes one round of swaps: each edge (vertex pair) is swapped back; they share no face. Fails on an
// edge that is not there or cannot be swapped. corners, when given, gets the corner of each swap.
draco::Status UndoSwapRound(const std::vector<std::array<VertexIndex, 2>> &edges, CornerTable *mesh,
                            std::vector<CornerIndex> *corners = nullptr);

// The faces of a rebuilt level in the input's vertex indices.
std::vector<Face> InputFaces(const RebuiltLevel &level);

// Rebuilds every level from the base, coarse to fine, by forward subdivision with the codes put into
// decoder face order, then undoing the swaps; calls visit(level) for each, base first. Fails when the
// hierarchy is inconsistent (a face or swap of a level that the rebuilt mesh does not have). visit may
// move parents, parent_corners, edge_vertex, swap_rounds and swap_corners out of the level (they are not read again,
// which saves copying them per level), and at the finest level everything; elsewhere mesh, input_vertex and codes it
// must leave as they are.
draco::Status RebuildLevels(const Hierarchy &hierarchy, const std::function<void(RebuiltLevel &)> &visit);
// The same from a base in any numbering (base.mesh and base.input_vertex set), as an encoder does from
// the base its embedded Draco stream decodes to.
draco::Status RebuildLevels(const Hierarchy &hierarchy, RebuiltLevel base,
                            const std::function<void(RebuiltLevel &)> &visit);

// Per-level statistics of a hierarchy, level 0 (base) first.
struct LevelStats {
  uint32_t vertices = 0;
  uint32_t faces = 0;
  double ratio = 0;  // faces of the next finer level over faces of this one (r^j, eq. 6); 0 for the finest
  std::array<uint32_t, 11> cases{};  // case counts of S^j
  uint32_t swaps = 0;
  uint32_t swap_rounds = 0;
  // Order-0 entropy estimates of S^j: the cases (the cheaper of one symbol per coarse face and one split
  // flag per coarse edge plus a diagonal flag per 3:1 face) and the swaps (one flag per fine edge and
  // round); their sum in all and per face of level j+1.
  double case_bits = 0;
  double swap_bits = 0;
  double code_bits = 0;
  double code_bits_per_fine_face = 0;
};
std::vector<LevelStats> ComputeLevelStats(const Hierarchy &hierarchy);

// The share in percent (rounded down) of the splits of `hierarchy` (each split edge of each coarse face,
// so a new vertex counts once per coarse face about its edge) whose new vertex v lies outside the sphere
// over its edge a-b, |2 v - a - b| > |a - b|, in `positions` (one per input vertex). 0 for no split.
// Levels of CornerTable::kParallelFaces faces or more on up to `threads` threads (at most 8); the same
// result on any number.
uint32_t FarSplitPercent(const Hierarchy &hierarchy, const std::vector<IntPosition> &positions, int threads = 1);

// True when the two face lists hold the same oriented triangles (each up to rotation of its corners).
bool SameOrientedTriangles(std::vector<Face> a, std::vector<Face> b);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_HIERARCHY_HIERARCHY_H_
