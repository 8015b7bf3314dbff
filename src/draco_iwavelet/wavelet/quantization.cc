#include "draco_iwavelet/wavelet/quantization.h"

#include <cmath>
#include <memory>
#include <string>

#include "draco/attributes/attribute_quantization_transform.h"
#include "draco/attributes/point_attribute.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// A position attribute of `type` holding `values` (three components each), one value per point.
template <class T>
std::unique_ptr<draco::PointAttribute> AttributeOf(draco::DataType type, const std::vector<std::array<T, 3>> &values) {
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, type, false, sizeof(std::array<T, 3>), 0);
  auto att = std::make_unique<draco::PointAttribute>(ga);
  att->Reset(values.size());
  att->SetIdentityMapping();
  for (size_t i = 0; i < values.size(); ++i) {
    att->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), values[i].data());
  }
  return att;
}

template <class T>
std::vector<std::array<T, 3>> ValuesOf(const draco::PointAttribute &att, size_t count) {
  std::vector<std::array<T, 3>> out(count);
  for (size_t i = 0; i < count; ++i) att.GetValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), out[i].data());
  return out;
}

bool SetTransform(const QuantizationParams &params, draco::AttributeQuantizationTransform *t) {
  return t->SetParameters(params.bits, params.origin.data(), 3, params.range);
}

}  // namespace

draco::StatusOr<QuantizationParams> ComputeQuantization(const draco::Mesh &mesh, int bits) {
  if (bits < 1 || bits > 30) return Error("quantization bits must be 1 to 30, not " + std::to_string(bits));
  const draco::PointAttribute *pos = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (pos == nullptr || pos->size() == 0) return Error("the mesh has no positions");
  // Draco quantizes NaN to garbage and then crashes coding it (draco_encoder too): refused here.
  for (uint32_t i = 0; i < pos->size(); ++i) {
    float v[3];
    if (!pos->ConvertValue<float, 3>(draco::AttributeValueIndex(i), v) || !std::isfinite(v[0]) ||
        !std::isfinite(v[1]) || !std::isfinite(v[2])) {
      return Error("position " + std::to_string(i) + " is not a finite number (NaN or infinity)");
    }
  }
  draco::AttributeQuantizationTransform t;
  if (!t.ComputeParameters(*pos, bits)) return Error("Draco cannot quantize these positions");
  QuantizationParams params;
  params.bits = bits;
  for (int i = 0; i < 3; ++i) params.origin[i] = t.min_value(i);
  params.range = t.range();
  return params;
}

draco::StatusOr<std::vector<IntPosition>> Quantize(const QuantizationParams &params,
                                                   const std::vector<Position> &positions) {
  draco::AttributeQuantizationTransform t;
  if (!SetTransform(params, &t)) return Error("invalid quantization parameters");
  for (size_t i = 0; i < positions.size(); ++i) {
    for (const float x : positions[i]) {
      if (!std::isfinite(x))
        return Error("position " + std::to_string(i) + " is not a finite number (NaN or infinity)");
    }
  }
  const auto source = AttributeOf(draco::DT_FLOAT32, positions);
  auto target = AttributeOf(draco::DT_INT32, std::vector<IntPosition>(positions.size()));
  if (!t.TransformAttribute(*source, {}, target.get())) return Error("quantization failed");
  return ValuesOf<int32_t>(*target, positions.size());
}

draco::StatusOr<std::vector<Position>> Dequantize(const QuantizationParams &params,
                                                  const std::vector<IntPosition> &values) {
  draco::AttributeQuantizationTransform t;
  if (!SetTransform(params, &t)) return Error("invalid quantization parameters");
  const auto source = AttributeOf(draco::DT_INT32, values);
  auto target = AttributeOf(draco::DT_FLOAT32, std::vector<Position>(values.size()));
  if (!t.InverseTransformAttribute(*source, target.get())) return Error("dequantization failed");
  return ValuesOf<float>(*target, values.size());
}

}  // namespace draco_iwavelet
