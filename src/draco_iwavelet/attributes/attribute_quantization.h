// The attributes besides the positions as integers, the way Draco 1.5.5 quantizes them, and back. The
// encoder quantizes each float attribute with Draco's own parameters (AttributeQuantizationTransform's
// minimum and range over every value of the attribute; Draco's octahedral coordinates for normals), so
// that the values a decoder gives back are the floats Draco's decoder gives for the same input and bits.
// Integer attributes, and float attributes at 0 bits, are carried exactly.
#ifndef DRACO_IWAVELET_ATTRIBUTES_ATTRIBUTE_QUANTIZATION_H_
#define DRACO_IWAVELET_ATTRIBUTES_ATTRIBUTE_QUANTIZATION_H_

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "draco/attributes/point_attribute.h"
#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/iwavelet.h"  // AttributeTypeName

namespace draco_iwavelet {

// Bits per attribute type, as draco_encoder's -qn, -qt, -qc, -qg and draco_transcoder's -qtg, -qw name
// them: a negative value drops every attribute of the type, 0 carries float values exactly (Draco's
// behaviour without a quantization). POSITION's entry is not used here.
using AttributeBits = std::array<int, draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT>;
// Draco's command-line defaults: normals 8, texture coordinates 10, colours 8, generic 8, tangents 8,
// weights 8; materials and joints 0 (draco_transcoder quantizes neither; they are integers in glTF).
AttributeBits DefaultAttributeBits();

// One attribute of a mesh as integers: every distinct coded value once.
struct QuantizedAttribute {
  AttributeDescriptor descriptor;
  std::vector<int32_t> values;        // descriptor.coded_components() integers per value
  std::vector<uint32_t> point_value;  // per point of the mesh, the index of its value
};

// The attributes of `mesh` besides POSITION, in the mesh's order, quantized as Draco quantizes them at
// `bits`. *dropped (when given) gets the type of each attribute left out by a negative bit count. Fails,
// naming the attribute, on one this format cannot carry (a data type other than 8 to 32-bit integers,
// bools and 32-bit floats, more than 4 components, values Draco cannot quantize).
draco::StatusOr<std::vector<QuantizedAttribute>> QuantizeAttributes(
    const draco::Mesh &mesh, const AttributeBits &bits, std::vector<draco::GeometryAttribute::Type> *dropped);

// A Draco attribute of `count` values from their coded integers (descriptor.coded_components() each),
// dequantized as Draco's decoder dequantizes them; identity mapping (the caller maps points). Fails on
// a value the data type cannot hold. Safe for untrusted values.
draco::StatusOr<std::unique_ptr<draco::PointAttribute>> MakeDracoAttribute(const AttributeDescriptor &descriptor,
                                                                           const int32_t *values, size_t count);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_ATTRIBUTES_ATTRIBUTE_QUANTIZATION_H_
