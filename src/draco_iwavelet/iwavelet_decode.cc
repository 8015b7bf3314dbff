// The facade's decoding half (iwavelet.h): Decoder and Inspect, in the decoder-only library.
#include <algorithm>
#include <string>

#include "draco_iwavelet/attributes/attribute_quantization.h"
#include "draco_iwavelet/bitstream/layout.h"
#include "draco_iwavelet/codec/decoder.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/mesh/draco_conversion.h"

namespace draco_iwavelet {
namespace {

draco::Status InvalidArgument(const std::string &message) {
  return draco::Status(draco::Status::INVALID_PARAMETER, message);
}

// The decoded level as a draco::Mesh: one point per distinct corner (vertex and the value of every
// attribute), the attributes' values as Draco's decoder gives them back.
draco::StatusOr<std::unique_ptr<draco::Mesh>> ToDracoMesh(const DecodedMesh &d) {
  if (d.attributes.empty()) return draco_iwavelet::ToDracoMesh(d.mesh.positions, d.mesh.faces);
  const size_t num_attributes = d.attributes.size(), width = num_attributes + 1;
  const uint32_t num_corners = static_cast<uint32_t>(3 * d.mesh.faces.size());
  for (const AttributeState &a : d.attributes) {
    if (a.corner_value.size() != num_corners) return draco::Status(draco::Status::DRACO_ERROR, "attributes lost");
  }
  // Per corner its key (vertex, then each attribute's value); points are the distinct keys, found vertex
  // by vertex (corners bucketed by vertex, each compared with the few points of its vertex so far).
  std::vector<uint32_t> keys(size_t{num_corners} * width);
  const uint32_t num_vertices = static_cast<uint32_t>(d.mesh.positions.size());
  std::vector<uint32_t> start(num_vertices + 1, 0);
  for (uint32_t c = 0; c < num_corners; ++c) {
    const uint32_t v = d.mesh.faces[c / 3][c % 3].value();
    if (v >= num_vertices) return draco::Status(draco::Status::DRACO_ERROR, "a corner without a vertex");
    keys[c * width] = v;
    for (size_t i = 0; i < num_attributes; ++i) keys[c * width + 1 + i] = d.attributes[i].corner_value[c];
    ++start[v + 1];
  }
  for (uint32_t v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> by_vertex(num_corners), fill(start.begin(), start.end() - 1);
  for (uint32_t c = 0; c < num_corners; ++c) by_vertex[fill[keys[c * width]]++] = c;
  // Within a vertex its corners sorted by key (ties by corner), so that a vertex of many distinct keys
  // costs k log k; points numbered vertex by vertex, each vertex's in the order of their first corners.
  std::vector<uint32_t> point(num_corners), first_corner, groups;
  const auto key_less = [&](uint32_t a, uint32_t b) {
    const uint32_t *ka = &keys[a * width], *kb = &keys[b * width];
    for (size_t i = 0; i < width; ++i) {
      if (ka[i] != kb[i]) return ka[i] < kb[i];
    }
    return a < b;
  };
  const auto same_key = [&](uint32_t a, uint32_t b) {
    return std::equal(&keys[a * width], &keys[a * width] + width, &keys[b * width]);
  };
  for (uint32_t v = 0; v < num_vertices; ++v) {
    uint32_t *begin = by_vertex.data() + start[v], *end = by_vertex.data() + start[v + 1];
    std::sort(begin, end, key_less);
    groups.clear();  // the first (lowest) corner of each distinct key
    for (uint32_t *c = begin; c != end; ++c) {
      if (c == begin || !same_key(c[-1], *c)) groups.push_back(*c);
    }
    std::sort(groups.begin(), groups.end());
    const uint32_t first_point = static_cast<uint32_t>(first_corner.size());
    first_corner.insert(first_corner.end(), groups.begin(), groups.end());
    uint32_t group_point = 0;
    for (uint32_t *c = begin; c != end; ++c) {
      // The point of c's key: its group's first corner's place among the sorted first corners.
      if (c == begin || !same_key(c[-1], *c)) {
        group_point =
            first_point + static_cast<uint32_t>(std::lower_bound(groups.begin(), groups.end(), *c) - groups.begin());
      }
      point[*c] = group_point;
    }
  }
  const uint32_t num_points = static_cast<uint32_t>(first_corner.size());
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(num_points);
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(Position), 0);
  draco::PointAttribute *pos =
      mesh->attribute(mesh->AddAttribute(ga, false, static_cast<uint32_t>(d.mesh.positions.size())));
  for (uint32_t v = 0; v < d.mesh.positions.size(); ++v) {
    pos->SetAttributeValue(draco::AttributeValueIndex(v), d.mesh.positions[v].data());
  }
  pos->SetExplicitMapping(num_points);
  for (uint32_t p = 0; p < num_points; ++p) {
    pos->SetPointMapEntry(draco::PointIndex(p), draco::AttributeValueIndex(keys[first_corner[p] * width]));
  }
  for (size_t i = 0; i < num_attributes; ++i) {
    // Only the values the level's points use (the list also holds coarser levels' values), in the order
    // of first use; two wedges with equal values keep a value each, as Draco's decoder keeps them (a
    // DeduplicateValues here cost beast's decode 10 %).
    const AttributeDescriptor &desc = d.attribute_descriptors[i];
    const AttributeState &a = d.attributes[i];
    const size_t n = static_cast<size_t>(desc.coded_components());
    const size_t count = a.values.size() / n;
    std::vector<uint32_t> remap(count, UINT32_MAX);
    std::vector<int32_t> used;
    std::vector<uint32_t> point_value(num_points);
    for (uint32_t p = 0; p < num_points; ++p) {
      const uint32_t value = keys[first_corner[p] * width + 1 + i];
      if (remap[value] == UINT32_MAX) {
        remap[value] = static_cast<uint32_t>(used.size() / n);
        used.insert(used.end(), a.values.begin() + value * n, a.values.begin() + (value + 1) * n);
      }
      point_value[p] = remap[value];
    }
    DRACO_ASSIGN_OR_RETURN(std::unique_ptr<draco::PointAttribute> attribute,
                           MakeDracoAttribute(desc, used.data(), used.size() / n));
    attribute->SetExplicitMapping(num_points);
    for (uint32_t p = 0; p < num_points; ++p) {
      attribute->SetPointMapEntry(draco::PointIndex(p), draco::AttributeValueIndex(point_value[p]));
    }
    const int id = mesh->AddAttribute(std::move(attribute));
    mesh->attribute(id)->set_unique_id(desc.unique_id);
  }
  // The positions take the smallest unique id no attribute of the stream has (the stream keeps the
  // others' ids, as Draco's does; a glTF reader's NORMAL or JOINTS may have 0).
  std::vector<uint32_t> ids;
  for (const AttributeDescriptor &desc : d.attribute_descriptors) ids.push_back(desc.unique_id);
  std::sort(ids.begin(), ids.end());
  uint32_t free_id = 0;
  for (const uint32_t id : ids) free_id += id == free_id ? 1 : 0;
  pos->set_unique_id(free_id);
  mesh->SetNumFaces(d.mesh.faces.size());
  for (uint32_t f = 0; f < d.mesh.faces.size(); ++f) {
    mesh->SetFace(draco::FaceIndex(f), {draco::PointIndex(point[3 * f]), draco::PointIndex(point[3 * f + 1]),
                                        draco::PointIndex(point[3 * f + 2])});
  }
  return mesh;
}

}  // namespace

draco::StatusOr<std::unique_ptr<draco::Mesh>> Decoder::Run(const uint8_t *data, size_t size, bool prefix) {
  info_ = DecodeInfo();
  DecoderOptions options;
  options.max_level = options_.max_level;
  options.max_faces = options_.max_faces;
  options.verify_checksums = options_.verify_checksums;
  options.allow_prefix = prefix;
  options.partial_level = prefix && options_.partial_level;
  auto decoded = draco_iwavelet::Decode(data, size, options, &info_.error);
  if (!decoded.ok()) {
    if (info_.error == StreamError::kTruncated) {
      // How long the stream must be for the part it lacks, when its size field is there.
      StreamLayout layout;
      StreamError ignored;
      if (ReadLayout(data, size, &layout, &ignored).ok()) info_.next_level_end = layout.next_part_end;
    }
    return decoded.status();
  }
  const DecodedMesh &d = decoded.value();
  info_.level = d.level;
  info_.partial = d.partial;
  info_.partial_vertices = d.partial_vertices;
  info_.partial_exact = d.partial_exact;
  info_.num_levels = d.num_levels;
  info_.bytes_used = d.bytes_used;
  info_.next_level_end = d.next_level_end;
  auto mesh = ToDracoMesh(d);
  if (!mesh.ok()) info_.error = StreamError::kCorrupt;
  return mesh;
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> Decoder::Decode(const uint8_t *data, size_t size) {
  return Run(data, size, false);
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> Decoder::DecodePrefix(const uint8_t *data, size_t size) {
  auto mesh = Run(data, size, true);
  if (mesh.ok() || !options_.partial_level) return mesh;
  // Perhaps the level the bytes cut short is damaged (nothing checks it): the whole levels before it, each
  // under its checksum, are still worth a mesh. Damage in those fails this decode too (and a prefix
  // without the base, again as truncated).
  const DecodeOptions asked = options_;
  const DecodeInfo failed = info_;
  options_.partial_level = false;
  auto whole = Run(data, size, true);
  options_ = asked;
  if (whole.ok()) return whole;
  info_ = failed;
  return mesh;
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> Decoder::DecodeMeshFromBuffer(draco::DecoderBuffer *in_buffer) {
  if (in_buffer == nullptr) {
    info_ = DecodeInfo();
    info_.error = StreamError::kInvalidArgument;
    return InvalidArgument("no input buffer");
  }
  const uint8_t *data = reinterpret_cast<const uint8_t *>(in_buffer->data_head());
  const size_t size = static_cast<size_t>(in_buffer->remaining_size());
  DRACO_ASSIGN_OR_RETURN(std::unique_ptr<draco::Mesh> mesh, Run(data, size, false));
  in_buffer->Advance(static_cast<int64_t>(info_.bytes_used));
  return mesh;
}

draco::StatusOr<StreamInfo> Inspect(const uint8_t *data, size_t size, StreamError *error) {
  StreamError local = StreamError::kNone;
  StreamError &kind = error != nullptr ? *error : local;
  if (data == nullptr && size > 0) {
    kind = StreamError::kInvalidArgument;
    return InvalidArgument("no data");
  }
  StreamLayout layout;
  DRACO_RETURN_IF_ERROR(ReadLayout(data, size, &layout, &kind));
  const StreamHeader &h = layout.header;
  StreamInfo info;
  info.version_major = h.version_major;
  info.version_minor = h.version_minor;
  info.quantization_bits = h.quantization_bits;
  for (int i = 0; i < 3; ++i) info.origin[i] = h.origin[i];
  info.range = h.range;
  info.predictor = h.predictor == 0 ? "midpoint" : "butterfly";
  info.lifting = h.lifting;
  info.checksums = h.checksums();
  info.reversed_faces = h.reversed_faces();
  info.num_vertices = h.num_vertices;
  info.num_faces = h.num_faces;
  info.num_levels = h.num_levels;
  info.header_bytes = layout.header_bytes;
  info.base_complete = layout.base_complete;
  info.base_end = layout.base.end;
  const size_t stage_chunks = kLevelChunks + h.attributes.size();
  for (const LevelLayout &level : layout.levels) {
    size_t attribute_bytes = 0;
    for (size_t i = kLevelChunks; i < stage_chunks; ++i) attribute_bytes += level.chunks[i].size;
    info.levels.push_back({level.begin, level.end, level.chunks[0].size, level.chunks[1].size, attribute_bytes});
    // The finest level's frame ends with the reversed faces' chunk (0.9 on, flag bit 1).
    if (level.chunks.size() > stage_chunks) info.reversed_faces_bytes = level.chunks.back().size;
  }
  if (h.num_levels == 0) info.reversed_faces_bytes = layout.base.reversed_faces.size;
  for (const AttributeDescriptor &a : h.attributes) {
    StreamAttribute out;
    out.type = a.type;
    out.data_type = a.data_type;
    out.components = a.components;
    out.normalized = a.normalized;
    out.unique_id = a.unique_id;
    out.transform = a.transform == AttributeTransform::kQuantization ? "quantization"
                    : a.transform == AttributeTransform::kOctahedron ? "octahedron"
                                                                     : "none";
    out.bits = a.bits;
    info.attributes.push_back(out);
  }
  info.next_part_end = layout.next_part_end;
  info.trailing_bytes = layout.trailing_bytes;
  return info;
}

}  // namespace draco_iwavelet
