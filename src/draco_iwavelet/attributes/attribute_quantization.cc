#include "draco_iwavelet/attributes/attribute_quantization.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "draco/attributes/attribute_quantization_transform.h"
#include "draco/compression/attributes/normal_compression_utils.h"
#include "draco/core/quantization_utils.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// The integer range of a data type carried as it is (floats as bit patterns cover all of int32).
bool FitsDataType(uint8_t data_type, int32_t v) {
  switch (data_type) {
    case draco::DT_INT8:
      return v >= INT8_MIN && v <= INT8_MAX;
    case draco::DT_UINT8:
      return v >= 0 && v <= UINT8_MAX;
    case draco::DT_INT16:
      return v >= INT16_MIN && v <= INT16_MAX;
    case draco::DT_UINT16:
      return v >= 0 && v <= UINT16_MAX;
    case draco::DT_BOOL:
      return v == 0 || v == 1;
    default:
      return true;  // INT32, UINT32 (bit pattern), FLOAT32 (bit pattern)
  }
}

// The value of component `c` of an attribute carried as it is, as the integer the stream holds.
int32_t RawComponent(const draco::PointAttribute &a, draco::AttributeValueIndex v, int c) {
  const uint8_t *p = a.GetAddress(v) + c * draco::DataTypeLength(a.data_type());
  switch (a.data_type()) {
    case draco::DT_INT8:
      return *reinterpret_cast<const int8_t *>(p);
    case draco::DT_UINT8:
    case draco::DT_BOOL:
      return *p;
    case draco::DT_INT16: {
      int16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    case draco::DT_UINT16: {
      uint16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    default: {  // INT32, UINT32, FLOAT32: the 32 bits
      int32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
  }
}

}  // namespace

AttributeBits DefaultAttributeBits() {
  AttributeBits bits;
  bits.fill(8);
  bits[draco::GeometryAttribute::POSITION] = 11;
  bits[draco::GeometryAttribute::TEX_COORD] = 10;
  bits[draco::GeometryAttribute::MATERIAL] = 0;  // draco_transcoder quantizes neither
  bits[draco::GeometryAttribute::JOINTS] = 0;
  return bits;
}

std::string AttributeTypeName(int type) {
  static const char *const kNames[] = {"POSITION", "NORMAL",   "COLOR",  "TEX_COORD", "GENERIC",
                                       "TANGENT",  "MATERIAL", "JOINTS", "WEIGHTS"};
  constexpr int kCount = static_cast<int>(sizeof(kNames) / sizeof(kNames[0]));
  return type >= 0 && type < kCount ? kNames[type] : "type " + std::to_string(type);
}

draco::StatusOr<std::vector<QuantizedAttribute>> QuantizeAttributes(
    const draco::Mesh &mesh, const AttributeBits &bits, std::vector<draco::GeometryAttribute::Type> *dropped) {
  std::vector<QuantizedAttribute> out;
  for (int32_t i = 0; i < mesh.num_attributes(); ++i) {
    const draco::PointAttribute &a = *mesh.attribute(i);
    const int type = a.attribute_type();
    if (type == draco::GeometryAttribute::POSITION) continue;
    const std::string name = "attribute " + std::to_string(i) + " (" + AttributeTypeName(type) + ")";
    if (type < 0 || type >= draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT) {
      return Error(name + ": a type this format does not code");
    }
    if (bits[type] < 0) {
      if (dropped != nullptr) dropped->push_back(a.attribute_type());
      continue;
    }
    if (!IsCodedDataType(a.data_type())) {
      return Error(name + ": data type " + std::to_string(a.data_type()) +
                   " is not coded (8 to 32-bit integers, bool and 32-bit float are)");
    }
    if (a.num_components() < 1 || a.num_components() > 4) {
      return Error(name + ": " + std::to_string(a.num_components()) + " components (1 to 4 are coded)");
    }
    if (a.size() == 0) return Error(name + ": no values");
    QuantizedAttribute q;
    AttributeDescriptor &d = q.descriptor;
    d.type = static_cast<uint8_t>(type);
    d.data_type = static_cast<uint8_t>(a.data_type());
    d.components = static_cast<uint8_t>(a.num_components());
    d.normalized = a.normalized();
    d.unique_id = a.unique_id();
    const bool is_float = a.data_type() == draco::DT_FLOAT32;
    const int b = bits[type];
    if (is_float && b > 0 && type == draco::GeometryAttribute::NORMAL && a.num_components() == 3) {
      if (b < 2 || b > 30) return Error(name + ": normals take 2 to 30 bits, not " + std::to_string(b));
      d.transform = AttributeTransform::kOctahedron;
      d.bits = static_cast<uint8_t>(b);
    } else if (is_float && b > 0) {
      if (b > 30) return Error(name + ": 1 to 30 bits, not " + std::to_string(b));
      // Draco's parameters do not catch every NaN (one between finite values passes).
      for (uint32_t v = 0; v < a.size(); ++v) {
        float value[4];
        a.GetValue(draco::AttributeValueIndex(v), value);
        for (int c = 0; c < a.num_components(); ++c) {
          if (!std::isfinite(value[c])) return Error(name + ": value " + std::to_string(v) + " is not finite");
        }
      }
      draco::AttributeQuantizationTransform transform;
      if (!transform.ComputeParameters(a, b)) {
        return Error(name + ": Draco cannot quantize its values (a value is not finite)");
      }
      d.transform = AttributeTransform::kQuantization;
      d.bits = static_cast<uint8_t>(b);
      for (int c = 0; c < d.components; ++c) d.min[c] = transform.min_value(c);
      d.range = transform.range();
      if (!std::isfinite(d.range))
        return Error(name + ": its values span more than a float holds (quantize at 0 bits)");
      // The quantizer scales by (2^bits - 1) / range: a range of denormals makes that infinite.
      if (!std::isfinite(static_cast<float>((1u << d.bits) - 1) / d.range)) {
        return Error(name + ": its values span too small a range to quantize (quantize at 0 bits)");
      }
    }
    // Every value of the attribute as integers, then the distinct ones.
    const int n = d.coded_components();
    const uint32_t size = static_cast<uint32_t>(a.size());
    std::vector<int32_t> all(size_t{size} * n);
    if (d.transform == AttributeTransform::kOctahedron) {
      draco::OctahedronToolBox octahedron;
      octahedron.SetQuantizationBits(d.bits);
      for (uint32_t v = 0; v < size; ++v) {
        float value[3];
        a.GetValue(draco::AttributeValueIndex(v), value);
        // Draco's conversion turns an infinite component into NaN and casts it to int32 (undefined).
        if (!std::isfinite(value[0]) || !std::isfinite(value[1]) || !std::isfinite(value[2])) {
          return Error(name + ": value " + std::to_string(v) + " is not finite");
        }
        octahedron.FloatVectorToQuantizedOctahedralCoords(value, &all[2 * v], &all[2 * v + 1]);
      }
    } else if (d.transform == AttributeTransform::kQuantization) {
      draco::Quantizer quantizer;
      quantizer.Init(d.range, static_cast<int32_t>((1u << d.bits) - 1));
      for (uint32_t v = 0; v < size; ++v) {
        float value[4];
        a.GetValue(draco::AttributeValueIndex(v), value);
        for (int c = 0; c < n; ++c) all[size_t{v} * n + c] = quantizer.QuantizeFloat(value[c] - d.min[c]);
      }
    } else {
      for (uint32_t v = 0; v < size; ++v) {
        for (int c = 0; c < n; ++c) {
          const int32_t x = RawComponent(a, draco::AttributeValueIndex(v), c);
          if (!FitsDataType(d.data_type, x)) {
            return Error(name + ": value " + std::to_string(v) + " is not a " +
                         (d.data_type == draco::DT_BOOL ? std::string("bool (0 or 1)") : std::string("valid value")));
          }
          all[size_t{v} * n + c] = x;
        }
      }
    }
    std::vector<uint32_t> order(size);
    std::iota(order.begin(), order.end(), 0u);
    const auto less = [&](uint32_t x, uint32_t y) {
      return std::lexicographical_compare(&all[size_t{x} * n], &all[size_t{x} * n] + n, &all[size_t{y} * n],
                                          &all[size_t{y} * n] + n);
    };
    std::sort(order.begin(), order.end(), less);
    std::vector<uint32_t> id(size);
    for (uint32_t k = 0; k < size; ++k) {
      if (k == 0 || less(order[k - 1], order[k])) {
        q.values.insert(q.values.end(), &all[size_t{order[k]} * n], &all[size_t{order[k]} * n] + n);
      }
      id[order[k]] = static_cast<uint32_t>(q.values.size() / n - 1);
    }
    q.point_value.resize(mesh.num_points());
    for (uint32_t p = 0; p < mesh.num_points(); ++p) {
      const draco::AttributeValueIndex v = a.mapped_index(draco::PointIndex(p));
      if (v.value() >= size) return Error(name + ": point " + std::to_string(p) + " maps to no value");
      q.point_value[p] = id[v.value()];
    }
    out.push_back(std::move(q));
  }
  return out;
}

draco::StatusOr<std::unique_ptr<draco::PointAttribute>> MakeDracoAttribute(const AttributeDescriptor &d,
                                                                           const int32_t *values, size_t count) {
  auto attribute = std::make_unique<draco::PointAttribute>();
  const draco::DataType data_type = static_cast<draco::DataType>(d.data_type);
  attribute->Init(static_cast<draco::GeometryAttribute::Type>(d.type), d.components, data_type, d.normalized, count);
  attribute->set_unique_id(d.unique_id);
  const int n = d.coded_components();
  if (d.transform == AttributeTransform::kOctahedron) {
    draco::OctahedronToolBox octahedron;
    if (!octahedron.SetQuantizationBits(d.bits)) return Error("octahedral bits out of range");
    const int32_t top = octahedron.max_value();  // 2^bits - 2: Draco's coordinates never reach 2^bits - 1
    for (size_t v = 0; v < count; ++v) {
      const int32_t s = values[2 * v], t = values[2 * v + 1];
      if (s < 0 || s > top || t < 0 || t > top) return Error("an octahedral coordinate out of range");
      float normal[3];
      octahedron.QuantizedOctahedralCoordsToUnitVector(s, t, normal);
      attribute->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(v)), normal);
    }
  } else if (d.transform == AttributeTransform::kQuantization) {
    draco::Dequantizer dequantizer;
    if (!dequantizer.Init(d.range, static_cast<int32_t>((1u << d.bits) - 1))) return Error("a bad quantization range");
    // From 24 bits on Draco's quantizer (float arithmetic) gives the top of the range as 2^bits, one above
    // its largest value; nothing else above or below.
    const int32_t top = static_cast<int32_t>(1u << d.bits);
    for (size_t v = 0; v < count; ++v) {
      float value[4];
      for (int c = 0; c < n; ++c) {
        if (values[v * n + c] < 0 || values[v * n + c] > top) return Error("a quantized value out of range");
        value[c] = dequantizer.DequantizeFloat(values[v * n + c]) + d.min[c];
      }
      attribute->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(v)), value);
    }
  } else {
    const int length = draco::DataTypeLength(data_type);
    uint8_t bytes[16];
    for (size_t v = 0; v < count; ++v) {
      for (int c = 0; c < n; ++c) {
        const int32_t x = values[v * n + c];
        if (!FitsDataType(d.data_type, x)) return Error("a value out of its data type's range");
        switch (length) {
          case 1:
            bytes[c] = static_cast<uint8_t>(x);
            break;
          case 2: {
            const uint16_t y = static_cast<uint16_t>(x);
            std::memcpy(bytes + 2 * c, &y, 2);
            break;
          }
          default:
            std::memcpy(bytes + 4 * c, &x, 4);
        }
      }
      attribute->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(v)), bytes);
    }
  }
  return attribute;
}

}  // namespace draco_iwavelet
