#include "draco_iwavelet/codec/decoder.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "draco/compression/bit_coders/direct_bit_decoder.h"
#include "draco/compression/decode.h"
#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/bitstream/checksum.h"
#include "draco_iwavelet/bitstream/layout.h"
#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/codec/level_stages.h"
#include "draco_iwavelet/codec/reversed_faces.h"
#include "draco_iwavelet/wavelet/lifting.h"
#include "draco_iwavelet/wavelet/quantization.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) {
  return draco::Status(draco::Status::DRACO_ERROR, "iwavelet stream: " + message);
}

// What the decoder holds between levels: the level decoded last, and the stages with their state.
struct DecoderState {
  explicit DecoderState(const StreamHeader &h)
      : header(h), stages(MakeLevelStageDecoders(h.features, h.attributes)), attributes(h.attributes.size()) {}
  const StreamHeader &header;
  CornerTable mesh;
  std::vector<IntPosition> values;
  uint32_t base_vertices = 0;
  std::vector<std::unique_ptr<LevelStageDecoder>> stages;
  SubdivisionResult subdivided;
  std::vector<IntPosition> predicted;
  std::vector<uint8_t> rounding;
  std::vector<AttributeState> attributes;  // per attribute of the header, at the level decoded last
  std::vector<uint32_t> face_parent;
};

// The base's attribute chunk: one chunk per attribute stage, in order.
draco::Status DecodeBaseAttributes(const uint8_t *stream, const BaseLayout &layout, DecoderState *state) {
  LevelState base;
  base.features = &state->header.features;
  base.fine = &state->mesh;
  base.fine_positions = &state->values;
  base.attributes = &state->attributes;
  ByteReader in(stream + layout.attributes.offset, layout.attributes.size);
  for (size_t i = kLevelChunks; i < state->stages.size(); ++i) {
    const uint8_t *chunk;
    size_t size;
    if (!state->stages[i]->CodesBase() || !in.GetChunk(&chunk, &size)) {
      return Error("base attributes: fewer chunks than attributes");
    }
    const draco::Status status = state->stages[i]->DecodeBase(&base, chunk, size);
    if (!status.ok())
      return Error("base attribute " + std::to_string(i - kLevelChunks) + ": " + status.error_msg_string());
  }
  if (in.remaining() != 0) return Error("base attributes: bytes after the last attribute");
  return draco::OkStatus();
}

// The counts the embedded Draco stream declares, checked against the header's before Draco's decoder
// allocates for them: Draco 1.5.5 sizes its corner table by the face count it reads (bounded only by
// 4/3 of its symbol count, which entropy coding makes nearly free), so a base chunk of a few bytes could
// make it allocate gigabytes. What this codec's encoder writes: Draco 2.2, a triangle mesh, edgebreaker
// (traversal type, then varint vertices and faces) or sequential (varint faces, then points), no metadata.
draco::Status CheckBaseCounts(const uint8_t *data, size_t size, const StreamHeader &header) {
  ByteReader in(data, size);
  uint8_t magic[5], major, minor, encoder_type, method, flags_low, flags_high;
  for (uint8_t &b : magic) {
    if (!in.GetU8(&b)) return Error("base mesh: truncated Draco header");
  }
  if (std::memcmp(magic, "DRACO", 5) != 0) return Error("base mesh: not a Draco stream");
  if (!in.GetU8(&major) || !in.GetU8(&minor) || !in.GetU8(&encoder_type) || !in.GetU8(&method) ||
      !in.GetU8(&flags_low) || !in.GetU8(&flags_high)) {
    return Error("base mesh: truncated Draco header");
  }
  if (major != 2 || minor != 2 || encoder_type != 1 || method > 1 || flags_low != 0 || flags_high != 0) {
    return Error("base mesh: not a Draco 2.2 triangle mesh stream of the kind this format embeds");
  }
  uint64_t vertices = 0, faces = 0;
  uint8_t traversal = 0;
  const bool counts = method == 1 ? in.GetU8(&traversal) && in.GetVarint(&vertices) && in.GetVarint(&faces)
                                  : in.GetVarint(&faces) && in.GetVarint(&vertices);
  if (!counts) return Error("base mesh: truncated Draco connectivity header");
  if (faces > header.num_faces || vertices > 3 * header.num_vertices + 3) {
    return Error("base mesh declares " + std::to_string(faces) + " faces and " + std::to_string(vertices) +
                 " vertices, more than the stream's " + std::to_string(header.num_faces) + " faces");
  }
  return draco::OkStatus();
}

// The base: the embedded Draco stream with integer positions, and their low bits above 16 bits.
draco::Status DecodeBase(const uint8_t *stream, const BaseLayout &layout, DecoderState *state) {
  const StreamHeader &header = state->header;
  DRACO_RETURN_IF_ERROR(CheckBaseCounts(stream + layout.mesh.offset, layout.mesh.size, header));
  draco::DecoderBuffer base_buffer;
  base_buffer.Init(reinterpret_cast<const char *>(stream + layout.mesh.offset), layout.mesh.size);
  draco::Decoder draco_decoder;
  auto base_or = draco_decoder.DecodeMeshFromBuffer(&base_buffer);
  if (!base_or.ok()) return Error("base mesh: " + base_or.status().error_msg_string());
  if (base_buffer.remaining_size() != 0) {
    return Error("base mesh: " + std::to_string(base_buffer.remaining_size()) + " bytes after the Draco stream");
  }
  const draco::Mesh &base = *base_or.value();
  const draco::PointAttribute *pos = base.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (pos == nullptr || pos->data_type() != draco::DT_INT32 || pos->num_components() != 3) {
    return Error("base mesh has no integer positions");
  }
  if (base.num_faces() > header.num_faces || base.num_points() > header.num_vertices) {
    return Error("base mesh is larger than the mesh");
  }
  std::vector<IntPosition> &values = state->values;
  values.resize(base.num_points());
  for (uint32_t p = 0; p < base.num_points(); ++p) pos->GetMappedValue(draco::PointIndex(p), values[p].data());
  const int low_bits = BaseLowBits(header.quantization_bits);
  if (low_bits > 0) {
    draco::DecoderBuffer low_buffer = DracoDecoderBuffer(stream + layout.low_bits.offset, layout.low_bits.size);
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
    low.EndDecoding();
    if (low_buffer.remaining_size() != 0) return Error("base low bits: bytes after the last position");
  }
  std::vector<Face> faces(base.num_faces());
  for (uint32_t f = 0; f < base.num_faces(); ++f) {
    const auto &face = base.face(draco::FaceIndex(f));
    faces[f] = {VertexIndex(face[0].value()), VertexIndex(face[1].value()), VertexIndex(face[2].value())};
  }
  auto mesh_or = CornerTable::Create(base.num_points(), faces);
  if (!mesh_or.ok()) return Error("base mesh: " + mesh_or.status().error_msg_string());
  state->mesh = std::move(mesh_or).value();
  state->base_vertices = base.num_points();
  return draco::OkStatus();
}

// The state of the next level as every stage sees it (level_stages.h).
LevelState LevelStateOf(DecoderState *state) {
  const StreamHeader &header = state->header;
  LevelState level;
  level.features = &header.features;
  level.predictor = static_cast<Predictor>(header.predictor);
  level.lifting = header.lifting;
  level.weighted_update = header.weighted_update;
  level.base_vertices = state->base_vertices;
  level.coarse = &state->mesh;
  level.coarse_values = &state->values;
  level.predicted = &state->predicted;
  level.rounding = &state->rounding;
  level.max_faces = header.num_faces;
  level.max_vertices = header.num_vertices;
  level.values = &state->values;
  level.subdivided = &state->subdivided;
  level.fine_positions = &state->values;  // the position stage makes them level j's
  if (!state->attributes.empty()) level.face_parent_out = &state->face_parent;
  level.attributes = &state->attributes;
  return level;
}

// One level: every stage on its chunk, in order (level_stages.h); `where` names the level in messages.
draco::Status DecodeLevel(const std::string &where, const uint8_t *stream, const LevelLayout &layout,
                          DecoderState *state) {
  LevelState level = LevelStateOf(state);
  for (size_t i = 0; i < state->stages.size(); ++i) {
    const ChunkSpan &chunk = layout.chunks[i];
    const draco::Status status = state->stages[i]->Decode(&level, stream + chunk.offset, chunk.size);
    if (!status.ok()) return Error(where + status.error_msg_string());
  }
  state->mesh = std::move(state->subdivided.mesh);
  return draco::OkStatus();
}

// A level cut short (StreamLayout::partial): its connectivity chunk, then the bytes of its geometry
// chunk that are there (positions only: the stream has no attribute stages).
draco::Status DecodePartialLevel(const std::string &where, const uint8_t *stream, const LevelLayout &layout,
                                 DecoderState *state, size_t *exact, size_t *vertices) {
  LevelState level = LevelStateOf(state);
  if (state->stages.size() != kLevelChunks) return Error(where + "a stream with attributes");
  const ChunkSpan &connectivity = layout.chunks[0], &geometry = layout.chunks[1];
  draco::Status status = state->stages[0]->Decode(&level, stream + connectivity.offset, connectivity.size);
  if (status.ok()) status = state->stages[1]->DecodePrefix(&level, stream + geometry.offset, geometry.size, exact);
  if (!status.ok()) return Error(where + status.error_msg_string());
  *vertices = level.parents->size();
  state->mesh = std::move(state->subdivided.mesh);
  return draco::OkStatus();
}

}  // namespace

draco::StatusOr<DecodedMesh> Decode(const uint8_t *data, size_t size, const DecoderOptions &options,
                                    StreamError *error) {
  StreamError local_error = StreamError::kNone;
  StreamError &kind = error != nullptr ? *error : local_error;
  kind = StreamError::kNone;
  const auto fail = [&kind](StreamError k, const draco::Status &status) {
    kind = k;
    return status;
  };
  if (data == nullptr && size > 0) return fail(StreamError::kInvalidArgument, Error("no data"));
  StreamLayout layout;
  DRACO_RETURN_IF_ERROR(ReadLayout(data, size, &layout, &kind));
  const StreamHeader &header = layout.header;
  const uint64_t max_faces = std::min<uint64_t>(options.max_faces, kMaxStreamFaces);
  if (header.num_faces > max_faces) {
    return fail(StreamError::kOverLimit, Error("declares " + std::to_string(header.num_faces) +
                                               " faces, more than the limit of " + std::to_string(max_faces)));
  }
  // Each attribute holds about as much per face as the positions and connectivity together, so the face
  // limit counts the faces once per attribute beyond the first two (a few bytes of stream must not make
  // 32 attributes of 2^24 faces: tens of gigabytes).
  const uint64_t attributes = header.attributes.size();
  if (attributes > 2 && header.num_faces > max_faces / (attributes - 1)) {
    return fail(StreamError::kOverLimit, Error("declares " + std::to_string(header.num_faces) + " faces with " +
                                               std::to_string(attributes) + " attributes, more than the limit of " +
                                               std::to_string(max_faces / (attributes - 1)) + " faces for that many"));
  }
  if (header.num_vertices > 3 * header.num_faces + 3) {
    return fail(StreamError::kCorrupt, Error("declares more vertices than its faces use"));
  }
  if (!layout.base_complete) {
    return fail(
        StreamError::kTruncated,
        Error("truncated base mesh" + (layout.next_part_end > 0
                                           ? " (the stream needs " + std::to_string(layout.next_part_end) + " bytes)"
                                           : std::string())));
  }
  DecodedMesh out;
  out.num_levels = static_cast<int>(header.num_levels);
  // The levels the call asks for, and of them the ones it decodes (a prefix: those it holds whole).
  const int wanted = options.max_level < 0 ? out.num_levels : std::min(options.max_level, out.num_levels);
  int last = wanted;
  const int whole = static_cast<int>(layout.levels.size());
  if (whole < last) {
    if (!options.allow_prefix) {
      return fail(StreamError::kTruncated, Error("level " + std::to_string(whole + 1) + ": truncated"));
    }
    last = whole;
  }
  if (last == out.num_levels && layout.trailing_bytes != 0) {
    return fail(StreamError::kTrailingBytes,
                Error(std::to_string(layout.trailing_bytes) + " bytes after the last level"));
  }
  const bool verify = options.verify_checksums && header.checksums();
  if (verify && Crc32(data, layout.base.end - 4) != layout.base.checksum) {
    return fail(StreamError::kCorrupt, Error("the header or the base fails its checksum"));
  }
  DecoderState state(header);
  if (state.stages.size() != kLevelChunks + header.attributes.size()) {
    return fail(StreamError::kInvalidArgument, Error("the level stages do not match the level chunks"));
  }
  draco::Status status = DecodeBase(data, layout.base, &state);
  if (status.ok() && !header.attributes.empty()) status = DecodeBaseAttributes(data, layout.base, &state);
  if (!status.ok()) return fail(StreamError::kCorrupt, status);
  for (int j = 0; j < last; ++j) {
    const LevelLayout &level = layout.levels[j];
    const std::string where = "level " + std::to_string(j + 1) + ": ";
    if (verify && Crc32(data + level.begin, level.end - 4 - level.begin) != level.checksum) {
      return fail(StreamError::kCorrupt, Error(where + "fails its checksum"));
    }
    status = DecodeLevel(where, data, level, &state);
    if (!status.ok()) return fail(StreamError::kCorrupt, status);
  }
  if (options.allow_prefix && options.partial_level && last < wanted && last == whole && layout.has_partial &&
      header.attributes.empty() && header.features.context_geometry) {
    // The level the bytes cut short: its connectivity whole, its details as far as the bytes go.
    const std::string where = "level " + std::to_string(last + 1) + " (cut short): ";
    status = DecodePartialLevel(where, data, layout.partial, &state, &out.partial_exact, &out.partial_vertices);
    if (!status.ok()) return fail(StreamError::kCorrupt, status);
    out.partial = true;
  }
  if (last == out.num_levels &&
      (state.mesh.num_faces() != header.num_faces || state.mesh.num_vertices() != header.num_vertices)) {
    return fail(StreamError::kCorrupt, Error("the decoded mesh does not have the declared size"));
  }
  // Every attribute has a value per corner of the level, each an index of its values: the facade maps
  // Draco's points by them (iwavelet_decode.cc, ToDracoMesh) without checking again.
  for (size_t i = 0; i < state.attributes.size(); ++i) {
    const AttributeState &a = state.attributes[i];
    const size_t n = static_cast<size_t>(header.attributes[i].coded_components());
    const size_t count = a.values.size() / n;
    bool consistent = a.corner_value.size() == state.mesh.num_corners() && a.values.size() % n == 0;
    for (size_t c = 0; consistent && c < a.corner_value.size(); ++c) consistent = a.corner_value[c] < count;
    if (!consistent)
      return fail(StreamError::kCorrupt, Error("attribute " + std::to_string(i) + ": inconsistent values"));
  }
  out.level = out.partial ? last + 1 : last;
  out.bytes_used = out.partial ? size : last == 0 ? layout.base.end : layout.levels[last - 1].end;
  if (last < wanted) out.next_level_end = layout.next_part_end;  // last == whole: the next level is cut short
  QuantizationParams quantization;
  quantization.bits = header.quantization_bits;
  quantization.origin = header.origin;
  quantization.range = header.range;
  auto positions = Dequantize(quantization, state.values);
  if (!positions.ok()) return fail(StreamError::kCorrupt, positions.status());
  out.mesh.positions = std::move(positions).value();
  out.mesh.faces = state.mesh.Faces();
  if (last == out.num_levels && header.reversed_faces()) {
    // The faces the encoder turned round to orient the input, turned back (codec/reversed_faces.h).
    const ChunkSpan &chunk = out.num_levels == 0 ? layout.base.reversed_faces : layout.levels.back().chunks.back();
    std::vector<uint8_t> reversed;
    status = DecodeReversedFaces(state.mesh, data + chunk.offset, chunk.size, &reversed);
    if (!status.ok()) return fail(StreamError::kCorrupt, status);
    std::vector<std::vector<uint32_t> *> corner_lists;
    for (AttributeState &a : state.attributes) corner_lists.push_back(&a.corner_value);
    TurnFacesRound(reversed, &out.mesh.faces, corner_lists);
  }
  out.attribute_descriptors = header.attributes;
  out.attributes = std::move(state.attributes);
  return out;
}

}  // namespace draco_iwavelet
