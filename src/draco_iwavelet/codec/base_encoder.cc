#include "draco_iwavelet/codec/base_encoder.h"

#include <memory>
#include <string>

#include "draco/compression/bit_coders/direct_bit_encoder.h"
#include "draco/core/encoder_buffer.h"
#include "draco_iwavelet/mesh/draco_cleanup.h"
#include "draco_iwavelet/mesh/draco_conversion.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

}  // namespace

// Draco's edgebreaker stream of a base mesh at `compression_level`, or for kAutoCompressionLevel the
// smaller of those at 7 and 10; *used gets the level of the stream returned.
draco::StatusOr<std::vector<char>> EncodeBaseWithDraco(const draco::Mesh &mesh, int compression_level, int *used) {
  if (compression_level >= 0) {
    *used = compression_level;
    return EncodeWithDraco(mesh, compression_level, draco::MESH_EDGEBREAKER_ENCODING);
  }
  DRACO_ASSIGN_OR_RETURN(std::vector<char> at7, EncodeWithDraco(mesh, 7, draco::MESH_EDGEBREAKER_ENCODING));
  DRACO_ASSIGN_OR_RETURN(std::vector<char> at10, EncodeWithDraco(mesh, 10, draco::MESH_EDGEBREAKER_ENCODING));
  *used = at10.size() < at7.size() ? 10 : 7;
  return at10.size() < at7.size() ? at10 : at7;
}

// Where Draco's decoder puts each base vertex: decoded point p is base vertex (*order)[p]. Draco's
// edgebreaker numbers points by connectivity alone, so an index stand-in with the same faces and options
// tells; the real stream must then decode to the same faces and to each vertex's own position (checked,
// so that base vertices sharing a position are placed right too), and *decoded is that decode. False when
// it does not.
static bool LearnPointOrder(const std::vector<char> &bytes, const std::vector<IntPosition> &base_values,
                            const std::vector<Face> &faces, int compression_level, std::vector<uint32_t> *order,
                            std::unique_ptr<draco::Mesh> *decoded) {
  const uint32_t n = static_cast<uint32_t>(base_values.size());
  auto stand_in_bytes = EncodeWithDraco(*IndexStandIn(n, faces), compression_level, draco::MESH_EDGEBREAKER_ENCODING);
  if (!stand_in_bytes.ok()) return false;
  auto stand_in = DecodeWithDraco(stand_in_bytes.value());
  auto real = DecodeWithDraco(bytes);
  if (!stand_in.ok() || !real.ok()) return false;
  const draco::Mesh &a = *stand_in.value(), &b = *real.value();
  auto sources = StandInSources(a, n);
  const draco::PointAttribute *pos = b.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!sources.ok() || pos == nullptr || a.num_points() != n || b.num_points() != n || a.num_faces() != b.num_faces() ||
      b.num_faces() != faces.size()) {
    return false;
  }
  for (uint32_t f = 0; f < a.num_faces(); ++f) {
    if (a.face(draco::FaceIndex(f)) != b.face(draco::FaceIndex(f))) return false;
  }
  for (uint32_t p = 0; p < n; ++p) {
    IntPosition value;
    pos->GetMappedValue(draco::PointIndex(p), value.data());
    if (value != base_values[sources.value()[p]]) return false;
  }
  *order = std::move(sources).value();
  *decoded = std::move(real).value();
  return true;
}

// The base mesh as an embedded Draco edgebreaker stream, and the base as its decoder will number it
// (LearnPointOrder). Should that ever fail, the sequential coder, which keeps the order, is used instead.
draco::Status EncodeBase(const Hierarchy &h, const std::vector<IntPosition> &values, int requested_level, int low_bits,
                         std::vector<uint8_t> *bytes, std::vector<uint8_t> *low_bytes, RebuiltLevel *base,
                         int *compression_level_used) {
  const RebuiltLevel first_use = BaseInFirstUseOrder(h);
  const uint32_t n = static_cast<uint32_t>(first_use.input_vertex.size());
  std::vector<IntPosition> base_values(n);
  for (size_t v = 0; v < n; ++v) {
    for (int i = 0; i < 3; ++i) base_values[v][i] = values[first_use.input_vertex[v].value()][i] >> low_bits;
  }
  const std::vector<Face> base_faces = first_use.mesh.Faces();
  const std::unique_ptr<draco::Mesh> mesh = ToIntegerDracoMesh(base_values, base_faces);
  int compression_level = 0;
  DRACO_ASSIGN_OR_RETURN(std::vector<char> buffer, EncodeBaseWithDraco(*mesh, requested_level, &compression_level));
  *compression_level_used = compression_level;
  std::vector<uint32_t> order;
  std::unique_ptr<draco::Mesh> decoded_base;  // the embedded stream decoded, as the decoder will see it
  if (!LearnPointOrder(buffer, base_values, base_faces, compression_level, &order, &decoded_base)) {
    DRACO_ASSIGN_OR_RETURN(buffer, EncodeWithDraco(*mesh, compression_level, draco::MESH_SEQUENTIAL_ENCODING));
    order.resize(n);
    for (uint32_t p = 0; p < n; ++p) order[p] = p;
    auto decoded_or = DecodeWithDraco(buffer);
    if (!decoded_or.ok())
      return Error("the embedded base mesh does not decode: " + decoded_or.status().error_msg_string());
    decoded_base = std::move(decoded_or).value();
  }
  bytes->assign(buffer.begin(), buffer.end());
  const draco::Mesh &decoded = *decoded_base;
  const draco::PointAttribute *pos = decoded.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (pos == nullptr || decoded.num_points() != n || decoded.num_faces() != mesh->num_faces()) {
    return Error("the embedded base mesh decodes to another mesh");
  }
  base->input_vertex.resize(n);
  for (uint32_t p = 0; p < n; ++p) {
    IntPosition value;
    pos->GetMappedValue(draco::PointIndex(p), value.data());
    if (value != base_values[order[p]]) return Error("the embedded base mesh decodes to other positions");
    base->input_vertex[p] = first_use.input_vertex[order[p]];
  }
  std::vector<Face> faces(decoded.num_faces());
  for (uint32_t f = 0; f < decoded.num_faces(); ++f) {
    const auto &face = decoded.face(draco::FaceIndex(f));
    faces[f] = {VertexIndex(face[0].value()), VertexIndex(face[1].value()), VertexIndex(face[2].value())};
  }
  DRACO_ASSIGN_OR_RETURN(base->mesh, CornerTable::Create(decoded.num_points(), faces));
  // The low bits of every base position, in the decoder's point order.
  low_bytes->clear();
  if (low_bits > 0) {
    draco::DirectBitEncoder low;
    low.StartEncoding();
    for (const VertexIndex &v : base->input_vertex) {
      for (int i = 0; i < 3; ++i) {
        low.EncodeLeastSignificantBits32(low_bits,
                                         static_cast<uint32_t>(values[v.value()][i]) & ((1u << low_bits) - 1));
      }
    }
    draco::EncoderBuffer buffer_low;
    low.EndEncoding(&buffer_low);
    low_bytes->assign(buffer_low.data(), buffer_low.data() + buffer_low.size());
  }
  return draco::OkStatus();
}

// Bytes of the base if the faces of one level (input indices) were the base: Draco's edgebreaker stream of
// them, plus their low bits. An estimate for choosing the base level (the real base is numbered as its
// decoder numbers it, which Draco's size hardly depends on).
draco::StatusOr<size_t> BaseBytesEstimate(const std::vector<Face> &faces, const std::vector<IntPosition> &values,
                                          int compression_level, int low_bits) {
  std::vector<Face> base_faces = faces;
  const std::vector<uint32_t> sources = RenumberByFirstUse(static_cast<uint32_t>(values.size()), &base_faces);
  std::vector<IntPosition> base_values(sources.size());
  for (size_t v = 0; v < sources.size(); ++v) {
    for (int i = 0; i < 3; ++i) base_values[v][i] = values[sources[v]][i] >> low_bits;
  }
  int used = 0;
  DRACO_ASSIGN_OR_RETURN(const std::vector<char> bytes,
                         EncodeBaseWithDraco(*ToIntegerDracoMesh(base_values, base_faces), compression_level, &used));
  return bytes.size() + (3 * base_values.size() * low_bits + 7) / 8;
}

}  // namespace draco_iwavelet
