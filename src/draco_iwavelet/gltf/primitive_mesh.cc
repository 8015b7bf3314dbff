#include "draco_iwavelet/gltf/primitive_mesh.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>

#include "draco/attributes/point_attribute.h"
#include "draco/core/draco_types.h"

namespace draco_iwavelet {
namespace gltf {
namespace {

using draco::GeometryAttribute;

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

draco::DataType DataTypeOf(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return draco::DT_INT8;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return draco::DT_UINT8;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return draco::DT_INT16;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return draco::DT_UINT16;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return draco::DT_UINT32;
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return draco::DT_FLOAT32;
    default:
      return draco::DT_INVALID;
  }
}

// Where an accessor's elements are: checked against its bufferView and buffer (an accessor without one,
// all zeros in glTF, is refused: WhyNotCompressible passes such primitives through).
struct ElementView {
  const uint8_t *base = nullptr;
  size_t stride = 0, element = 0;
  uint32_t count = 0;
  int components = 0;
  draco::DataType data_type = draco::DT_INVALID;
  bool normalized = false;
  const uint8_t *At(uint32_t i) const { return base + stride * i; }
};

draco::StatusOr<ElementView> ViewOf(const gltf_model::Model &model, int index, const std::string &what) {
  const std::string name = what + " (accessor " + std::to_string(index) + ")";
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) return Error(name + " does not exist");
  const gltf_model::Accessor &accessor = model.accessors[static_cast<size_t>(index)];
  ElementView view;
  view.data_type = DataTypeOf(accessor.componentType);
  view.components = gltf_model::GetNumComponentsInType(static_cast<uint32_t>(accessor.type));
  if (view.data_type == draco::DT_INVALID || view.components < 1 || view.components > 4) {
    return Error(name + " has a component type or type glTF vertex data cannot have");
  }
  view.element = draco::DataTypeLength(view.data_type) * static_cast<size_t>(view.components);
  view.normalized = accessor.normalized;
  if (accessor.count > std::numeric_limits<uint32_t>::max() / 4) return Error(name + " has too many elements");
  view.count = static_cast<uint32_t>(accessor.count);
  if (accessor.bufferView < 0) return Error(name + ": no bufferView");
  DRACO_ASSIGN_OR_RETURN(const auto bytes, BufferViewBytes(model, accessor.bufferView, name));
  view.stride = model.bufferViews[static_cast<size_t>(accessor.bufferView)].byteStride;
  if (view.stride == 0) view.stride = view.element;
  const uint64_t last =
      view.count == 0 ? 0 : uint64_t{accessor.byteOffset} + uint64_t{view.stride} * (view.count - 1) + view.element;
  if (view.stride < view.element || last > bytes.second)
    return Error(name + ": its elements lie outside its bufferView");
  view.base = bytes.first + accessor.byteOffset;
  return view;
}

uint32_t ReadIndex(const ElementView &view, uint32_t i) {
  const uint8_t *p = view.At(i);
  switch (view.data_type) {
    case draco::DT_UINT8:
      return *p;
    case draco::DT_UINT16: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

double ComponentValue(const uint8_t *p, draco::DataType type) {
  switch (type) {
    case draco::DT_INT8:
      return static_cast<int8_t>(*p);
    case draco::DT_UINT8:
      return *p;
    case draco::DT_INT16: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case draco::DT_UINT16: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case draco::DT_UINT32: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

draco::StatusOr<std::pair<const uint8_t *, size_t>> BufferViewBytes(const gltf_model::Model &model, int index,
                                                                    const std::string &where) {
  if (index < 0 || static_cast<size_t>(index) >= model.bufferViews.size()) {
    return Error(where + ": bufferView " + std::to_string(index) + " does not exist");
  }
  const gltf_model::BufferView &view = model.bufferViews[static_cast<size_t>(index)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    return Error(where + ": bufferView " + std::to_string(index) + " names no buffer");
  }
  const std::vector<unsigned char> &data = model.buffers[static_cast<size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    return Error(where + ": bufferView " + std::to_string(index) + " lies outside its buffer");
  }
  return std::make_pair(data.data() + view.byteOffset, view.byteLength);
}

int GltfComponentType(draco::DataType type) {
  switch (type) {
    case draco::DT_INT8:
      return TINYGLTF_COMPONENT_TYPE_BYTE;
    case draco::DT_UINT8:
      return TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    case draco::DT_INT16:
      return TINYGLTF_COMPONENT_TYPE_SHORT;
    case draco::DT_UINT16:
      return TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    case draco::DT_UINT32:
      return TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    case draco::DT_FLOAT32:
      return TINYGLTF_COMPONENT_TYPE_FLOAT;
    default:
      return 0;
  }
}

GeometryAttribute::Type SemanticType(const std::string &semantic) {
  const auto starts = [&](const char *prefix) { return semantic.rfind(prefix, 0) == 0; };
  if (semantic == "POSITION") return GeometryAttribute::POSITION;
  if (semantic == "NORMAL") return GeometryAttribute::NORMAL;
  if (semantic == "TANGENT") return GeometryAttribute::TANGENT;
  if (starts("TEXCOORD_")) return GeometryAttribute::TEX_COORD;
  if (starts("COLOR_")) return GeometryAttribute::COLOR;
  if (starts("JOINTS_")) return GeometryAttribute::JOINTS;
  if (starts("WEIGHTS_")) return GeometryAttribute::WEIGHTS;
  return GeometryAttribute::GENERIC;
}

std::string WhyNotCompressible(const gltf_model::Model &model, const gltf_model::Primitive &primitive) {
  const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
  if (mode == TINYGLTF_MODE_POINTS) return "POINTS, not triangles";
  if (mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP) {
    return "lines, not triangles";
  }
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    return "an unknown mode " + std::to_string(mode);
  }
  if (!primitive.targets.empty()) return "morph targets (the codec reorders vertices, the targets would not follow)";
  if (primitive.attributes.count("POSITION") == 0) return "no POSITION attribute";
  const auto accessor_ok = [&](int index, std::string *why) {
    if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
      *why = "accessor " + std::to_string(index) + " does not exist";
      return false;
    }
    const gltf_model::Accessor &a = model.accessors[static_cast<size_t>(index)];
    if (a.sparse.isSparse) {
      *why = "a sparse accessor (" + std::to_string(index) + ")";
      return false;
    }
    const int components = gltf_model::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    if (components < 1 || components > 4) {
      *why = "a matrix attribute (accessor " + std::to_string(index) + ")";
      return false;
    }
    if (a.bufferView < 0) {
      // All zeros in glTF: nothing to compress, and a count that no data bounds.
      *why = "accessor " + std::to_string(index) + " has no data (no bufferView)";
      return false;
    }
    return true;
  };
  std::string why;
  for (const auto &attribute : primitive.attributes) {
    if (!accessor_ok(attribute.second, &why)) return why;
  }
  if (primitive.indices >= 0 && !accessor_ok(primitive.indices, &why)) return why;
  return "";
}

draco::StatusOr<PrimitiveMesh> PrimitiveToMesh(const gltf_model::Model &model, const gltf_model::Primitive &primitive) {
  PrimitiveMesh out;
  out.semantics.push_back("POSITION");
  for (const auto &attribute : primitive.attributes) {
    if (attribute.first != "POSITION") out.semantics.push_back(attribute.first);
  }
  std::vector<ElementView> views;
  for (const std::string &semantic : out.semantics) {
    DRACO_ASSIGN_OR_RETURN(ElementView view, ViewOf(model, primitive.attributes.at(semantic), semantic));
    if (!views.empty() && view.count != views[0].count) {
      return Error(semantic + " has " + std::to_string(view.count) + " elements, POSITION " +
                   std::to_string(views[0].count));
    }
    views.push_back(view);
  }
  const uint32_t num_points = views[0].count;

  // The vertex index of every corner, strips and fans made lists.
  ElementView index_view;
  uint32_t num_indices = num_points;
  if (primitive.indices >= 0) {
    DRACO_ASSIGN_OR_RETURN(index_view, ViewOf(model, primitive.indices, "indices"));
    if (index_view.components != 1 ||
        (index_view.data_type != draco::DT_UINT8 && index_view.data_type != draco::DT_UINT16 &&
         index_view.data_type != draco::DT_UINT32)) {
      return Error("indices (accessor " + std::to_string(primitive.indices) + ") are not unsigned integer scalars");
    }
    num_indices = index_view.count;
  }
  const auto index_at = [&](uint32_t i) -> uint32_t { return primitive.indices < 0 ? i : ReadIndex(index_view, i); };
  const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
  const uint32_t num_faces =
      mode == TINYGLTF_MODE_TRIANGLES ? num_indices / 3 : (num_indices >= 3 ? num_indices - 2 : 0);
  if (num_faces == 0) return Error("no triangle");
  out.mesh = std::make_unique<draco::Mesh>();
  draco::Mesh &mesh = *out.mesh;
  mesh.set_num_points(num_points);
  mesh.SetNumFaces(num_faces);
  for (uint32_t f = 0; f < num_faces; ++f) {
    uint32_t v[3];
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      v[0] = index_at(3 * f), v[1] = index_at(3 * f + 1), v[2] = index_at(3 * f + 2);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // Every second triangle of a strip turns the other way round.
      v[0] = index_at(f + (f & 1)), v[1] = index_at(f + 1 - (f & 1)), v[2] = index_at(f + 2);
    } else {
      v[0] = index_at(0), v[1] = index_at(f + 1), v[2] = index_at(f + 2);
    }
    for (uint32_t k : v) {
      if (k >= num_points) {
        return Error("indices: " + std::to_string(k) + " at triangle " + std::to_string(f) + ", beyond the " +
                     std::to_string(num_points) + " vertices");
      }
    }
    mesh.SetFace(draco::FaceIndex(f), {draco::PointIndex(v[0]), draco::PointIndex(v[1]), draco::PointIndex(v[2])});
  }
  for (size_t a = 0; a < views.size(); ++a) {
    const ElementView &view = views[a];
    draco::GeometryAttribute attribute;
    attribute.Init(SemanticType(out.semantics[a]), nullptr, static_cast<uint8_t>(view.components), view.data_type,
                   view.normalized, static_cast<int64_t>(view.element), 0);
    const int id = mesh.AddAttribute(attribute, /*identity_mapping=*/true, num_points);
    draco::PointAttribute *added = mesh.attribute(id);
    added->set_unique_id(static_cast<uint32_t>(a));
    out.unique_ids.push_back(static_cast<uint32_t>(a));
    for (uint32_t i = 0; i < num_points; ++i) {
      added->SetAttributeValue(draco::AttributeValueIndex(i), view.At(i));
    }
  }
  mesh.DeduplicateAttributeValues();
  mesh.DeduplicatePointIds();
  return out;
}

draco::StatusOr<MeshAccessors> MeshAccessorData(const draco::Mesh &mesh, const std::vector<std::string> &semantics,
                                                const std::vector<uint32_t> &unique_ids, uint32_t index_points) {
  MeshAccessors out;
  const uint32_t num_points = mesh.num_points();
  AccessorData &indices = out.indices;
  indices.type = TINYGLTF_TYPE_SCALAR;
  const bool short_indices =
      std::max(num_points, index_points) <= 0xffff;  // 0xffff itself is the primitive restart value
  indices.component_type =
      short_indices ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  indices.count = 3 * mesh.num_faces();
  indices.bytes.resize(size_t{indices.count} * (short_indices ? 2 : 4));
  uint8_t *at = indices.bytes.data();
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    for (const draco::PointIndex &p : mesh.face(f)) {
      const uint32_t v = p.value();
      if (short_indices) {
        const uint16_t s = static_cast<uint16_t>(v);
        std::memcpy(at, &s, 2);
        at += 2;
      } else {
        std::memcpy(at, &v, 4);
        at += 4;
      }
    }
  }
  for (size_t a = 0; a < semantics.size(); ++a) {
    const draco::PointAttribute *attribute = mesh.GetAttributeByUniqueId(unique_ids[a]);
    if (attribute == nullptr)
      return Error(semantics[a] + ": the decoded mesh has no attribute " + std::to_string(unique_ids[a]));
    AccessorData data;
    data.component_type = GltfComponentType(attribute->data_type());
    const int components = attribute->num_components();
    if (data.component_type == 0 || components < 1 || components > 4) {
      return Error(semantics[a] + ": decoded as a type glTF vertex data cannot have");
    }
    static constexpr int kTypes[] = {TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4};
    data.type = kTypes[components - 1];
    data.normalized = attribute->normalized();
    data.count = num_points;
    const size_t component = draco::DataTypeLength(attribute->data_type());
    const size_t element = component * static_cast<size_t>(components);
    data.bytes.resize(element * num_points);
    data.min.assign(static_cast<size_t>(components), std::numeric_limits<double>::infinity());
    data.max.assign(static_cast<size_t>(components), -std::numeric_limits<double>::infinity());
    for (draco::PointIndex p(0); p < num_points; ++p) {
      const uint8_t *value = attribute->GetAddress(attribute->mapped_index(p));
      std::memcpy(data.bytes.data() + element * p.value(), value, element);
      for (int c = 0; c < components; ++c) {
        const double v = ComponentValue(value + component * static_cast<size_t>(c), attribute->data_type());
        data.min[static_cast<size_t>(c)] = std::min(data.min[static_cast<size_t>(c)], v);
        data.max[static_cast<size_t>(c)] = std::max(data.max[static_cast<size_t>(c)], v);
      }
    }
    out.attributes.push_back(std::move(data));
  }
  return out;
}

}  // namespace gltf
}  // namespace draco_iwavelet
