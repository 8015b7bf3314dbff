// The facade's encoding half (iwavelet.h): Encoder, on the codec's encoder (codec/encoder.h).
#include <chrono>
#include <new>
#include <string>

#include "draco_iwavelet/attributes/attribute_quantization.h"
#include "draco_iwavelet/codec/encoder.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/iwavelet_tuning.h"
#include "draco_iwavelet/mesh/input_check.h"

namespace draco_iwavelet {
namespace {

draco::Status InvalidArgument(const std::string &message) {
  return draco::Status(draco::Status::INVALID_PARAMETER, message);
}

// The codec's options for the facade's: user-level settings, then the tuning.
draco::StatusOr<EncoderOptions> CodecOptions(const EncodeOptions &options, const Encoder::Tuning &tuning) {
  if (options.position_quantization_bits < 1 || options.position_quantization_bits > 30) {
    return InvalidArgument("position quantization must be 1 to 30 bits, not " +
                           std::to_string(options.position_quantization_bits));
  }
  if (options.compression_level != EncodeOptions::kAutoCompressionLevel &&
      (options.compression_level < 0 || options.compression_level > 10)) {
    return InvalidArgument("compression level must be 0 to 10 (or automatic), not " +
                           std::to_string(options.compression_level));
  }
  if (options.threads < 1 || options.threads > 64) {
    return InvalidArgument("threads must be 1 to 64, not " + std::to_string(options.threads));
  }
  if (tuning.format_minor < 4 || tuning.format_minor > kFormatVersionMinor) {
    return InvalidArgument("the encoder writes format 0.4 to 0." + std::to_string(kFormatVersionMinor));
  }
  for (int type = 1; type < draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT; ++type) {
    const int bits = options.attribute_quantization_bits[type];
    if (bits > 30) {
      return InvalidArgument(AttributeTypeName(type) + " quantization must be at most 30 bits, not " +
                             std::to_string(bits));
    }
  }
  EncoderOptions o;
  o.quantization_bits = options.position_quantization_bits;
  o.compression_level = options.compression_level == EncodeOptions::kAutoCompressionLevel
                            ? EncoderOptions::kAutoCompressionLevel
                            : options.compression_level;
  o.threads = options.threads;
  o.checksums = options.checksums;
  o.format_minor = tuning.format_minor;
  for (int type = 1; type < draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT; ++type) {
    o.attribute_bits[type] = options.attribute_quantization_bits[type];
  }
  using Drop = EncoderOptions::DropCoarseLevels;
  switch (options.progression) {
    case Progression::kAuto:
      o.drop_costly_coarse_levels = Drop::kSmallMeshes;
      break;
    case Progression::kAllLevels:
      // Every level the merge finds: the hierarchy's own (deepest) stop, not the encoder's (a fifth);
      // levels are still cut into parts as the encoder cuts them.
      o.drop_costly_coarse_levels = Drop::kNever;
      o.hierarchy = HierarchyOptions();
      o.hierarchy.level.part_faces = kCodecPartFaces;
      break;
    case Progression::kSmallest:
      o.drop_costly_coarse_levels = Drop::kAlways;
      break;
  }
  using TP = Encoder::Tuning::Predictor;
  o.choose_predictor = tuning.predictor == TP::kAuto;
  o.predictor = tuning.predictor == TP::kMidpoint ? Predictor::kMidpoint : Predictor::kButterfly;
  using TN = Encoder::Tuning::NearMidpoints;
  using Near = EncoderOptions::NearMidpoints;
  o.near_midpoints = tuning.near_midpoints == TN::kAuto    ? Near::kAuto
                     : tuning.near_midpoints == TN::kNever ? Near::kNever
                                                           : Near::kAlways;
  o.lifting = tuning.lifting;
  o.weighted_update = tuning.weighted_update;
  if (tuning.part_faces >= 0) {
    if (tuning.part_faces > INT32_MAX) return InvalidArgument("part faces must be 0 to 2^31 - 1");
    o.hierarchy.level.part_faces = static_cast<uint32_t>(tuning.part_faces);
  }
  return o;
}

}  // namespace

void Encoder::SetAttributeQuantization(draco::GeometryAttribute::Type type, int quantization_bits) {
  if (type == draco::GeometryAttribute::POSITION) {
    options_.position_quantization_bits = quantization_bits;
  } else if (type > draco::GeometryAttribute::POSITION && type < draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT) {
    options_.attribute_quantization_bits[type] = quantization_bits;
  }
}

void Encoder::SetSpeedOptions(int encoding_speed, int /*decoding_speed*/) {
  options_.compression_level = 10 - encoding_speed;
}

void Encoder::SetTuning(const Tuning &tuning) { tuning_ = std::make_shared<const Tuning>(tuning); }

draco::Status Encoder::EncodeMeshToBuffer(const draco::Mesh &mesh, draco::EncoderBuffer *out_buffer) {
  if (out_buffer == nullptr) return InvalidArgument("no output buffer");
  const auto start = std::chrono::steady_clock::now();
  DRACO_ASSIGN_OR_RETURN(const EncoderOptions options, CodecOptions(options_, tuning_ ? *tuning_ : Tuning()));
  DRACO_RETURN_IF_ERROR(CheckMeshForEncoding(mesh));
  EncodeStats stats;
  EncoderStats codec_stats;
  std::vector<uint8_t> bytes;
  try {
    DRACO_ASSIGN_OR_RETURN(bytes, draco_iwavelet::Encode(mesh, options, &codec_stats));
  } catch (const std::bad_alloc &) {
    return draco::Status(draco::Status::DRACO_ERROR, "out of memory while encoding the mesh");
  }
  stats.input_faces = codec_stats.cleanup.input_faces;
  stats.input_positions = codec_stats.cleanup.input_values;
  stats.vertices = codec_stats.vertices;
  stats.faces = codec_stats.faces;
  stats.dropped_faces = codec_stats.cleanup.dropped_faces;
  stats.unreferenced_positions = codec_stats.cleanup.unreferenced_values;
  stats.split_vertices = codec_stats.cleanup.split_vertices;
  stats.reversed_faces = codec_stats.cleanup.reversed_faces;
  stats.levels = codec_stats.levels;
  stats.base_vertices = codec_stats.base_vertices;
  stats.base_faces = codec_stats.base_faces;
  stats.base_compression_level = codec_stats.base_compression_level;
  stats.header_bytes = codec_stats.header_bytes;
  stats.base_bytes = codec_stats.base_bytes;
  stats.connectivity_bytes = codec_stats.connectivity_bytes;
  stats.geometry_bytes = codec_stats.geometry_bytes;
  stats.reversed_faces_bytes = codec_stats.reversed_faces_bytes;
  stats.total_bytes = codec_stats.total_bytes;
  stats.level_end_bytes = codec_stats.prefix_bytes;
  stats.predictor = codec_stats.predictor == Predictor::kMidpoint ? "midpoint" : "butterfly";
  stats.near_midpoints = codec_stats.near_midpoints;
  stats.far_split_percent = codec_stats.far_split_percent;
  stats.part_faces = options.hierarchy.level.part_faces;
  stats.cleanup_seconds = codec_stats.cleanup_seconds;
  stats.hierarchy_seconds = codec_stats.hierarchy_seconds;
  stats.coding_seconds = codec_stats.coding_seconds;
  for (size_t i = 0; i < codec_stats.attributes.size(); ++i) {
    stats.attribute_types.push_back(static_cast<draco::GeometryAttribute::Type>(codec_stats.attributes[i].type));
    stats.attribute_bytes.push_back(codec_stats.attribute_bytes[i]);
  }
  stats.dropped_attributes = codec_stats.dropped_attributes;
  if (!out_buffer->Encode(bytes.data(), bytes.size())) return draco::Status(draco::Status::DRACO_ERROR, "cannot write");
  stats.encode_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats_ = std::move(stats);
  return draco::OkStatus();
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> ReadMeshFile(const std::string &path) {
  return ReadMeshForEncoding(path);
}

}  // namespace draco_iwavelet
