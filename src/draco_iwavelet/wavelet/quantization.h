// Position quantization exactly as Draco's AttributeQuantizationTransform does it (same origin, range and
// rounding), so that decoded positions are the ones Draco's own decoder returns for the same input and qp.
#ifndef DRACO_IWAVELET_WAVELET_QUANTIZATION_H_
#define DRACO_IWAVELET_WAVELET_QUANTIZATION_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "draco_iwavelet/mesh/int_position.h"

namespace draco_iwavelet {

struct QuantizationParams {
  int bits = 11;  // 1..30
  std::array<float, 3> origin{};
  float range = 0;
};

// Draco's parameters for the position attribute of `mesh` at `bits` (computed over all its position
// values, as draco_encoder does), and the quantized value of every position value.
draco::StatusOr<QuantizationParams> ComputeQuantization(const draco::Mesh &mesh, int bits);
draco::StatusOr<std::vector<IntPosition>> Quantize(const QuantizationParams &params,
                                                   const std::vector<Position> &positions);

// The floats Draco's decoder produces for quantized values (its own dequantization code).
draco::StatusOr<std::vector<Position>> Dequantize(const QuantizationParams &params,
                                                  const std::vector<IntPosition> &values);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_WAVELET_QUANTIZATION_H_
