// The encoder's search for the coarse levels to leave out (EncoderOptions::drop_costly_coarse_levels):
// where Draco's coding of a finer level as the base costs less than the coarser levels' code.
#ifndef DRACO_IWAVELET_CODEC_COARSE_LEVEL_SEARCH_H_
#define DRACO_IWAVELET_CODEC_COARSE_LEVEL_SEARCH_H_

#include <cstddef>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/mesh/int_position.h"

namespace draco_iwavelet {

// The hierarchy without its coarsest `k` levels: level k becomes the base (finest: the input).
Hierarchy WithoutCoarsestLevels(const Hierarchy &h, size_t k, const CornerTable &finest);

// Of a stream of `h` with header_bytes, total_bytes and prefix_bytes[k] (the end of level k): the number
// of coarsest levels whose leaving out makes it smallest by the base estimate (BaseBytesEstimate at
// compression_level), searched coarse to fine until the cost has risen twice in a row.
draco::StatusOr<size_t> CoarseLevelsToDrop(const Hierarchy &h, const CornerTable &finest,
                                           const std::vector<IntPosition> &values, int compression_level, int low_bits,
                                           size_t header_bytes, size_t total_bytes,
                                           const std::vector<size_t> &prefix_bytes);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_COARSE_LEVEL_SEARCH_H_
