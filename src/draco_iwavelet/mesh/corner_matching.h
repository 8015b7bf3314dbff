// Which corner of one face list is which corner of another that holds the same oriented triangles in
// another order and rotation: how the encoder finds, for each corner of the hierarchy's finest level, the
// input corner whose attribute values it carries.
#ifndef DRACO_IWAVELET_MESH_CORNER_MATCHING_H_
#define DRACO_IWAVELET_MESH_CORNER_MATCHING_H_

#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

// For every corner 3 f + k of `from`, the corner of `to` at the same vertex in a face of `to` with the
// same oriented triangle (each face of `to` matched at most once; of several equal triangles, in order).
// Fails, naming the face, when a face of `from` has no unmatched equal in `to`. O(n log n).
draco::StatusOr<std::vector<uint32_t>> MatchCorners(const std::vector<Face> &from, const std::vector<Face> &to);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_MESH_CORNER_MATCHING_H_
