#include "testdata/draco_reference.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "draco/compression/decode.h"
#include "draco/compression/encode.h"

namespace draco_iwavelet {
namespace testdata {

draco::StatusOr<IndexedMesh> DracoRoundTrip(const draco::Mesh &mesh, int qp) {
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, qp);
  draco::EncoderBuffer buffer;
  DRACO_RETURN_IF_ERROR(encoder.EncodeMeshToBuffer(mesh, &buffer));
  draco::DecoderBuffer in;
  in.Init(buffer.data(), buffer.size());
  DRACO_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded, draco::Decoder().DecodeMeshFromBuffer(&in));
  return FromDracoMesh(*decoded);
}

const std::vector<draco::GeometryAttribute::Type> &AttributeBitsTypes() {
  using GA = draco::GeometryAttribute;
  static const std::vector<GA::Type> types = {GA::POSITION, GA::NORMAL,  GA::COLOR,  GA::TEX_COORD,
                                              GA::GENERIC,  GA::TANGENT, GA::WEIGHTS};
  return types;
}

int BitsForType(const AttributeBits &bits, draco::GeometryAttribute::Type type) {
  using GA = draco::GeometryAttribute;
  switch (type) {
    case GA::POSITION:
      return bits.position;
    case GA::NORMAL:
      return bits.normal;
    case GA::COLOR:
      return bits.color;
    case GA::TEX_COORD:
      return bits.tex_coord;
    case GA::GENERIC:
      return bits.generic;
    case GA::TANGENT:
      return bits.tangent;
    case GA::WEIGHTS:
      return bits.weights;
    default:
      return 0;
  }
}

namespace {

// Draco 1.5.5's bitstream writes the types after GENERIC (TANGENT, MATERIAL, JOINTS, WEIGHTS) as GENERIC
// (its glTF transcoder gets them back from the glTF file). `decoded` with each attribute's type taken from
// the attribute of `input` with the same unique id (which the bitstream keeps), in a new mesh, so that the
// mesh's index of attributes by type agrees.
draco::StatusOr<std::unique_ptr<draco::Mesh>> WithInputTypes(const draco::Mesh &input, const draco::Mesh &decoded) {
  auto out = std::make_unique<draco::Mesh>();
  out->set_num_points(decoded.num_points());
  out->SetNumFaces(decoded.num_faces());
  for (draco::FaceIndex f(0); f < decoded.num_faces(); ++f) out->SetFace(f, decoded.face(f));
  for (int i = 0; i < decoded.num_attributes(); ++i) {
    const draco::PointAttribute &attribute = *decoded.attribute(i);
    const draco::PointAttribute *source = input.GetAttributeByUniqueId(attribute.unique_id());
    if (source == nullptr || (source->attribute_type() != attribute.attribute_type() &&
                              attribute.attribute_type() != draco::GeometryAttribute::GENERIC)) {
      return draco::Status(draco::Status::DRACO_ERROR,
                           "Draco's decoded attribute " + std::to_string(i) + " matches no input attribute");
    }
    auto restored = std::make_unique<draco::PointAttribute>();
    restored->CopyFrom(attribute);
    restored->set_attribute_type(source->attribute_type());
    out->AddAttribute(std::move(restored));
  }
  return out;
}

}  // namespace

draco::StatusOr<std::unique_ptr<draco::Mesh>> DracoRoundTripMesh(const draco::Mesh &mesh, const AttributeBits &bits) {
  draco::Mesh copy;
  copy.Copy(mesh);
  copy.SetCompressionEnabled(false);
  bool removed = false;
  for (int i = copy.num_attributes() - 1; i >= 0; --i) {
    const draco::GeometryAttribute::Type type = copy.attribute(i)->attribute_type();
    if (type != draco::GeometryAttribute::POSITION && BitsForType(bits, type) < 0) {
      copy.DeleteAttribute(i);
      removed = true;
    }
  }
  if (removed) copy.DeduplicatePointIds();
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, bits.position);
  for (const draco::GeometryAttribute::Type type : AttributeBitsTypes()) {
    if (type != draco::GeometryAttribute::POSITION && BitsForType(bits, type) > 0) {
      encoder.SetAttributeQuantization(type, BitsForType(bits, type));
    }
  }
  draco::EncoderBuffer buffer;
  DRACO_RETURN_IF_ERROR(encoder.EncodeMeshToBuffer(copy, &buffer));
  draco::DecoderBuffer in;
  in.Init(buffer.data(), buffer.size());
  DRACO_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded, draco::Decoder().DecodeMeshFromBuffer(&in));
  return WithInputTypes(copy, *decoded);
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> WithInputAttributeTypes(const draco::Mesh &input,
                                                                      const draco::Mesh &decoded) {
  return WithInputTypes(input, decoded);
}

void ApplyAttributeBits(Encoder *encoder, const AttributeBits &bits) {
  for (const draco::GeometryAttribute::Type type : AttributeBitsTypes()) {
    encoder->SetAttributeQuantization(type, BitsForType(bits, type));
  }
}

std::vector<const draco::PointAttribute *> CanonicalAttributes(const draco::Mesh &mesh) {
  std::vector<const draco::PointAttribute *> attributes;
  for (int type = 0; type < draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT; ++type) {
    const auto t = static_cast<draco::GeometryAttribute::Type>(type);
    for (int i = 0; i < mesh.NumNamedAttributes(t); ++i) attributes.push_back(mesh.GetNamedAttribute(t, i));
  }
  return attributes;
}

namespace {

template <typename T>
void Read(const uint8_t *address, int n, std::vector<double> *out) {
  for (int i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, address + i * sizeof(T), sizeof(T));
    out->push_back(static_cast<double>(v));
  }
}

// The point's value index, or an invalid index (which AttributeValue reads as no value) when the point is
// beyond the attribute's map: a decoded mesh under test is not trusted to be consistent.
draco::AttributeValueIndex SafeMappedIndex(const draco::PointAttribute &attribute, draco::PointIndex point) {
  if (!attribute.is_mapping_identity() && point.value() >= attribute.indices_map_size()) {
    return draco::kInvalidAttributeValueIndex;
  }
  return attribute.mapped_index(point);
}

// Whether face f has two corners on the same position value (Draco's encoder drops such faces; a face
// whose positions only quantization made equal it keeps, and so does the comparison).
bool RepeatsPosition(const draco::Mesh &mesh, draco::FaceIndex f) {
  const draco::PointAttribute *position = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (position == nullptr) return false;
  const draco::Mesh::Face &face = mesh.face(f);
  draco::AttributeValueIndex p[3];
  for (int c = 0; c < 3; ++c) p[c] = SafeMappedIndex(*position, face[c]);
  return p[0] == p[1] || p[1] == p[2] || p[2] == p[0];
}

std::vector<std::vector<double>> Tuples(const draco::Mesh &mesh,
                                        const std::vector<const draco::PointAttribute *> &attributes) {
  std::vector<std::vector<double>> tuples;
  tuples.reserve(3 * static_cast<size_t>(mesh.num_faces()));
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    if (RepeatsPosition(mesh, f)) continue;
    for (int c = 0; c < 3; ++c) {
      std::vector<double> tuple;
      for (const draco::PointAttribute *a : attributes) {
        const std::vector<double> v = AttributeValue(*a, SafeMappedIndex(*a, mesh.face(f)[c]));
        tuple.insert(tuple.end(), v.begin(), v.end());
      }
      tuples.push_back(std::move(tuple));
    }
  }
  std::sort(tuples.begin(), tuples.end());
  return tuples;
}

}  // namespace

std::vector<double> AttributeValue(const draco::PointAttribute &attribute, draco::AttributeValueIndex index) {
  std::vector<double> out;
  const int n = attribute.num_components();
  if (index.value() >= attribute.size()) return out;  // no value: an empty tuple, which never matches one
  const uint8_t *address = attribute.GetAddress(index);
  switch (attribute.data_type()) {
    case draco::DT_INT8:
      Read<int8_t>(address, n, &out);
      break;
    case draco::DT_UINT8:
      Read<uint8_t>(address, n, &out);
      break;
    case draco::DT_INT16:
      Read<int16_t>(address, n, &out);
      break;
    case draco::DT_UINT16:
      Read<uint16_t>(address, n, &out);
      break;
    case draco::DT_INT32:
      Read<int32_t>(address, n, &out);
      break;
    case draco::DT_UINT32:
      Read<uint32_t>(address, n, &out);
      break;
    case draco::DT_INT64:
      Read<int64_t>(address, n, &out);
      break;
    case draco::DT_UINT64:
      Read<uint64_t>(address, n, &out);
      break;
    case draco::DT_FLOAT32:
      Read<float>(address, n, &out);
      break;
    case draco::DT_FLOAT64:
      Read<double>(address, n, &out);
      break;
    case draco::DT_BOOL:
      Read<bool>(address, n, &out);
      break;
    default:
      break;
  }
  return out;
}

std::vector<std::vector<double>> AttributeCornerValues(const draco::Mesh &mesh,
                                                       const draco::PointAttribute &attribute) {
  return Tuples(mesh, {&attribute});
}

std::vector<std::vector<double>> CornerTuples(const draco::Mesh &mesh) {
  return Tuples(mesh, CanonicalAttributes(mesh));
}

std::vector<std::vector<double>> CornerAttributeTuples(const draco::Mesh &mesh) {
  std::vector<const draco::PointAttribute *> attributes = CanonicalAttributes(mesh);
  attributes.erase(std::remove_if(attributes.begin(), attributes.end(),
                                  [](const draco::PointAttribute *a) {
                                    return a->attribute_type() == draco::GeometryAttribute::POSITION;
                                  }),
                   attributes.end());
  return Tuples(mesh, attributes);
}

}  // namespace testdata
}  // namespace draco_iwavelet
