#include "draco_iwavelet/gltf/wavelet_extension.h"

#include <cmath>
#include <limits>
#include <utility>

namespace draco_iwavelet {
namespace gltf {
namespace {

using Value = gltf_model::Value;

draco::Status Error(const std::string &where, const std::string &message) {
  return draco::Status(draco::Status::DRACO_ERROR, where + ": " + message);
}

// A JSON integer as a Value: an int where it fits, else a double (exact below 2^53).
Value Number(uint64_t v) {
  if (v <= static_cast<uint64_t>(std::numeric_limits<int>::max())) return Value(static_cast<int>(v));
  return Value(static_cast<double>(v));
}

// A non-negative integer property below 2^53.
bool ReadCount(const Value &object, const char *key, uint64_t *out) {
  if (!object.Has(key)) return false;
  const Value &v = object.Get(key);
  if (!v.IsNumber()) return false;
  const double d = v.GetNumberAsDouble();
  if (!(d >= 0) || d > 9007199254740992.0 || std::floor(d) != d) return false;
  *out = static_cast<uint64_t>(d);
  return true;
}

draco::Status ReadAttributes(const Value &object, const std::string &where, std::map<std::string, int> *attributes) {
  if (!object.Has("attributes") || !object.Get("attributes").IsObject()) {
    return Error(where, "'attributes' is missing or not an object");
  }
  const Value &map = object.Get("attributes");
  for (const std::string &key : map.Keys()) {
    uint64_t id = 0;
    if (!ReadCount(map, key.c_str(), &id) || id > static_cast<uint64_t>(std::numeric_limits<int>::max())) {
      return Error(where, "attributes." + key + " is not a unique id (a non-negative integer)");
    }
    (*attributes)[key] = static_cast<int>(id);
  }
  if (attributes->empty()) return Error(where, "'attributes' is empty");
  return draco::OkStatus();
}

}  // namespace

int ValueIndex(const Value &value) {
  if (!value.IsNumber()) return -2;
  const double d = value.GetNumberAsDouble();
  if (!(d >= 0) || d > 2147483647.0 || std::floor(d) != d) return -2;
  return static_cast<int>(d);
}

Value ToValue(const WaveletExtension &extension) {
  Value::Object object;
  object["bufferView"] = Value(extension.buffer_view);
  Value::Object attributes;
  for (const auto &a : extension.attributes) attributes[a.first] = Value(a.second);
  object["attributes"] = Value(std::move(attributes));
  Value::Array levels;
  for (const ExtensionLevel &level : extension.levels) {
    Value::Object l;
    l["byteOffset"] = Number(level.byte_offset);
    l["byteLength"] = Number(level.byte_length);
    l["vertexCount"] = Number(level.vertex_count);
    l["faceCount"] = Number(level.face_count);
    levels.push_back(Value(std::move(l)));
  }
  object["levels"] = Value(std::move(levels));
  return Value(std::move(object));
}

draco::StatusOr<WaveletExtension> ParseWaveletExtension(const Value &value, uint64_t buffer_view_length,
                                                        const std::string &where) {
  if (!value.IsObject()) return Error(where, "not an object");
  WaveletExtension out;
  uint64_t view = 0;
  if (!ReadCount(value, "bufferView", &view) || view > static_cast<uint64_t>(std::numeric_limits<int>::max())) {
    return Error(where, "'bufferView' is missing or not an index");
  }
  out.buffer_view = static_cast<int>(view);
  DRACO_RETURN_IF_ERROR(ReadAttributes(value, where, &out.attributes));
  if (out.attributes.count("POSITION") == 0) return Error(where, "'attributes' has no POSITION");
  if (!value.Has("levels") || !value.Get("levels").IsArray() || value.Get("levels").ArrayLen() == 0) {
    return Error(where, "'levels' is missing, not an array or empty");
  }
  const Value &levels = value.Get("levels");
  uint64_t end = 0;
  for (size_t i = 0; i < levels.ArrayLen(); ++i) {
    const Value &l = levels.Get(static_cast<int>(i));
    const std::string at = where + ": levels[" + std::to_string(i) + "]";
    ExtensionLevel level;
    if (!l.IsObject() || !ReadCount(l, "byteOffset", &level.byte_offset) ||
        !ReadCount(l, "byteLength", &level.byte_length) || !ReadCount(l, "vertexCount", &level.vertex_count) ||
        !ReadCount(l, "faceCount", &level.face_count)) {
      return draco::Status(draco::Status::DRACO_ERROR,
                           at + ": byteOffset, byteLength, vertexCount and faceCount must be non-negative integers");
    }
    if (level.byte_offset != end || level.byte_length == 0) {
      return draco::Status(draco::Status::DRACO_ERROR,
                           at + ": the levels' byte ranges must follow each other from 0, none empty");
    }
    end = level.byte_offset + level.byte_length;
    out.levels.push_back(level);
  }
  if (end != buffer_view_length) {
    return Error(where, "the levels end at byte " + std::to_string(end) + ", the bufferView at " +
                            std::to_string(buffer_view_length));
  }
  return out;
}

Value DracoExtensionValue(int buffer_view, const std::map<std::string, int> &attributes) {
  Value::Object object;
  object["bufferView"] = Value(buffer_view);
  Value::Object map;
  for (const auto &a : attributes) map[a.first] = Value(a.second);
  object["attributes"] = Value(std::move(map));
  return Value(std::move(object));
}

draco::Status ParseDracoExtension(const Value &value, const std::string &where, int *buffer_view,
                                  std::map<std::string, int> *attributes) {
  if (!value.IsObject()) return Error(where, "not an object");
  uint64_t view = 0;
  if (!ReadCount(value, "bufferView", &view) || view > static_cast<uint64_t>(std::numeric_limits<int>::max())) {
    return Error(where, "'bufferView' is missing or not an index");
  }
  *buffer_view = static_cast<int>(view);
  return ReadAttributes(value, where, attributes);
}

}  // namespace gltf
}  // namespace draco_iwavelet
