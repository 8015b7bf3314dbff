// Conversion between draco::Mesh and the hierarchy's indexed triangle meshes (positions only for now;
// attributes follow the hierarchy in a later stage).
#ifndef DRACO_IWAVELET_MESH_DRACO_CONVERSION_H_
#define DRACO_IWAVELET_MESH_DRACO_CONVERSION_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "draco/compression/config/compression_shared.h"
#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

using Position = std::array<float, 3>;

// Triangles over a position array: vertex i of the faces is positions[i].
struct IndexedMesh {
  std::vector<Position> positions;
  std::vector<Face> faces;
};

// The oriented triangles of a mesh over their positions, each in its least rotation, sorted: equal for
// two meshes exactly when they hold the same triangles over the same positions, whatever the numbering.
using PositionTriangle = std::array<Position, 3>;
std::vector<PositionTriangle> CanonicalTriangles(const IndexedMesh &mesh);

// Faces over the position attribute's values (Draco's points that share a position value share a
// vertex). Fails when the mesh has no position attribute or no faces.
draco::StatusOr<IndexedMesh> FromDracoMesh(const draco::Mesh &mesh);

// A draco::Mesh with one float position attribute and the given faces; vertices keep their indices.
std::unique_ptr<draco::Mesh> ToDracoMesh(const std::vector<Position> &positions, const std::vector<Face> &faces);

// A draco::Mesh with one INT32 position attribute (three components, not quantized: Draco codes
// integers exactly) and the given faces; vertex i is point i.
std::unique_ptr<draco::Mesh> ToIntegerDracoMesh(const std::vector<std::array<int32_t, 3>> &positions,
                                                const std::vector<Face> &faces);

// Draco's stream of `mesh` by the given method at speed 10 - compression_level (ExpertEncoder), and the
// decode of such a stream.
draco::StatusOr<std::vector<char>> EncodeWithDraco(const draco::Mesh &mesh, int compression_level,
                                                   draco::MeshEncoderMethod method);
draco::StatusOr<std::unique_ptr<draco::Mesh>> DecodeWithDraco(const std::vector<char> &bytes);

// Reads any file Draco reads (PLY, OBJ, STL, glTF/GLB) into an IndexedMesh.
draco::StatusOr<IndexedMesh> ReadIndexedMesh(const std::string &path);

// Writes PLY or OBJ (chosen by the extension) through Draco's writers, into a temporary file that is
// renamed over `path` only when complete, so a failure leaves nothing half written.
draco::Status WriteIndexedMesh(const std::string &path, const std::vector<Position> &positions,
                               const std::vector<Face> &faces);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_MESH_DRACO_CONVERSION_H_
