// A glTF mesh primitive as a draco::Mesh and back: the transcoder's bridge between the asset and the codec.
//
// PrimitiveToMesh reads a triangle primitive's indices and attributes (any component type, stride and
// normalization glTF allows) into a draco::Mesh with one attribute per glTF attribute, of the Draco type
// its semantic names (POSITION, NORMAL, TEXCOORD_n -> TEX_COORD, COLOR_n -> COLOR, TANGENT, JOINTS_n,
// WEIGHTS_n, anything else GENERIC), unique ids 0, 1, ... in the order of `semantics`, POSITION first, and
// Draco's deduplication of values and points applied, as Draco's own glTF reader leaves a mesh.
// MeshAccessorData goes the other way: a decoded mesh's attributes and triangles as glTF accessor data.
#ifndef DRACO_IWAVELET_GLTF_PRIMITIVE_MESH_H_
#define DRACO_IWAVELET_GLTF_PRIMITIVE_MESH_H_

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "draco/attributes/geometry_attribute.h"
#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "third_party/tinygltf/tinygltf_private.h"

namespace draco_iwavelet {
namespace gltf {

// The Draco attribute type of a glTF attribute semantic.
draco::GeometryAttribute::Type SemanticType(const std::string &semantic);
// The glTF component type (TINYGLTF_COMPONENT_TYPE_*) of a Draco data type; 0 for those glTF has not.
int GltfComponentType(draco::DataType type);

// The bytes of a bufferView, checked against its buffer; `where` starts the messages.
draco::StatusOr<std::pair<const uint8_t *, size_t>> BufferViewBytes(const gltf_model::Model &model, int index,
                                                                    const std::string &where);

// "" when the transcoder can compress the primitive; else why not, for the message that it passes through
// untouched: not triangles (POINTS, LINES*), morph targets, no POSITION, a sparse or matrix attribute, an
// accessor without data (no bufferView), accessors out of range.
std::string WhyNotCompressible(const gltf_model::Model &model, const gltf_model::Primitive &primitive);

// A primitive's mesh with the glTF semantic and the unique id of each attribute (POSITION first).
struct PrimitiveMesh {
  std::unique_ptr<draco::Mesh> mesh;
  std::vector<std::string> semantics;
  std::vector<uint32_t> unique_ids;  // of the mesh's attribute for semantics[i]
};
// For a primitive WhyNotCompressible accepts (TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN; strips and fans
// become triangle lists). Fails, naming the accessor, on data outside its bufferView or buffer, an index
// beyond the vertices, or no triangle at all.
draco::StatusOr<PrimitiveMesh> PrimitiveToMesh(const gltf_model::Model &model, const gltf_model::Primitive &primitive);

// One accessor's worth of decoded data, tightly packed.
struct AccessorData {
  int component_type = 0;  // TINYGLTF_COMPONENT_TYPE_*
  int type = 0;            // TINYGLTF_TYPE_* (SCALAR, VEC2, ...)
  bool normalized = false;
  uint32_t count = 0;
  std::vector<uint8_t> bytes;
  std::vector<double> min, max;  // per component
};
// A decoded mesh's triangles (the indices accessor: unsigned short when max(index_points, the mesh's
// points) allows, else unsigned int) and attributes, one AccessorData per attribute of the mesh, in the order of the
// semantics given (each found by its unique id, as `semantics` of PrimitiveMesh). Fails when an attribute is missing or
// its data type has no glTF component type.
struct MeshAccessors {
  AccessorData indices;
  std::vector<AccessorData> attributes;
};
draco::StatusOr<MeshAccessors> MeshAccessorData(const draco::Mesh &mesh, const std::vector<std::string> &semantics,
                                                const std::vector<uint32_t> &unique_ids, uint32_t index_points = 0);

}  // namespace gltf
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_GLTF_PRIMITIVE_MESH_H_
