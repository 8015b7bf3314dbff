#include "draco_iwavelet/mesh/draco_cleanup.h"

#include <array>
#include <string>

#include "draco_iwavelet/mesh/corner_matching.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// Vertex i as three small integers (10, 10 and 12 bits), so Draco's integer coder sees small numbers.
constexpr int kDigitBits = 10;
std::array<int32_t, 3> IndexDigits(uint32_t i) {
  const uint32_t mask = (1u << kDigitBits) - 1;
  return {static_cast<int32_t>(i & mask), static_cast<int32_t>((i >> kDigitBits) & mask),
          static_cast<int32_t>(i >> (2 * kDigitBits))};
}

}  // namespace

std::unique_ptr<draco::Mesh> IndexStandIn(uint32_t num_vertices, const std::vector<Face> &faces) {
  std::vector<std::array<int32_t, 3>> digits(num_vertices);
  for (uint32_t i = 0; i < num_vertices; ++i) digits[i] = IndexDigits(i);
  return ToIntegerDracoMesh(digits, faces);
}

draco::StatusOr<std::vector<uint32_t>> StandInSources(const draco::Mesh &decoded, uint32_t num_vertices) {
  const draco::PointAttribute *pos = decoded.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (pos == nullptr || pos->num_components() != 3) return Error("Draco's round trip lost the stand-in positions");
  std::vector<uint32_t> sources(decoded.num_points());
  for (uint32_t p = 0; p < decoded.num_points(); ++p) {
    std::array<int32_t, 3> digits;
    pos->GetMappedValue(draco::PointIndex(p), digits.data());
    const uint32_t i = static_cast<uint32_t>(digits[0]) | (static_cast<uint32_t>(digits[1]) << kDigitBits) |
                       (static_cast<uint32_t>(digits[2]) << (2 * kDigitBits));
    if (i >= num_vertices) return Error("Draco's round trip returned an unknown vertex");
    sources[p] = i;
  }
  return sources;
}

draco::StatusOr<IndexedMesh> CleanUpAsDraco(const draco::Mesh &mesh, CleanupStats *stats,
                                            std::vector<uint32_t> *input_corners) {
  DRACO_ASSIGN_OR_RETURN(const IndexedMesh input, FromDracoMesh(mesh));
  const uint32_t num_values = static_cast<uint32_t>(input.positions.size());
  if (uint64_t{num_values} > (uint64_t{1} << 31)) return Error("the mesh has too many positions (over 2^31)");

  // The stand-in: the input's faces over its value indices, each value replaced by its index.
  const std::unique_ptr<draco::Mesh> stand_in = IndexStandIn(num_values, input.faces);
  // Speed 10 (compression level 0): the connectivity is the same at every speed.
  auto encoded = EncodeWithDraco(*stand_in, 0, draco::MESH_EDGEBREAKER_ENCODING);
  if (!encoded.ok()) return Error("Draco's edgebreaker refuses the mesh: " + encoded.status().error_msg_string());
  auto decoded_or = DecodeWithDraco(encoded.value());
  if (!decoded_or.ok())
    return Error("Draco's edgebreaker round trip failed: " + decoded_or.status().error_msg_string());
  const draco::Mesh &decoded = *decoded_or.value();
  if (decoded.num_faces() == 0) return Error("no triangle is left once faces with a repeated vertex are dropped");
  DRACO_ASSIGN_OR_RETURN(const std::vector<uint32_t> sources, StandInSources(decoded, num_values));

  IndexedMesh out;
  out.positions.resize(decoded.num_points());
  std::vector<uint8_t> used(num_values, 0);
  uint32_t distinct = 0;
  for (uint32_t p = 0; p < decoded.num_points(); ++p) {
    out.positions[p] = input.positions[sources[p]];
    distinct += used[sources[p]] == 0;
    used[sources[p]] = 1;
  }
  out.faces.resize(decoded.num_faces());
  for (uint32_t f = 0; f < decoded.num_faces(); ++f) {
    const draco::Mesh::Face &face = decoded.face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) out.faces[f][k] = VertexIndex(face[k].value());
  }
  if (input_corners != nullptr) {
    // Draco keeps each face's orientation, so every kept face is an input face over the same values.
    std::vector<Face> over_values(out.faces.size());
    for (size_t f = 0; f < out.faces.size(); ++f) {
      for (int k = 0; k < 3; ++k) over_values[f][k] = VertexIndex(sources[out.faces[f][k].value()]);
    }
    auto corners = MatchCorners(over_values, input.faces);
    if (!corners.ok()) return Error("Draco's clean-up made a face the input does not have");
    *input_corners = std::move(corners).value();
  }
  if (stats != nullptr) {
    stats->input_faces = static_cast<uint32_t>(input.faces.size());
    stats->input_values = num_values;
    stats->faces = decoded.num_faces();
    stats->vertices = decoded.num_points();
    stats->dropped_faces = stats->input_faces - stats->faces;
    stats->unreferenced_values = num_values - distinct;
    stats->split_vertices = stats->vertices - distinct;
  }
  return out;
}

}  // namespace draco_iwavelet
