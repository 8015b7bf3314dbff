// The encoder's base stage: the coarsest level as an embedded Draco edgebreaker stream (docs/bitstream.md,
// "Base mesh"), numbered as Draco's decoder will number it, and the estimate of what a level would cost
// as the base (for the search in coarse_level_search.h).
#ifndef DRACO_IWAVELET_CODEC_BASE_ENCODER_H_
#define DRACO_IWAVELET_CODEC_BASE_ENCODER_H_

#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/mesh/int_position.h"

namespace draco_iwavelet {

// Chooses Draco's edgebreaker level for the base: `compression_level`, or for kAutoCompressionLevel (-1)
// the smaller of the streams at 7 and 10; *used gets the level of the stream returned.
draco::StatusOr<std::vector<char>> EncodeBaseWithDraco(const draco::Mesh &mesh, int compression_level, int *used);

// The base of `h` with `values` (the input's quantized positions) shifted right by low_bits: *bytes the
// Draco stream, *low_bytes the low bits (when low_bits > 0), *base the level as the decoder will number
// it, *compression_level_used Draco's level.
draco::Status EncodeBase(const Hierarchy &h, const std::vector<IntPosition> &values, int requested_level, int low_bits,
                         std::vector<uint8_t> *bytes, std::vector<uint8_t> *low_bytes, RebuiltLevel *base,
                         int *compression_level_used);

// Bytes of the base if `faces` (input indices) were the base.
draco::StatusOr<size_t> BaseBytesEstimate(const std::vector<Face> &faces, const std::vector<IntPosition> &values,
                                          int compression_level, int low_bits);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_BASE_ENCODER_H_
