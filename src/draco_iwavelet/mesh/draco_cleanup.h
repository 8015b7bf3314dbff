// The input clean-up that makes this codec's results equal Draco's: the triangles Draco's edgebreaker
// round trip keeps of a mesh, over the mesh's own position values.
//
// Draco's edgebreaker builds its corner table from the position attribute's value indices, drops faces
// with a repeated vertex, pairs only consistently oriented half-edges (so a non-manifold edge or a flipped
// face becomes a boundary), splits every non-manifold vertex into one vertex per fan, and drops vertices
// without faces. Rather than imitating each rule, this stage runs Draco itself on a stand-in mesh: the same
// faces over the same value indices, with each position value replaced by its own index as an integer
// (Draco does not quantize integers, so the index survives exactly). The decoded stand-in says, for every
// vertex Draco keeps, which input value it came from, and gives Draco's triangles. Its connectivity does not
// depend on the quantization, so this stays exact and fast at every qp (Draco's own coder is slow at 30 bits).
#ifndef DRACO_IWAVELET_MESH_DRACO_CLEANUP_H_
#define DRACO_IWAVELET_MESH_DRACO_CLEANUP_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "draco_iwavelet/mesh/face_orientation.h"

namespace draco_iwavelet {

struct CleanupStats {
  uint32_t input_faces = 0, input_values = 0;  // faces, and position values, of the input
  uint32_t faces = 0, vertices = 0;            // what Draco keeps (vertices: one per fan of a value)
  uint32_t dropped_faces = 0;                  // faces with a repeated vertex
  uint32_t unreferenced_values = 0;            // position values no face uses
  uint32_t split_vertices = 0;                 // extra vertices from splitting values at non-manifold places
  uint32_t reversed_faces = 0;                 // kept faces turned round (CleanupOptions::orient_faces)
};

struct CleanupOptions {
  // Turn faces round first where they disagree with their neighbours (mesh/face_orientation.h; format
  // 0.9 on), so that Draco splits the surface only where it is not orientable or not manifold. Kept only
  // where Draco's round trip then has fewer vertices than with the input's own orientation (at a
  // non-manifold or non-orientable place turning can make it split more: then nothing is turned).
  bool orient_faces = false;
  // Also say, for every corner of the result, the input corner it comes from (CleanedMesh::input_corners).
  bool input_corners = false;
};

struct CleanedMesh {
  // `positions` are copies of the input's position values (a value split into several vertices is copied
  // once per vertex), `faces` Draco's triangles, each vertex manifold, no face repeating a vertex.
  IndexedMesh mesh;
  // With CleanupOptions::input_corners: for every corner 3 f + k of `mesh`, the corner 3 g + i of the
  // input mesh it comes from (the input's face g, its point face(g)[i]): where the attributes of the
  // corner are. A face turned round has its corners 1 and 2 from the input's corners 2 and 1.
  std::vector<uint32_t> input_corners;
  // Per face of `mesh`: 1 where it is the input's face turned round; empty where none is.
  std::vector<uint8_t> reversed;
};

// The mesh as Draco's edgebreaker round trip gives it, after the turning round of faces the options ask
// for (Draco itself keeps each face's orientation). Fails with a message when the mesh has no position
// attribute, no faces, or no face Draco keeps.
draco::StatusOr<CleanedMesh> CleanUpAsDraco(const draco::Mesh &mesh, const CleanupOptions &options,
                                            CleanupStats *stats);

// The stand-in itself, for any faces over vertices 0..num_vertices-1 (at most 2^31): a Draco mesh whose INT32
// position of vertex i encodes i. Draco's edgebreaker orders and splits vertices by connectivity alone, so
// the round trip of a stand-in says where each vertex of the real mesh goes (the encoder uses it to learn
// the point order of its embedded base mesh, even where base vertices share a position).
std::unique_ptr<draco::Mesh> IndexStandIn(uint32_t num_vertices, const std::vector<Face> &faces);
// For every point of a decoded stand-in, the vertex it came from; fails on a value that is no vertex.
draco::StatusOr<std::vector<uint32_t>> StandInSources(const draco::Mesh &decoded, uint32_t num_vertices);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_MESH_DRACO_CLEANUP_H_
