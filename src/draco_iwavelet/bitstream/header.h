// The stream header (docs/bitstream.md, "Header"): one struct, its writer and its reader. Every stream
// starts with it; the reader checks each field it can check alone and says which kind of failure it met.
#ifndef DRACO_IWAVELET_BITSTREAM_HEADER_H_
#define DRACO_IWAVELET_BITSTREAM_HEADER_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco/core/status.h"
#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/bitstream/format.h"
#include "draco_iwavelet/bitstream/stream_error.h"

namespace draco_iwavelet {

// Header flag bits (0.5 on); a reader refuses a stream with any other bit set. Bit 1 (0.9 on): the
// finest level has faces turned round, and one more chunk saying which (FormatFeatures::reversed_faces).
constexpr uint8_t kFlagChecksums = 1;
constexpr uint8_t kFlagReversedFaces = 2;
inline uint8_t KnownFlags(const FormatFeatures &features) {
  return kFlagChecksums | (features.reversed_faces ? kFlagReversedFaces : 0);
}

// How an attribute's values are coded (0.6 on): as integers, one per coded component.
enum class AttributeTransform : uint8_t {
  kNone = 0,          // the values themselves: integers as they are, 32-bit floats as their bit patterns
  kQuantization = 1,  // Draco's AttributeQuantizationTransform: origin `min`, `range`, `bits`
  kOctahedron = 2,    // Draco's AttributeOctahedronTransform of unit 3-vectors: two coordinates of `bits`
};

// One attribute besides the positions, as the header declares it: what the decoder gives back (Draco's
// type, data type and components, its unique id) and how its values are coded.
struct AttributeDescriptor {
  uint8_t type = 0;        // draco::GeometryAttribute::Type, not POSITION
  uint8_t data_type = 0;   // draco::DataType of the decoded values
  uint8_t components = 0;  // 1..4 (3 for kOctahedron)
  bool normalized = false;
  uint32_t unique_id = 0;
  AttributeTransform transform = AttributeTransform::kNone;
  uint8_t bits = 0;  // kQuantization: 1..30; kOctahedron: 2..30; kNone: 0
  std::array<float, 4> min = {0, 0, 0, 0};
  float range = 0;
  // 0.7 on, TANGENT only: 1 + the index in the header's list of the texture coordinates (two quantized
  // components) and of the normals (octahedral) its direction is predicted with, each before it; 0 none.
  uint8_t uv_reference = 0, normal_reference = 0;

  int coded_components() const { return transform == AttributeTransform::kOctahedron ? 2 : components; }
};

struct StreamHeader {
  uint8_t version_major = kVersionMajor;
  uint8_t version_minor = kVersionMinor;
  uint8_t quantization_bits = 11;  // 1..30
  uint8_t predictor = 0;           // 0: midpoint, 1: butterfly (wavelet/lifting.h's Predictor)
  bool lifting = false;            // with the update step of eq. 19-20
  bool weighted_update = false;    // 0.7 on, with lifting: its weights from the faces (K(tau) of eq. 9)
  uint8_t flags = 0;               // 0.5 on: kFlagChecksums, 0.9 on also kFlagReversedFaces; 0 before
  // Draco's quantization of the positions: origin (minimum per axis) and range.
  std::array<float, 3> origin = {0, 0, 0};
  float range = 0;
  uint64_t num_vertices = 0, num_faces = 0;     // of the finest level
  uint64_t num_levels = 0;                      // after the base, at most kMaxLevels
  std::vector<AttributeDescriptor> attributes;  // 0.6 on, at most kMaxAttributes
  // What the version codes differently (set by ReadHeader; WriteHeader writes the version above).
  FormatFeatures features;

  bool checksums() const { return (flags & kFlagChecksums) != 0; }
  bool reversed_faces() const { return (flags & kFlagReversedFaces) != 0; }
};

// The data types whose values a stream can carry (8 to 32-bit integers, bool, 32-bit float).
bool IsCodedDataType(uint8_t data_type);

// Appends the header in the layout of header.version_minor (no flags byte before 0.5).
void WriteHeader(const StreamHeader &header, ByteWriter *out);

// Reads a header: bad magic, an unsupported version or an unknown flag, a value out of range (kCorrupt),
// or too few bytes (kTruncated) fail with *error set to the kind. Safe for untrusted input.
draco::Status ReadHeader(ByteReader *in, StreamHeader *header, StreamError *error);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_BITSTREAM_HEADER_H_
