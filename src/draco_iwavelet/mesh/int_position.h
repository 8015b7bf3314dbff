// A quantized position: the three integers Draco's quantization (wavelet/quantization.h) makes of a float
// position. The one type of position the hierarchy, the wavelets and the coders work on.
#ifndef DRACO_IWAVELET_MESH_INT_POSITION_H_
#define DRACO_IWAVELET_MESH_INT_POSITION_H_

#include <array>
#include <cstdint>

namespace draco_iwavelet {

using IntPosition = std::array<int32_t, 3>;

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_MESH_INT_POSITION_H_
