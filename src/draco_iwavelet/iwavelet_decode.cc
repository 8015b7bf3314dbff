// The facade's decoding half (iwavelet.h): Decoder and Inspect, in the decoder-only library.
#include <string>

#include "draco_iwavelet/bitstream/layout.h"
#include "draco_iwavelet/codec/decoder.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/mesh/draco_conversion.h"

namespace draco_iwavelet {
namespace {

draco::Status InvalidArgument(const std::string &message) {
  return draco::Status(draco::Status::INVALID_PARAMETER, message);
}

}  // namespace

draco::StatusOr<std::unique_ptr<draco::Mesh>> Decoder::Run(const uint8_t *data, size_t size, bool prefix) {
  info_ = DecodeInfo();
  DecoderOptions options;
  options.max_level = options_.max_level;
  options.max_faces = options_.max_faces;
  options.verify_checksums = options_.verify_checksums;
  options.allow_prefix = prefix;
  auto decoded = draco_iwavelet::Decode(data, size, options, &info_.error);
  if (!decoded.ok()) {
    if (info_.error == StreamError::kTruncated) {
      // How long the stream must be for the part it lacks, when its size field is there.
      StreamLayout layout;
      StreamError ignored;
      if (ReadLayout(data, size, &layout, &ignored).ok()) info_.next_level_end = layout.next_part_end;
    }
    return decoded.status();
  }
  const DecodedMesh &d = decoded.value();
  info_.level = d.level;
  info_.num_levels = d.num_levels;
  info_.bytes_used = d.bytes_used;
  info_.next_level_end = d.next_level_end;
  return ToDracoMesh(d.mesh.positions, d.mesh.faces);
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> Decoder::Decode(const uint8_t *data, size_t size) {
  return Run(data, size, false);
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> Decoder::DecodePrefix(const uint8_t *data, size_t size) {
  return Run(data, size, true);
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> Decoder::DecodeMeshFromBuffer(draco::DecoderBuffer *in_buffer) {
  if (in_buffer == nullptr) {
    info_ = DecodeInfo();
    info_.error = StreamError::kInvalidArgument;
    return InvalidArgument("no input buffer");
  }
  const uint8_t *data = reinterpret_cast<const uint8_t *>(in_buffer->data_head());
  const size_t size = static_cast<size_t>(in_buffer->remaining_size());
  DRACO_ASSIGN_OR_RETURN(std::unique_ptr<draco::Mesh> mesh, Run(data, size, false));
  in_buffer->Advance(static_cast<int64_t>(info_.bytes_used));
  return mesh;
}

draco::StatusOr<StreamInfo> Inspect(const uint8_t *data, size_t size, StreamError *error) {
  StreamError local = StreamError::kNone;
  StreamError &kind = error != nullptr ? *error : local;
  if (data == nullptr && size > 0) {
    kind = StreamError::kInvalidArgument;
    return InvalidArgument("no data");
  }
  StreamLayout layout;
  DRACO_RETURN_IF_ERROR(ReadLayout(data, size, &layout, &kind));
  const StreamHeader &h = layout.header;
  StreamInfo info;
  info.version_major = h.version_major;
  info.version_minor = h.version_minor;
  info.quantization_bits = h.quantization_bits;
  for (int i = 0; i < 3; ++i) info.origin[i] = h.origin[i];
  info.range = h.range;
  info.predictor = h.predictor == 0 ? "midpoint" : "butterfly";
  info.lifting = h.lifting;
  info.checksums = h.checksums();
  info.num_vertices = h.num_vertices;
  info.num_faces = h.num_faces;
  info.num_levels = h.num_levels;
  info.header_bytes = layout.header_bytes;
  info.base_complete = layout.base_complete;
  info.base_end = layout.base.end;
  for (const LevelLayout &level : layout.levels) {
    info.levels.push_back({level.begin, level.end, level.chunks[0].size, level.chunks[1].size});
  }
  info.next_part_end = layout.next_part_end;
  info.trailing_bytes = layout.trailing_bytes;
  return info;
}

}  // namespace draco_iwavelet
