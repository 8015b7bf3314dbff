#include "draco_iwavelet/gltf/transcoder.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <utility>

#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/encoder_buffer.h"
#include "draco_iwavelet/gltf/primitive_mesh.h"
#include "draco_iwavelet/gltf/wavelet_extension.h"

namespace draco_iwavelet {
namespace gltf {
namespace {

using gltf_model::Model;
using gltf_model::Primitive;
using gltf_model::Value;

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

bool StartsWith(const std::string &s, const char *prefix) { return s.rfind(prefix, 0) == 0; }

// The extension's attributes as the mesh's semantics and ids, POSITION first. The ids must be distinct and
// the semantics the primitive's own.
draco::Status MapAttributes(const std::map<std::string, int> &map, const Primitive &primitive, PrimitiveMesh *source,
                            const std::string &where) {
  std::set<int> ids;
  for (const auto &a : map) {
    if (!ids.insert(a.second).second) return Error(where + ": two attributes have the id " + std::to_string(a.second));
    if (primitive.attributes.count(a.first) == 0) {
      return Error(where + ": " + a.first + " is not one of the primitive's attributes");
    }
  }
  for (const auto &a : map) {
    if (source->mesh->GetAttributeByUniqueId(static_cast<uint32_t>(a.second)) == nullptr) {
      return Error(where + ": the stream has no attribute " + std::to_string(a.second) + " for " + a.first);
    }
    if (a.first == "POSITION") {
      source->semantics.insert(source->semantics.begin(), a.first);
      source->unique_ids.insert(source->unique_ids.begin(), static_cast<uint32_t>(a.second));
    } else {
      source->semantics.push_back(a.first);
      source->unique_ids.push_back(static_cast<uint32_t>(a.second));
    }
  }
  if (source->semantics.empty() || source->semantics[0] != "POSITION") return Error(where + ": no POSITION");
  return draco::OkStatus();
}

// The checks of the extension's conformance a decode can make: as many levels as the stream has, the
// decoded counts those of the level decoded, every attribute of the stream named (and nothing else).
draco::Status CheckAgainstStream(const WaveletExtension &extension, const uint8_t *data, size_t size, int level,
                                 const draco::Mesh &mesh, const std::string &at) {
  DRACO_ASSIGN_OR_RETURN(const StreamInfo info, Inspect(data, size));
  if (extension.levels.size() != info.num_levels + 1) {
    return Error(at + ": " + std::to_string(extension.levels.size()) + " levels listed, the stream has " +
                 std::to_string(info.num_levels + 1) + " (the base included)");
  }
  if (level < 0 || static_cast<size_t>(level) >= extension.levels.size()) return Error(at + ": no such level decoded");
  const ExtensionLevel &l = extension.levels[static_cast<size_t>(level)];
  if (mesh.num_points() != l.vertex_count || mesh.num_faces() != l.face_count) {
    return Error(at + ": level " + std::to_string(level) + " decodes to " + std::to_string(mesh.num_points()) +
                 " vertices and " + std::to_string(mesh.num_faces()) + " faces, the extension says " +
                 std::to_string(l.vertex_count) + " and " + std::to_string(l.face_count));
  }
  std::set<uint32_t> named, streamed;
  for (const auto &a : extension.attributes) {
    if (a.first != "POSITION") named.insert(static_cast<uint32_t>(a.second));
  }
  for (const StreamAttribute &a : info.attributes) streamed.insert(a.unique_id);
  if (named != streamed) return Error(at + ": the attributes named are not the stream's");
  const draco::PointAttribute *position = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (position == nullptr || position->unique_id() != static_cast<uint32_t>(extension.attributes.at("POSITION"))) {
    return Error(at + ": POSITION's id is not the one the stream gives the positions");
  }
  return draco::OkStatus();
}

// A copy of a decoded mesh with the attributes the extension names, of the Draco types of their semantics.
draco::StatusOr<std::unique_ptr<draco::Mesh>> WithSemanticTypes(const draco::Mesh &decoded,
                                                                const std::map<std::string, int> &attributes,
                                                                const std::string &at) {
  auto out = std::make_unique<draco::Mesh>();
  out->set_num_points(decoded.num_points());
  out->SetNumFaces(decoded.num_faces());
  for (draco::FaceIndex f(0); f < decoded.num_faces(); ++f) out->SetFace(f, decoded.face(f));
  for (int i = 0; i < decoded.num_attributes(); ++i) {
    const draco::PointAttribute &in = *decoded.attribute(i);
    bool named = false;
    for (const auto &a : attributes) named = named || static_cast<uint32_t>(a.second) == in.unique_id();
    if (!named) continue;  // a stream attribute no semantic names is no attribute of the primitive
    auto copy = std::make_unique<draco::PointAttribute>();
    copy->CopyFrom(in);
    for (const auto &a : attributes) {
      if (static_cast<uint32_t>(a.second) == in.unique_id()) {
        const draco::GeometryAttribute::Type type = SemanticType(a.first);
        const bool position = in.attribute_type() == draco::GeometryAttribute::POSITION;
        if ((type == draco::GeometryAttribute::POSITION) != position) {
          return Error(at + ": " + a.first + " names attribute " + std::to_string(a.second) + ", which is " +
                       (position ? "" : "not ") + "the stream's positions");
        }
        copy->set_attribute_type(type);
      }
    }
    const int id = out->AddAttribute(std::move(copy));
    out->attribute(id)->set_unique_id(in.unique_id());  // AddAttribute numbers it anew
  }
  return out;
}

}  // namespace

draco::StatusOr<PrimitiveMesh> DecodeCompressedPrimitive(const Model &model, const Primitive &primitive,
                                                         const std::string &where, bool *found, int max_level) {
  PrimitiveMesh source;
  *found = true;
  const auto wavelet = primitive.extensions.find(kWaveletExtension);
  if (wavelet != primitive.extensions.end()) {
    const std::string at = where + ": " + kWaveletExtension;
    int view = -1;
    if (wavelet->second.IsObject() && wavelet->second.Has("bufferView") &&
        wavelet->second.Get("bufferView").IsNumber()) {
      view = ValueIndex(wavelet->second.Get("bufferView"));
    }
    DRACO_ASSIGN_OR_RETURN(const auto bytes, BufferViewBytes(model, view, at));
    DRACO_ASSIGN_OR_RETURN(const WaveletExtension extension, ParseWaveletExtension(wavelet->second, bytes.second, at));
    Decoder decoder;
    decoder.SetMaxLevel(max_level);
    auto decoded =
        decoder.Decode(bytes.first, max_level < 0 || static_cast<size_t>(max_level) >= extension.levels.size()
                                        ? bytes.second
                                        : extension.levels[static_cast<size_t>(max_level)].byte_offset +
                                              extension.levels[static_cast<size_t>(max_level)].byte_length);
    if (!decoded.ok()) return Error(at + ": the stream does not decode: " + decoded.status().error_msg_string());
    source.mesh = std::move(decoded).value();
    if (extension.attributes.size() != primitive.attributes.size()) {
      return Error(at + ": the primitive has attributes the extension does not name");
    }
    DRACO_RETURN_IF_ERROR(MapAttributes(extension.attributes, primitive, &source, at));
    DRACO_RETURN_IF_ERROR(
        CheckAgainstStream(extension, bytes.first, bytes.second, decoder.last_info().level, *source.mesh, at));
    return source;
  }
  const auto draco_ext = primitive.extensions.find(kDracoExtension);
  if (draco_ext != primitive.extensions.end()) {
    const std::string at = where + ": " + kDracoExtension;
    int view = -1;
    std::map<std::string, int> attributes;
    DRACO_RETURN_IF_ERROR(ParseDracoExtension(draco_ext->second, at, &view, &attributes));
    DRACO_ASSIGN_OR_RETURN(const auto bytes, BufferViewBytes(model, view, at));
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char *>(bytes.first), bytes.second);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) return Error(at + ": the stream does not decode: " + decoded.status().error_msg_string());
    // Draco 1.5.5 writes TANGENT, JOINTS and WEIGHTS as GENERIC: their semantics give the types back.
    DRACO_ASSIGN_OR_RETURN(source.mesh, WithSemanticTypes(*decoded.value(), attributes, at));
    DRACO_RETURN_IF_ERROR(MapAttributes(attributes, primitive, &source, at));
    return source;
  }
  *found = false;
  return source;
}

namespace {

draco::StatusOr<std::vector<uint8_t>> DracoEncode(const draco::Mesh &mesh, const TranscodeOptions &options) {
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, options.encode.position_quantization_bits);
  for (int type = draco::GeometryAttribute::NORMAL; type < draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT; ++type) {
    const int bits = options.encode.attribute_quantization_bits[static_cast<size_t>(type)];
    if (bits > 0) encoder.SetAttributeQuantization(static_cast<draco::GeometryAttribute::Type>(type), bits);
  }
  const int speed = 10 - options.draco_compression_level;
  encoder.SetSpeedOptions(speed, speed);
  draco::EncoderBuffer buffer;
  DRACO_RETURN_IF_ERROR(encoder.EncodeMeshToBuffer(mesh, &buffer));
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> DracoDecode(const std::vector<uint8_t> &stream) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char *>(stream.data()), stream.size());
  draco::Decoder decoder;
  return decoder.DecodeMeshFromBuffer(&buffer);
}

// The wavelet stream's levels: byte ranges from the stream's own layout, counts from decoding each
// prefix (which also proves that every level decodes). *finest gets the full decode.
draco::StatusOr<std::vector<ExtensionLevel>> StreamLevels(const std::vector<uint8_t> &stream,
                                                          std::unique_ptr<draco::Mesh> *finest) {
  DRACO_ASSIGN_OR_RETURN(const StreamInfo info, Inspect(stream.data(), stream.size()));
  if (!info.base_complete || info.trailing_bytes != 0 || info.levels.size() != info.num_levels) {
    return Error("the encoder's stream is not whole (internal error)");
  }
  std::vector<size_t> ends = {info.base_end};
  for (const LevelRange &level : info.levels) ends.push_back(level.end);
  if (ends.back() != stream.size())
    return Error("the encoder's stream has bytes after its last level (internal error)");
  std::vector<ExtensionLevel> levels;
  Decoder decoder;
  for (size_t k = 0; k < ends.size(); ++k) {
    decoder.SetMaxLevel(static_cast<int>(k));
    DRACO_ASSIGN_OR_RETURN(std::unique_ptr<draco::Mesh> mesh, decoder.Decode(stream.data(), ends[k]));
    ExtensionLevel level;
    level.byte_offset = k == 0 ? 0 : ends[k - 1];
    level.byte_length = ends[k] - level.byte_offset;
    level.vertex_count = mesh->num_points();
    level.face_count = mesh->num_faces();
    levels.push_back(level);
    if (k + 1 == ends.size()) *finest = std::move(mesh);
  }
  return levels;
}

// Appends data to the staging buffer (the last of model.buffers) as a new bufferView; returns its index.
int AppendView(Model *model, const uint8_t *data, size_t size, size_t stride, int target) {
  std::vector<unsigned char> &staging = model->buffers.back().data;
  while (staging.size() % 4 != 0) staging.push_back(0);
  gltf_model::BufferView view;
  view.buffer = static_cast<int>(model->buffers.size() - 1);
  view.byteOffset = staging.size();
  view.byteLength = size;
  view.byteStride = stride;
  view.target = target;
  staging.insert(staging.end(), data, data + size);
  model->bufferViews.push_back(view);
  return static_cast<int>(model->bufferViews.size() - 1);
}

// A new accessor for the data, with the data in a bufferView of its own when with_data (vertex data
// padded to a stride that is a multiple of 4, as glTF requires of vertex attributes).
int AddAccessor(Model *model, const AccessorData &data, bool with_data, bool vertex_data, bool with_bounds) {
  gltf_model::Accessor accessor;
  accessor.componentType = data.component_type;
  accessor.type = data.type;
  accessor.normalized = data.normalized;
  accessor.count = data.count;
  if (with_bounds) {
    accessor.minValues = data.min;
    accessor.maxValues = data.max;
  }
  if (with_data) {
    const size_t element = data.count == 0 ? 0 : data.bytes.size() / data.count;
    if (vertex_data && element % 4 != 0) {
      const size_t stride = (element + 3) / 4 * 4;
      std::vector<uint8_t> padded(stride * data.count, 0);
      for (uint32_t i = 0; i < data.count; ++i) std::memcpy(&padded[stride * i], &data.bytes[element * i], element);
      accessor.bufferView = AppendView(model, padded.data(), padded.size(), stride, TINYGLTF_TARGET_ARRAY_BUFFER);
    } else {
      accessor.bufferView =
          AppendView(model, data.bytes.data(), data.bytes.size(), 0,
                     vertex_data ? TINYGLTF_TARGET_ARRAY_BUFFER : TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    }
  }
  model->accessors.push_back(accessor);
  return static_cast<int>(model->accessors.size() - 1);
}

// What a transcoded primitive becomes; primitives with the same key get the same.
struct Result {
  int indices = -1;
  std::map<std::string, int> attributes;
  gltf_model::ExtensionMap extensions;  // the compression extensions to set (others kept)
  PrimitiveReport report;
};

std::string PrimitiveKey(const Primitive &primitive) {
  // Every name length-prefixed: semantics may hold any character.
  std::string key = std::to_string(primitive.mode) + "/" + std::to_string(primitive.indices);
  const auto add = [&](const std::string &name, int index) {
    key += "/" + std::to_string(name.size()) + ":" + name + "=" + std::to_string(index);
  };
  for (const auto &a : primitive.attributes) add(a.first, a.second);
  for (const auto &target : primitive.targets) {  // such primitives pass through, but must not share
    key += "/target";
    for (const auto &a : target) add(a.first, a.second);
  }
  for (const char *name : {kWaveletExtension, kDracoExtension}) {
    const auto it = primitive.extensions.find(name);
    if (it != primitive.extensions.end() && it->second.IsObject() && it->second.Has("bufferView")) {
      add(name, ValueIndex(it->second.Get("bufferView")));
    }
  }
  return key;
}

// A primitive with KHR_draco_mesh_compression (and not this extension) with attributes its stream lacks.
bool HasUncompressedDracoAttributes(const Primitive &primitive) {
  if (primitive.extensions.count(kWaveletExtension) != 0) return false;
  const auto it = primitive.extensions.find(kDracoExtension);
  if (it == primitive.extensions.end() || !it->second.IsObject() || !it->second.Has("attributes")) return false;
  const Value &map = it->second.Get("attributes");
  if (!map.IsObject()) return false;
  for (const auto &a : primitive.attributes) {
    if (!map.Has(a.first)) return true;
  }
  return false;
}

// Drops the attributes of types the options drop (negative bits), noting each.
void DropAttributes(const TranscodeOptions &options, const std::string &where, PrimitiveMesh *source,
                    TranscodeReport *report) {
  for (size_t a = source->semantics.size(); a-- > 1;) {
    const draco::PointAttribute *attribute = source->mesh->GetAttributeByUniqueId(source->unique_ids[a]);
    const int type = attribute->attribute_type();
    if (type < draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT &&
        options.encode.attribute_quantization_bits[static_cast<size_t>(type)] < 0) {
      report->notes.push_back(where + ": " + source->semantics[a] + " dropped, as asked");
      source->mesh->DeleteAttribute(source->mesh->GetAttributeIdByUniqueId(source->unique_ids[a]));
      source->semantics.erase(source->semantics.begin() + static_cast<std::ptrdiff_t>(a));
      source->unique_ids.erase(source->unique_ids.begin() + static_cast<std::ptrdiff_t>(a));
    }
  }
}

// A joint index with a weight of 0 has no influence; glTF asks that it be 0 (the validator warns). In
// data a plain loader reads, such joints are set to 0, JOINTS_n against WEIGHTS_n of the same n.
void ZeroUnweightedJoints(const std::vector<std::string> &semantics, MeshAccessors *accessors, bool *changed) {
  for (size_t j = 0; j < semantics.size(); ++j) {
    if (!StartsWith(semantics[j], "JOINTS_")) continue;
    const auto w = std::find(semantics.begin(), semantics.end(), "WEIGHTS_" + semantics[j].substr(7));
    if (w == semantics.end()) continue;
    AccessorData &joints = accessors->attributes[j];
    const AccessorData &weights = accessors->attributes[static_cast<size_t>(w - semantics.begin())];
    const int joint_size = gltf_model::GetComponentSizeInBytes(static_cast<uint32_t>(joints.component_type));
    const int weight_size = gltf_model::GetComponentSizeInBytes(static_cast<uint32_t>(weights.component_type));
    if (joints.count == 0 || joints.count != weights.count || joint_size <= 0 || weight_size <= 0 ||
        joints.bytes.size() / static_cast<size_t>(joint_size) !=
            weights.bytes.size() / static_cast<size_t>(weight_size)) {
      continue;
    }
    const size_t values = joints.bytes.size() / static_cast<size_t>(joint_size);
    for (size_t v = 0; v < values; ++v) {
      const uint8_t *weight = &weights.bytes[v * static_cast<size_t>(weight_size)];
      bool zero = true;
      for (int b = 0; b < weight_size; ++b) zero = zero && weight[b] == 0;  // +0.0f and integer 0
      uint8_t *joint = &joints.bytes[v * static_cast<size_t>(joint_size)];
      bool joint_zero = true;
      for (int b = 0; b < joint_size; ++b) joint_zero = joint_zero && joint[b] == 0;
      if (zero && !joint_zero) {
        std::memset(joint, 0, static_cast<size_t>(joint_size));
        *changed = true;
      }
    }
  }
}

// Joint weights quantized component by component no longer sum to 1 (the validator's error); in data a
// plain loader reads (the raw fallback, --decode), float weights are scaled back to a sum of 1, over all
// WEIGHTS_n sets of the vertex together. The extension's own decode keeps Draco's values. (Their
// accessors carry no min/max: only POSITION's are written.)
void NormalizeWeights(const std::vector<std::string> &semantics, MeshAccessors *accessors, bool *changed) {
  std::vector<AccessorData *> sets;
  for (size_t a = 0; a < semantics.size(); ++a) {
    AccessorData &data = accessors->attributes[a];
    if (StartsWith(semantics[a], "WEIGHTS_") && data.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT)
      sets.push_back(&data);
  }
  if (sets.empty()) return;
  const uint32_t count = sets[0]->count;
  for (uint32_t i = 0; i < count; ++i) {
    double sum = 0;
    for (AccessorData *set : sets) {
      const size_t components = set->bytes.size() / 4 / set->count;
      for (size_t c = 0; c < components; ++c) {
        float w;
        std::memcpy(&w, &set->bytes[4 * (components * i + c)], 4);
        sum += w;
      }
    }
    if (!(sum > 0) || sum == 1.0) continue;
    *changed = true;
    for (AccessorData *set : sets) {
      const size_t components = set->bytes.size() / 4 / set->count;
      for (size_t c = 0; c < components; ++c) {
        float w;
        std::memcpy(&w, &set->bytes[4 * (components * i + c)], 4);
        w = static_cast<float>(w / sum);
        std::memcpy(&set->bytes[4 * (components * i + c)], &w, 4);
      }
    }
  }
}

// The unique ids of a decoded mesh's attributes in the order of source's semantics: the source's, but
// the positions' as the decode numbers them.
std::vector<uint32_t> DecodedIds(const draco::Mesh &decoded, const PrimitiveMesh &source) {
  std::vector<uint32_t> ids = source.unique_ids;
  const draco::PointAttribute *position = decoded.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (position != nullptr && !ids.empty()) ids[0] = position->unique_id();
  return ids;
}

// Codes one primitive's source mesh as the options ask and adds what the primitive needs to the model.
draco::StatusOr<Result> CodePrimitive(Model *model, PrimitiveMesh source, const TranscodeOptions &options,
                                      const std::string &where, TranscodeReport *report) {
  Result result;
  DropAttributes(options, where, &source, report);
  std::unique_ptr<draco::Mesh> described;  // the mesh the accessors describe
  std::map<std::string, int> ids;
  for (size_t a = 0; a < source.semantics.size(); ++a)
    ids[source.semantics[a]] = static_cast<int>(source.unique_ids[a]);
  if (options.output == Output::kWavelet) {
    Encoder encoder;
    encoder.SetOptions(options.encode);
    draco::EncoderBuffer buffer;
    DRACO_RETURN_IF_ERROR(encoder.EncodeMeshToBuffer(*source.mesh, &buffer));
    const std::vector<uint8_t> stream(buffer.data(), buffer.data() + buffer.size());
    WaveletExtension extension;
    DRACO_ASSIGN_OR_RETURN(extension.levels, StreamLevels(stream, &described));
    extension.buffer_view = AppendView(model, stream.data(), stream.size(), 0, 0);
    extension.attributes = ids;
    // The stream numbers every attribute but the positions, whose id is the smallest the others leave
    // free (the decoder's rule), whatever the source gave them.
    const draco::PointAttribute *decoded_position = described->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    if (decoded_position == nullptr) return Error("the decoded stream has no positions (internal error)");
    extension.attributes["POSITION"] = static_cast<int>(decoded_position->unique_id());
    result.extensions[kWaveletExtension] = ToValue(extension);
    result.report.stream_bytes = stream.size();
    result.report.levels = static_cast<int>(extension.levels.size());
    result.report.vertices = described->num_points();
  }
  if (options.output == Output::kDraco ||
      (options.output == Output::kWavelet && options.fallback == Fallback::kDraco)) {
    DRACO_ASSIGN_OR_RETURN(const std::vector<uint8_t> stream, DracoEncode(*source.mesh, options));
    DRACO_ASSIGN_OR_RETURN(described, DracoDecode(stream));  // KHR_draco_mesh_compression is required
    const int view = AppendView(model, stream.data(), stream.size(), 0, 0);
    result.extensions[kDracoExtension] = DracoExtensionValue(view, ids);
    result.report.draco_bytes = stream.size();
    if (options.output == Output::kDraco) result.report.stream_bytes = stream.size();
  }
  if (options.output == Output::kPlain) described = std::move(source.mesh);
  // Indices that fit both decodes' vertex counts (a loader with the extension may reuse the accessor's
  // component type).
  const uint32_t max_points = std::max(described->num_points(), static_cast<uint32_t>(result.report.vertices));
  DRACO_ASSIGN_OR_RETURN(MeshAccessors accessors,
                         MeshAccessorData(*described, source.semantics, DecodedIds(*described, source), max_points));
  const bool with_data =
      options.output == Output::kPlain || (options.output == Output::kWavelet && options.fallback == Fallback::kRaw);
  bool renormalized = false, zeroed = false;
  if (with_data) {
    NormalizeWeights(source.semantics, &accessors, &renormalized);
    ZeroUnweightedJoints(source.semantics, &accessors, &zeroed);
  }
  if (renormalized) report->notes.push_back(where + ": joint weights scaled back to a sum of 1 in the plain data");
  if (zeroed) report->notes.push_back(where + ": joints of weight 0 set to 0 in the plain data");
  result.indices = AddAccessor(model, accessors.indices, with_data, /*vertex_data=*/false, /*with_bounds=*/false);
  for (size_t a = 0; a < source.semantics.size(); ++a) {
    result.attributes[source.semantics[a]] =
        AddAccessor(model, accessors.attributes[a], with_data, /*vertex_data=*/true, /*with_bounds=*/a == 0);
  }
  result.report.compressed = options.output != Output::kPlain;
  result.report.transcoded = true;
  if (options.output != Output::kWavelet) result.report.vertices = described->num_points();
  result.report.faces = described->num_faces();
  return result;
}

// Whether every extension the asset uses is one whose references to accessors and bufferViews are known
// here (so that unreferenced ones can be left out and the rest renumbered).
bool ReferencesKnown(const Model &model, std::string *unknown) {
  // KHR_ extensions reference accessors and bufferViews only where this file handles them
  // (KHR_draco_mesh_compression); EXT_mesh_gpu_instancing's accessors are remapped.
  for (const std::string &name : model.extensionsUsed) {
    if (StartsWith(name, "KHR_") || name == kWaveletExtension || name == "EXT_mesh_gpu_instancing" ||
        name == "EXT_texture_webp" || name == "EXT_texture_avif") {
      continue;
    }
    *unknown = name;
    return false;
  }
  return true;
}

void SetViewOf(Value *extension, int view) {
  Value::Object object = extension->Get<Value::Object>();
  object["bufferView"] = Value(view);
  *extension = Value(std::move(object));
}

// The bytes of every buffer of the model together.
uint64_t BufferBytes(const Model &model) {
  uint64_t bytes = 0;
  for (const auto &buffer : model.buffers) bytes += buffer.data.size();
  return bytes;
}

// glTF allows byteStride only on bufferViews of vertex attributes; some assets give one to the views of
// animation samplers and inverse bind matrices too (the validator's error). Such accessors get tightly
// packed copies of their data.
draco::Status UnstrideNonVertexAccessors(Model *model, TranscodeReport *report) {
  std::set<int> indices;
  for (const auto &skin : model->skins) indices.insert(skin.inverseBindMatrices);
  for (const auto &animation : model->animations) {
    for (const auto &sampler : animation.samplers) {
      indices.insert(sampler.input);
      indices.insert(sampler.output);
    }
  }
  size_t fixed = 0;
  uint64_t copied = 0;
  const uint64_t budget = 2 * BufferBytes(*model) + (uint64_t{1} << 20);
  for (const int index : indices) {
    if (index < 0 || static_cast<size_t>(index) >= model->accessors.size()) continue;
    gltf_model::Accessor &accessor = model->accessors[static_cast<size_t>(index)];
    if (accessor.bufferView < 0 || accessor.sparse.isSparse ||
        static_cast<size_t>(accessor.bufferView) >= model->bufferViews.size() ||
        model->bufferViews[static_cast<size_t>(accessor.bufferView)].byteStride == 0) {
      continue;
    }
    const size_t stride = model->bufferViews[static_cast<size_t>(accessor.bufferView)].byteStride;
    const int component = gltf_model::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
    const int components = gltf_model::GetNumComponentsInType(static_cast<uint32_t>(accessor.type));
    if (component <= 0 || components <= 0) continue;
    const size_t element = static_cast<size_t>(component) * static_cast<size_t>(components);
    DRACO_ASSIGN_OR_RETURN(const auto bytes,
                           BufferViewBytes(*model, accessor.bufferView, "accessor " + std::to_string(index)));
    if (accessor.count > 0 && (accessor.byteOffset > bytes.second ||
                               (bytes.second - accessor.byteOffset - element) / stride < accessor.count - 1 ||
                               bytes.second - accessor.byteOffset < element)) {
      return Error("accessor " + std::to_string(index) + ": its elements lie outside its bufferView");
    }
    copied += element * accessor.count;
    if (copied > budget) return Error("accessors share strided bufferViews beyond twice the buffers' bytes");
    std::vector<uint8_t> packed(element * accessor.count);
    for (size_t i = 0; i < accessor.count; ++i) {
      std::memcpy(&packed[element * i], bytes.first + accessor.byteOffset + stride * i, element);
    }
    accessor.bufferView = AppendView(model, packed.data(), packed.size(), 0, 0);
    accessor.byteOffset = 0;
    ++fixed;
  }
  if (fixed != 0) {
    report->notes.push_back(std::to_string(fixed) +
                            " animation or inverse-bind-matrix accessors had a bufferView with a byteStride (which "
                            "glTF does not allow there): their data copied tightly packed");
  }
  return draco::OkStatus();
}

// Leaves out accessors and bufferViews nothing references (when every extension's references are known)
// and packs every bufferView into one buffer.
draco::Status RebuildBuffers(Model *model, TranscodeReport *report) {
  std::string unknown;
  const bool collect = ReferencesKnown(*model, &unknown);
  if (!collect) {
    report->notes.push_back(
        "the asset uses " + unknown +
        ": every accessor and bufferView is kept (this transcoder does not know what it references)");
  }
  const size_t num_accessors = model->accessors.size();
  std::vector<int> accessor_map(num_accessors, collect ? -1 : 0);
  std::string bad;  // the first reference to an object that does not exist
  const auto use_accessor = [&](int index) {
    if (index >= 0 && static_cast<size_t>(index) < num_accessors) accessor_map[static_cast<size_t>(index)] = 0;
    if ((index < -1 || (index >= 0 && static_cast<size_t>(index) >= num_accessors)) && bad.empty()) {
      bad = "accessor " + std::to_string(index) + " is named, of " + std::to_string(num_accessors);
    }
  };
  const auto instancing = [](gltf_model::Node &node) -> Value * {
    const auto it = node.extensions.find("EXT_mesh_gpu_instancing");
    return it != node.extensions.end() && it->second.IsObject() && it->second.Has("attributes") ? &it->second : nullptr;
  };
  {  // every reference checked; with collect, the unreferenced left out
    for (const auto &mesh : model->meshes) {
      for (const auto &primitive : mesh.primitives) {
        use_accessor(primitive.indices);
        for (const auto &a : primitive.attributes) use_accessor(a.second);
        for (const auto &target : primitive.targets) {
          for (const auto &a : target) use_accessor(a.second);
        }
      }
    }
    for (const auto &skin : model->skins) use_accessor(skin.inverseBindMatrices);
    for (const auto &animation : model->animations) {
      for (const auto &sampler : animation.samplers) {
        use_accessor(sampler.input);
        use_accessor(sampler.output);
      }
    }
    for (auto &node : model->nodes) {
      if (Value *ext = instancing(node)) {
        const Value &attributes = ext->Get("attributes");
        for (const std::string &key : attributes.Keys()) use_accessor(ValueIndex(attributes.Get(key)));
      }
    }
  }
  if (!bad.empty()) return Error("the asset is not valid glTF: " + bad);
  // New accessor indices.
  std::vector<gltf_model::Accessor> accessors;
  for (size_t i = 0; i < num_accessors; ++i) {
    if (accessor_map[i] < 0) continue;
    accessor_map[i] = static_cast<int>(accessors.size());
    accessors.push_back(std::move(model->accessors[i]));
  }
  model->accessors = std::move(accessors);
  const auto remap_accessor = [&](int *index) {
    if (*index >= 0 && static_cast<size_t>(*index) < num_accessors) *index = accessor_map[static_cast<size_t>(*index)];
  };
  for (auto &mesh : model->meshes) {
    for (auto &primitive : mesh.primitives) {
      remap_accessor(&primitive.indices);
      for (auto &a : primitive.attributes) remap_accessor(&a.second);
      for (auto &target : primitive.targets) {
        for (auto &a : target) remap_accessor(&a.second);
      }
    }
  }
  for (auto &skin : model->skins) remap_accessor(&skin.inverseBindMatrices);
  for (auto &animation : model->animations) {
    for (auto &sampler : animation.samplers) {
      remap_accessor(&sampler.input);
      remap_accessor(&sampler.output);
    }
  }
  for (auto &node : model->nodes) {
    if (Value *ext = instancing(node)) {
      Value::Object object = ext->Get<Value::Object>();
      Value::Object attributes = object["attributes"].Get<Value::Object>();
      for (auto &a : attributes) {
        int index = ValueIndex(a.second);
        remap_accessor(&index);
        a.second = Value(index);
      }
      object["attributes"] = Value(std::move(attributes));
      *ext = Value(std::move(object));
    }
  }

  // The bufferViews still referenced, packed into one buffer in their order.
  const size_t num_views = model->bufferViews.size();
  std::vector<int> view_map(num_views, collect ? -1 : 0);
  const auto use_view = [&](int index) {
    if (index >= 0 && static_cast<size_t>(index) < num_views) view_map[static_cast<size_t>(index)] = 0;
    if ((index < -1 || (index >= 0 && static_cast<size_t>(index) >= num_views)) && bad.empty()) {
      bad = "bufferView " + std::to_string(index) + " is named, of " + std::to_string(num_views);
    }
  };
  const auto extension_view = [](Primitive &primitive, const char *name) -> Value * {
    const auto it = primitive.extensions.find(name);
    return it != primitive.extensions.end() && it->second.IsObject() && it->second.Has("bufferView") ? &it->second
                                                                                                     : nullptr;
  };
  for (const auto &accessor : model->accessors) {
    use_view(accessor.bufferView);
    if (accessor.sparse.isSparse) {
      use_view(accessor.sparse.indices.bufferView);
      use_view(accessor.sparse.values.bufferView);
    }
  }
  for (const auto &image : model->images) use_view(image.bufferView);
  for (auto &mesh : model->meshes) {
    for (auto &primitive : mesh.primitives) {
      for (const char *name : {kWaveletExtension, kDracoExtension}) {
        if (Value *ext = extension_view(primitive, name)) use_view(ValueIndex(ext->Get("bufferView")));
      }
    }
  }
  if (!bad.empty()) return Error("the asset is not valid glTF: " + bad);
  // Views may overlap; each is copied on its own, so many views over the same bytes would multiply them.
  const uint64_t budget = 2 * BufferBytes(*model) + (uint64_t{1} << 20);
  std::vector<unsigned char> packed;
  std::vector<gltf_model::BufferView> views;
  for (size_t i = 0; i < num_views; ++i) {
    if (view_map[i] < 0) continue;
    DRACO_ASSIGN_OR_RETURN(const auto bytes, BufferViewBytes(*model, static_cast<int>(i), "the asset"));
    if (packed.size() + bytes.second > budget) {
      return Error(
          "the asset's bufferViews overlap so much that copying them would take more than twice its "
          "buffers' bytes");
    }
    while (packed.size() % 4 != 0) packed.push_back(0);
    gltf_model::BufferView view = std::move(model->bufferViews[i]);
    view.buffer = 0;
    view.byteOffset = packed.size();
    packed.insert(packed.end(), bytes.first, bytes.first + bytes.second);
    view_map[i] = static_cast<int>(views.size());
    views.push_back(std::move(view));
  }
  while (packed.size() % 4 != 0) packed.push_back(0);
  model->bufferViews = std::move(views);
  const auto remap_view = [&](int *index) {
    if (*index >= 0 && static_cast<size_t>(*index) < num_views) *index = view_map[static_cast<size_t>(*index)];
  };
  for (auto &accessor : model->accessors) {
    remap_view(&accessor.bufferView);
    if (accessor.sparse.isSparse) {
      remap_view(&accessor.sparse.indices.bufferView);
      remap_view(&accessor.sparse.values.bufferView);
    }
  }
  for (auto &image : model->images) remap_view(&image.bufferView);
  for (auto &mesh : model->meshes) {
    for (auto &primitive : mesh.primitives) {
      for (const char *name : {kWaveletExtension, kDracoExtension}) {
        if (Value *ext = extension_view(primitive, name)) {
          int index = ValueIndex(ext->Get("bufferView"));
          remap_view(&index);
          SetViewOf(ext, index);
        }
      }
    }
  }
  gltf_model::Buffer buffer;
  if (!model->buffers.empty()) {
    buffer.name = model->buffers[0].name;
    buffer.extras = model->buffers[0].extras;
  }
  buffer.data = std::move(packed);
  model->buffers.clear();
  if (!buffer.data.empty()) model->buffers.push_back(std::move(buffer));
  return draco::OkStatus();
}

void SetExtensionUse(Model *model, const std::string &name, bool used, bool required) {
  const auto set = [&](std::vector<std::string> *list, bool on) {
    const auto it = std::find(list->begin(), list->end(), name);
    if (on && it == list->end()) list->push_back(name);
    if (!on && it != list->end()) list->erase(it);
  };
  set(&model->extensionsUsed, used);
  set(&model->extensionsRequired, required);
}

}  // namespace

draco::Status Transcode(Asset *asset, const TranscodeOptions &options, TranscodeReport *report) {
  *report = TranscodeReport();
  Model &model = asset->model;
  if (options.draco_compression_level < 0 || options.draco_compression_level > 10) {
    return Error("the Draco compression level must be 0 to 10");
  }
  for (const std::string &name : model.extensionsUsed) {
    if (name == "EXT_meshopt_compression" || name == "KHR_meshopt_compression") {
      return Error("the asset uses " + name + ": decompress it first (gltfpack -noq, or gltf-transform)");
    }
  }
  model.buffers.emplace_back();  // the staging buffer of what is added

  std::map<std::string, Result> done;
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      Primitive &primitive = model.meshes[m].primitives[p];
      const std::string where = "mesh " + std::to_string(m) +
                                (model.meshes[m].name.empty() ? "" : " '" + model.meshes[m].name + "'") +
                                " primitive " + std::to_string(p);
      PrimitiveReport entry;
      entry.mesh = static_cast<int>(m);
      entry.primitive = static_cast<int>(p);
      entry.mesh_name = model.meshes[m].name;
      const std::string key = PrimitiveKey(primitive);
      auto found = done.find(key);
      if (found == done.end()) {
        if (HasUncompressedDracoAttributes(primitive)) {
          // KHR_draco_mesh_compression lets a primitive keep attributes outside its stream, in the decoded
          // vertex order; the codec would reorder them.
          entry.message = "KHR_draco_mesh_compression with attributes outside its stream: kept as it is";
          report->primitives.push_back(entry);
          continue;
        }
        bool compressed = false;
        DRACO_ASSIGN_OR_RETURN(PrimitiveMesh source,
                               DecodeCompressedPrimitive(model, primitive, where, &compressed,
                                                         options.output == Output::kPlain ? options.decode_level : -1));
        if (!compressed) {
          const std::string why = WhyNotCompressible(model, primitive);
          if (!why.empty() || options.output == Output::kPlain) {
            entry.message = why.empty() ? "not compressed" : why;
            report->primitives.push_back(entry);
            continue;
          }
          auto read = PrimitiveToMesh(model, primitive);
          if (!read.ok()) {
            entry.message = read.status().error_msg_string();
            report->primitives.push_back(entry);
            continue;
          }
          source = std::move(read).value();
          auto coded = CodePrimitive(&model, std::move(source), options, where, report);
          if (!coded.ok()) {
            // The encoder refused the data (a coordinate that is not finite, say): kept as it was.
            entry.message = coded.status().error_msg_string();
            report->primitives.push_back(entry);
            continue;
          }
          found = done.emplace(key, std::move(coded).value()).first;
        } else {
          auto coded = CodePrimitive(&model, std::move(source), options, where, report);
          if (!coded.ok()) return Error(where + ": " + coded.status().error_msg_string());
          found = done.emplace(key, std::move(coded).value()).first;
        }
        report->stream_bytes += found->second.report.stream_bytes;
        report->draco_bytes += found->second.report.draco_bytes;
      } else {
        entry.shared = true;
      }
      const Result &result = found->second;
      primitive.indices = result.indices;
      primitive.attributes = result.attributes;
      primitive.mode = TINYGLTF_MODE_TRIANGLES;  // strips and fans were made lists; the codec codes triangles
      primitive.extensions.erase(kWaveletExtension);
      primitive.extensions.erase(kDracoExtension);
      for (const auto &ext : result.extensions) primitive.extensions[ext.first] = ext.second;
      const PrimitiveReport &coded = result.report;
      entry.compressed = coded.compressed;
      entry.transcoded = coded.transcoded;
      entry.vertices = coded.vertices;
      entry.faces = coded.faces;
      entry.levels = coded.levels;
      entry.stream_bytes = coded.stream_bytes;
      entry.draco_bytes = coded.draco_bytes;
      report->primitives.push_back(entry);
    }
  }

  // Images given by URI or data URI go into the buffer, so that the output stands alone wherever it is.
  for (size_t i = 0; i < model.images.size() && i < asset->image_bytes.size(); ++i) {
    gltf_model::Image &image = model.images[i];
    const std::vector<unsigned char> &bytes = asset->image_bytes[i];
    if (image.bufferView >= 0 || bytes.empty()) continue;
    image.bufferView = AppendView(&model, bytes.data(), bytes.size(), 0, 0);
    // The bytes tell, whatever the name or the asset said (a .png holding a JPEG is not rare).
    const std::string sniffed = ImageMimeType(bytes, "");
    if (!sniffed.empty()) image.mimeType = sniffed;
    if (image.mimeType.empty()) {
      return Error("image " + std::to_string(i) + ": not PNG, JPEG, WebP or KTX2 by its bytes, and no mimeType");
    }
    image.uri.clear();
  }
  asset->image_bytes.assign(model.images.size(), {});
  DRACO_RETURN_IF_ERROR(UnstrideNonVertexAccessors(&model, report));
  DRACO_RETURN_IF_ERROR(RebuildBuffers(&model, report));

  bool wavelet = false, draco_used = false;
  for (const auto &mesh : model.meshes) {
    for (const auto &primitive : mesh.primitives) {
      wavelet = wavelet || primitive.extensions.count(kWaveletExtension) != 0;
      draco_used = draco_used || primitive.extensions.count(kDracoExtension) != 0;
    }
  }
  const bool wavelet_required = wavelet && options.output == Output::kWavelet && options.fallback == Fallback::kNone;
  SetExtensionUse(&model, kWaveletExtension, wavelet, wavelet_required);
  SetExtensionUse(&model, kDracoExtension, draco_used, draco_used);
  return draco::OkStatus();
}

}  // namespace gltf
}  // namespace draco_iwavelet
