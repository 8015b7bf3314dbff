#include "draco_iwavelet/wavelet/quantization.h"

#include <memory>
#include <string>

#include "draco/attributes/attribute_quantization_transform.h"
#include "draco/attributes/point_attribute.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) {
  return draco::Status(draco::Status::DRACO_ERROR, message);
}

std::unique_ptr<draco::PointAttribute> MakeAttribute(draco::DataType type, size_t count) {
  draco::GeometryAttribute ga;
  const int64_t stride = 3 * (type == draco::DT_FLOAT32 ? sizeof(float) : sizeof(int32_t));
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, type, false, stride, 0);
  auto att = std::make_unique<draco::PointAttribute>(ga);
  att->Reset(count);
  att->SetIdentityMapping();
  return att;
}

bool SetTransform(const QuantizationParams &params, draco::AttributeQuantizationTransform *t) {
  return t->SetParameters(params.bits, params.origin.data(), 3, params.range);
}

}  // namespace

draco::StatusOr<QuantizationParams> ComputeQuantization(const draco::Mesh &mesh, int bits) {
  if (bits < 1 || bits > 30) return Error("quantization bits must be 1 to 30, not " + std::to_string(bits));
  const draco::PointAttribute *pos = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (pos == nullptr || pos->size() == 0) return Error("the mesh has no positions");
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
  auto source = MakeAttribute(draco::DT_FLOAT32, positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    source->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), positions[i].data());
  }
  auto target = MakeAttribute(draco::DT_INT32, positions.size());
  if (!t.TransformAttribute(*source, {}, target.get())) return Error("quantization failed");
  std::vector<IntPosition> out(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    target->GetValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), out[i].data());
  }
  return out;
}

draco::StatusOr<std::vector<Position>> Dequantize(const QuantizationParams &params,
                                                  const std::vector<IntPosition> &values) {
  draco::AttributeQuantizationTransform t;
  if (!SetTransform(params, &t)) return Error("invalid quantization parameters");
  auto source = MakeAttribute(draco::DT_INT32, values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    source->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), values[i].data());
  }
  auto target = MakeAttribute(draco::DT_FLOAT32, values.size());
  if (!t.InverseTransformAttribute(*source, target.get())) return Error("dequantization failed");
  std::vector<Position> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    target->GetValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), out[i].data());
  }
  return out;
}

}  // namespace draco_iwavelet
