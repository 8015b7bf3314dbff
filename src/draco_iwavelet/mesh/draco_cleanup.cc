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

draco::StatusOr<CleanedMesh> CleanUpAsDraco(const draco::Mesh &mesh, const CleanupOptions &options,
                                            CleanupStats *stats) {
  DRACO_ASSIGN_OR_RETURN(const IndexedMesh input, FromDracoMesh(mesh));
  const uint32_t num_values = static_cast<uint32_t>(input.positions.size());
  if (uint64_t{num_values} > (uint64_t{1} << 31)) return Error("the mesh has too many positions (over 2^31)");
  // The faces as Draco is to see them: the input's, some turned round.
  std::vector<uint8_t> turned;
  uint32_t num_turned = options.orient_faces ? OrientFaces(num_values, input.faces, &turned) : 0;
  // Draco's round trip of the stand-in of `faces`: those faces over the input's value indices, each value
  // replaced by its index. Speed 10 (compression level 0): the connectivity is the same at every speed.
  const auto round_trip =
      [num_values](const std::vector<Face> &faces) -> draco::StatusOr<std::unique_ptr<draco::Mesh>> {
    const std::unique_ptr<draco::Mesh> stand_in = IndexStandIn(num_values, faces);
    auto encoded = EncodeWithDraco(*stand_in, 0, draco::MESH_EDGEBREAKER_ENCODING);
    if (!encoded.ok()) return Error("Draco's edgebreaker refuses the mesh: " + encoded.status().error_msg_string());
    auto decoded = DecodeWithDraco(encoded.value());
    if (!decoded.ok()) return Error("Draco's edgebreaker round trip failed: " + decoded.status().error_msg_string());
    return std::move(decoded).value();
  };
  std::vector<Face> oriented;
  std::unique_ptr<draco::Mesh> decoded_mesh;
  if (num_turned > 0) {
    oriented = input.faces;
    for (size_t g = 0; g < oriented.size(); ++g) {
      if (turned[g]) oriented[g] = Reversed(oriented[g]);
    }
    DRACO_ASSIGN_OR_RETURN(decoded_mesh, round_trip(oriented));
    // Turning faces can also make Draco split more (where its pairing at a non-manifold or non-orientable
    // place changes): kept only where it splits fewer vertices than the input's own orientation.
    DRACO_ASSIGN_OR_RETURN(std::unique_ptr<draco::Mesh> as_given, round_trip(input.faces));
    if (as_given->num_points() <= decoded_mesh->num_points()) {
      decoded_mesh = std::move(as_given);
      oriented.clear();
      num_turned = 0;
    }
  } else {
    DRACO_ASSIGN_OR_RETURN(decoded_mesh, round_trip(input.faces));
  }
  const std::vector<Face> &faces = num_turned > 0 ? oriented : input.faces;
  const draco::Mesh &decoded = *decoded_mesh;
  if (decoded.num_faces() == 0) return Error("no triangle is left once faces with a repeated vertex are dropped");
  DRACO_ASSIGN_OR_RETURN(const std::vector<uint32_t> sources, StandInSources(decoded, num_values));

  CleanedMesh out;
  IndexedMesh &m = out.mesh;
  m.positions.resize(decoded.num_points());
  std::vector<uint8_t> used(num_values, 0);
  uint32_t distinct = 0;
  for (uint32_t p = 0; p < decoded.num_points(); ++p) {
    m.positions[p] = input.positions[sources[p]];
    distinct += used[sources[p]] == 0;
    used[sources[p]] = 1;
  }
  m.faces.resize(decoded.num_faces());
  for (uint32_t f = 0; f < decoded.num_faces(); ++f) {
    const draco::Mesh::Face &face = decoded.face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) m.faces[f][k] = VertexIndex(face[k].value());
  }
  uint32_t num_reversed = 0;
  if (options.input_corners || num_turned > 0) {
    // Draco keeps each face's orientation, so every kept face is one of `faces` over the same values.
    std::vector<Face> over_values(m.faces.size());
    for (size_t f = 0; f < m.faces.size(); ++f) {
      for (int k = 0; k < 3; ++k) over_values[f][k] = VertexIndex(sources[m.faces[f][k].value()]);
    }
    auto corners_or = MatchCorners(over_values, faces);
    if (!corners_or.ok()) return Error("Draco's clean-up made a face the input does not have");
    std::vector<uint32_t> corners = std::move(corners_or).value();
    if (num_turned > 0) {
      out.reversed.resize(m.faces.size());
      for (size_t f = 0; f < m.faces.size(); ++f) {
        out.reversed[f] = turned[corners[3 * f] / 3];
        num_reversed += out.reversed[f];
      }
      if (num_reversed == 0) out.reversed.clear();
      // Corner i of a face turned round is corner (3 - i) % 3 of the input's face.
      for (uint32_t &c : corners) c = turned[c / 3] ? c - c % 3 + (3 - c % 3) % 3 : c;
    }
    if (options.input_corners) out.input_corners = std::move(corners);
  }
  if (stats != nullptr) {
    stats->input_faces = static_cast<uint32_t>(input.faces.size());
    stats->input_values = num_values;
    stats->faces = decoded.num_faces();
    stats->vertices = decoded.num_points();
    stats->dropped_faces = stats->input_faces - stats->faces;
    stats->unreferenced_values = num_values - distinct;
    stats->split_vertices = stats->vertices - distinct;
    stats->reversed_faces = num_reversed;
  }
  return out;
}

}  // namespace draco_iwavelet
