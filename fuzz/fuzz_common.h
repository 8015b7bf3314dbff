// Helpers shared by the fuzz targets (fuzz/*_fuzzer.cc): a property check that aborts with a message,
// and the decoded draco::Mesh (positions, faces, attributes) as plain arrays for exact comparison.
#ifndef DRACO_IWAVELET_FUZZ_FUZZ_COMMON_H_
#define DRACO_IWAVELET_FUZZ_FUZZ_COMMON_H_

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "draco/core/draco_types.h"
#include "draco/mesh/mesh.h"

namespace draco_iwavelet {
namespace fuzz {

// A violated property: print where and what, then abort() (libFuzzer saves the input as a crash).
[[noreturn]] inline void Fail(const char *file, int line, const char *what, const char *detail) {
  std::fprintf(stderr, "%s:%d: fuzz property violated: %s%s%s\n", file, line, what, detail[0] ? ": " : "", detail);
  std::fflush(stderr);
  std::abort();
}

#define FUZZ_CHECK(cond)                                                      \
  do {                                                                        \
    if (!(cond)) ::draco_iwavelet::fuzz::Fail(__FILE__, __LINE__, #cond, ""); \
  } while (0)
#define FUZZ_CHECK_MSG(cond, detail)                                                                   \
  do {                                                                                                 \
    if (!(cond)) ::draco_iwavelet::fuzz::Fail(__FILE__, __LINE__, #cond, std::string(detail).c_str()); \
  } while (0)

// A decoded mesh as the decoder facade returns it, by value: each point's position float bits (so that
// two decodes compare equal bit for bit, NaN included), the faces' point indices, and every other
// attribute (format 0.6 on) with each point's value bytes.
struct PlainAttribute {
  int type = 0, data_type = 0, components = 0;
  bool normalized = false;
  uint32_t unique_id = 0;
  std::vector<uint8_t> point_bytes;  // per point its value, components * DataTypeLength bytes
  bool operator==(const PlainAttribute &o) const {
    return type == o.type && data_type == o.data_type && components == o.components && normalized == o.normalized &&
           unique_id == o.unique_id && point_bytes == o.point_bytes;
  }
};
struct PlainMesh {
  uint32_t num_points = 0;
  uint32_t num_positions = 0;                          // position values (the decoded vertices)
  std::vector<std::array<uint32_t, 3>> position_bits;  // one per point
  std::vector<std::array<uint32_t, 3>> faces;
  std::vector<PlainAttribute> attributes;  // besides POSITION, in the mesh's order
  bool operator==(const PlainMesh &o) const {
    return num_points == o.num_points && num_positions == o.num_positions && position_bits == o.position_bits &&
           faces == o.faces && attributes == o.attributes;
  }
};

// The value index of point p, checked against the attribute's map and values (abort otherwise).
inline draco::AttributeValueIndex CheckedMappedIndex(const draco::PointAttribute &a, uint32_t p) {
  FUZZ_CHECK(a.is_mapping_identity() || p < a.indices_map_size());
  const draco::AttributeValueIndex v = a.mapped_index(draco::PointIndex(p));
  FUZZ_CHECK_MSG(v.value() < a.size(), "point " + std::to_string(p) + " maps to value " + std::to_string(v.value()) +
                                           " of " + std::to_string(a.size()));
  return v;
}

// The facade's contract for a decoded mesh: exactly one POSITION attribute of 3 floats; without other
// attributes one position value per point, with them (0.6) every point maps to existing values of every
// attribute, each of a type, data type and component count a stream can carry and with its values all in
// its buffer; every face corner an existing point. Checked here (abort otherwise), then returned plainly.
inline PlainMesh CheckedPlainMesh(const draco::Mesh &mesh) {
  PlainMesh out;
  out.num_points = mesh.num_points();
  FUZZ_CHECK(mesh.NumNamedAttributes(draco::GeometryAttribute::POSITION) == 1);
  const draco::PointAttribute *pos = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  FUZZ_CHECK(pos != nullptr);
  FUZZ_CHECK(pos->data_type() == draco::DT_FLOAT32 && pos->num_components() == 3);
  if (mesh.num_attributes() == 1) FUZZ_CHECK(pos->size() == mesh.num_points());
  out.num_positions = static_cast<uint32_t>(pos->size());
  out.position_bits.resize(mesh.num_points());
  for (uint32_t p = 0; p < mesh.num_points(); ++p) {
    const draco::AttributeValueIndex v = CheckedMappedIndex(*pos, p);
    float xyz[3];
    FUZZ_CHECK((pos->ConvertValue<float, 3>(v, xyz)));
    std::memcpy(out.position_bits[p].data(), xyz, sizeof(xyz));
  }
  for (int32_t i = 0; i < mesh.num_attributes(); ++i) {
    const draco::PointAttribute *a = mesh.attribute(i);
    FUZZ_CHECK(a != nullptr);
    if (a == pos) continue;
    FUZZ_CHECK(a->attribute_type() != draco::GeometryAttribute::POSITION && a->attribute_type() >= 0 &&
               a->attribute_type() < draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT);
    FUZZ_CHECK(a->num_components() >= 1 && a->num_components() <= 4);
    const int length = draco::DataTypeLength(a->data_type());
    FUZZ_CHECK(length >= 1 && length <= 4);
    const size_t value_bytes = static_cast<size_t>(length) * a->num_components();
    FUZZ_CHECK(a->byte_stride() == static_cast<int64_t>(value_bytes));
    FUZZ_CHECK(a->buffer() != nullptr && a->byte_offset() >= 0 &&
               static_cast<size_t>(a->byte_offset()) + a->size() * value_bytes <= a->buffer()->data_size());
    PlainAttribute plain;
    plain.type = a->attribute_type();
    plain.data_type = a->data_type();
    plain.components = a->num_components();
    plain.normalized = a->normalized();
    plain.unique_id = a->unique_id();
    plain.point_bytes.resize(value_bytes * mesh.num_points());
    for (uint32_t p = 0; p < mesh.num_points(); ++p) {
      std::memcpy(&plain.point_bytes[value_bytes * p], a->GetAddress(CheckedMappedIndex(*a, p)), value_bytes);
    }
    out.attributes.push_back(std::move(plain));
  }
  out.faces.resize(mesh.num_faces());
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face &face = mesh.face(draco::FaceIndex(f));
    for (int i = 0; i < 3; ++i) {
      FUZZ_CHECK_MSG(face[i].value() < mesh.num_points(), "face " + std::to_string(f) + " corner " + std::to_string(i) +
                                                              " is point " + std::to_string(face[i].value()) + " of " +
                                                              std::to_string(mesh.num_points()));
      out.faces[f][i] = face[i].value();
    }
  }
  return out;
}

}  // namespace fuzz
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_FUZZ_FUZZ_COMMON_H_
