// draco_iwavelet: a progressive, lossless-capable triangle mesh codec for Draco 1.5.5, on an irregular
// wavelet hierarchy (Valette, Kim and Prost). This is the one header a program includes.
//
// The calls have the shapes of Draco's own draco::Encoder and draco::Decoder, so that a program that uses
// Draco switches with a one-line change:
//
//   draco_iwavelet::Encoder encoder;                     // was: draco::Encoder encoder;
//   encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 12);
//   draco::EncoderBuffer buffer;
//   DRACO_RETURN_IF_ERROR(encoder.EncodeMeshToBuffer(mesh, &buffer));
//
//   draco::DecoderBuffer in;
//   in.Init(buffer.data(), buffer.size());
//   draco_iwavelet::Decoder decoder;                     // was: draco::Decoder decoder;
//   DRACO_ASSIGN_OR_RETURN(std::unique_ptr<draco::Mesh> decoded, decoder.DecodeMeshFromBuffer(&in));
//
// What is coded: the positions and triangles of the mesh, as Draco's edgebreaker round trip at the same
// quantization keeps them (docs/input.md), and every other attribute per corner (normals, texture
// coordinates, colours, generic, tangents, joints, weights, with their seams); the decoded values are the
// ones Draco's decoder returns at the same settings, and every level of a stream has all of them.
//
// Thread safety: Encoder and Decoder objects hold only their settings and the last call's statistics;
// calls on different objects may run concurrently. The free functions are safe to call from any thread.
// Untrusted input: every decoding call is safe for any bytes: it fails with a draco::Status and a
// StreamError kind, never reads outside the buffer, and allocates within a fixed multiple of the counts
// it has checked against its limits.
#ifndef DRACO_IWAVELET_IWAVELET_H_
#define DRACO_IWAVELET_IWAVELET_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "draco/attributes/geometry_attribute.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/encoder_buffer.h"
#include "draco/core/status.h"
#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/bitstream/stream_error.h"

namespace draco_iwavelet {

// The format version the encoder writes (docs/bitstream.md); decoders read 0.1 up to it.
constexpr int kFormatVersionMajor = 0;
constexpr int kFormatVersionMinor = 9;

// How much of the hierarchy a stream keeps: the trade between size and progressiveness.
enum class Progression : uint8_t {
  // Every level worth its bytes; for meshes of at most 1024 faces only as many as make it smallest.
  kAuto,
  // Every level the hierarchy finds, down to the smallest base: the most prefixes, a few bytes more.
  kAllLevels,
  // Only the levels that make the stream smaller than coding them in the base: smallest, fewest prefixes.
  kSmallest,
};

struct EncodeOptions {
  int position_quantization_bits = 11;  // 1..30, as draco_encoder -qp
  // Per attribute type besides POSITION (indexed by draco::GeometryAttribute::Type): the bits of Draco's
  // quantization of its float attributes (normals in Draco's octahedral coordinates), as draco_encoder's
  // -qn -qc -qt -qg and draco_transcoder's -qtg -qw; the decoded values are Draco's at the same bits. 0
  // carries the floats exactly; a negative value drops the type's attributes. Integer attributes (joints,
  // integer colours, ...) are carried exactly. Defaults: draco_transcoder's (normal 8, colour 8, texture
  // coordinates 10, generic 8, tangent 8, weights 8; materials and joints, which it does not quantize, 0).
  // Indexed POSITION, NORMAL, COLOR, TEX_COORD, GENERIC, TANGENT, MATERIAL, JOINTS, WEIGHTS.
  std::array<int, draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT> attribute_quantization_bits = {11, 8, 8, 10, 8,
                                                                                                   8,  0, 0, 8};
  // Draco's compression level 0..10 for the embedded base mesh; kAutoCompressionLevel: the smaller of
  // Draco's streams at 7 and at 10.
  static constexpr int kAutoCompressionLevel = -1;
  int compression_level = kAutoCompressionLevel;
  int threads = 2;  // 1..64; the stream is the same for any number
  Progression progression = Progression::kAuto;
  // A CRC-32 after the base and every level (4 bytes each): a damaged stream is refused, not decoded
  // into another mesh.
  bool checksums = true;
};

struct EncodeStats {
  uint32_t input_faces = 0, input_positions = 0;  // of the mesh given (position values, not points)
  uint32_t vertices = 0, faces = 0;               // as coded (after Draco's clean-up)
  // What the clean-up changed: faces with a repeated vertex dropped, unused positions dropped,
  // vertices split at non-manifold places, and (format 0.9 on) faces turned round to agree with their
  // neighbours, which the decoder turns back (docs/input.md).
  uint32_t dropped_faces = 0, unreferenced_positions = 0, split_vertices = 0, reversed_faces = 0;
  uint32_t levels = 0, base_vertices = 0, base_faces = 0;
  int base_compression_level = 0;  // Draco's level for the base
  size_t header_bytes = 0, base_bytes = 0, connectivity_bytes = 0, geometry_bytes = 0, total_bytes = 0;
  size_t reversed_faces_bytes = 0;  // the chunk saying which faces the decoder turns back (0.9 on; 0: none)
  // level_end_bytes[k]: the stream's length up to the end of level k (0: header and base): all that a
  // decoder needs to reconstruct level k.
  std::vector<size_t> level_end_bytes;
  // Per attribute coded besides the positions (in the stream's order): its type and its bytes (base and
  // every level); the types of the attributes dropped (by a negative bit count, or by format 0.5 or older).
  std::vector<draco::GeometryAttribute::Type> attribute_types;
  std::vector<size_t> attribute_bytes;
  std::vector<draco::GeometryAttribute::Type> dropped_attributes;
  // The encoder's choices: the wavelet predictor ("butterfly" or "midpoint"), whether the hierarchy
  // splits edges near their midpoints only, and the share of far splits that decided it; the part size
  // of large levels.
  const char *predictor = "";
  bool near_midpoints = false;
  uint32_t far_split_percent = 0;
  uint32_t part_faces = 0;
  // Wall time: in all, and by stage (Draco's clean-up, the hierarchy, the coding).
  double encode_seconds = 0, cleanup_seconds = 0, hierarchy_seconds = 0, coding_seconds = 0;
};

class Encoder {
 public:
  Encoder() = default;

  // As draco::Encoder, for POSITION and every other type (EncodeOptions::attribute_quantization_bits;
  // a negative value drops the type's attributes).
  void SetAttributeQuantization(draco::GeometryAttribute::Type type, int quantization_bits);
  // As draco::Encoder: compression_level = 10 - encoding_speed for the base mesh (0..10; the decoding
  // speed is not used).
  void SetSpeedOptions(int encoding_speed, int decoding_speed);
  void SetThreads(int threads) { options_.threads = threads; }
  void SetProgression(Progression progression) { options_.progression = progression; }
  void SetChecksums(bool on) { options_.checksums = on; }
  void SetOptions(const EncodeOptions &options) { options_ = options; }
  const EncodeOptions &options() const { return options_; }

  // Encodes the mesh and appends the stream to *out_buffer. Deterministic: the same mesh and options give
  // the same bytes. Fails, with a message that says what is wrong and where, on options out of range
  // and on a mesh that cannot be coded (no positions, no triangle, a face index out of range, a
  // coordinate that is not finite or whose range overflows).
  draco::Status EncodeMeshToBuffer(const draco::Mesh &mesh, draco::EncoderBuffer *out_buffer);
  // The statistics of the last successful encoding.
  const EncodeStats &last_stats() const { return stats_; }

  // Internal tuning (iwavelet_tuning.h); not part of the stable interface.
  struct Tuning;
  void SetTuning(const Tuning &tuning);

 private:
  EncodeOptions options_;
  EncodeStats stats_;
  std::shared_ptr<const Tuning> tuning_;
};

// The name of an attribute type as Draco's enum spells it ("NORMAL", "TEX_COORD", "JOINTS", ...).
std::string AttributeTypeName(int type);

// Reads a mesh file as draco::ReadMeshFromFile does (PLY, OBJ, STL, glTF, GLB), made safe: the path must
// be a regular file, PLY, OBJ and STL files are checked with Draco's own parsing rules before Draco's
// reader runs (Draco 1.5.5's readers crash or allocate without bound on some bad files: a face index of
// -1 or 2,000,000,000, counts beyond the file), and the mesh must pass the checks of
// Encoder::EncodeMeshToBuffer. Every error message starts with the path in quotes.
draco::StatusOr<std::unique_ptr<draco::Mesh>> ReadMeshFile(const std::string &path);

struct DecodeOptions {
  int max_level = -1;  // stop after this level (0 = the base mesh); -1: every level
  // Streams that declare more faces are refused (kOverLimit); memory while decoding stays within about
  // 50 bytes a face of this. A stream with A > 2 attributes may have max_faces / (A - 1) faces (each
  // attribute holds about as much a face again).
  uint64_t max_faces = uint64_t{1} << 24;
  bool verify_checksums = true;  // where the stream has them
  // DecodePrefix also decodes the level the bytes cut short, when they hold its connectivity (streams with
  // positions alone): its new vertices whose details the bytes hold exactly,
  // the others at the wavelet's prediction (a smooth guess); last_info() tells how many. The best mesh
  // the bytes hold, so on by default. A level cut short has no checksum to check (the whole levels
  // before it have theirs checked); where it fails, DecodePrefix gives the finest whole level instead
  // (last_info().partial false). Off: always the finest level the bytes hold whole.
  bool partial_level = true;
};

struct DecodeInfo {
  int level = 0;  // the level decoded (0 = base); with a partial level (DecodeOptions), that level
  // A partial level: its new vertices, and how many of them have their details (the others sit at the
  // wavelet's prediction); next_level_end is then where that level is whole.
  bool partial = false;
  size_t partial_vertices = 0, partial_exact = 0;
  int num_levels = 0;     // in the stream
  size_t bytes_used = 0;  // the stream's bytes up to the end of that level
  // For a prefix: the stream length that holds the next level whole (after a kTruncated failure: the
  // base, or the level the call needs), when the bytes given tell it; 0 when they do not yet (fetch a few
  // more), or when there is no next level to decode.
  size_t next_level_end = 0;
  StreamError error = StreamError::kNone;  // the kind of the last failure
};

class Decoder {
 public:
  Decoder() = default;
  void SetMaxLevel(int level) { options_.max_level = level; }
  void SetOptions(const DecodeOptions &options) { options_ = options; }
  const DecodeOptions &options() const { return options_; }

  // As draco::Decoder: decodes the stream that fills the buffer's remaining bytes (up to options'
  // max_level) into a mesh with a float POSITION attribute and every attribute the stream carries (one
  // point per distinct corner), the values as Draco's decoder returns them, ready for Draco's PLY, OBJ or
  // glTF writers. A stream cut short is an error (kTruncated): see
  // DecodePrefix for progressive loading.
  draco::StatusOr<std::unique_ptr<draco::Mesh>> DecodeMeshFromBuffer(draco::DecoderBuffer *in_buffer);
  // The same on a byte range.
  draco::StatusOr<std::unique_ptr<draco::Mesh>> Decode(const uint8_t *data, size_t size);
  // Streaming: the first `size` bytes of a stream decode to the finest level they hold whole, and (the
  // default, DecodeOptions::partial_level) for streams of positions alone to the level they cut short
  // where they hold its connectivity; last_info() says which, and next_level_end how long the stream must
  // be for the next whole level. Fails (kTruncated) when the bytes do not hold the base yet; corruption
  // inside a level they hold is an error (kCorrupt).
  draco::StatusOr<std::unique_ptr<draco::Mesh>> DecodePrefix(const uint8_t *data, size_t size);
  // The last call's level, sizes and error kind.
  const DecodeInfo &last_info() const { return info_; }

 private:
  draco::StatusOr<std::unique_ptr<draco::Mesh>> Run(const uint8_t *data, size_t size, bool prefix);
  DecodeOptions options_;
  DecodeInfo info_;
};

// A stream's header and layout, read without decoding it (from any prefix that holds the header).
struct LevelRange {
  size_t begin = 0, end = 0;                          // the level's bytes in the stream
  size_t connectivity_bytes = 0, geometry_bytes = 0;  // its connectivity and position chunks
  size_t attribute_bytes = 0;                         // its attribute chunks (0.6 on)
};
// An attribute a stream carries besides the positions (0.6 on), as its header declares it.
struct StreamAttribute {
  int type = 0;        // draco::GeometryAttribute::Type
  int data_type = 0;   // draco::DataType of the decoded values
  int components = 0;  // of the decoded values
  bool normalized = false;
  uint32_t unique_id = 0;
  const char *transform = "";  // "none" (exact), "quantization" or "octahedron" (Draco's)
  int bits = 0;                // of the quantization or octahedral coordinates
};
struct StreamInfo {
  int version_major = 0, version_minor = 0;
  int quantization_bits = 0;
  float origin[3] = {0, 0, 0};
  float range = 0;
  const char *predictor = "";  // "midpoint" or "butterfly"
  bool lifting = false, checksums = false;
  // Faces of the finest level the encoder turned round to orient the input, turned back by the decoder
  // (0.9 on; the clean-up, docs/input.md): the finest level then has fewer vertices than Draco's decode.
  bool reversed_faces = false;
  size_t reversed_faces_bytes = 0;  // the chunk saying which (in the finest level, or the base), once read
  uint64_t num_vertices = 0, num_faces = 0, num_levels = 0;  // of the finest level
  std::vector<StreamAttribute> attributes;
  size_t header_bytes = 0;
  bool base_complete = false;
  size_t base_end = 0;  // the stream's length up to the end of the base
  // The levels the bytes hold whole, coarse to fine.
  std::vector<LevelRange> levels;
  size_t next_part_end = 0;  // as DecodeInfo::next_level_end, for the base or the next level
  size_t trailing_bytes = 0;
};
// Fails on a header that is not whole or not valid (with *error, when given, set to the kind).
draco::StatusOr<StreamInfo> Inspect(const uint8_t *data, size_t size, StreamError *error = nullptr);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_IWAVELET_H_
