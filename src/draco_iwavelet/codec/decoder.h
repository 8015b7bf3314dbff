// The iwavelet decoder driver: the header and framing through bitstream/layout.h, then the base and
// one level after another, each through the same per-level step (DecodeLevel in decoder.cc). Every byte is treated as
// hostile: each declared count is checked before it is used, every failure is a draco::Status with a
// message naming the level and the part, and its kind (bitstream/stream_error.h).
#ifndef DRACO_IWAVELET_CODEC_DECODER_H_
#define DRACO_IWAVELET_CODEC_DECODER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/bitstream/stream_error.h"
#include "draco_iwavelet/codec/level_stages.h"
#include "draco_iwavelet/mesh/draco_conversion.h"

namespace draco_iwavelet {

struct DecoderOptions {
  int max_level = -1;  // stop after this level (0 = the base mesh); -1 decodes all
  // Streams that declare more faces are refused; memory while decoding stays within about 50 bytes a face.
  uint64_t max_faces = uint64_t{1} << 24;
  // A prefix of a stream decodes to the finest level it holds whole (instead of failing as truncated);
  // it must still hold the base. Corruption inside a level it holds whole is an error either way.
  bool allow_prefix = false;
  // With allow_prefix: also the level the bytes cut short, when they hold its connectivity chunk (and the
  // stream has no attributes besides the positions): the new vertices whose details the bytes hold,
  // exactly, the others at the wavelet's prediction (with the update step, the update of the details it
  // holds undone). A level cut short has no checksum to check.
  bool partial_level = false;
  // Check the CRC-32 of the base and of every level decoded, where the stream has them (0.5 on).
  bool verify_checksums = true;
};

struct DecodedMesh {
  IndexedMesh mesh;  // positions dequantized exactly as Draco's decoder does
  // The attributes besides the positions (0.6 on): as the header declares them, and per attribute the
  // value of every corner of mesh.faces (corner 3 f + k) and the values, still as coded integers
  // (MakeDracoAttribute, attributes/attribute_quantization.h, gives Draco's floats).
  std::vector<AttributeDescriptor> attribute_descriptors;
  std::vector<AttributeState> attributes;
  int level = 0;  // the level decoded (0 = base); with a partial level, that level
  // A partial level (DecoderOptions::partial_level): its new vertices, and how many of them (the first in
  // the geometry chunk's order) have their details.
  bool partial = false;
  size_t partial_vertices = 0, partial_exact = 0;
  int num_levels = 0;     // in the stream
  size_t bytes_used = 0;  // the stream's bytes up to the end of that level
  // The stream length that holds the next level whole, when the bytes given tell it (0 when they do not
  // yet, or when there is no next level to decode).
  size_t next_level_end = 0;
};

// Decodes a stream, or with options.allow_prefix the first `size` bytes of one. On failure *error (when
// given) gets the kind.
draco::StatusOr<DecodedMesh> Decode(const uint8_t *data, size_t size, const DecoderOptions &options,
                                    StreamError *error = nullptr);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_DECODER_H_
