#include "draco_iwavelet/codec/decoder.h"

#include <cmath>
#include <cstring>
#include <string>

#include "draco/compression/bit_coders/direct_bit_decoder.h"
#include "draco/compression/config/compression_shared.h"
#include "draco/compression/decode.h"
#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/codec/geometry_coder.h"
#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/hierarchy/subdivision_cases.h"
#include "draco_iwavelet/wavelet/lifting.h"
#include "draco_iwavelet/wavelet/quantization.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) {
  return draco::Status(draco::Status::DRACO_ERROR, "iwavelet stream: " + message);
}

struct Header {
  QuantizationParams quantization;
  Predictor predictor = Predictor::kMidpoint;
  bool lifting = false;
  uint64_t num_vertices = 0, num_faces = 0, num_levels = 0;
  FormatFeatures features;
};

draco::StatusOr<Header> ReadHeader(ByteReader *in) {
  char magic[4];
  for (char &c : magic) {
    uint8_t b;
    if (!in->GetU8(&b)) return Error("truncated header");
    c = static_cast<char>(b);
  }
  if (std::memcmp(magic, kMagic, 4) != 0) return Error("not an iwavelet stream (wrong magic)");
  uint8_t major, minor, bits;
  if (!in->GetU8(&major) || !in->GetU8(&minor)) return Error("truncated header");
  auto features = FeaturesOfVersion(major, minor);
  if (!features.ok()) return Error(features.status().error_msg_string());
  Header h;
  h.features = features.value();
  if (!in->GetU8(&bits)) return Error("truncated header");
  if (bits < 1 || bits > 30) return Error("quantization bits " + std::to_string(bits) + " out of range");
  h.quantization.bits = bits;
  uint8_t predictor;
  if (!in->GetU8(&predictor)) return Error("truncated header");
  if (predictor > static_cast<uint8_t>(Predictor::kButterfly)) return Error("unknown predictor " + std::to_string(predictor));
  h.predictor = static_cast<Predictor>(predictor);
  uint8_t lifting;
  if (!in->GetU8(&lifting)) return Error("truncated header");
  if (lifting > 1) return Error("unknown lifting mode " + std::to_string(lifting));
  h.lifting = lifting == 1;
  for (float &o : h.quantization.origin) {
    if (!in->GetF32(&o)) return Error("truncated header");
  }
  if (!in->GetF32(&h.quantization.range)) return Error("truncated header");
  for (const float v : {h.quantization.origin[0], h.quantization.origin[1], h.quantization.origin[2],
                        h.quantization.range}) {
    if (!std::isfinite(v)) return Error("quantization parameters are not finite");
  }
  if (!in->GetVarint(&h.num_vertices) || !in->GetVarint(&h.num_faces) || !in->GetVarint(&h.num_levels)) {
    return Error("truncated header");
  }
  if (h.num_levels > kMaxLevels) return Error("declares " + std::to_string(h.num_levels) + " levels");
  return h;
}

// The one place where the format versions differ: how a level's geometry chunk codes its details.
// 0.1: Draco's symbol coder, no context (DecodeDetails); 0.2: the context-modelled range coder.
draco::Status DecodeLevelDetails(const Header &header, const LevelGeometry &level, const uint8_t *chunk,
                                 size_t chunk_size, GeometryCoder *coder, std::vector<IntPosition> *details);

draco::DecoderBuffer ChunkBuffer(const uint8_t *data, size_t size) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char *>(data), size, draco::kDracoMeshBitstreamVersion);
  return buffer;
}

draco::Status DecodeLevelDetails(const Header &header, const LevelGeometry &level, const uint8_t *chunk,
                                 size_t chunk_size, GeometryCoder *coder, std::vector<IntPosition> *details) {
  if (!header.features.context_geometry) {
    draco::DecoderBuffer buffer = ChunkBuffer(chunk, chunk_size);
    return DecodeDetails(level.parents->size(), &buffer, details);
  }
  return coder->Decode(level, chunk, chunk_size, details);
}

}  // namespace

draco::StatusOr<DecodedMesh> Decode(const uint8_t *data, size_t size, const DecoderOptions &options) {
  ByteReader in(data, size);
  DRACO_ASSIGN_OR_RETURN(const Header header, ReadHeader(&in));
  if (header.num_faces > options.max_faces) {
    return Error("declares " + std::to_string(header.num_faces) + " faces, more than the limit of " +
                 std::to_string(options.max_faces));
  }
  if (header.num_vertices > 3 * header.num_faces + 3) return Error("declares more vertices than its faces use");

  // The base: an embedded Draco stream with integer positions.
  const uint8_t *chunk;
  size_t chunk_size;
  if (!in.GetChunk(&chunk, &chunk_size)) return Error("truncated base mesh chunk");
  draco::DecoderBuffer base_buffer;
  base_buffer.Init(reinterpret_cast<const char *>(chunk), chunk_size);
  draco::Decoder draco_decoder;
  auto base_or = draco_decoder.DecodeMeshFromBuffer(&base_buffer);
  if (!base_or.ok()) return Error("base mesh: " + base_or.status().error_msg_string());
  const draco::Mesh &base = *base_or.value();
  const draco::PointAttribute *pos = base.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (pos == nullptr || pos->data_type() != draco::DT_INT32 || pos->num_components() != 3) {
    return Error("base mesh has no integer positions");
  }
  if (base.num_faces() > header.num_faces || base.num_points() > header.num_vertices) {
    return Error("base mesh is larger than the mesh");
  }
  std::vector<IntPosition> values(base.num_points());
  for (uint32_t p = 0; p < base.num_points(); ++p) pos->GetMappedValue(draco::PointIndex(p), values[p].data());
  const int low_bits = BaseLowBits(header.quantization.bits);
  if (low_bits > 0) {
    if (!in.GetChunk(&chunk, &chunk_size)) return Error("truncated base low bits chunk");
    draco::DecoderBuffer low_buffer = ChunkBuffer(chunk, chunk_size);
    draco::DirectBitDecoder low;
    if (!low.StartDecoding(&low_buffer)) return Error("base low bits: truncated");
    for (IntPosition &v : values) {
      for (int32_t &x : v) {
        uint32_t bits;
        if (x < 0 || x >= (int32_t{1} << (31 - low_bits))) return Error("base position out of range");
        if (!low.DecodeLeastSignificantBits32(low_bits, &bits)) return Error("base low bits: truncated");
        x = static_cast<int32_t>((static_cast<uint32_t>(x) << low_bits) | bits);
      }
    }
  }
  std::vector<Face> faces(base.num_faces());
  for (uint32_t f = 0; f < base.num_faces(); ++f) {
    const auto &face = base.face(draco::FaceIndex(f));
    faces[f] = {VertexIndex(face[0].value()), VertexIndex(face[1].value()), VertexIndex(face[2].value())};
  }
  auto mesh_or = CornerTable::Create(base.num_points(), faces);
  if (!mesh_or.ok()) return Error("base mesh: " + mesh_or.status().error_msg_string());
  CornerTable mesh = std::move(mesh_or).value();

  DecodedMesh out;
  out.num_levels = static_cast<int>(header.num_levels);
  const int last = options.max_level < 0 ? out.num_levels : std::min(options.max_level, out.num_levels);
  std::vector<uint8_t> codes;
  std::vector<IntPosition> details, update, predicted;
  std::vector<uint8_t> rounding;
  // 0.2 reads the new level's predictions twice, for the swap contexts and in the geometry coder.
  const bool uses_predictions = header.features.geometric_contexts || header.features.context_geometry;
  GeometryCoder geometry_coder(header.features.rounding_contexts);
  for (int j = 0; j < last; ++j) {
    const std::string where = "level " + std::to_string(j + 1) + ": ";
    if (!in.GetChunk(&chunk, &chunk_size)) return Error(where + "truncated connectivity chunk");
    draco::DecoderBuffer connectivity = ChunkBuffer(chunk, chunk_size);
    const uint8_t *geometry;
    size_t geometry_size;
    if (!in.GetChunk(&geometry, &geometry_size)) return Error(where + "truncated geometry chunk");
    ConnectivityPositions level_geometry = {&values, nullptr, mesh.num_vertices()};
    DRACO_RETURN_IF_ERROR(DecodeCodes(header.features, mesh, level_geometry, &connectivity, &codes));
    uint64_t fine_faces = 0;
    for (const uint8_t code : codes) fine_faces += NumFineFaces(code);
    if (fine_faces > header.num_faces) return Error(where + "grows beyond the declared " + std::to_string(header.num_faces) + " faces");
    auto sub_or = Subdivide(mesh, codes);
    if (!sub_or.ok()) return Error(where + sub_or.status().error_msg_string());
    SubdivisionResult sub = std::move(sub_or).value();
    if (sub.mesh.num_vertices() > header.num_vertices) return Error(where + "more vertices than declared");
    // The swaps, with contexts from the coarse positions and the predictions of the new vertices.
    if (uses_predictions) {
      PredictLevel(header.predictor, mesh, values, sub.parents, sub.parent_corner, &predicted,
                   header.features.rounding_contexts ? &rounding : nullptr);
    }
    level_geometry.fine_values = uses_predictions ? &predicted : nullptr;
    const draco::Status swaps = DecodeAndUndoSwaps(header.features, level_geometry, &connectivity, &sub.mesh);
    if (!swaps.ok()) return Error(where + swaps.error_msg_string());
    const draco::Status detail_status = DecodeLevelDetails(header, {&mesh, &values, &sub.parents, &sub.parent_corner, &sub.edge_vertex, &sub.mesh, header.predictor,
                                                                     uses_predictions ? &predicted : nullptr,
                                                                     uses_predictions ? &rounding : nullptr},
                                                           geometry, geometry_size, &geometry_coder, &details);
    if (!detail_status.ok()) return Error(where + detail_status.error_msg_string());
    if (header.lifting) {
      ComputeUpdate(sub.parents, details, base.num_points(), mesh.num_vertices(), &update);
      for (uint32_t v = 0; v < mesh.num_vertices(); ++v) {
        for (int i = 0; i < 3; ++i) {
          const int64_t even = int64_t{values[v][i]} - update[v][i];
          if (even < INT32_MIN || even > INT32_MAX) return Error(where + "a value leaves the 32-bit range");
          values[v][i] = static_cast<int32_t>(even);
        }
      }
    }
    values.resize(sub.mesh.num_vertices());
    if (header.features.context_geometry && !header.lifting) {
      // Every new vertex is predicted from these same values already (PredictLevel above).
      const uint32_t first_new = mesh.num_vertices();
      if (predicted.size() != first_new + details.size() || values.size() != first_new + details.size()) {
        return Error(where + "inconsistent level");
      }
      for (size_t k = 0; k < details.size(); ++k) {
        for (int i = 0; i < 3; ++i) {
          const int64_t v = int64_t{predicted[first_new + k][i]} + details[k][i];
          if (v < INT32_MIN || v > INT32_MAX) return Error(where + "a detail leaves the 32-bit range");
          values[first_new + k][i] = static_cast<int32_t>(v);
        }
      }
    } else if (!SynthesizeLevel(header.predictor, mesh, sub.parents, sub.parent_corner, details, &values)) {
      return Error(where + "a detail leaves the 32-bit range");
    }
    mesh = std::move(sub.mesh);
  }
  if (last == out.num_levels) {
    if (mesh.num_faces() != header.num_faces || mesh.num_vertices() != header.num_vertices) {
      return Error("the decoded mesh does not have the declared size");
    }
    if (in.remaining() != 0) return Error(std::to_string(in.remaining()) + " bytes after the last level");
  }
  out.level = last;
  DRACO_ASSIGN_OR_RETURN(out.mesh.positions, Dequantize(header.quantization, values));
  out.mesh.faces = mesh.Faces();
  return out;
}

}  // namespace draco_iwavelet
