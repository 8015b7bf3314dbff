// The glTF transcoder (transcoder.h, gltf_asset.h) end to end, in process: assets generated in memory
// (testdata/gltf_assets.h: several meshes, primitives sharing accessors, a non-indexed primitive, a strip,
// a fan, points, lines, a skin, an animation, a textured material) and the corpus' glTF assets (skipped
// when ../shared/corpus is missing) are written with WriteAsset (.gltf and .glb), read with ReadAsset,
// transcoded in every mode (fallback none, raw and draco; Output::kDraco; --decode, Output::kPlain, of the
// none output), written and read again, and checked primitive by primitive:
// - compressed primitives decode (DecodeCompressedPrimitive) to exactly Draco's own edgebreaker round trip
//   of the input primitive at the same quantization (testdata/draco_reference.h), as multisets of corner
//   tuples over every attribute; the extension object is what the specification says (contiguous levels
//   ending at the bufferView's length, ids from the stream header, each level's prefix decoding to its
//   counts, accessors that describe the decode, POSITION bounds of the decoded data); the raw fallback's
//   data and KHR_draco_mesh_compression's stream decode to the same; extensionsUsed and
//   extensionsRequired as the specification's layouts have them;
// - primitives that pass through (points, lines, morph targets, sparse accessors, bad indices) keep their
//   accessors' bytes, with a message;
// - everything else is kept: nodes, scenes, materials, textures, images (their bytes), skins, animations,
//   names, extras, an unknown extension (then every accessor and bufferView too, with a note);
// - bad input fails with a message: a truncated GLB, a buffer outside the asset's folder, an extension
//   whose levels or stream do not hold together.
// Draco's own glTF reader (draco::ReadSceneFromFile) must load the raw and draco outputs.
#include "draco_iwavelet/gltf/transcoder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "draco/core/draco_types.h"
#include "draco/io/scene_io.h"
#include "draco_iwavelet/gltf/gltf_asset.h"
#include "draco_iwavelet/gltf/primitive_mesh.h"
#include "draco_iwavelet/gltf/wavelet_extension.h"
#include "draco_iwavelet/iwavelet.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "testdata/corpus.h"
#include "testdata/draco_reference.h"
#include "testdata/gltf_assets.h"
#include "third_party/tinygltf/tinygltf_private.h"

namespace draco_iwavelet {
namespace gltf {
namespace {

using gltf_model::Model;
using gltf_model::Primitive;
using gltf_model::Value;
using Rows = std::vector<std::vector<double>>;  // an accessor's elements
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------------------
// Files.

// A fresh folder under the test temporary directory, removed with everything in it at the end.
class TempDir {
 public:
  TempDir() {
    std::string base = ::testing::TempDir();
    if (base.empty()) base = "/tmp/";
    if (base.back() != '/') base += '/';
    std::string pattern = base + "iwavelet_gltf_test_XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const char *made = mkdtemp(buffer.data());
    path_ = made == nullptr ? "" : made;
  }
  ~TempDir() {
    std::error_code ignored;
    if (!path_.empty()) fs::remove_all(path_, ignored);
  }
  const std::string &path() const { return path_; }
  std::string File(const std::string &name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

std::vector<uint8_t> ReadBytes(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
void WriteBytes(const std::string &path, const void *data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char *>(data), static_cast<std::streamsize>(size));
}
void WriteText(const std::string &path, const std::string &text) { WriteBytes(path, text.data(), text.size()); }
bool Exists(const std::string &path) { return fs::exists(path); }
uint32_t U32At(const std::vector<uint8_t> &bytes, size_t at) {
  return uint32_t{bytes[at]} | uint32_t{bytes[at + 1]} << 8 | uint32_t{bytes[at + 2]} << 16 |
         uint32_t{bytes[at + 3]} << 24;
}
void SetU32At(std::vector<uint8_t> *bytes, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) (*bytes)[at + static_cast<size_t>(i)] = static_cast<uint8_t>(v >> (8 * i));
}

// The model written to `path` (a copy: WriteAsset changes the buffer's uri) and read back.
std::unique_ptr<Asset> WriteAndRead(const Model &model, const std::string &path) {
  Model copy = model;
  const draco::Status written = WriteAsset(&copy, path);
  EXPECT_TRUE(written.ok()) << path << ": " << written.error_msg_string();
  if (!written.ok()) return nullptr;
  auto read = ReadAsset(path);
  EXPECT_TRUE(read.ok()) << path << ": " << read.status().error_msg_string();
  return read.ok() ? std::move(read).value() : nullptr;
}

bool Contains(const std::vector<std::string> &list, const std::string &name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}
bool HasSubstring(const std::string &text, const std::string &part) { return text.find(part) != std::string::npos; }

// ---------------------------------------------------------------------------------------------------------
// Accessors, read here independently of the code under test.

// Where an accessor's elements are; false (with *error) when they lie outside their bufferView or buffer.
struct Elements {
  const uint8_t *base = nullptr;  // nullptr: no bufferView (zeros)
  size_t stride = 0, element = 0, component = 0, count = 0;
  int components = 0, component_type = 0;
};
bool LocateElements(const Model &model, int index, Elements *out, std::string *error) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    *error = "accessor " + std::to_string(index) + " does not exist";
    return false;
  }
  const gltf_model::Accessor &a = model.accessors[static_cast<size_t>(index)];
  out->component_type = a.componentType;
  out->components = gltf_model::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  const int component = gltf_model::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  if (out->components <= 0 || component <= 0) {
    *error = "accessor " + std::to_string(index) + " has a bad type or componentType";
    return false;
  }
  out->component = static_cast<size_t>(component);
  out->element = out->component * static_cast<size_t>(out->components);
  out->count = a.count;
  if (a.bufferView < 0) return true;
  if (static_cast<size_t>(a.bufferView) >= model.bufferViews.size()) {
    *error = "accessor " + std::to_string(index) + ": no bufferView " + std::to_string(a.bufferView);
    return false;
  }
  const gltf_model::BufferView &view = model.bufferViews[static_cast<size_t>(a.bufferView)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    *error = "accessor " + std::to_string(index) + ": its bufferView has no buffer";
    return false;
  }
  const std::vector<unsigned char> &data = model.buffers[static_cast<size_t>(view.buffer)].data;
  out->stride = view.byteStride != 0 ? view.byteStride : out->element;
  const uint64_t end = a.count == 0 ? 0 : a.byteOffset + out->stride * (a.count - 1) + out->element;
  if (view.byteOffset + view.byteLength > data.size() || end > view.byteLength) {
    *error = "accessor " + std::to_string(index) + ": its data lie outside its bufferView or buffer";
    return false;
  }
  out->base = data.data() + view.byteOffset + a.byteOffset;
  return true;
}

double ComponentAt(const uint8_t *p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return static_cast<int8_t>(*p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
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

// Every element as its components' stored values (integers as integers, not normalized); sparse
// substitution is not applied (the tests read sparse accessors as bytes only).
bool ReadAccessor(const Model &model, int index, Rows *out, std::string *error) {
  Elements e;
  if (!LocateElements(model, index, &e, error)) return false;
  out->assign(e.count, std::vector<double>(static_cast<size_t>(e.components), 0.0));
  if (e.base == nullptr) return true;
  for (size_t i = 0; i < e.count; ++i) {
    for (int c = 0; c < e.components; ++c) {
      (*out)[i][static_cast<size_t>(c)] =
          ComponentAt(e.base + e.stride * i + e.component * static_cast<size_t>(c), e.component_type);
    }
  }
  return true;
}

// The accessor's description and bytes, element by element, with a sparse accessor's indices and values:
// equal for two accessors exactly when a loader reads the same data from them.
std::string AccessorFingerprint(const Model &model, int index) {
  std::string error;
  Elements e;
  if (!LocateElements(model, index, &e, &error)) return "error: " + error;
  const gltf_model::Accessor &a = model.accessors[static_cast<size_t>(index)];
  std::ostringstream out;
  out << "type " << a.type << " component " << a.componentType << " normalized " << a.normalized << " count " << a.count
      << " min";
  for (double v : a.minValues) out << " " << v;
  out << " max";
  for (double v : a.maxValues) out << " " << v;
  out << " data ";
  std::string bytes;
  for (size_t i = 0; e.base != nullptr && i < e.count; ++i) {
    bytes.append(reinterpret_cast<const char *>(e.base + e.stride * i), e.element);
  }
  out << bytes.size() << ":" << std::hash<std::string>()(bytes);
  if (a.sparse.isSparse) {
    out << " sparse " << a.sparse.count << " index type " << a.sparse.indices.componentType;
    const int index_size = gltf_model::GetComponentSizeInBytes(static_cast<uint32_t>(a.sparse.indices.componentType));
    const struct {
      int view, offset;
      size_t size;
    } parts[] = {
        {a.sparse.indices.bufferView, a.sparse.indices.byteOffset,
         static_cast<size_t>(a.sparse.count) * static_cast<size_t>(std::max(index_size, 0))},
        {a.sparse.values.bufferView, a.sparse.values.byteOffset, static_cast<size_t>(a.sparse.count) * e.element}};
    for (const auto &part : parts) {
      if (part.view < 0 || static_cast<size_t>(part.view) >= model.bufferViews.size()) {
        out << " no view";
        continue;
      }
      const gltf_model::BufferView &view = model.bufferViews[static_cast<size_t>(part.view)];
      const std::vector<unsigned char> &data = model.buffers[static_cast<size_t>(view.buffer)].data;
      if (part.offset < 0 || static_cast<size_t>(part.offset) + part.size > view.byteLength ||
          view.byteOffset + view.byteLength > data.size()) {
        out << " outside its view";
        continue;
      }
      const std::string bytes_of(reinterpret_cast<const char *>(data.data() + view.byteOffset + part.offset),
                                 part.size);
      out << " " << part.size << ":" << std::hash<std::string>()(bytes_of);
    }
  }
  return out.str();
}

// The bytes of a bufferView.
std::vector<uint8_t> ViewData(const Model &model, int index) {
  if (index < 0 || static_cast<size_t>(index) >= model.bufferViews.size()) return {};
  const gltf_model::BufferView &view = model.bufferViews[static_cast<size_t>(index)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) return {};
  const std::vector<unsigned char> &data = model.buffers[static_cast<size_t>(view.buffer)].data;
  if (view.byteOffset + view.byteLength > data.size()) return {};
  return std::vector<uint8_t>(data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset),
                              data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset + view.byteLength));
}

// ---------------------------------------------------------------------------------------------------------
// Meshes as multisets of corner tuples, attributes by glTF semantic.

std::map<std::string, uint32_t> IdsOf(const PrimitiveMesh &mesh) {
  std::map<std::string, uint32_t> ids;
  for (size_t i = 0; i < mesh.semantics.size(); ++i) ids[mesh.semantics[i]] = mesh.unique_ids[i];
  return ids;
}

// POSITION first, then the others in name order, leaving out those `skip` names.
std::vector<std::string> Ordered(const std::map<std::string, uint32_t> &ids, bool skip_skinning = false) {
  std::vector<std::string> out;
  if (ids.count("POSITION") != 0) out.push_back("POSITION");
  for (const auto &id : ids) {
    if (id.first == "POSITION") continue;
    if (skip_skinning && (id.first.rfind("JOINTS_", 0) == 0 || id.first.rfind("WEIGHTS_", 0) == 0)) continue;
    out.push_back(id.first);
  }
  return out;
}

// One value's components appended as doubles, exactly as stored (testdata::AttributeValue without its
// allocation, for meshes of hundreds of thousands of corners); NaN for a value index out of range.
template <typename T>
void AppendComponents(const uint8_t *p, int n, std::vector<double> *out) {
  for (int i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, p + sizeof(T) * static_cast<size_t>(i), sizeof(T));
    out->push_back(static_cast<double>(v));
  }
}
void AppendValue(const draco::PointAttribute &a, draco::AttributeValueIndex index, std::vector<double> *out) {
  const int n = a.num_components();
  if (index.value() >= a.size()) {
    out->insert(out->end(), static_cast<size_t>(n), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const uint8_t *p = a.GetAddress(index);
  switch (a.data_type()) {
    case draco::DT_INT8:
      return AppendComponents<int8_t>(p, n, out);
    case draco::DT_UINT8:
      return AppendComponents<uint8_t>(p, n, out);
    case draco::DT_INT16:
      return AppendComponents<int16_t>(p, n, out);
    case draco::DT_UINT16:
      return AppendComponents<uint16_t>(p, n, out);
    case draco::DT_INT32:
      return AppendComponents<int32_t>(p, n, out);
    case draco::DT_UINT32:
      return AppendComponents<uint32_t>(p, n, out);
    case draco::DT_FLOAT32:
      return AppendComponents<float>(p, n, out);
    default: {
      const std::vector<double> v = testdata::AttributeValue(a, index);
      out->insert(out->end(), v.begin(), v.end());
      out->resize(out->size() + static_cast<size_t>(n) - std::min(v.size(), static_cast<size_t>(n)),
                  std::numeric_limits<double>::quiet_NaN());
    }
  }
}

// A multiset of corners, `width` values each: the corners as given, and one 64-bit hash of each corner's
// values, sorted. Two sets are equal when their sorted hashes are (a difference of the values that the
// hashes miss has a chance of about 2^-64 a corner); the corners themselves are sorted for messages only.
struct CornerSet {
  size_t width = 0;
  std::vector<double> values;
  std::vector<uint64_t> hashes;
  size_t size() const { return hashes.size(); }
  bool operator==(const CornerSet &other) const { return width == other.width && hashes == other.hashes; }
};

uint64_t Mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}
uint64_t HashCorner(const double *v, size_t width) {
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (size_t i = 0; i < width; ++i) {
    const double x = v[i] == 0 ? 0.0 : v[i];  // -0 and +0 alike, as == has them
    uint64_t bits;
    std::memcpy(&bits, &x, 8);
    h = Mix(h ^ Mix(bits + i));
  }
  return h;
}

// Every corner of every face: the values of the named attributes (found by unique id).
CornerSet SemanticTuples(const draco::Mesh &mesh, const std::map<std::string, uint32_t> &ids,
                         const std::vector<std::string> &semantics) {
  std::vector<const draco::PointAttribute *> attributes;
  CornerSet out;
  for (const std::string &s : semantics) {
    const auto it = ids.find(s);
    attributes.push_back(it == ids.end() ? nullptr : mesh.GetAttributeByUniqueId(it->second));
    EXPECT_NE(attributes.back(), nullptr) << "no attribute for " << s;
    if (attributes.back() == nullptr) return out;
    out.width += static_cast<size_t>(attributes.back()->num_components());
  }
  out.values.reserve(3 * static_cast<size_t>(mesh.num_faces()) * out.width);
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      for (const draco::PointAttribute *a : attributes) AppendValue(*a, a->mapped_index(mesh.face(f)[c]), &out.values);
    }
  }
  const size_t n = out.width == 0 ? 0 : out.values.size() / out.width;
  out.hashes.resize(n);
  for (size_t i = 0; i < n; ++i) out.hashes[i] = HashCorner(out.values.data() + i * out.width, out.width);
  std::sort(out.hashes.begin(), out.hashes.end());
  return out;
}
CornerSet SemanticTuples(const PrimitiveMesh &mesh, const std::vector<std::string> &semantics) {
  return SemanticTuples(*mesh.mesh, IdsOf(mesh), semantics);
}

std::vector<std::vector<double>> SortedCorners(const CornerSet &set) {
  std::vector<std::vector<double>> rows;
  for (size_t i = 0; set.width != 0 && i + set.width <= set.values.size(); i += set.width) {
    rows.emplace_back(set.values.begin() + static_cast<std::ptrdiff_t>(i),
                      set.values.begin() + static_cast<std::ptrdiff_t>(i + set.width));
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

::testing::AssertionResult SameTuples(const CornerSet &a, const CornerSet &b, const std::string &what) {
  if (a == b) return ::testing::AssertionSuccess();
  if (a.width != b.width) {
    return ::testing::AssertionFailure() << what << ": " << a.width << " values a corner against " << b.width;
  }
  const std::vector<std::vector<double>> x = SortedCorners(a), y = SortedCorners(b);
  size_t differ = 0;
  std::ostringstream first;
  for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (x[i] == y[i]) continue;
    if (differ++ == 0) {
      first << "first difference at corner " << i << " of the sorted corners:";
      for (double v : x[i]) first << " " << v;
      first << " against";
      for (double v : y[i]) first << " " << v;
    }
  }
  return ::testing::AssertionFailure() << what << ": " << a.size() << " corners against " << b.size() << ", " << differ
                                       << " differ; " << first.str();
}

// The bounds of a mesh's attribute over its points.
void Bounds(const draco::PointAttribute &attribute, uint32_t num_points, std::vector<double> *min,
            std::vector<double> *max) {
  min->assign(static_cast<size_t>(attribute.num_components()), std::numeric_limits<double>::infinity());
  max->assign(static_cast<size_t>(attribute.num_components()), -std::numeric_limits<double>::infinity());
  for (draco::PointIndex p(0); p < num_points; ++p) {
    const std::vector<double> v = testdata::AttributeValue(attribute, attribute.mapped_index(p));
    for (size_t c = 0; c < v.size(); ++c) {
      (*min)[c] = std::min((*min)[c], v[c]);
      (*max)[c] = std::max((*max)[c], v[c]);
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// The transcoder's settings and the reference.

struct Mode {
  const char *name;
  Output output;
  Fallback fallback;
};
const Mode kModes[] = {{"none", Output::kWavelet, Fallback::kNone},
                       {"raw", Output::kWavelet, Fallback::kRaw},
                       {"draco", Output::kWavelet, Fallback::kDraco},
                       {"khr_draco", Output::kDraco, Fallback::kNone}};

// The transcoder's default bits (draco_transcoder's), for Draco's round trip.
testdata::AttributeBits TranscoderBits(const TranscodeOptions &options) {
  testdata::AttributeBits bits;
  const auto &b = options.encode.attribute_quantization_bits;
  using GA = draco::GeometryAttribute;
  bits.position = options.encode.position_quantization_bits;
  bits.normal = b[GA::NORMAL];
  bits.color = b[GA::COLOR];
  bits.tex_coord = b[GA::TEX_COORD];
  bits.generic = b[GA::GENERIC];
  bits.tangent = b[GA::TANGENT];
  bits.weights = b[GA::WEIGHTS];
  return bits;
}

std::string InputKey(const Primitive &p) {
  std::string key = std::to_string(p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode) + "/" + std::to_string(p.indices);
  for (const auto &a : p.attributes) key += "/" + a.first + "=" + std::to_string(a.second);
  return key;
}

std::string Where(const Model &model, size_t m, size_t p) {
  return "mesh " + std::to_string(m) + (model.meshes[m].name.empty() ? "" : " '" + model.meshes[m].name + "'") +
         " primitive " + std::to_string(p);
}

// What an input primitive must become.
struct Expected {
  bool compressible = false;
  std::string why;                      // when not
  std::map<std::string, uint32_t> ids;  // the input mesh's (PrimitiveToMesh)
  CornerSet tuples;                     // Draco's round trip, every attribute, semantics in Ordered(ids) order
  CornerSet tuples_unskinned;           // the same without JOINTS_n and WEIGHTS_n
};

// The source mesh of an input primitive: the decode of its IWAVELET_mesh_compression or
// KHR_draco_mesh_compression stream, or its accessors' data; *why says why there is none.
std::unique_ptr<PrimitiveMesh> SourceOf(const Model &model, const Primitive &primitive, std::string *why) {
  bool found = false;
  auto decoded = DecodeCompressedPrimitive(model, primitive, "the input", &found);
  if (found) {
    EXPECT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    if (!decoded.ok()) {
      *why = decoded.status().error_msg_string();
      return nullptr;
    }
    return std::make_unique<PrimitiveMesh>(std::move(decoded).value());
  }
  *why = WhyNotCompressible(model, primitive);
  if (!why->empty()) return nullptr;
  auto read = PrimitiveToMesh(model, primitive);
  if (!read.ok()) {
    *why = read.status().error_msg_string();
    return nullptr;
  }
  return std::make_unique<PrimitiveMesh>(std::move(read).value());
}

Expected ExpectedOf(const Model &model, const Primitive &primitive, const testdata::AttributeBits &bits) {
  Expected expected;
  std::unique_ptr<PrimitiveMesh> source = SourceOf(model, primitive, &expected.why);
  if (source == nullptr) return expected;
  expected.compressible = true;
  // DracoRoundTripMesh numbers its result's attributes 0, 1, ... in their order: the source's unique ids
  // made the same (PrimitiveToMesh's already are; a decoded stream's need not be).
  draco::Mesh input;
  input.Copy(*source->mesh);
  const std::map<std::string, uint32_t> source_ids = IdsOf(*source);
  for (const auto &id : source_ids) {
    const int index = source->mesh->GetAttributeIdByUniqueId(id.second);
    EXPECT_GE(index, 0) << id.first;
    if (index < 0) return expected;
    expected.ids[id.first] = static_cast<uint32_t>(index);
  }
  for (int i = 0; i < input.num_attributes(); ++i) input.attribute(i)->set_unique_id(static_cast<uint32_t>(i));
  auto reference = testdata::DracoRoundTripMesh(input, bits);
  EXPECT_TRUE(reference.ok()) << "Draco's round trip: " << reference.status().error_msg_string();
  if (!reference.ok()) return expected;
  EXPECT_EQ(reference.value()->num_attributes(), input.num_attributes());
  for (int i = 0; i < std::min(input.num_attributes(), reference.value()->num_attributes()); ++i) {
    EXPECT_EQ(reference.value()->attribute(i)->unique_id(), static_cast<uint32_t>(i));
    EXPECT_EQ(reference.value()->attribute(i)->attribute_type(), input.attribute(i)->attribute_type());
    EXPECT_EQ(reference.value()->attribute(i)->num_components(), input.attribute(i)->num_components());
  }
  expected.tuples = SemanticTuples(*reference.value(), expected.ids, Ordered(expected.ids));
  const bool skinned = Ordered(expected.ids, true).size() != expected.ids.size();
  expected.tuples_unskinned =
      skinned ? SemanticTuples(*reference.value(), expected.ids, Ordered(expected.ids, true)) : expected.tuples;
  return expected;
}

// ---------------------------------------------------------------------------------------------------------
// The checks.

// The extension object of a primitive, read here as the specification describes it.
struct ExtensionView {
  int buffer_view = -1;
  std::map<std::string, uint32_t> attributes;
  std::vector<ExtensionLevel> levels;
  std::vector<uint8_t> stream;
};

uint64_t Count(const Value &object, const char *key) {
  EXPECT_TRUE(object.Has(key) && object.Get(key).IsNumber()) << key << " missing";
  if (!object.Has(key) || !object.Get(key).IsNumber()) return 0;
  const double v = object.Get(key).GetNumberAsDouble();
  EXPECT_EQ(v, std::floor(v)) << key;
  EXPECT_GE(v, 0) << key;
  return static_cast<uint64_t>(v);
}

draco::GeometryAttribute::Type StreamTypeOf(const std::string &semantic) { return SemanticType(semantic); }
int ComponentTypeOfDataType(int data_type) {
  switch (data_type) {
    case draco::DT_INT8:
      return TINYGLTF_COMPONENT_TYPE_BYTE;
    case draco::DT_UINT8:
      return TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    case draco::DT_INT16:
      return TINYGLTF_COMPONENT_TYPE_SHORT;
    case draco::DT_UINT16:
      return TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    case draco::DT_FLOAT32:
      return TINYGLTF_COMPONENT_TYPE_FLOAT;
    default:
      return -1;  // INT32, UINT32, BOOL must not occur
  }
}

// Reads and checks the extension object of `primitive` against the specification (the object, the buffer
// view, the stream's magic, version and header); false when it is missing.
bool CheckExtensionObject(const Model &model, const Primitive &primitive, ExtensionView *out) {
  const auto it = primitive.extensions.find(kWaveletExtension);
  EXPECT_TRUE(it != primitive.extensions.end()) << "no " << kWaveletExtension;
  if (it == primitive.extensions.end()) return false;
  const Value &ext = it->second;
  EXPECT_TRUE(ext.IsObject());
  if (!ext.IsObject()) return false;
  out->buffer_view = static_cast<int>(Count(ext, "bufferView"));
  EXPECT_TRUE(ext.Has("attributes") && ext.Get("attributes").IsObject());
  EXPECT_TRUE(ext.Has("levels") && ext.Get("levels").IsArray());
  if (!ext.Has("attributes") || !ext.Has("levels") || !ext.Get("levels").IsArray()) return false;
  for (const std::string &key : ext.Get("attributes").Keys()) {
    out->attributes[key] = static_cast<uint32_t>(Count(ext.Get("attributes"), key.c_str()));
  }
  const Value &levels = ext.Get("levels");
  EXPECT_GE(levels.ArrayLen(), 1u);
  EXPECT_LE(levels.ArrayLen(), 65u);
  for (size_t i = 0; i < levels.ArrayLen(); ++i) {
    const Value &l = levels.Get(static_cast<int>(i));
    ExtensionLevel level;
    level.byte_offset = Count(l, "byteOffset");
    level.byte_length = Count(l, "byteLength");
    level.vertex_count = Count(l, "vertexCount");
    level.face_count = Count(l, "faceCount");
    out->levels.push_back(level);
  }
  EXPECT_GE(out->buffer_view, 0);
  EXPECT_LT(static_cast<size_t>(out->buffer_view), model.bufferViews.size());
  if (out->buffer_view < 0 || static_cast<size_t>(out->buffer_view) >= model.bufferViews.size()) return false;
  const gltf_model::BufferView &view = model.bufferViews[static_cast<size_t>(out->buffer_view)];
  EXPECT_EQ(view.byteStride, 0u) << "the stream's bufferView must not define byteStride";
  out->stream = ViewData(model, out->buffer_view);
  EXPECT_EQ(out->stream.size(), view.byteLength) << "the stream's bufferView lies outside its buffer";

  // Contiguous from 0, none empty, ending at the bufferView's length; counts within their ranges and
  // growing level by level.
  uint64_t end = 0;
  for (size_t k = 0; k < out->levels.size(); ++k) {
    const ExtensionLevel &l = out->levels[k];
    EXPECT_EQ(l.byte_offset, end) << "levels[" << k << "] does not follow levels[" << k - 1 << "]";
    EXPECT_GE(l.byte_length, 1u) << "levels[" << k << "]";
    EXPECT_GE(l.vertex_count, 3u) << "levels[" << k << "]";
    EXPECT_GE(l.face_count, 1u) << "levels[" << k << "]";
    EXPECT_LE(l.vertex_count, 3 * l.face_count) << "levels[" << k << "]";
    if (k > 0) {
      EXPECT_GT(l.face_count, out->levels[k - 1].face_count) << "levels[" << k << "]";
    }
    end = l.byte_offset + l.byte_length;
  }
  EXPECT_EQ(end, view.byteLength) << "the levels must end at the bufferView's byteLength";
  // Our own parser agrees.
  const auto parsed = ParseWaveletExtension(ext, view.byteLength, "test");
  EXPECT_TRUE(parsed.ok()) << parsed.status().error_msg_string();

  // The stream: magic, the format the encoder writes, the header against the object.
  EXPECT_GE(out->stream.size(), 8u);
  if (out->stream.size() < 8) return false;
  EXPECT_EQ(std::string(out->stream.begin(), out->stream.begin() + 4), "IWVL");
  EXPECT_EQ(out->stream[4], 0);
  EXPECT_EQ(out->stream[5], kFormatVersionMinor);
  const auto info = Inspect(out->stream.data(), out->stream.size());
  EXPECT_TRUE(info.ok()) << info.status().error_msg_string();
  if (!info.ok()) return false;
  EXPECT_EQ(info.value().num_levels + 1, out->levels.size()) << "levels must have num_levels + 1 items";
  EXPECT_EQ(info.value().num_faces, out->levels.back().face_count);
  EXPECT_EQ(info.value().trailing_bytes, 0u);
  EXPECT_EQ(info.value().base_end, out->levels[0].byte_offset + out->levels[0].byte_length);
  for (size_t k = 0; k < info.value().levels.size() && k + 1 < out->levels.size(); ++k) {
    EXPECT_EQ(info.value().levels[k].end, out->levels[k + 1].byte_offset + out->levels[k + 1].byte_length)
        << "level " << k + 1;
  }
  EXPECT_FALSE(info.value().lifting);

  // attributes: exactly the primitive's semantics; distinct ids; POSITION's the smallest id the header
  // leaves free; every other one a descriptor's, agreeing with the accessor.
  std::set<std::string> semantics, named;
  for (const auto &a : primitive.attributes) semantics.insert(a.first);
  std::set<uint32_t> ids;
  for (const auto &a : out->attributes) {
    named.insert(a.first);
    ids.insert(a.second);
  }
  EXPECT_EQ(named, semantics) << "the extension's attributes must name exactly the primitive's";
  EXPECT_EQ(ids.size(), out->attributes.size()) << "the ids must be distinct";
  std::set<uint32_t> descriptor_ids;
  for (const StreamAttribute &d : info.value().attributes) descriptor_ids.insert(d.unique_id);
  uint32_t position_id = 0;
  while (descriptor_ids.count(position_id) != 0) ++position_id;
  EXPECT_EQ(out->attributes["POSITION"], position_id);
  std::set<uint32_t> non_position;
  for (const auto &a : out->attributes) {
    if (a.first == "POSITION") continue;
    non_position.insert(a.second);
    const auto d = std::find_if(info.value().attributes.begin(), info.value().attributes.end(),
                                [&](const StreamAttribute &s) { return s.unique_id == a.second; });
    EXPECT_TRUE(d != info.value().attributes.end()) << a.first << ": no descriptor with id " << a.second;
    if (d == info.value().attributes.end()) continue;
    EXPECT_EQ(d->type, static_cast<int>(StreamTypeOf(a.first))) << a.first;
    const auto accessor_index = primitive.attributes.find(a.first);
    if (accessor_index == primitive.attributes.end() || accessor_index->second < 0 ||
        static_cast<size_t>(accessor_index->second) >= model.accessors.size()) {
      continue;
    }
    const gltf_model::Accessor &accessor = model.accessors[static_cast<size_t>(accessor_index->second)];
    EXPECT_EQ(d->components, gltf_model::GetNumComponentsInType(static_cast<uint32_t>(accessor.type))) << a.first;
    EXPECT_EQ(d->normalized, accessor.normalized) << a.first;
    EXPECT_EQ(ComponentTypeOfDataType(d->data_type), accessor.componentType) << a.first;
  }
  EXPECT_EQ(non_position, descriptor_ids) << "every attribute of the stream must be named";
  return true;
}

// Each level's prefix decodes to that level's counts, through DecodeCompressedPrimitive, and as a
// progressive loader fetches it (DecodePrefix; a byte less gives the level before); the positions of
// every level lie within the POSITION accessor's bounds.
void CheckLevels(const Model &model, const Primitive &primitive, const ExtensionView &ext, const std::string &where) {
  const auto position = primitive.attributes.find("POSITION");
  ASSERT_TRUE(position != primitive.attributes.end());
  const gltf_model::Accessor &accessor = model.accessors[static_cast<size_t>(position->second)];
  for (size_t k = 0; k < ext.levels.size(); ++k) {
    SCOPED_TRACE("level " + std::to_string(k));
    bool found = false;
    auto level = DecodeCompressedPrimitive(model, primitive, where, &found, static_cast<int>(k));
    ASSERT_TRUE(level.ok()) << level.status().error_msg_string();
    ASSERT_TRUE(found);
    EXPECT_EQ(level.value().mesh->num_points(), ext.levels[k].vertex_count);
    EXPECT_EQ(level.value().mesh->num_faces(), ext.levels[k].face_count);
    const draco::PointAttribute *p = level.value().mesh->GetAttributeByUniqueId(ext.attributes.at("POSITION"));
    ASSERT_NE(p, nullptr);
    std::vector<double> min, max;
    Bounds(*p, level.value().mesh->num_points(), &min, &max);
    for (size_t c = 0; c < 3 && accessor.minValues.size() == 3 && accessor.maxValues.size() == 3; ++c) {
      EXPECT_GE(min[c], accessor.minValues[c]);
      EXPECT_LE(max[c], accessor.maxValues[c]);
    }
    // As a progressive loader fetches them: the first refinement (and a byte less, the base) and the last
    // (every level's prefix is decoded above already).
    if (k != 1 && k + 1 != ext.levels.size()) continue;
    const size_t end = ext.levels[k].byte_offset + ext.levels[k].byte_length;
    Decoder decoder;
    auto prefix = decoder.DecodePrefix(ext.stream.data(), end);
    ASSERT_TRUE(prefix.ok()) << prefix.status().error_msg_string();
    EXPECT_EQ(decoder.last_info().level, static_cast<int>(k));
    EXPECT_EQ(prefix.value()->num_points(), ext.levels[k].vertex_count);
    EXPECT_EQ(prefix.value()->num_faces(), ext.levels[k].face_count);
    if (k == 1) {
      auto shorter = decoder.DecodePrefix(ext.stream.data(), end - 1);
      ASSERT_TRUE(shorter.ok()) << shorter.status().error_msg_string();
      EXPECT_EQ(decoder.last_info().level, static_cast<int>(k) - 1);
      EXPECT_EQ(shorter.value()->num_faces(), ext.levels[k - 1].face_count);
    }
  }
}

// The primitive's accessors hold the decoded mesh's data in its vertex order (the raw fallback, and
// --decode): indices = the faces, each attribute's element v = the value of point v, float WEIGHTS_n
// scaled to a sum of 1 over the sets, JOINTS_n set to 0 where their weight is 0 in the data; POSITION's
// bounds those of the data. Also as corner tuples through PrimitiveToMesh (the skinning attributes aside).
void CheckAccessorsHoldDecode(const Model &model, const Primitive &primitive, const PrimitiveMesh &decoded) {
  const draco::Mesh &mesh = *decoded.mesh;
  std::string error;
  Rows indices;
  ASSERT_TRUE(ReadAccessor(model, primitive.indices, &indices, &error)) << error;
  ASSERT_EQ(indices.size(), 3 * static_cast<size_t>(mesh.num_faces()));
  size_t wrong_indices = 0;
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      wrong_indices += indices[3 * f.value() + static_cast<size_t>(c)][0] != mesh.face(f)[c].value() ? 1 : 0;
    }
  }
  EXPECT_EQ(wrong_indices, 0u) << "indices differ from the decoded faces";
  const std::map<std::string, uint32_t> ids = IdsOf(decoded);
  std::map<std::string, Rows> data;
  for (const auto &a : primitive.attributes) {
    ASSERT_EQ(ids.count(a.first), 1u) << a.first << " not decoded";
    ASSERT_TRUE(ReadAccessor(model, a.second, &data[a.first], &error)) << error;
    ASSERT_EQ(data[a.first].size(), mesh.num_points()) << a.first;
    EXPECT_NE(model.accessors[static_cast<size_t>(a.second)].bufferView, -1) << a.first << " has no data";
  }
  // The decoded weights' sums per point, over every float WEIGHTS_n set.
  std::vector<double> weight_sum(mesh.num_points(), 0.0);
  for (const auto &a : primitive.attributes) {
    if (a.first.rfind("WEIGHTS_", 0) != 0 ||
        model.accessors[static_cast<size_t>(a.second)].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
      continue;
    }
    const draco::PointAttribute *w = mesh.GetAttributeByUniqueId(ids.at(a.first));
    for (draco::PointIndex p(0); p < mesh.num_points(); ++p) {
      for (double v : testdata::AttributeValue(*w, w->mapped_index(p))) weight_sum[p.value()] += v;
    }
  }
  for (const auto &a : primitive.attributes) {
    SCOPED_TRACE(a.first);
    const draco::PointAttribute *attribute = mesh.GetAttributeByUniqueId(ids.at(a.first));
    ASSERT_NE(attribute, nullptr);
    const bool weights = a.first.rfind("WEIGHTS_", 0) == 0 &&
                         model.accessors[static_cast<size_t>(a.second)].componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool joints = a.first.rfind("JOINTS_", 0) == 0;
    const std::string weight_name = joints ? "WEIGHTS_" + a.first.substr(7) : "";
    size_t wrong = 0;
    std::string first;
    std::vector<double> value;
    for (draco::PointIndex p(0); p < mesh.num_points(); ++p) {
      value.clear();
      AppendValue(*attribute, attribute->mapped_index(p), &value);
      const std::vector<double> &stored = data[a.first][p.value()];
      ASSERT_EQ(value.size(), stored.size());
      for (size_t c = 0; c < value.size(); ++c) {
        double expected = value[c];
        bool near = false;
        if (weights && weight_sum[p.value()] > 0) {
          expected = value[c] / weight_sum[p.value()];
          near = true;
        }
        if (joints && data.count(weight_name) != 0 && data[weight_name][p.value()][c] == 0) expected = 0;
        const bool ok = near ? std::abs(stored[c] - expected) <= 1e-6 : stored[c] == expected;
        if (!ok && wrong++ == 0) {
          first = "point " + std::to_string(p.value()) + " component " + std::to_string(c) + ": " +
                  std::to_string(stored[c]) + ", decoded " + std::to_string(value[c]);
        }
      }
    }
    EXPECT_EQ(wrong, 0u) << "values differ from the decode; first: " << first;
    if (weights) {
      for (uint32_t p = 0; p < mesh.num_points(); ++p) {
        double sum = 0;
        for (const auto &b : primitive.attributes) {
          if (b.first.rfind("WEIGHTS_", 0) == 0) {
            for (double v : data[b.first][p]) sum += v;
          }
        }
        if (weight_sum[p] > 0) {
          ASSERT_NEAR(sum, 1.0, 2e-6) << "point " << p;
        }
      }
    }
  }
  // POSITION's bounds.
  const gltf_model::Accessor &position = model.accessors[static_cast<size_t>(primitive.attributes.at("POSITION"))];
  std::vector<double> min, max;
  Bounds(*mesh.GetAttributeByUniqueId(ids.at("POSITION")), mesh.num_points(), &min, &max);
  EXPECT_EQ(position.minValues, min);
  EXPECT_EQ(position.maxValues, max);
  // As corner tuples, through the transcoder's own reader.
  auto read = PrimitiveToMesh(model, primitive);
  ASSERT_TRUE(read.ok()) << read.status().error_msg_string();
  EXPECT_TRUE(SameTuples(SemanticTuples(read.value(), Ordered(IdsOf(read.value()), true)),
                         SemanticTuples(decoded, Ordered(ids, true)), "PrimitiveToMesh of the plain data"));
}

// A primitive that passed through: the same mode, attributes, indices and targets, each accessor's data
// the same bytes.
void CheckPassedThrough(const Model &in, const Primitive &a, const Model &out, const Primitive &b) {
  EXPECT_EQ(a.mode < 0 ? 4 : a.mode, b.mode < 0 ? 4 : b.mode);
  EXPECT_EQ(a.material, b.material);
  ASSERT_EQ(a.attributes.size(), b.attributes.size());
  for (const auto &attribute : a.attributes) {
    ASSERT_EQ(b.attributes.count(attribute.first), 1u) << attribute.first;
    EXPECT_EQ(AccessorFingerprint(in, attribute.second), AccessorFingerprint(out, b.attributes.at(attribute.first)))
        << attribute.first;
  }
  ASSERT_EQ(a.indices < 0, b.indices < 0);
  if (a.indices >= 0) {
    EXPECT_EQ(AccessorFingerprint(in, a.indices), AccessorFingerprint(out, b.indices));
  }
  ASSERT_EQ(a.targets.size(), b.targets.size());
  for (size_t t = 0; t < a.targets.size(); ++t) {
    ASSERT_EQ(a.targets[t].size(), b.targets[t].size());
    for (const auto &attribute : a.targets[t]) {
      ASSERT_EQ(b.targets[t].count(attribute.first), 1u);
      EXPECT_EQ(AccessorFingerprint(in, attribute.second), AccessorFingerprint(out, b.targets[t].at(attribute.first)))
          << "target " << t << " " << attribute.first;
    }
  }
  EXPECT_EQ(b.extensions.count(kWaveletExtension), 0u);
}

// The image bytes of the asset's image i: its bufferView's, else what ReadAsset kept of a URI.
std::vector<uint8_t> ImageBytes(const Asset &asset, size_t i) {
  const gltf_model::Image &image = asset.model.images[i];
  if (image.bufferView >= 0) return ViewData(asset.model, image.bufferView);
  if (i < asset.image_bytes.size())
    return std::vector<uint8_t>(asset.image_bytes[i].begin(), asset.image_bytes[i].end());
  return {};
}

// Everything besides the meshes' accessors is kept.
void CheckRestKept(const Asset &in, const Asset &out) {
  const Model &a = in.model, &b = out.model;
  EXPECT_EQ(a.asset.version, b.asset.version);
  EXPECT_TRUE(a.asset.extras == b.asset.extras);
  EXPECT_TRUE(a.extras == b.extras);
  EXPECT_EQ(a.defaultScene, b.defaultScene);
  ASSERT_EQ(a.scenes.size(), b.scenes.size());
  for (size_t i = 0; i < a.scenes.size(); ++i) EXPECT_TRUE(a.scenes[i] == b.scenes[i]) << "scene " << i;
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_TRUE(a.nodes[i] == b.nodes[i]) << "node " << i << " '" << a.nodes[i].name << "'";
    EXPECT_EQ(a.nodes[i].name, b.nodes[i].name);
    EXPECT_TRUE(a.nodes[i].extras == b.nodes[i].extras) << "node " << i;
    EXPECT_TRUE(a.nodes[i].extensions == b.nodes[i].extensions) << "node " << i;
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (size_t i = 0; i < a.materials.size(); ++i) {
    // Property by property (Material's operator== also compares tinygltf's legacy `values`, which list
    // the properties the JSON spelled out, defaults included).
    const gltf_model::Material &x = a.materials[i], &y = b.materials[i];
    SCOPED_TRACE("material " + std::to_string(i) + " '" + x.name + "'");
    EXPECT_EQ(x.name, y.name);
    EXPECT_TRUE(x.pbrMetallicRoughness == y.pbrMetallicRoughness);
    EXPECT_TRUE(x.normalTexture == y.normalTexture);
    EXPECT_TRUE(x.occlusionTexture == y.occlusionTexture);
    EXPECT_TRUE(x.emissiveTexture == y.emissiveTexture);
    EXPECT_EQ(x.emissiveFactor, y.emissiveFactor);
    EXPECT_EQ(x.alphaMode, y.alphaMode);
    EXPECT_EQ(x.alphaCutoff, y.alphaCutoff);
    EXPECT_EQ(x.doubleSided, y.doubleSided);
    EXPECT_TRUE(x.extensions == y.extensions);
    EXPECT_TRUE(x.extras == y.extras);
  }
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t i = 0; i < a.textures.size(); ++i) EXPECT_TRUE(a.textures[i] == b.textures[i]) << "texture " << i;
  ASSERT_EQ(a.samplers.size(), b.samplers.size());
  for (size_t i = 0; i < a.samplers.size(); ++i) EXPECT_TRUE(a.samplers[i] == b.samplers[i]) << "sampler " << i;
  EXPECT_EQ(a.cameras.size(), b.cameras.size());
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_EQ(a.images[i].name, b.images[i].name);
    const std::vector<uint8_t> bytes = ImageBytes(in, i);
    EXPECT_FALSE(bytes.empty()) << "image " << i;
    EXPECT_EQ(bytes, ImageBytes(out, i)) << "image " << i << ": other bytes";
    EXPECT_GE(b.images[i].bufferView, 0) << "image " << i << " not embedded";
    EXPECT_TRUE(b.images[i].uri.empty()) << "image " << i;
    if (!a.images[i].mimeType.empty()) {
      EXPECT_EQ(a.images[i].mimeType, b.images[i].mimeType);
    }
    EXPECT_FALSE(b.images[i].mimeType.empty());
  }
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_EQ(a.meshes[i].name, b.meshes[i].name);
    EXPECT_TRUE(a.meshes[i].extras == b.meshes[i].extras);
    EXPECT_EQ(a.meshes[i].weights, b.meshes[i].weights);
    ASSERT_EQ(a.meshes[i].primitives.size(), b.meshes[i].primitives.size());
    for (size_t p = 0; p < a.meshes[i].primitives.size(); ++p) {
      const Primitive &pa = a.meshes[i].primitives[p], &pb = b.meshes[i].primitives[p];
      EXPECT_EQ(pa.material, pb.material);
      EXPECT_TRUE(pa.extras == pb.extras);
      for (const auto &e : pa.extensions) {
        if (e.first == kWaveletExtension || e.first == kDracoExtension) continue;
        EXPECT_TRUE(pb.extensions.count(e.first) != 0 && pb.extensions.at(e.first) == e.second) << e.first;
      }
    }
  }
  // Skins and animations: the same structure and data (accessors may be renumbered).
  ASSERT_EQ(a.skins.size(), b.skins.size());
  for (size_t i = 0; i < a.skins.size(); ++i) {
    EXPECT_EQ(a.skins[i].name, b.skins[i].name);
    EXPECT_EQ(a.skins[i].joints, b.skins[i].joints);
    EXPECT_EQ(a.skins[i].skeleton, b.skins[i].skeleton);
    ASSERT_EQ(a.skins[i].inverseBindMatrices < 0, b.skins[i].inverseBindMatrices < 0);
    if (a.skins[i].inverseBindMatrices >= 0) {
      Rows ta, tb;
      std::string error;
      ASSERT_TRUE(ReadAccessor(a, a.skins[i].inverseBindMatrices, &ta, &error)) << error;
      ASSERT_TRUE(ReadAccessor(b, b.skins[i].inverseBindMatrices, &tb, &error)) << error;
      EXPECT_EQ(ta, tb) << "skin " << i << " inverse bind matrices";
    }
  }
  ASSERT_EQ(a.animations.size(), b.animations.size());
  for (size_t i = 0; i < a.animations.size(); ++i) {
    const gltf_model::Animation &x = a.animations[i], &y = b.animations[i];
    EXPECT_EQ(x.name, y.name);
    ASSERT_EQ(x.channels.size(), y.channels.size());
    for (size_t c = 0; c < x.channels.size(); ++c) EXPECT_TRUE(x.channels[c] == y.channels[c]);
    ASSERT_EQ(x.samplers.size(), y.samplers.size());
    for (size_t s = 0; s < x.samplers.size(); ++s) {
      EXPECT_EQ(x.samplers[s].interpolation, y.samplers[s].interpolation);
      for (const auto &io : {std::make_pair(x.samplers[s].input, y.samplers[s].input),
                             std::make_pair(x.samplers[s].output, y.samplers[s].output)}) {
        Rows ta, tb;
        std::string error;
        ASSERT_TRUE(ReadAccessor(a, io.first, &ta, &error)) << error;
        ASSERT_TRUE(ReadAccessor(b, io.second, &tb, &error)) << error;
        EXPECT_EQ(ta, tb) << "animation " << i << " sampler " << s;
        EXPECT_EQ(a.accessors[static_cast<size_t>(io.first)].minValues,
                  b.accessors[static_cast<size_t>(io.second)].minValues);
        EXPECT_EQ(a.accessors[static_cast<size_t>(io.first)].maxValues,
                  b.accessors[static_cast<size_t>(io.second)].maxValues);
      }
    }
  }
  // The input's other extensions stay listed.
  for (const std::string &name : a.extensionsUsed) {
    if (name != kWaveletExtension && name != kDracoExtension) {
      EXPECT_TRUE(Contains(b.extensionsUsed, name)) << name;
    }
  }
  for (const std::string &name : a.extensionsRequired) {
    if (name != kWaveletExtension && name != kDracoExtension) {
      EXPECT_TRUE(Contains(b.extensionsRequired, name)) << name;
    }
  }
  EXPECT_LE(b.buffers.size(), 1u) << "the output has one buffer";
}

// Whether the asset uses only extensions whose references the transcoder knows (Khronos' and ours); with
// another, it keeps every accessor and bufferView.
bool OnlyKnownExtensions(const Model &model) {
  for (const std::string &name : model.extensionsUsed) {
    if (name.rfind("KHR_", 0) != 0 && name != kWaveletExtension) return false;
  }
  return true;
}

// Every accessor and bufferView of the output is referenced (when no unknown extension keeps them all).
void CheckNothingUnreferenced(const Model &model) {
  std::set<int> accessors, views;
  for (const auto &mesh : model.meshes) {
    for (const auto &p : mesh.primitives) {
      accessors.insert(p.indices);
      for (const auto &a : p.attributes) accessors.insert(a.second);
      for (const auto &t : p.targets) {
        for (const auto &a : t) accessors.insert(a.second);
      }
      for (const char *name : {kWaveletExtension, kDracoExtension}) {
        const auto it = p.extensions.find(name);
        if (it != p.extensions.end()) views.insert(it->second.Get("bufferView").GetNumberAsInt());
      }
    }
  }
  for (const auto &s : model.skins) accessors.insert(s.inverseBindMatrices);
  for (const auto &a : model.animations) {
    for (const auto &s : a.samplers) accessors.insert({s.input, s.output});
  }
  for (size_t i = 0; i < model.accessors.size(); ++i) {
    EXPECT_EQ(accessors.count(static_cast<int>(i)), 1u) << "accessor " << i << " is referenced by nothing";
    const gltf_model::Accessor &a = model.accessors[i];
    views.insert(a.bufferView);
    if (a.sparse.isSparse) views.insert({a.sparse.indices.bufferView, a.sparse.values.bufferView});
  }
  for (const auto &image : model.images) views.insert(image.bufferView);
  for (size_t i = 0; i < model.bufferViews.size(); ++i) {
    EXPECT_EQ(views.count(static_cast<int>(i)), 1u) << "bufferView " << i << " is referenced by nothing";
  }
}

// The decode of a primitive's KHR_draco_mesh_compression stream (its IWAVELET_mesh_compression object
// taken away, so that DecodeCompressedPrimitive takes Draco's).
draco::StatusOr<PrimitiveMesh> DecodeDraco(const Model &model, const Primitive &primitive, const std::string &where) {
  Primitive draco_only = primitive;
  draco_only.extensions.erase(kWaveletExtension);
  bool found = false;
  auto decoded = DecodeCompressedPrimitive(model, draco_only, where, &found);
  if (decoded.ok() && !found) return draco::Status(draco::Status::DRACO_ERROR, "no KHR_draco_mesh_compression");
  return decoded;
}

struct OutputCounts {
  size_t compressed = 0, passed = 0, streams = 0;
};

// One transcoded asset against its input.
// `streams`: the extension objects of the modes checked before, by input key: the stream does not depend
// on the fallback (the encoder is deterministic), so its levels are decoded in the first mode only.
void CheckOutput(const Asset &input, const Asset &output, const TranscodeReport &report, const Mode &mode,
                 const std::map<std::string, Expected> &expected, OutputCounts *counts,
                 std::map<std::string, ExtensionView> *streams) {
  const Model &in = input.model, &out = output.model;
  ASSERT_EQ(in.meshes.size(), out.meshes.size());
  size_t total = 0;
  for (const auto &mesh : in.meshes) total += mesh.primitives.size();
  ASSERT_EQ(report.primitives.size(), total);
  size_t r = 0;
  std::map<std::string, std::pair<size_t, size_t>> first_of_key;  // input key -> the first (mesh, primitive)
  std::set<int> wavelet_views, draco_views;
  size_t stream_bytes = 0, draco_bytes = 0;
  bool any_wavelet = false, any_draco = false;
  for (size_t m = 0; m < in.meshes.size(); ++m) {
    ASSERT_EQ(in.meshes[m].primitives.size(), out.meshes[m].primitives.size());
    for (size_t p = 0; p < in.meshes[m].primitives.size(); ++p, ++r) {
      const std::string where = Where(in, m, p);
      SCOPED_TRACE(where);
      const Primitive &a = in.meshes[m].primitives[p], &b = out.meshes[m].primitives[p];
      const PrimitiveReport &entry = report.primitives[r];
      EXPECT_EQ(entry.mesh, static_cast<int>(m));
      EXPECT_EQ(entry.primitive, static_cast<int>(p));
      EXPECT_EQ(entry.mesh_name, in.meshes[m].name);
      any_wavelet = any_wavelet || b.extensions.count(kWaveletExtension) != 0;
      any_draco = any_draco || b.extensions.count(kDracoExtension) != 0;
      const std::string key = InputKey(a);
      const Expected &e = expected.at(key);
      if (!e.compressible) {
        ++counts->passed;
        EXPECT_FALSE(entry.compressed);
        EXPECT_FALSE(entry.transcoded);
        EXPECT_FALSE(entry.message.empty());
        EXPECT_EQ(entry.message, e.why);
        CheckPassedThrough(in, a, out, b);
        EXPECT_EQ(b.extensions.count(kDracoExtension), 0u);
        continue;
      }
      ++counts->compressed;
      EXPECT_TRUE(entry.compressed);
      EXPECT_TRUE(entry.transcoded);
      EXPECT_TRUE(entry.message.empty()) << entry.message;
      EXPECT_EQ(b.mode, TINYGLTF_MODE_TRIANGLES);
      EXPECT_GE(b.indices, 0);
      // Primitives on the same accessors share everything.
      const auto first = first_of_key.find(key);
      EXPECT_EQ(entry.shared, first != first_of_key.end());
      if (first != first_of_key.end()) {
        const Primitive &f = out.meshes[first->second.first].primitives[first->second.second];
        EXPECT_EQ(b.indices, f.indices);
        EXPECT_EQ(b.attributes, f.attributes);
        for (const char *name : {kWaveletExtension, kDracoExtension}) {
          EXPECT_EQ(b.extensions.count(name), f.extensions.count(name));
          if (b.extensions.count(name) != 0 && f.extensions.count(name) != 0) {
            EXPECT_TRUE(b.extensions.at(name) == f.extensions.at(name)) << name;
          }
        }
      } else {
        first_of_key[key] = {m, p};
      }
      // The same semantics, and accessors of the input's component types.
      std::set<std::string> sa, sb;
      for (const auto &x : a.attributes) sa.insert(x.first);
      for (const auto &x : b.attributes) sb.insert(x.first);
      ASSERT_EQ(sa, sb);
      for (const auto &x : a.attributes) {
        const gltf_model::Accessor &ia = in.accessors[static_cast<size_t>(x.second)];
        const gltf_model::Accessor &oa = out.accessors[static_cast<size_t>(b.attributes.at(x.first))];
        EXPECT_EQ(ia.componentType, oa.componentType) << x.first;
        EXPECT_EQ(ia.type, oa.type) << x.first;
        EXPECT_EQ(ia.normalized, oa.normalized) << x.first;
        EXPECT_EQ(oa.byteOffset, 0u) << x.first;
      }
      const gltf_model::Accessor &indices = out.accessors[static_cast<size_t>(b.indices)];
      EXPECT_EQ(indices.type, TINYGLTF_TYPE_SCALAR);
      EXPECT_TRUE(indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                  indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
      const uint64_t index_limit =
          indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 0xffff : 0xffffffffull;
      const gltf_model::Accessor &position = out.accessors[static_cast<size_t>(b.attributes.at("POSITION"))];

      // Draco's stream, when there is one: the reference's corners, the accessors' counts with Draco's
      // output alone.
      uint64_t draco_points = 0;
      const bool with_draco = mode.output == Output::kDraco || mode.fallback == Fallback::kDraco;
      EXPECT_EQ(b.extensions.count(kDracoExtension), with_draco ? 1u : 0u);
      if (with_draco) {
        auto draco_mesh = DecodeDraco(out, b, where);
        ASSERT_TRUE(draco_mesh.ok()) << draco_mesh.status().error_msg_string();
        EXPECT_TRUE(SameTuples(SemanticTuples(draco_mesh.value(), Ordered(e.ids)), e.tuples,
                               "KHR_draco_mesh_compression's decode against Draco's round trip"));
        draco_points = draco_mesh.value().mesh->num_points();
        const int view = b.extensions.at(kDracoExtension).Get("bufferView").GetNumberAsInt();
        if (draco_views.insert(view).second) draco_bytes += ViewData(out, view).size();
        EXPECT_EQ(entry.draco_bytes, ViewData(out, view).size());
        EXPECT_EQ(indices.count, 3 * static_cast<size_t>(draco_mesh.value().mesh->num_faces()));
        // The same values at every corner in both decodes, so the same bounds.
        std::vector<double> min, max;
        Bounds(*draco_mesh.value().mesh->GetAttributeByUniqueId(IdsOf(draco_mesh.value()).at("POSITION")),
               draco_mesh.value().mesh->num_points(), &min, &max);
        EXPECT_EQ(position.minValues, min) << "POSITION's min must be Draco's decoded data's";
        EXPECT_EQ(position.maxValues, max) << "POSITION's max must be Draco's decoded data's";
        EXPECT_LT(draco_points, index_limit);
        if (mode.output == Output::kDraco) {
          EXPECT_EQ(entry.vertices, draco_points);
          EXPECT_EQ(entry.faces, draco_mesh.value().mesh->num_faces());
          EXPECT_EQ(entry.stream_bytes, ViewData(out, view).size());
          EXPECT_EQ(entry.levels, 0);
        }
      } else {
        EXPECT_EQ(entry.draco_bytes, 0u);
      }
      if (mode.output == Output::kDraco) {
        EXPECT_EQ(b.extensions.count(kWaveletExtension), 0u);
        for (const auto &x : b.attributes) {
          const gltf_model::Accessor &oa = out.accessors[static_cast<size_t>(x.second)];
          EXPECT_EQ(oa.bufferView, -1) << x.first;
          EXPECT_EQ(oa.count, draco_points) << x.first;
        }
        EXPECT_EQ(indices.bufferView, -1);
        continue;
      }

      // The extension.
      ExtensionView ext;
      ASSERT_TRUE(CheckExtensionObject(out, b, &ext));
      if (wavelet_views.insert(ext.buffer_view).second) stream_bytes += ext.stream.size();
      bool found = false;
      auto decoded = DecodeCompressedPrimitive(out, b, where, &found);
      ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
      ASSERT_TRUE(found);
      EXPECT_TRUE(SameTuples(SemanticTuples(decoded.value(), Ordered(e.ids)), e.tuples,
                             "the extension's decode against Draco's round trip"));
      const draco::Mesh &mesh = *decoded.value().mesh;
      EXPECT_EQ(ext.levels.back().vertex_count, mesh.num_points());
      EXPECT_EQ(ext.levels.back().face_count, mesh.num_faces());
      EXPECT_EQ(entry.vertices, mesh.num_points());
      EXPECT_EQ(entry.faces, mesh.num_faces());
      EXPECT_EQ(entry.levels, static_cast<int>(ext.levels.size()));
      EXPECT_EQ(entry.stream_bytes, ext.stream.size());
      EXPECT_EQ(indices.count, 3 * ext.levels.back().face_count);
      EXPECT_LT(std::max<uint64_t>(mesh.num_points(), draco_points), index_limit)
          << "the indices' type must hold every vertex index below its largest value";
      std::vector<double> min, max;
      Bounds(*mesh.GetAttributeByUniqueId(ext.attributes.at("POSITION")), mesh.num_points(), &min, &max);
      EXPECT_EQ(position.minValues, min) << "POSITION's min must be the decoded data's";
      EXPECT_EQ(position.maxValues, max) << "POSITION's max must be the decoded data's";
      const auto known = streams->find(key);
      if (known == streams->end()) {
        CheckLevels(out, b, ext, where);
        (*streams)[key] = ext;
      } else {
        EXPECT_TRUE(known->second.stream == ext.stream) << "another stream than with the fallback before";
        EXPECT_EQ(known->second.attributes, ext.attributes);
        ASSERT_EQ(known->second.levels.size(), ext.levels.size());
        for (size_t k = 0; k < ext.levels.size(); ++k) {
          EXPECT_EQ(known->second.levels[k].byte_length, ext.levels[k].byte_length) << "level " << k;
          EXPECT_EQ(known->second.levels[k].vertex_count, ext.levels[k].vertex_count) << "level " << k;
          EXPECT_EQ(known->second.levels[k].face_count, ext.levels[k].face_count) << "level " << k;
        }
      }
      for (const auto &x : b.attributes) {
        const gltf_model::Accessor &oa = out.accessors[static_cast<size_t>(x.second)];
        EXPECT_EQ(oa.count, mode.fallback == Fallback::kDraco ? draco_points : mesh.num_points()) << x.first;
        EXPECT_EQ(oa.bufferView >= 0, mode.fallback == Fallback::kRaw) << x.first;
      }
      EXPECT_EQ(indices.bufferView >= 0, mode.fallback == Fallback::kRaw);
      if (mode.fallback == Fallback::kRaw) {
        Primitive plain = b;
        plain.extensions.erase(kWaveletExtension);
        CheckAccessorsHoldDecode(out, plain, decoded.value());
      }
    }
  }
  counts->streams = mode.output == Output::kDraco ? draco_views.size() : wavelet_views.size();
  EXPECT_EQ(report.stream_bytes, mode.output == Output::kDraco ? draco_bytes : stream_bytes);
  EXPECT_EQ(report.draco_bytes, draco_bytes);

  // extensionsUsed and extensionsRequired, as the specification's layouts have them.
  const bool compressed = counts->compressed > 0;
  const bool wavelet_output = mode.output == Output::kWavelet;
  EXPECT_EQ(any_wavelet, wavelet_output && compressed);
  EXPECT_EQ(Contains(out.extensionsUsed, kWaveletExtension), wavelet_output && compressed);
  EXPECT_EQ(Contains(out.extensionsRequired, kWaveletExtension),
            wavelet_output && compressed && mode.fallback == Fallback::kNone);
  const bool draco_expected = compressed && (mode.output == Output::kDraco || mode.fallback == Fallback::kDraco);
  EXPECT_EQ(any_draco, draco_expected);
  EXPECT_EQ(Contains(out.extensionsUsed, kDracoExtension), draco_expected);
  EXPECT_EQ(Contains(out.extensionsRequired, kDracoExtension), draco_expected);
  CheckRestKept(input, output);
}

// --decode (Output::kPlain) of a none output: every compressed primitive's accessors hold the
// extension's decode; nothing compressed is left, and no extension listed.
void CheckPlain(const Asset &input, const Asset &none_output, const Asset &plain, const TranscodeReport &report,
                const std::map<std::string, Expected> &expected) {
  const Model &in = input.model, &none = none_output.model, &out = plain.model;
  ASSERT_EQ(out.meshes.size(), none.meshes.size());
  size_t r = 0;
  for (size_t m = 0; m < none.meshes.size(); ++m) {
    ASSERT_EQ(out.meshes[m].primitives.size(), none.meshes[m].primitives.size());
    for (size_t p = 0; p < none.meshes[m].primitives.size(); ++p, ++r) {
      const std::string where = Where(none, m, p);
      SCOPED_TRACE("--decode " + where);
      const Primitive &a = none.meshes[m].primitives[p], &b = out.meshes[m].primitives[p];
      ASSERT_LT(r, report.primitives.size());
      const PrimitiveReport &entry = report.primitives[r];
      EXPECT_EQ(b.extensions.count(kWaveletExtension), 0u);
      EXPECT_EQ(b.extensions.count(kDracoExtension), 0u);
      if (a.extensions.count(kWaveletExtension) == 0) {
        EXPECT_FALSE(entry.transcoded);
        EXPECT_FALSE(entry.message.empty());
        CheckPassedThrough(none, a, out, b);
        continue;
      }
      EXPECT_TRUE(entry.transcoded);
      EXPECT_FALSE(entry.compressed);
      bool found = false;
      auto decoded = DecodeCompressedPrimitive(none, a, where, &found);
      ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
      EXPECT_EQ(entry.vertices, decoded.value().mesh->num_points());
      EXPECT_EQ(entry.faces, decoded.value().mesh->num_faces());
      CheckAccessorsHoldDecode(out, b, decoded.value());
      const Expected &e = expected.at(InputKey(in.meshes[m].primitives[p]));
      auto read = PrimitiveToMesh(out, b);
      ASSERT_TRUE(read.ok()) << read.status().error_msg_string();
      EXPECT_TRUE(SameTuples(SemanticTuples(read.value(), Ordered(e.ids, true)), e.tuples_unskinned,
                             "--decode's plain data against Draco's round trip"));
    }
  }
  EXPECT_FALSE(Contains(out.extensionsUsed, kWaveletExtension));
  EXPECT_FALSE(Contains(out.extensionsRequired, kWaveletExtension));
  EXPECT_FALSE(Contains(out.extensionsUsed, kDracoExtension));
  EXPECT_FALSE(Contains(out.extensionsRequired, kDracoExtension));
  CheckRestKept(input, plain);
  if (OnlyKnownExtensions(in)) CheckNothingUnreferenced(out);
}

struct AllModesResult {
  OutputCounts counts[4];
  std::vector<std::string> notes[4];
  std::vector<std::string> outputs[4];  // the files written
};

// The whole round: `input` transcoded in every mode, written as `stem`.<mode>.glb|.gltf into `dir`, read back
// and checked; the none output decoded back (--decode) and checked too.
void CheckAllModes(const Asset &input, const std::string &dir, const std::string &stem, bool glb,
                   AllModesResult *result, const TranscodeOptions &base = TranscodeOptions()) {
  std::map<std::string, Expected> expected;
  const testdata::AttributeBits bits = TranscoderBits(base);
  for (const auto &mesh : input.model.meshes) {
    for (const auto &primitive : mesh.primitives) {
      const std::string key = InputKey(primitive);
      if (expected.count(key) == 0) expected[key] = ExpectedOf(input.model, primitive, bits);
    }
  }
  std::map<std::string, ExtensionView> streams;
  for (size_t i = 0; i < 4; ++i) {
    const Mode &mode = kModes[i];
    SCOPED_TRACE(std::string("mode ") + mode.name);
    Asset copy = input;
    TranscodeOptions options = base;
    options.output = mode.output;
    options.fallback = mode.fallback;
    TranscodeReport report;
    const draco::Status status = Transcode(&copy, options, &report);
    ASSERT_TRUE(status.ok()) << status.error_msg_string();
    result->notes[i] = report.notes;
    const std::string path = dir + "/" + stem + "." + mode.name + (glb ? ".glb" : ".gltf");
    result->outputs[i].push_back(path);
    std::unique_ptr<Asset> output = WriteAndRead(copy.model, path);
    ASSERT_NE(output, nullptr);
    CheckOutput(input, *output, report, mode, expected, &result->counts[i], &streams);
    if (OnlyKnownExtensions(input.model)) CheckNothingUnreferenced(output->model);
    if (mode.output == Output::kWavelet && mode.fallback == Fallback::kNone) {
      Asset plain = *output;
      TranscodeOptions decode;
      decode.output = Output::kPlain;
      TranscodeReport plain_report;
      const draco::Status decoded = Transcode(&plain, decode, &plain_report);
      ASSERT_TRUE(decoded.ok()) << decoded.error_msg_string();
      const std::string plain_path = dir + "/" + stem + ".plain" + (glb ? ".gltf" : ".glb");
      std::unique_ptr<Asset> read = WriteAndRead(plain.model, plain_path);
      ASSERT_NE(read, nullptr);
      CheckPlain(input, *output, *read, plain_report, expected);
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Generated assets.

std::unique_ptr<Asset> GeneratedInput(const TempDir &dir, const testdata::MixedAssetOptions &options, bool glb,
                                      const std::string &stem = "mixed") {
  return WriteAndRead(testdata::MixedAsset(options), dir.File(stem + (glb ? ".glb" : ".gltf")));
}

TEST(GltfAssets, TheGeneratedAssetReadsBackAsWritten) {
  TempDir dir;
  const Model model = testdata::MixedAsset();
  for (const bool glb : {false, true}) {
    SCOPED_TRACE(glb ? "glb" : "gltf");
    std::unique_ptr<Asset> asset = GeneratedInput(dir, testdata::MixedAssetOptions(), glb);
    ASSERT_NE(asset, nullptr);
    const Model &read = asset->model;
    ASSERT_EQ(read.meshes.size(), 7u);
    EXPECT_EQ(read.meshes[testdata::kSphere].primitives.size(), 2u);
    EXPECT_EQ(read.meshes[testdata::kStripAndFan].primitives[0].mode, TINYGLTF_MODE_TRIANGLE_STRIP);
    EXPECT_EQ(read.meshes[testdata::kStripAndFan].primitives[1].mode, TINYGLTF_MODE_TRIANGLE_FAN);
    EXPECT_EQ(read.meshes[testdata::kPoints].primitives[0].mode, TINYGLTF_MODE_POINTS);
    EXPECT_EQ(read.meshes[testdata::kLines].primitives[0].mode, TINYGLTF_MODE_LINE);
    EXPECT_EQ(read.meshes[testdata::kTorus].primitives[0].indices, -1);
    ASSERT_EQ(read.accessors.size(), model.accessors.size());
    for (size_t i = 0; i < model.accessors.size(); ++i) {
      EXPECT_EQ(AccessorFingerprint(model, static_cast<int>(i)), AccessorFingerprint(read, static_cast<int>(i)));
    }
    ASSERT_EQ(read.buffers.size(), 1u);
    EXPECT_EQ(read.buffers[0].data, model.buffers[0].data);
    EXPECT_EQ(ImageBytes(*asset, 0), testdata::TinyPng());
    EXPECT_TRUE(read.nodes[0].extras == model.nodes[0].extras);
    EXPECT_EQ(read.skins.size(), 1u);
    EXPECT_EQ(read.animations.size(), 1u);
  }
}

// The fixture of the command-line test is the generated asset.
TEST(GltfAssets, FixtureIsTheGeneratedAsset) {
  const std::string fixture = std::string(IWAVELET_SOURCE_DIR) + "/testdata/gltf/mixed_primitives.glb";
  Model model = testdata::MixedAsset(testdata::FixtureOptions());
  if (const char *target = std::getenv("IWAVELET_WRITE_GLTF_FIXTURE")) {
    const draco::Status written = WriteAsset(&model, target);
    ASSERT_TRUE(written.ok()) << written.error_msg_string();
    model = testdata::MixedAsset(testdata::FixtureOptions());
  }
  auto read = ReadAsset(fixture);
  ASSERT_TRUE(read.ok()) << read.status().error_msg_string()
                         << " (write it with IWAVELET_WRITE_GLTF_FIXTURE=" << fixture << ")";
  const Model &m = read.value()->model;
  ASSERT_EQ(m.buffers.size(), 1u);
  EXPECT_EQ(m.buffers[0].data, model.buffers[0].data)
      << "the fixture is not MixedAsset(FixtureOptions()): rewrite it with IWAVELET_WRITE_GLTF_FIXTURE=" << fixture;
  EXPECT_EQ(m.meshes.size(), model.meshes.size());
  EXPECT_EQ(m.accessors.size(), model.accessors.size());
  EXPECT_EQ(m.nodes.size(), model.nodes.size());
  EXPECT_LT(ReadBytes(fixture).size(), 10000u);
}

class GeneratedAssetTest : public ::testing::TestWithParam<bool> {};  // the input as .glb

TEST_P(GeneratedAssetTest, EveryModeDecodesToDracosRoundTrip) {
  TempDir dir;
  const bool glb = GetParam();
  std::unique_ptr<Asset> input = GeneratedInput(dir, testdata::MixedAssetOptions(), glb);
  ASSERT_NE(input, nullptr);
  AllModesResult result;
  // The output in the other format than the input's.
  CheckAllModes(*input, dir.path(), "mixed_out", !glb, &result);
  for (size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(kModes[i].name);
    // Compressed: the 2 + 1 sphere primitives, the torus, the strip, the fan, the grid; passed through:
    // points and lines. Streams: the sphere's (shared by three primitives), torus, strip, fan, grid.
    EXPECT_EQ(result.counts[i].compressed, 7u);
    EXPECT_EQ(result.counts[i].passed, 2u);
    EXPECT_EQ(result.counts[i].streams, 5u);
    const bool plain_data = kModes[i].fallback == Fallback::kRaw && kModes[i].output == Output::kWavelet;
    bool zeroed = false;
    for (const std::string &note : result.notes[i]) zeroed = zeroed || HasSubstring(note, "joints of weight 0");
    EXPECT_EQ(zeroed, plain_data) << "the grid has weights that quantize to 0";
  }
}

TEST_P(GeneratedAssetTest, SeveralLevelsOnTheSphere) {
  TempDir dir;
  std::unique_ptr<Asset> input = GeneratedInput(dir, testdata::MixedAssetOptions(), GetParam());
  ASSERT_NE(input, nullptr);
  Asset copy = *input;
  TranscodeReport report;
  ASSERT_TRUE(Transcode(&copy, TranscodeOptions(), &report).ok());
  ASSERT_FALSE(report.primitives.empty());
  EXPECT_EQ(report.primitives[0].faces, 1280u);
  EXPECT_GE(report.primitives[0].levels, 3) << "the level checks need a stream with levels";
}

INSTANTIATE_TEST_SUITE_P(Formats, GeneratedAssetTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool> &param_info) {
                           return param_info.param ? "glb" : "gltf";
                         });

TEST(GeneratedAsset, ImageFromADataUriIsEmbedded) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.image_data_uri = true;
  options.sphere_subdivisions = 2;
  std::unique_ptr<Asset> input = GeneratedInput(dir, options, /*glb=*/false);
  ASSERT_NE(input, nullptr);
  ASSERT_EQ(input->model.images.size(), 1u);
  EXPECT_EQ(input->model.images[0].bufferView, -1);
  EXPECT_EQ(ImageBytes(*input, 0), testdata::TinyPng());
  AllModesResult result;
  CheckAllModes(*input, dir.path(), "data_uri_out", /*glb=*/true, &result);
}

// An image in a file beside the .gltf: embedded in the output, its bytes unchanged.
TEST(GeneratedAsset, ImageFromAFileIsEmbedded) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.image_data_uri = true;
  options.sphere_subdivisions = 1;
  options.triangles_only = true;
  Model model = testdata::MixedAsset(options);
  ASSERT_TRUE(WriteAsset(&model, dir.File("file_image.gltf")).ok());
  std::ifstream in(dir.File("file_image.gltf"));
  nlohmann::json json = nlohmann::json::parse(in);
  json["images"][0]["uri"] = "textures/checker%20image.png";
  WriteText(dir.File("file_image.gltf"), json.dump());
  fs::create_directories(dir.File("textures"));
  WriteBytes(dir.File("textures/checker image.png"), testdata::TinyPng().data(), testdata::TinyPng().size());
  auto input = ReadAsset(dir.File("file_image.gltf"));
  ASSERT_TRUE(input.ok()) << input.status().error_msg_string();
  EXPECT_EQ(ImageBytes(*input.value(), 0), testdata::TinyPng());
  EXPECT_EQ(input.value()->model.images[0].mimeType, "image/png");
  AllModesResult result;
  CheckAllModes(*input.value(), dir.path(), "file_image_out", /*glb=*/false, &result);
  // The output stands alone: moved elsewhere, it still has its image.
  fs::create_directories(dir.File("moved"));
  fs::copy_file(dir.File("file_image_out.raw.gltf"), dir.File("moved/a.gltf"));
  fs::copy_file(dir.File("file_image_out.raw.bin"), dir.File("moved/file_image_out.raw.bin"));
  auto moved = ReadAsset(dir.File("moved/a.gltf"));
  ASSERT_TRUE(moved.ok()) << moved.status().error_msg_string();
  EXPECT_EQ(ImageBytes(*moved.value(), 0), testdata::TinyPng());
}

// An unknown extension: the transcoder keeps every accessor and bufferView (it cannot know what the
// extension references), with a note; the extension itself is kept on its node and in extensionsUsed.
TEST(GeneratedAsset, UnknownExtensionKeepsEveryAccessorAndView) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.unknown_extension = true;
  options.sphere_subdivisions = 2;
  std::unique_ptr<Asset> input = GeneratedInput(dir, options, /*glb=*/true);
  ASSERT_NE(input, nullptr);
  ASSERT_TRUE(Contains(input->model.extensionsUsed, "EXT_foo_bar"));
  ASSERT_EQ(input->model.nodes[0].extensions.count("EXT_foo_bar"), 1u);
  AllModesResult result;
  CheckAllModes(*input, dir.path(), "unknown_out", /*glb=*/true, &result);
  for (size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(kModes[i].name);
    bool noted = false;
    for (const std::string &note : result.notes[i]) noted = noted || HasSubstring(note, "EXT_foo_bar");
    EXPECT_TRUE(noted);
    ASSERT_FALSE(result.outputs[i].empty());
    auto output = ReadAsset(result.outputs[i][0]);
    ASSERT_TRUE(output.ok());
    const Model &in = input->model, &out = output.value()->model;
    ASSERT_GE(out.accessors.size(), in.accessors.size());
    ASSERT_GE(out.bufferViews.size(), in.bufferViews.size());
    for (size_t a = 0; a < in.accessors.size(); ++a) {
      EXPECT_EQ(AccessorFingerprint(in, static_cast<int>(a)), AccessorFingerprint(out, static_cast<int>(a)))
          << "accessor " << a;
    }
    for (size_t v = 0; v < in.bufferViews.size(); ++v) {
      EXPECT_EQ(ViewData(in, static_cast<int>(v)), ViewData(out, static_cast<int>(v))) << "bufferView " << v;
    }
    EXPECT_TRUE(out.nodes[0].extensions.at("EXT_foo_bar") == in.nodes[0].extensions.at("EXT_foo_bar"));
  }
}

// Without an unknown extension, the input's accessors nothing references any more are left out (checked
// in every round by CheckNothingUnreferenced); here: the counts exactly.
TEST(GeneratedAsset, UnreferencedAccessorsAreLeftOut) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.sphere_subdivisions = 2;
  std::unique_ptr<Asset> input = GeneratedInput(dir, options, /*glb=*/true);
  ASSERT_NE(input, nullptr);
  Asset copy = *input;
  TranscodeReport report;
  ASSERT_TRUE(Transcode(&copy, TranscodeOptions(), &report).ok());
  // Kept: points (1), lines (2), the inverse bind matrices (1), the animation (2); new: per stream
  // (sphere, torus, strip, fan, grid) its indices and attributes: 1 + 3, 1 + 4, 1 + 2, 1 + 1, 1 + 3.
  EXPECT_EQ(copy.model.accessors.size(), 6u + 18u);
  // Views: those of the kept accessors (6), the image (1), the 5 streams; the none fallback has no
  // accessor data.
  EXPECT_EQ(copy.model.bufferViews.size(), 6u + 1u + 5u);
  EXPECT_TRUE(report.notes.empty()) << report.notes[0];
}

// The outputs as inputs: a compressed primitive is decoded (the extension's stream, or Draco's) and coded
// again; the result is Draco's round trip of that decode.
TEST(GeneratedAsset, CompressedInputsTranscodeAgain) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.sphere_subdivisions = 2;
  std::unique_ptr<Asset> input = GeneratedInput(dir, options, /*glb=*/true);
  ASSERT_NE(input, nullptr);
  for (const Mode &mode : kModes) {
    SCOPED_TRACE(std::string("input: the ") + mode.name + " output");
    Asset copy = *input;
    TranscodeOptions first;
    first.output = mode.output;
    first.fallback = mode.fallback;
    TranscodeReport report;
    ASSERT_TRUE(Transcode(&copy, first, &report).ok());
    std::unique_ptr<Asset> compressed = WriteAndRead(copy.model, dir.File(std::string("first.") + mode.name + ".glb"));
    ASSERT_NE(compressed, nullptr);
    AllModesResult result;
    CheckAllModes(*compressed, dir.path(), std::string("again.") + mode.name, /*glb=*/true, &result);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(result.counts[i].compressed, 7u) << kModes[i].name;
      EXPECT_EQ(result.counts[i].passed, 2u) << kModes[i].name;
      EXPECT_EQ(result.counts[i].streams, 5u) << kModes[i].name;
    }
  }
}

// --decode --level K (TranscodeOptions::decode_level): every wavelet stream decoded up to level K, the
// plain data that level's mesh; a stream with fewer levels whole.
TEST(GeneratedAsset, DecodeAtACoarseLevel) {
  TempDir dir;
  std::unique_ptr<Asset> input = GeneratedInput(dir, testdata::MixedAssetOptions(), /*glb=*/true);
  ASSERT_NE(input, nullptr);
  Asset copy = *input;
  TranscodeReport report;
  ASSERT_TRUE(Transcode(&copy, TranscodeOptions(), &report).ok());
  std::unique_ptr<Asset> none = WriteAndRead(copy.model, dir.File("none.glb"));
  ASSERT_NE(none, nullptr);
  for (const int level : {0, 1, 2, 1000}) {
    SCOPED_TRACE("level " + std::to_string(level));
    Asset plain = *none;
    TranscodeOptions decode;
    decode.output = Output::kPlain;
    decode.decode_level = level;
    TranscodeReport plain_report;
    ASSERT_TRUE(Transcode(&plain, decode, &plain_report).ok());
    std::unique_ptr<Asset> read = WriteAndRead(plain.model, dir.File("coarse.gltf"));
    ASSERT_NE(read, nullptr);
    size_t coarser = 0;
    for (size_t m = 0; m < none->model.meshes.size(); ++m) {
      for (size_t p = 0; p < none->model.meshes[m].primitives.size(); ++p) {
        const Primitive &a = none->model.meshes[m].primitives[p];
        if (a.extensions.count(kWaveletExtension) == 0) continue;
        SCOPED_TRACE(Where(none->model, m, p));
        bool found = false;
        auto decoded = DecodeCompressedPrimitive(none->model, a, "none", &found, level);
        ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
        auto whole = DecodeCompressedPrimitive(none->model, a, "none", &found);
        ASSERT_TRUE(whole.ok());
        coarser += decoded.value().mesh->num_faces() < whole.value().mesh->num_faces() ? 1 : 0;
        const Primitive &b = read->model.meshes[m].primitives[p];
        EXPECT_EQ(b.extensions.count(kWaveletExtension), 0u);
        CheckAccessorsHoldDecode(read->model, b, decoded.value());
      }
    }
    // The sphere's three primitives have levels below the finest.
    EXPECT_EQ(coarser, level < 2 ? 3u : level == 1000 ? 0u : coarser);
  }
}

// An accessor without a bufferView (all zeros in glTF): its primitive passes through, with a message.
TEST(GeneratedAsset, AccessorWithoutDataPassesThrough) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.sphere_subdivisions = 1;
  Model model = testdata::MixedAsset(options);
  model.accessors[static_cast<size_t>(model.meshes[testdata::kTorus].primitives[0].attributes.at("_TEMPERATURE"))]
      .bufferView = -1;
  std::unique_ptr<Asset> input = WriteAndRead(model, dir.File("no_data.glb"));
  ASSERT_NE(input, nullptr);
  AllModesResult result;
  CheckAllModes(*input, dir.path(), "no_data_out", /*glb=*/true, &result);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(result.counts[i].compressed, 6u);
    EXPECT_EQ(result.counts[i].passed, 3u);
  }
}

// Other quantization: positions at 14 bits, texture coordinates at 12, normals dropped (-1): the decode is
// Draco's at those settings, without NORMAL, and the drop is noted.
TEST(GeneratedAsset, OtherBitsAndADroppedAttribute) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.sphere_subdivisions = 2;
  options.triangles_only = true;
  std::unique_ptr<Asset> input = GeneratedInput(dir, options, /*glb=*/true);
  ASSERT_NE(input, nullptr);
  TranscodeOptions base;
  base.encode.position_quantization_bits = 14;
  base.encode.attribute_quantization_bits[draco::GeometryAttribute::TEX_COORD] = 12;
  for (const Mode &mode : kModes) {
    SCOPED_TRACE(mode.name);
    Asset copy = *input;
    TranscodeOptions options_with_drop = base;
    options_with_drop.encode.attribute_quantization_bits[draco::GeometryAttribute::NORMAL] = -1;
    options_with_drop.output = mode.output;
    options_with_drop.fallback = mode.fallback;
    TranscodeReport report;
    ASSERT_TRUE(Transcode(&copy, options_with_drop, &report).ok());
    std::unique_ptr<Asset> out = WriteAndRead(copy.model, dir.File(std::string("bits.") + mode.name + ".glb"));
    ASSERT_NE(out, nullptr);
    const Primitive &sphere = out->model.meshes[0].primitives[0];
    EXPECT_EQ(sphere.attributes.count("NORMAL"), 0u);
    EXPECT_EQ(sphere.attributes.size(), 2u);
    bool noted = false;
    for (const std::string &note : report.notes) noted = noted || HasSubstring(note, "NORMAL dropped");
    EXPECT_TRUE(noted);
    // Draco's round trip of the input without its normals, at 14 and 12 bits.
    auto source = PrimitiveToMesh(input->model, input->model.meshes[0].primitives[0]);
    ASSERT_TRUE(source.ok());
    // (The normals deleted here, the unique ids made the attributes' indices again, as DracoRoundTripMesh
    // gives its result's.)
    std::map<std::string, uint32_t> ids = IdsOf(source.value());
    draco::Mesh without_normals;
    without_normals.Copy(*source.value().mesh);
    without_normals.DeleteAttribute(without_normals.GetAttributeIdByUniqueId(ids.at("NORMAL")));
    ids.erase("NORMAL");
    for (auto &id : ids) {
      const int index = without_normals.GetAttributeIdByUniqueId(id.second);
      without_normals.attribute(index)->set_unique_id(static_cast<uint32_t>(index));
      id.second = static_cast<uint32_t>(index);
    }
    auto reference = testdata::DracoRoundTripMesh(without_normals, TranscoderBits(base));
    ASSERT_TRUE(reference.ok()) << reference.status().error_msg_string();
    const CornerSet expected = SemanticTuples(*reference.value(), ids, Ordered(ids));
    bool found = false;
    auto decoded = mode.output == Output::kDraco ? DecodeDraco(out->model, sphere, "sphere")
                                                 : DecodeCompressedPrimitive(out->model, sphere, "sphere", &found);
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_TRUE(SameTuples(SemanticTuples(decoded.value(), Ordered(ids)), expected, "at 14/12 bits"));
    if (mode.fallback == Fallback::kDraco) {
      auto draco_mesh = DecodeDraco(out->model, sphere, "sphere");
      ASSERT_TRUE(draco_mesh.ok()) << draco_mesh.status().error_msg_string();
      EXPECT_TRUE(SameTuples(SemanticTuples(draco_mesh.value(), Ordered(ids)), expected, "Draco at 14/12 bits"));
    }
    if (mode.output == Output::kWavelet) {
      ExtensionView ext;
      ASSERT_TRUE(CheckExtensionObject(out->model, sphere, &ext));
      auto info = Inspect(ext.stream.data(), ext.stream.size());
      ASSERT_TRUE(info.ok());
      EXPECT_EQ(info.value().quantization_bits, 14);
      ASSERT_EQ(info.value().attributes.size(), 1u);
      EXPECT_EQ(info.value().attributes[0].bits, 12);
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Bad input.

TEST(GltfBadInput, TruncatedBinChunkIsRefused) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.sphere_subdivisions = 1;
  Model model = testdata::MixedAsset(options);
  ASSERT_TRUE(WriteAsset(&model, dir.File("whole.glb")).ok());
  const std::vector<uint8_t> whole = ReadBytes(dir.File("whole.glb"));
  ASSERT_GT(whole.size(), 100u);
  const size_t bin = 20 + U32At(whole, 12);  // the BIN chunk's header
  ASSERT_EQ(U32At(whole, bin + 4), 0x004E4942u);
  ASSERT_EQ(bin + 8 + U32At(whole, bin), whole.size());
  for (const size_t cut : {4u, 8u, 12u, 200u}) {
    SCOPED_TRACE("cut " + std::to_string(cut));
    // The file cut short, its header's length as it was.
    std::vector<uint8_t> bytes(whole.begin(), whole.end() - static_cast<std::ptrdiff_t>(cut));
    WriteBytes(dir.File("cut.glb"), bytes.data(), bytes.size());
    auto read = ReadAsset(dir.File("cut.glb"));
    EXPECT_FALSE(read.ok());
    if (!read.ok()) {
      EXPECT_TRUE(HasSubstring(read.status().error_msg_string(), "cut.glb"));
    }
    // The header's length made the file's: only the BIN chunk's own length says it is short.
    SetU32At(&bytes, 8, static_cast<uint32_t>(bytes.size()));
    WriteBytes(dir.File("cut_bin.glb"), bytes.data(), bytes.size());
    auto read_bin = ReadAsset(dir.File("cut_bin.glb"));
    EXPECT_FALSE(read_bin.ok()) << "a BIN chunk " << cut << " bytes shorter than its length was read";
    if (!read_bin.ok()) {
      EXPECT_TRUE(HasSubstring(read_bin.status().error_msg_string(), "cut_bin.glb"));
    }
  }
}

TEST(GltfBadInput, FilesOutsideTheAssetsFolderAreRefused) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.sphere_subdivisions = 1;
  Model model = testdata::MixedAsset(options);
  fs::create_directories(dir.File("asset"));
  ASSERT_TRUE(WriteAsset(&model, dir.File("asset/a.gltf")).ok());
  // The same .bin beside the folder, so that only the path check can refuse it.
  fs::copy_file(dir.File("asset/a.bin"), dir.File("x.bin"));
  WriteBytes(dir.File("x.png"), testdata::TinyPng().data(), testdata::TinyPng().size());
  std::ifstream in(dir.File("asset/a.gltf"));
  const nlohmann::json original = nlohmann::json::parse(in);
  struct Case {
    const char *list, *uri;
  };
  for (const Case &c :
       {Case{"buffers", "../x.bin"}, Case{"buffers", "sub/../../x.bin"}, Case{"buffers", "%2E%2E/x.bin"},
        Case{"buffers", "/etc/passwd"}, Case{"buffers", "file:///etc/passwd"}, Case{"images", "../x.png"}}) {
    SCOPED_TRACE(std::string(c.list) + " " + c.uri);
    nlohmann::json json = original;
    if (std::string(c.list) == "images") json["images"][0].erase("bufferView");
    json[c.list][0]["uri"] = c.uri;
    WriteText(dir.File("asset/bad.gltf"), json.dump());
    auto read = ReadAsset(dir.File("asset/bad.gltf"));
    ASSERT_FALSE(read.ok());
    EXPECT_TRUE(HasSubstring(read.status().error_msg_string(), "bad.gltf")) << read.status().error_msg_string();
    EXPECT_TRUE(HasSubstring(read.status().error_msg_string(), "outside")) << read.status().error_msg_string();
  }
  // A missing file is an error naming the asset too.
  nlohmann::json json = original;
  json["buffers"][0]["uri"] = "missing.bin";
  WriteText(dir.File("asset/missing.gltf"), json.dump());
  auto read = ReadAsset(dir.File("asset/missing.gltf"));
  ASSERT_FALSE(read.ok());
  EXPECT_TRUE(HasSubstring(read.status().error_msg_string(), "missing.gltf")) << read.status().error_msg_string();
}

// A none output whose extension object or stream is damaged: --decode and a new transcode fail with a
// message naming the mesh and the primitive (the tool then writes nothing: WriteAsset is not reached).
class DamagedExtensionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::unique_ptr<Asset> input = GeneratedInput(dir_, testdata::MixedAssetOptions(), /*glb=*/true);
    ASSERT_NE(input, nullptr);
    Asset copy = *input;
    TranscodeReport report;
    ASSERT_TRUE(Transcode(&copy, TranscodeOptions(), &report).ok());
    none_ = WriteAndRead(copy.model, dir_.File("none.glb"));
    ASSERT_NE(none_, nullptr);
  }
  // The torus' extension object (mesh 2), and the sphere's (mesh 0, several levels), to damage.
  Value &TorusExtension(Asset *asset) {
    return asset->model.meshes[testdata::kTorus].primitives[0].extensions.at(kWaveletExtension);
  }
  Value &SphereExtension(Asset *asset) {
    return asset->model.meshes[testdata::kSphere].primitives[0].extensions.at(kWaveletExtension);
  }
  static void SetLevel(Value *ext, size_t level, const char *key, double value) {
    Value::Object object = ext->Get<Value::Object>();
    Value::Array levels = object["levels"].Get<Value::Array>();
    Value::Object l = levels[level].Get<Value::Object>();
    l[key] = Value(value);
    levels[level] = Value(l);
    object["levels"] = Value(levels);
    *ext = Value(object);
  }
  // Both ways of reading the asset fail, naming the primitive (the torus' unless said).
  void ExpectFailure(const Asset &damaged, const std::string &what,
                     const std::string &where = "mesh 2 'torus_unindexed' primitive 0") {
    for (const Output output : {Output::kPlain, Output::kWavelet}) {
      Asset copy = damaged;
      TranscodeOptions options;
      options.output = output;
      options.fallback = Fallback::kRaw;
      TranscodeReport report;
      const draco::Status status = Transcode(&copy, options, &report);
      EXPECT_FALSE(status.ok()) << what << ": transcoded to " << (output == Output::kPlain ? "plain" : "raw");
      EXPECT_TRUE(HasSubstring(status.error_msg_string(), where)) << status.error_msg_string();
    }
  }
  TempDir dir_;
  std::unique_ptr<Asset> none_;
};

TEST_F(DamagedExtensionTest, LevelsNotEndingAtTheViewsLength) {
  Asset damaged = *none_;
  Value &ext = TorusExtension(&damaged);
  const size_t last = ext.Get("levels").ArrayLen() - 1;
  const double length = ext.Get("levels").Get(static_cast<int>(last)).Get("byteLength").GetNumberAsDouble();
  SetLevel(&ext, last, "byteLength", length - 1);
  ExpectFailure(damaged, "levels ending a byte early");
  Asset longer = *none_;
  SetLevel(&TorusExtension(&longer), last, "byteLength", length + 1);
  ExpectFailure(longer, "levels ending a byte late");
}

TEST_F(DamagedExtensionTest, LevelsWithAGap) {
  Asset damaged = *none_;
  Value &ext = TorusExtension(&damaged);
  const double offset = ext.Get("levels").Get(0).Get("byteOffset").GetNumberAsDouble();
  SetLevel(&ext, 0, "byteOffset", offset + 4);
  ExpectFailure(damaged, "levels[0] not at 0");
}

TEST_F(DamagedExtensionTest, CorruptedStreamBytes) {
  Asset damaged = *none_;
  const int view = TorusExtension(&damaged).Get("bufferView").GetNumberAsInt();
  const gltf_model::BufferView &v = damaged.model.bufferViews[static_cast<size_t>(view)];
  damaged.model.buffers[0].data[v.byteOffset + v.byteLength / 2] ^= 0x5a;
  ExpectFailure(damaged, "a byte of the stream changed");
  Asset cut = *none_;
  const int cut_view = TorusExtension(&cut).Get("bufferView").GetNumberAsInt();
  std::memcpy(&cut.model.buffers[0].data[cut.model.bufferViews[static_cast<size_t>(cut_view)].byteOffset], "XXXX", 4);
  ExpectFailure(cut, "no IWVL magic");
}

// The specification's conformance steps 3 and 4: a header or a decode that disagrees with the object makes
// the primitive invalid.
TEST_F(DamagedExtensionTest, CountsThatDisagreeWithTheDecode) {
  Asset damaged = *none_;
  Value &ext = TorusExtension(&damaged);
  const size_t last = ext.Get("levels").ArrayLen() - 1;
  const double vertices = ext.Get("levels").Get(static_cast<int>(last)).Get("vertexCount").GetNumberAsDouble();
  SetLevel(&ext, last, "vertexCount", vertices + 1);
  ExpectFailure(damaged, "the last level's vertexCount one more than the decode's");
}

// Conformance step 3: `levels` must have the stream header's num_levels + 1 items; here the sphere's
// last two levels merged into one (the ranges still contiguous and ending at the view's end).
TEST_F(DamagedExtensionTest, FewerLevelsThanTheStreamHas) {
  Asset damaged = *none_;
  Value &ext = SphereExtension(&damaged);
  Value::Object object = ext.Get<Value::Object>();
  Value::Array levels = object["levels"].Get<Value::Array>();
  ASSERT_GE(levels.size(), 3u);
  Value::Object last = levels.back().Get<Value::Object>();
  Value::Object before = levels[levels.size() - 2].Get<Value::Object>();
  before["byteLength"] = Value(before["byteLength"].GetNumberAsInt() + last["byteLength"].GetNumberAsInt());
  before["vertexCount"] = last["vertexCount"];
  before["faceCount"] = last["faceCount"];
  levels.pop_back();
  levels.back() = Value(before);
  object["levels"] = Value(levels);
  ext = Value(object);
  ExpectFailure(damaged, "levels with one item less than the stream's levels", "mesh 0 'sphere' primitive 0");
}

// Conformance step 3: every attribute of the stream must be named; here TEXCOORD_0 taken out of both the
// primitive's and the extension's attributes.
TEST_F(DamagedExtensionTest, StreamAttributeThatIsNotNamed) {
  Asset damaged = *none_;
  Primitive &primitive = damaged.model.meshes[testdata::kTorus].primitives[0];
  primitive.attributes.erase("TEXCOORD_0");
  Value &ext = primitive.extensions.at(kWaveletExtension);
  Value::Object object = ext.Get<Value::Object>();
  Value::Object attributes = object["attributes"].Get<Value::Object>();
  attributes.erase("TEXCOORD_0");
  object["attributes"] = Value(attributes);
  ext = Value(object);
  ExpectFailure(damaged, "the stream's TEXCOORD_0 not named");
}

TEST_F(DamagedExtensionTest, AttributeIdThatIsNotTheStreams) {
  Asset damaged = *none_;
  Value &ext = TorusExtension(&damaged);
  Value::Object object = ext.Get<Value::Object>();
  Value::Object attributes = object["attributes"].Get<Value::Object>();
  attributes["COLOR_0"] = Value(40);
  object["attributes"] = Value(attributes);
  ext = Value(object);
  ExpectFailure(damaged, "COLOR_0 mapped to an id the stream does not have");
}

// An index beyond the vertices: the primitive passes through untouched, with a message; the rest is
// compressed.
TEST(GltfBadInput, IndexBeyondTheVerticesPassesThrough) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.sphere_subdivisions = 1;
  Model model = testdata::MixedAsset(options);
  const gltf_model::Accessor &strip_indices =
      model.accessors[static_cast<size_t>(model.meshes[testdata::kStripAndFan].primitives[0].indices)];
  const gltf_model::BufferView &view = model.bufferViews[static_cast<size_t>(strip_indices.bufferView)];
  model.buffers[0].data[view.byteOffset + 5] = 200;  // the ribbon has 26 vertices
  std::unique_ptr<Asset> input = WriteAndRead(model, dir.File("bad_index.glb"));
  ASSERT_NE(input, nullptr);
  AllModesResult result;
  CheckAllModes(*input, dir.path(), "bad_index_out", /*glb=*/true, &result);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(result.counts[i].compressed, 6u);
    EXPECT_EQ(result.counts[i].passed, 3u);
  }
  Asset copy = *input;
  TranscodeReport report;
  ASSERT_TRUE(Transcode(&copy, TranscodeOptions(), &report).ok());
  const PrimitiveReport &strip = report.primitives[4];  // mesh 3 primitive 0
  EXPECT_EQ(strip.mesh, 3);
  EXPECT_FALSE(strip.transcoded);
  EXPECT_TRUE(HasSubstring(strip.message, "200")) << strip.message;
  EXPECT_TRUE(HasSubstring(strip.message, "beyond")) << strip.message;
}

TEST(GltfBadInput, WriteAssetRefusesOtherExtensionsAndLeavesNothing) {
  TempDir dir;
  Model model = testdata::MixedAsset(testdata::FixtureOptions());
  const draco::Status status = WriteAsset(&model, dir.File("out.obj"));
  EXPECT_FALSE(status.ok());
  EXPECT_TRUE(HasSubstring(status.error_msg_string(), "out.obj"));
  EXPECT_FALSE(Exists(dir.File("out.obj")));
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(GltfBadInput, OverlappingViewsDoNotMultiplyTheirBytes) {
  // Many bufferViews over the same bytes, each kept (an unknown extension keeps every view): copying each
  // would take their number times the buffer; the transcoder refuses past twice the buffers' bytes.
  TempDir dir;
  Model model = testdata::MixedAsset(testdata::FixtureOptions());
  model.extensionsUsed.push_back("EXT_foo_bar");
  const gltf_model::BufferView whole = [&] {
    gltf_model::BufferView v;
    v.buffer = 0;
    v.byteOffset = 0;
    v.byteLength = model.buffers[0].data.size();
    return v;
  }();
  const size_t copies = 4 * ((size_t{3} << 20) / model.buffers[0].data.size() + 1);
  for (size_t i = 0; i < copies; ++i) model.bufferViews.push_back(whole);
  auto asset = WriteAndRead(model, dir.File("overlap.glb"));
  ASSERT_NE(asset, nullptr);
  TranscodeReport report;
  const draco::Status status = Transcode(asset.get(), TranscodeOptions(), &report);
  EXPECT_FALSE(status.ok());
  EXPECT_TRUE(HasSubstring(status.error_msg_string(), "overlap")) << status.error_msg_string();
}

TEST(GltfBadInput, IndicesThatAreNotWholeNumbersAreRefused) {
  // A compressed primitive's bufferView given as 1e30 (undefined behaviour as an int cast) and as a string.
  TempDir dir;
  const Model model = testdata::MixedAsset(testdata::FixtureOptions());
  auto input = WriteAndRead(model, dir.File("in.glb"));
  ASSERT_NE(input, nullptr);
  TranscodeReport report;
  ASSERT_TRUE(Transcode(input.get(), TranscodeOptions(), &report).ok());
  for (const Value &bad : {Value(1e30), Value(std::string("3")), Value(2.5)}) {
    Asset damaged = *input;
    Primitive &primitive = damaged.model.meshes[testdata::kSphere].primitives[0];
    Value::Object object = primitive.extensions.at(kWaveletExtension).Get<Value::Object>();
    object["bufferView"] = bad;
    primitive.extensions[kWaveletExtension] = Value(std::move(object));
    TranscodeOptions decode;
    decode.output = Output::kPlain;
    const draco::Status status = Transcode(&damaged, decode, &report);
    EXPECT_FALSE(status.ok());
  }
}

TEST(GltfAssets, TheBinsUriIsPercentEncoded) {
  // The .bin beside "a%41 b#.gltf" is "a%41 b#.bin", its URI "a%2541%20b%23.bin": the output reads back.
  TempDir dir;
  Model model = testdata::MixedAsset(testdata::FixtureOptions());
  const std::string path = dir.File("a%41 b#.gltf");
  auto read = WriteAndRead(model, path);
  ASSERT_NE(read, nullptr);
  EXPECT_TRUE(Exists(dir.File("a%41 b#.bin")));
  EXPECT_EQ(read->model.buffers.size(), 1u);
  EXPECT_EQ(read->model.buffers[0].data, model.buffers[0].data);
  const std::vector<uint8_t> json = ReadBytes(path);
  EXPECT_TRUE(HasSubstring(std::string(json.begin(), json.end()), "a%2541%20b%23.bin"));
}

// ---------------------------------------------------------------------------------------------------------
// Draco's own glTF reader on the outputs.

// draco::ReadSceneFromFile loads the raw and draco outputs with the input's meshes; on none outputs it
// either fails cleanly or loads (which, is printed: accessors without data are what Draco's tinygltf sees).
void CheckDracoReads(const std::string &input_path, const AllModesResult &result) {
  auto input = draco::ReadSceneFromFile(input_path);
  ASSERT_TRUE(input.ok()) << "Draco cannot read the input " << input_path << ": " << input.status().error_msg_string();
  for (size_t i = 0; i < 4; ++i) {
    for (const std::string &path : result.outputs[i]) {
      SCOPED_TRACE(path);
      auto scene = draco::ReadSceneFromFile(path);
      if (kModes[i].output == Output::kWavelet && kModes[i].fallback == Fallback::kNone) {
        std::printf("draco::ReadSceneFromFile on the none output %s: %s\n", path.c_str(),
                    scene.ok() ? ("loads, " + std::to_string(scene.value()->NumMeshes()) + " meshes").c_str()
                               : ("fails: " + scene.status().error_msg_string()).c_str());
        continue;
      }
      ASSERT_TRUE(scene.ok()) << scene.status().error_msg_string();
      EXPECT_GT(scene.value()->NumMeshes(), 0);
      EXPECT_EQ(scene.value()->NumMeshes(), input.value()->NumMeshes());
      EXPECT_EQ(scene.value()->NumMeshGroups(), input.value()->NumMeshGroups());
      EXPECT_EQ(scene.value()->NumNodes(), input.value()->NumNodes());
      EXPECT_EQ(scene.value()->NumSkins(), input.value()->NumSkins());
      EXPECT_EQ(scene.value()->NumAnimations(), input.value()->NumAnimations());
      int faces_in = 0, faces_out = 0;
      for (draco::MeshIndex m(0); m < input.value()->NumMeshes(); ++m)
        faces_in += input.value()->GetMesh(m).num_faces();
      for (draco::MeshIndex m(0); m < scene.value()->NumMeshes(); ++m)
        faces_out += scene.value()->GetMesh(m).num_faces();
      EXPECT_EQ(faces_out, faces_in) << "Draco's reader sees other triangles";
    }
  }
}

TEST(DracoReader, LoadsTheGeneratedOutputs) {
  TempDir dir;
  testdata::MixedAssetOptions options;
  options.sphere_subdivisions = 2;
  options.triangles_only = true;       // Draco 1.5.5's reader takes triangle lists only
  options.integer_tex_coords = false;  // and refuses texture coordinates of two types in one scene
  for (const bool glb : {true, false}) {
    std::unique_ptr<Asset> input = GeneratedInput(dir, options, glb, glb ? "triangles" : "triangles_gltf");
    ASSERT_NE(input, nullptr);
    AllModesResult result;
    CheckAllModes(*input, dir.path(), glb ? "draco_reader" : "draco_reader_gltf", glb, &result);
    CheckDracoReads(dir.File(glb ? "triangles.glb" : "triangles_gltf.gltf"), result);
  }
}

// ---------------------------------------------------------------------------------------------------------
// The corpus' glTF assets.

struct CorpusAsset {
  const char *name, *path;
  size_t compressed, passed, streams;  // per output, as the corpus README lists the primitives
  bool draco_reads;                    // Draco's reader loads the input
};
const CorpusAsset kCorpusAssets[] = {
    {"Box", "gltf/Box.glb", 1, 0, 1, true},
    {"Triangle", "gltf/Triangle/Triangle.gltf", 1, 0, 1, true},
    {"CesiumMan", "gltf/CesiumMan.glb", 1, 0, 1, true},
    {"SheenCloth", "gltf/SheenCloth.glb", 1, 0, 1, true},
    {"MultiUVTest", "gltf/MultiUVTest/MultiUVTest.gltf", 1, 0, 1, true},
    {"VertexColorTest", "gltf/VertexColorTest/VertexColorTest.gltf", 2, 0, 2, true},
    {"TwoSidedPlane", "gltf/TwoSidedPlane/TwoSidedPlane.gltf", 1, 0, 1, true},
    {"DuplicateMeshes", "gltf/DuplicateMeshes/duplicate_meshes.gltf", 7, 0, 1, true},
    {"SpheresScaledInstances", "gltf/SpheresScaledInstances/spheres_scaled_instances.gltf", 1, 0, 1, true},
    {"AnimatedMorphCube", "gltf/AnimatedMorphCube/AnimatedMorphCube.gltf", 0, 1, 0, false},
    {"SimpleSparseAccessor", "gltf/SimpleSparseAccessor/SimpleSparseAccessor.gltf", 0, 1, 0, false},
    {"fox", "fox.glb", 1, 0, 1, true},
    {"CesiumMilkTruck", "CesiumMilkTruck/CesiumMilkTruck.gltf", 4, 0, 4, true},
};

// gtest prints the parameter in test names (ctest's too): the asset's name, not its bytes.
void PrintTo(const CorpusAsset &asset, std::ostream *out) { *out << asset.path; }

class CorpusAssetTest : public ::testing::TestWithParam<CorpusAsset> {};

TEST_P(CorpusAssetTest, EveryModeDecodesToDracosRoundTrip) {
  const CorpusAsset &asset = GetParam();
  const std::string path = testdata::CorpusDir() + "/" + asset.path;
  if (!std::ifstream(path).good()) GTEST_SKIP() << path << " not in the corpus";
  auto input = ReadAsset(path);
  ASSERT_TRUE(input.ok()) << input.status().error_msg_string();
  TempDir dir;
  AllModesResult result;
  CheckAllModes(*input.value(), dir.path(), asset.name, /*glb=*/true, &result);
  for (size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(kModes[i].name);
    EXPECT_EQ(result.counts[i].compressed, asset.compressed);
    EXPECT_EQ(result.counts[i].passed, asset.passed);
    EXPECT_EQ(result.counts[i].streams, asset.streams);
  }
  if (asset.draco_reads) CheckDracoReads(path, result);
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusAssetTest, ::testing::ValuesIn(kCorpusAssets),
                         [](const ::testing::TestParamInfo<CorpusAsset> &param_info) {
                           return std::string(param_info.param.name);
                         });

}  // namespace
}  // namespace gltf
}  // namespace draco_iwavelet
