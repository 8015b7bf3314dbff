// Forward irregular subdivision (the paper's direct problem, eq. 5): M^{j+1} = S^j(M^j). The decoder runs
// exactly this, so everything here is deterministic and checks its input as hostile.
#ifndef DRACO_IWAVELET_HIERARCHY_FORWARD_SUBDIVISION_H_
#define DRACO_IWAVELET_HIERARCHY_FORWARD_SUBDIVISION_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

struct SubdivisionResult {
  // The fine mesh. Coarse vertex v keeps index v; new vertices follow, numbered in order of first use
  // (coarse faces in order, then their edges e_0, e_1, e_2). Fine faces come coarse face by coarse face,
  // each in the order of subdivision_cases.h.
  CornerTable mesh;
  // edge_vertex[3 f + i]: the new vertex on edge e_i of coarse face f, kInvalidVertexIndex if unsplit.
  std::vector<VertexIndex> edge_vertex;
  // parents[k]: the two ends of the coarse edge that new vertex coarse.num_vertices() + k splits.
  std::vector<std::array<VertexIndex, 2>> parents;
  // parent_corners[k]: the corner of coarse at parents[k][0] whose face holds parents[k][0] -> parents[k][1]
  // (what coarse.FindHalfEdge(parents[k][0], parents[k][1]) returns), so that no one has to search.
  std::vector<CornerIndex> parent_corners;
};

// Subdivides every face f of `coarse` by case codes[f] (0..10, see subdivision_cases.h). Fails on a
// wrong number of codes, a code out of range, or an edge split on one side and not the other.
draco::StatusOr<SubdivisionResult> Subdivide(const CornerTable &coarse, const std::vector<uint8_t> &codes);
// The same into *result (its arrays refilled, the mesh replaced). On failure *result holds no usable level.
draco::Status Subdivide(const CornerTable &coarse, const std::vector<uint8_t> &codes, SubdivisionResult *result);

// The coarse face each fine face of Subdivide(coarse, codes) lies in (swaps keep face indices, so this
// holds for the level with its swaps undone too, though a swapped face may then reach outside it).
// The codes must be valid (Subdivide accepted them).
void FaceParents(const std::vector<uint8_t> &codes, std::vector<uint32_t> *parents);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_HIERARCHY_FORWARD_SUBDIVISION_H_
