// The iwavelet decoder. Every byte is treated as hostile: each declared count is checked before it is
// used, and every failure is a draco::Status with a message.
#ifndef DRACO_IWAVELET_CODEC_DECODER_H_
#define DRACO_IWAVELET_CODEC_DECODER_H_

#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/mesh/draco_conversion.h"

namespace draco_iwavelet {

struct DecoderOptions {
  int max_level = -1;                  // stop after this level (0 = the base mesh); -1 decodes all
  // Streams that declare more faces are refused; memory while decoding stays within about 50 bytes a face.
  uint64_t max_faces = uint64_t{1} << 24;
};

struct DecodedMesh {
  IndexedMesh mesh;      // positions dequantized exactly as Draco's decoder does
  int level = 0;         // the level decoded (0 = base)
  int num_levels = 0;    // in the stream
};

draco::StatusOr<DecodedMesh> Decode(const uint8_t *data, size_t size, const DecoderOptions &options);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_DECODER_H_
