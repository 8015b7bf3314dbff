// The stream header (docs/bitstream.md, "Header"): one struct, its writer and its reader. Every stream
// starts with it; the reader checks each field it can check alone and says which kind of failure it met.
#ifndef DRACO_IWAVELET_BITSTREAM_HEADER_H_
#define DRACO_IWAVELET_BITSTREAM_HEADER_H_

#include <array>
#include <cstdint>

#include "draco/core/status.h"
#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/bitstream/format.h"
#include "draco_iwavelet/bitstream/stream_error.h"

namespace draco_iwavelet {

// Header flag bits (0.5 on); a reader refuses a stream with any other bit set.
constexpr uint8_t kFlagChecksums = 1;
constexpr uint8_t kKnownFlags = kFlagChecksums;

struct StreamHeader {
  uint8_t version_major = kVersionMajor;
  uint8_t version_minor = kVersionMinor;
  uint8_t quantization_bits = 11;  // 1..30
  uint8_t predictor = 0;           // 0: midpoint, 1: butterfly (wavelet/lifting.h's Predictor)
  bool lifting = false;            // with the update step of eq. 19-20
  uint8_t flags = 0;               // 0.5 on: kFlagChecksums; 0 before
  // Draco's quantization of the positions: origin (minimum per axis) and range.
  std::array<float, 3> origin = {0, 0, 0};
  float range = 0;
  uint64_t num_vertices = 0, num_faces = 0;  // of the finest level
  uint64_t num_levels = 0;                   // after the base, at most kMaxLevels
  // What the version codes differently (set by ReadHeader; WriteHeader writes the version above).
  FormatFeatures features;

  bool checksums() const { return (flags & kFlagChecksums) != 0; }
};

// Appends the header in the layout of header.version_minor (no flags byte before 0.5).
void WriteHeader(const StreamHeader &header, ByteWriter *out);

// Reads a header: bad magic, an unsupported version or an unknown flag, a value out of range (kCorrupt),
// or too few bytes (kTruncated) fail with *error set to the kind. Safe for untrusted input.
draco::Status ReadHeader(ByteReader *in, StreamHeader *header, StreamError *error);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_BITSTREAM_HEADER_H_
