#include "draco_iwavelet/bitstream/header.h"

#include <cmath>
#include <cstring>
#include <string>

namespace draco_iwavelet {
namespace {

draco::Status Failure(StreamError kind, const std::string &message, StreamError *error) {
  *error = kind;
  const draco::Status::Code code =
      kind == StreamError::kUnsupportedVersion ? draco::Status::UNSUPPORTED_VERSION : draco::Status::DRACO_ERROR;
  return draco::Status(code, "iwavelet stream: " + message);
}

}  // namespace

void WriteHeader(const StreamHeader &header, ByteWriter *out) {
  out->PutBytes(kMagic, 4);
  out->PutU8(header.version_major);
  out->PutU8(header.version_minor);
  out->PutU8(header.quantization_bits);
  out->PutU8(header.predictor);
  out->PutU8(header.lifting ? 1 : 0);
  if (header.version_minor >= 5) out->PutU8(header.flags);
  for (const float o : header.origin) out->PutF32(o);
  out->PutF32(header.range);
  out->PutVarint(header.num_vertices);
  out->PutVarint(header.num_faces);
  out->PutVarint(header.num_levels);
}

draco::Status ReadHeader(ByteReader *in, StreamHeader *header, StreamError *error) {
  const auto truncated = [error] { return Failure(StreamError::kTruncated, "truncated header", error); };
  StreamHeader h;
  uint8_t magic[4];
  for (uint8_t &c : magic) {
    if (!in->GetU8(&c)) return truncated();
  }
  if (std::memcmp(magic, kMagic, 4) != 0) {
    return Failure(StreamError::kBadMagic, "not an iwavelet stream (wrong magic)", error);
  }
  if (!in->GetU8(&h.version_major) || !in->GetU8(&h.version_minor)) return truncated();
  auto features = FeaturesOfVersion(h.version_major, h.version_minor);
  if (!features.ok()) return Failure(StreamError::kUnsupportedVersion, features.status().error_msg_string(), error);
  h.features = features.value();
  uint8_t lifting = 0;
  if (!in->GetU8(&h.quantization_bits) || !in->GetU8(&h.predictor) || !in->GetU8(&lifting)) return truncated();
  if (h.quantization_bits < 1 || h.quantization_bits > 30) {
    return Failure(StreamError::kCorrupt, "quantization bits " + std::to_string(h.quantization_bits) + " out of range",
                   error);
  }
  if (h.predictor > 1) return Failure(StreamError::kCorrupt, "unknown predictor " + std::to_string(h.predictor), error);
  if (lifting > 1) return Failure(StreamError::kCorrupt, "unknown lifting mode " + std::to_string(lifting), error);
  h.lifting = lifting == 1;
  if (h.features.level_frames) {
    if (!in->GetU8(&h.flags)) return truncated();
    if ((h.flags & ~kKnownFlags) != 0) {
      return Failure(StreamError::kUnsupportedVersion, "unknown header flags " + std::to_string(h.flags), error);
    }
  }
  for (float &o : h.origin) {
    if (!in->GetF32(&o)) return truncated();
  }
  if (!in->GetF32(&h.range)) return truncated();
  for (const float v : {h.origin[0], h.origin[1], h.origin[2], h.range}) {
    if (!std::isfinite(v)) return Failure(StreamError::kCorrupt, "quantization parameters are not finite", error);
  }
  for (uint64_t *count : {&h.num_vertices, &h.num_faces, &h.num_levels}) {
    if (in->MalformedVarint()) return Failure(StreamError::kCorrupt, "a malformed count in the header", error);
    if (!in->GetVarint(count)) return truncated();
  }
  if (h.num_levels > kMaxLevels) {
    return Failure(StreamError::kOverLimit,
                   "declares " + std::to_string(h.num_levels) + " levels, more than " + std::to_string(kMaxLevels),
                   error);
  }
  *header = h;
  *error = StreamError::kNone;
  return draco::OkStatus();
}

}  // namespace draco_iwavelet
