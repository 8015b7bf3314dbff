// Helpers shared by the fuzz targets (fuzz/*_fuzzer.cc): a property check that aborts with a message,
// and the decoded draco::Mesh as plain arrays for exact comparison.
#ifndef DRACO_IWAVELET_FUZZ_FUZZ_COMMON_H_
#define DRACO_IWAVELET_FUZZ_FUZZ_COMMON_H_

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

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

// A decoded mesh as the decoder facade returns it, by value: each position's float bits (so that two
// decodes compare equal bit for bit, NaN included) and the faces' point indices.
struct PlainMesh {
  uint32_t num_points = 0;
  std::vector<std::array<uint32_t, 3>> position_bits;  // one per point
  std::vector<std::array<uint32_t, 3>> faces;
  bool operator==(const PlainMesh &o) const {
    return num_points == o.num_points && position_bits == o.position_bits && faces == o.faces;
  }
};

// The facade's contract for a decoded mesh: exactly one POSITION attribute of 3 floats, one value per
// point, every face corner an existing point. Checked here (abort otherwise), then returned plainly.
inline PlainMesh CheckedPlainMesh(const draco::Mesh &mesh) {
  PlainMesh out;
  out.num_points = mesh.num_points();
  const draco::PointAttribute *pos = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  FUZZ_CHECK(pos != nullptr);
  FUZZ_CHECK(mesh.num_attributes() == 1);
  FUZZ_CHECK(pos->data_type() == draco::DT_FLOAT32 && pos->num_components() == 3);
  FUZZ_CHECK(pos->size() == mesh.num_points());
  out.position_bits.resize(mesh.num_points());
  for (uint32_t p = 0; p < mesh.num_points(); ++p) {
    const draco::AttributeValueIndex v = pos->mapped_index(draco::PointIndex(p));
    FUZZ_CHECK(v.value() < pos->size());
    float xyz[3];
    FUZZ_CHECK((pos->ConvertValue<float, 3>(v, xyz)));
    std::memcpy(out.position_bits[p].data(), xyz, sizeof(xyz));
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
