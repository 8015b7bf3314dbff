// Writes the seed corpora of the fuzz targets (testdata/fuzz/decode, testdata/fuzz/round_trip): streams
// of small generated meshes at several qp and options (format 0.6 with and without checksums, 0.5, 0.4,
// the update step, each predictor, all levels), streams of the generated meshes with attributes
// (testdata/attribute_meshes.h: texture seams, flat normals, a skinned torus, a colour border, UV
// islands; 0.6) at several attribute bits, a few of either cut short, and structured inputs of the
// round-trip target, one or two per shape it builds, with and without attributes; and, given a third
// folder, the glTF target's (testdata/fuzz/gltf): small assets built as gltf_model::Model, as .glb and as
// .gltf with data: URIs (plain triangles; normals and texture coordinates; interleaved data, a strip,
// points, a shared primitive; skinning and an animation; a morph target, a sparse accessor, an image,
// instancing, an unknown extension; KHR_draco_mesh_compression made by draco::Encoder;
// IWAVELET_mesh_compression made by gltf::Transcode, without a fallback, with the raw one, with Draco's).
// Not installed; run it again only to refresh the seeds:
//   build/fuzz_make_seeds testdata/fuzz/decode testdata/fuzz/round_trip [testdata/fuzz/gltf]
// (the golden streams of testdata/golden are copied into the decode seeds by hand).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

// tinygltf_private.h before any header that could include <tiny_gltf.h>.
#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/encoder_buffer.h"
#include "draco_iwavelet/gltf/gltf_asset.h"
#include "draco_iwavelet/gltf/transcoder.h"
#include "draco_iwavelet/gltf/wavelet_extension.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/iwavelet_tuning.h"
#include "testdata/attribute_meshes.h"
#include "testdata/generators.h"
#include "testdata/gltf_assets.h"
#include "third_party/tinygltf/tinygltf_private.h"

namespace {

using draco_iwavelet::IndexedMesh;
namespace testdata = draco_iwavelet::testdata;

bool Write(const std::string &path, const std::vector<uint8_t> &bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    return false;
  }
  std::printf("%s: %zu bytes\n", path.c_str(), bytes.size());
  return true;
}

// A generated mesh with attributes (attribute_meshes.h), encoded at qp with the given attribute bits.
struct AttributeSeed {
  const char *name;
  const char *mesh;  // an AttributeMeshGenerators() name
  int qp;
  draco_iwavelet::EncodeOptions options;  // attribute_quantization_bits among them
};

std::vector<uint8_t> EncodeMesh(const char *name, const draco::Mesh &mesh, draco_iwavelet::EncodeOptions options,
                                const draco_iwavelet::Encoder::Tuning &tuning) {
  draco_iwavelet::Encoder encoder;
  options.threads = 1;
  encoder.SetOptions(options);
  encoder.SetTuning(tuning);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  if (!status.ok()) {
    std::fprintf(stderr, "%s: %s\n", name, status.error_msg_string().c_str());
    return {};
  }
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

std::unique_ptr<draco::Mesh> MakeAttributeMesh(const std::string &name) {
  for (const auto &g : draco_iwavelet::testdata::AttributeMeshGenerators()) {
    if (name == g.name) return g.make();
  }
  std::fprintf(stderr, "no generated mesh %s\n", name.c_str());
  return nullptr;
}

struct StreamSeed {
  const char *name;
  IndexedMesh mesh;
  int qp;
  draco_iwavelet::EncodeOptions options;
  draco_iwavelet::Encoder::Tuning tuning;
};

std::vector<uint8_t> Encode(const StreamSeed &seed) {
  draco_iwavelet::EncodeOptions options = seed.options;
  options.position_quantization_bits = seed.qp;
  const auto mesh = draco_iwavelet::ToDracoMesh(seed.mesh.positions, seed.mesh.faces);
  return EncodeMesh(seed.name, *mesh, options, seed.tuning);
}

// Cut short: inside the header, inside the base, inside the last level, and one byte too many.
bool WriteCuts(const std::string &dir, const std::string &name, const std::vector<uint8_t> &bytes) {
  draco_iwavelet::StreamError error;
  const auto info = draco_iwavelet::Inspect(bytes.data(), bytes.size(), &error);
  if (!info.ok() || info.value().levels.empty()) {
    std::fprintf(stderr, "%s: no level to cut\n", name.c_str());
    return false;
  }
  bool ok = true;
  const size_t cuts[3] = {info.value().header_bytes - 3, info.value().base_end / 2 + 1,
                          info.value().levels.back().begin + 7};
  const char *names[3] = {"_cut_header", "_cut_base", "_cut_last_level"};
  for (int i = 0; i < 3; ++i) {
    ok &= Write(dir + "/" + name + names[i] + ".iwv", std::vector<uint8_t>(bytes.begin(), bytes.begin() + cuts[i]));
  }
  std::vector<uint8_t> trailing = bytes;
  trailing.push_back(0);
  ok &= Write(dir + "/" + name + "_trailing_byte.iwv", trailing);
  return ok;
}

// A deterministic byte sequence (xorshift) for the round-trip seeds' coordinates and indices.
std::vector<uint8_t> Noise(size_t n, uint32_t seed) {
  std::vector<uint8_t> out(n);
  uint32_t x = seed * 2654435761u + 1;
  for (uint8_t &b : out) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    b = static_cast<uint8_t>(x >> 24);
  }
  return out;
}

std::vector<uint8_t> Concat(std::vector<uint8_t> a, const std::vector<uint8_t> &b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// ---- The glTF target's seeds (fuzz/gltf_fuzzer.cc).

// A model under construction: one buffer, bufferViews appended to it (4-byte aligned), accessors on them,
// one mesh of the primitives added, one node and scene showing it.
struct GltfBuilder {
  gltf_model::Model model;
  GltfBuilder() {
    model.asset.version = "2.0";
    model.asset.generator = "fuzz_make_seeds";
    model.buffers.emplace_back();
    model.meshes.emplace_back();
    gltf_model::Node node;
    node.mesh = 0;
    model.nodes.push_back(node);
    gltf_model::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
  }
  // Views and accessors as the generated test assets make them.
  testdata::GltfViews views{&model};
  int View(const void *data, size_t size, size_t stride = 0, int target = 0) {
    return views.View(data, size, stride, target);
  }
  int Accessor(int view, size_t offset, int component_type, int type, size_t count, bool normalized = false,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    return views.Accessor(view, offset, component_type, type, count, normalized, std::move(min), std::move(max));
  }
  template <typename T>
  int Data(const std::vector<T> &values, int component_type, int type, size_t count, bool normalized = false,
           int target = TINYGLTF_TARGET_ARRAY_BUFFER) {
    return Accessor(View(values.data(), values.size() * sizeof(T), 0, target), 0, component_type, type, count,
                    normalized);
  }
  // Float VEC3 positions with their bounds (glTF requires them).
  int Positions(const std::vector<float> &xyz) {
    std::vector<double> min(3, 1e30), max(3, -1e30);
    for (size_t i = 0; i < xyz.size(); ++i) {
      min[i % 3] = std::min<double>(min[i % 3], xyz[i]);
      max[i % 3] = std::max<double>(max[i % 3], xyz[i]);
    }
    const int a = Data(xyz, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, xyz.size() / 3);
    model.accessors[static_cast<size_t>(a)].minValues = min;
    model.accessors[static_cast<size_t>(a)].maxValues = max;
    return a;
  }
  gltf_model::Primitive &Add(int indices, std::map<std::string, int> attributes, int mode = TINYGLTF_MODE_TRIANGLES) {
    gltf_model::Primitive primitive;
    primitive.indices = indices;
    primitive.attributes = std::move(attributes);
    primitive.mode = mode;
    model.meshes[0].primitives.push_back(primitive);
    return model.meshes[0].primitives.back();
  }
};

// A sphere's vertices as glTF data: positions, normals (the positions, on the unit sphere), spherical
// texture coordinates, indices.
struct SphereData {
  std::vector<float> positions, normals, texcoords;
  std::vector<uint16_t> indices;
  size_t vertices = 0, faces = 0;
};
constexpr double kPi = 3.14159265358979323846;
SphereData Sphere(int subdivisions) {
  const IndexedMesh mesh = testdata::SubdivideUniformly(testdata::Icosahedron(), subdivisions, true);
  SphereData out;
  out.vertices = mesh.positions.size();
  out.faces = mesh.faces.size();
  for (const auto &p : mesh.positions) {
    const float length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int c = 0; c < 3; ++c) {
      out.positions.push_back(p[c]);
      out.normals.push_back(p[c] / length);
    }
    out.texcoords.push_back(static_cast<float>(std::atan2(p[2], p[0]) / (2 * kPi) + 0.5));
    out.texcoords.push_back(static_cast<float>(std::acos(std::max(-1.0f, std::min(1.0f, p[1] / length))) / kPi));
  }
  for (const auto &f : mesh.faces) {
    for (int c = 0; c < 3; ++c) out.indices.push_back(static_cast<uint16_t>(f[c].value()));
  }
  return out;
}

// The sphere with POSITION (and NORMAL and TEXCOORD_0 when with_attributes) and u16 indices.
gltf_model::Model SphereModel(int subdivisions, bool with_attributes) {
  const SphereData s = Sphere(subdivisions);
  GltfBuilder b;
  std::map<std::string, int> attributes = {{"POSITION", b.Positions(s.positions)}};
  if (with_attributes) {
    attributes["NORMAL"] = b.Data(s.normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, s.vertices);
    attributes["TEXCOORD_0"] = b.Data(s.texcoords, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, s.vertices);
  }
  const int indices = b.Data(s.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, s.indices.size(),
                             false, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  b.Add(indices, attributes);
  return b.model;
}

// A 4 x 3 grid of vertices: interleaved POSITION + NORMAL (stride 24), normalized u16 TEXCOORD_0, u8 RGBA
// COLOR_0; a TRIANGLE_STRIP of u8 indices, a TRIANGLES primitive of the same accessors without indices, a
// primitive sharing the first one's accessors, and POINTS (passed through).
gltf_model::Model InterleavedModel() {
  GltfBuilder b;
  std::vector<float> interleaved;
  std::vector<uint16_t> uv;
  std::vector<uint8_t> rgba;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      interleaved.insert(interleaved.end(), {static_cast<float>(x), static_cast<float>(y), 0.25f * x * y, 0, 0, 1});
      uv.push_back(static_cast<uint16_t>(x * 21845));
      uv.push_back(static_cast<uint16_t>(y * 32767));
      rgba.insert(rgba.end(), {static_cast<uint8_t>(60 * x), static_cast<uint8_t>(120 * y), 200, 255});
    }
  }
  const int view = b.View(interleaved.data(), interleaved.size() * 4, 24, TINYGLTF_TARGET_ARRAY_BUFFER);
  const int position =
      b.Accessor(view, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 12, false, {0, 0, 0}, {3, 2, 1.5});
  const int normal = b.Accessor(view, 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 12);
  const int texcoord = b.Data(uv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC2, 12, true);
  const int color = b.Data(rgba, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, 12, true);
  // Two strips of the rows joined by degenerate triangles.
  const std::vector<uint8_t> strip = {0, 4, 1, 5, 2, 6, 3, 7, 7, 4, 4, 8, 5, 9, 6, 10, 7, 11};
  const int indices = b.Data(strip, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_SCALAR, strip.size(), false,
                             TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  const std::map<std::string, int> attributes = {
      {"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", texcoord}, {"COLOR_0", color}};
  b.Add(indices, attributes, TINYGLTF_MODE_TRIANGLE_STRIP);
  b.Add(-1, {{"POSITION", position}, {"COLOR_0", color}}, TINYGLTF_MODE_TRIANGLES);
  b.Add(indices, attributes, TINYGLTF_MODE_TRIANGLE_STRIP);
  b.Add(-1, {{"POSITION", position}}, TINYGLTF_MODE_POINTS);
  return b.model;
}

// A skinned strip of quads: u8 JOINTS_0 (some with a weight of 0 on a joint that is not 0), float
// WEIGHTS_0 that do not sum to 1 exactly, a skin whose inverse bind matrices have a byteStride (not
// allowed there: copied packed), two joint nodes, an animation of one of them (u32 indices).
gltf_model::Model SkinnedModel() {
  GltfBuilder b;
  std::vector<float> xyz;
  std::vector<uint8_t> joints;
  std::vector<float> weights;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 2; ++j) {
      xyz.insert(xyz.end(), {static_cast<float>(j), static_cast<float>(i), 0});
      const float w = i / 5.0f;
      joints.insert(joints.end(), {0, 1, static_cast<uint8_t>(i % 2), 0});
      weights.insert(weights.end(), {1 - w, w * 0.999f, 0, 0});
    }
  }
  std::vector<uint32_t> indices;
  for (uint32_t i = 0; i + 1 < 6; ++i) {
    indices.insert(indices.end(), {2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 1, 2 * i + 3, 2 * i + 2});
  }
  const int position = b.Positions(xyz);
  const int joint = b.Data(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, 12);
  const int weight = b.Data(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 12);
  const int index = b.Data(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size(), false,
                           TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  b.Add(index, {{"POSITION", position}, {"JOINTS_0", joint}, {"WEIGHTS_0", weight}});
  std::vector<float> matrices(32, 0);
  for (int m = 0; m < 2; ++m) {
    for (int d = 0; d < 4; ++d) matrices[16 * m + 5 * d] = 1;
    matrices[16 * m + 13] = -3.0f * m;
  }
  const int inverse = b.Accessor(b.View(matrices.data(), matrices.size() * 4, 64), 0, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                 TINYGLTF_TYPE_MAT4, 2);
  gltf_model::Skin skin;
  skin.inverseBindMatrices = inverse;
  skin.joints = {1, 2};
  b.model.skins.push_back(skin);
  b.model.nodes[0].skin = 0;
  gltf_model::Node root, child;
  root.children = {2};
  child.translation = {0, 3, 0};
  b.model.nodes.push_back(root);
  b.model.nodes.push_back(child);
  b.model.scenes[0].nodes.push_back(1);
  const std::vector<float> times = {0, 1}, rotations = {0, 0, 0, 1, 0, 0, 0.7071068f, 0.7071068f};
  gltf_model::AnimationSampler sampler;
  sampler.input =
      b.Accessor(b.View(times.data(), 8), 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 2, false, {0}, {1});
  sampler.output = b.Accessor(b.View(rotations.data(), 32), 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 2);
  sampler.interpolation = "LINEAR";
  gltf_model::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 2;
  channel.target_path = "rotation";
  gltf_model::Animation animation;
  animation.samplers.push_back(sampler);
  animation.channels.push_back(channel);
  b.model.animations.push_back(animation);
  return b.model;
}

// The smallest PNG: 1 x 1, grey.
const std::vector<unsigned char> &TinyPng() {
  static const std::vector<unsigned char> png = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00,
      0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00, 0x00, 0x3a, 0x7e, 0x9b, 0x55, 0x00,
      0x00, 0x00, 0x0a, 0x49, 0x44, 0x41, 0x54, 0x08, 0xd7, 0x63, 0x68, 0x00, 0x00, 0x00, 0x82, 0x00, 0x81,
      0x77, 0xcd, 0x72, 0xb6, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  return png;
}

std::string Base64(const std::vector<unsigned char> &bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = uint32_t{bytes[i]} << 16 | (i + 1 < bytes.size() ? uint32_t{bytes[i + 1]} << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t{bytes[i + 2]} : 0);
    out.push_back(kAlphabet[n >> 18 & 63]);
    out.push_back(kAlphabet[n >> 12 & 63]);
    out.push_back(i + 1 < bytes.size() ? kAlphabet[n >> 6 & 63] : '=');
    out.push_back(i + 2 < bytes.size() ? kAlphabet[n & 63] : '=');
  }
  return out;
}

// The icosahedron with the odds and ends around a mesh: a textured material (the image in a bufferView
// for a .glb, a data URI for a .gltf), a morph target on a second primitive (passed through), a sparse
// accessor, EXT_mesh_gpu_instancing on a node.
gltf_model::Model ExtrasModel(bool glb) {
  gltf_model::Model model = SphereModel(0, true);
  GltfBuilder b;
  b.model = std::move(model);
  gltf_model::Image image;
  image.mimeType = "image/png";
  if (glb) {
    image.bufferView = b.View(TinyPng().data(), TinyPng().size());
  } else {
    image.uri = "data:image/png;base64," + Base64(TinyPng());
  }
  b.model.images.push_back(image);
  gltf_model::Texture texture;
  texture.source = 0;
  b.model.textures.push_back(texture);
  gltf_model::Material material;
  material.pbrMetallicRoughness.baseColorTexture.index = 0;
  b.model.materials.push_back(material);
  gltf_model::Primitive &first = b.model.meshes[0].primitives[0];
  first.material = 0;
  const gltf_model::Primitive copy = first;
  // The morph target: a sparse accessor that moves two vertices.
  const std::vector<uint16_t> sparse_indices = {0, 5};
  const std::vector<float> sparse_values = {0, 0.5f, 0, 0.25f, 0, 0};
  const int sparse = b.Accessor(-1, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 12, false,
                                {-0.25, -0.5, -0.5}, {0.5, 0.5, 0.5});
  gltf_model::Accessor &accessor = b.model.accessors[static_cast<size_t>(sparse)];
  accessor.sparse.isSparse = true;
  accessor.sparse.count = 2;
  accessor.sparse.indices.byteOffset = 0;  // tinygltf 2.7.0 leaves sparse's members uninitialized
  accessor.sparse.values.byteOffset = 0;
  accessor.sparse.indices.bufferView = b.View(sparse_indices.data(), 4);
  accessor.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  accessor.sparse.values.bufferView = b.View(sparse_values.data(), 24);
  // With indices of its own, so that it is not the first primitive again (which the transcoder would reuse).
  gltf_model::Primitive morphed = copy;
  gltf_model::Accessor indices = b.model.accessors[static_cast<size_t>(copy.indices)];
  b.model.accessors.push_back(indices);
  morphed.indices = static_cast<int>(b.model.accessors.size() - 1);
  morphed.targets.push_back({{"POSITION", sparse}});
  b.model.meshes[0].primitives.push_back(morphed);
  b.model.meshes[0].weights = {0.5};
  const std::vector<float> translations = {0, 0, 0, 3, 0, 0};
  const int translation = b.Data(translations, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 2, false, 0);
  gltf_model::Value::Object attributes, instancing;
  attributes["TRANSLATION"] = gltf_model::Value(translation);
  instancing["attributes"] = gltf_model::Value(std::move(attributes));
  b.model.nodes[0].extensions["EXT_mesh_gpu_instancing"] = gltf_model::Value(std::move(instancing));
  b.model.extensionsUsed = {"EXT_mesh_gpu_instancing"};
  return b.model;
}

// The sphere as a KHR_draco_mesh_compression primitive (draco::Encoder at cl 7, qp 11, qn 8, qt 10; with
// NORMAL and TEXCOORD_0 when with_attributes), its accessors without data, as draco_transcoder writes them.
gltf_model::Model DracoModel(int subdivisions, bool with_attributes) {
  const SphereData s = Sphere(subdivisions);
  draco::Mesh mesh;
  mesh.set_num_points(static_cast<uint32_t>(s.vertices));
  const auto add = [&](draco::GeometryAttribute::Type type, const std::vector<float> &values, int components) {
    draco::GeometryAttribute attribute;
    attribute.Init(type, nullptr, static_cast<uint8_t>(components), draco::DT_FLOAT32, false, 4 * components, 0);
    const int id = mesh.AddAttribute(attribute, true, static_cast<uint32_t>(s.vertices));
    for (uint32_t v = 0; v < s.vertices; ++v) {
      mesh.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(v), &values[components * v]);
    }
    return id;
  };
  std::map<std::string, int> ids;
  ids["POSITION"] = add(draco::GeometryAttribute::POSITION, s.positions, 3);
  if (with_attributes) {
    ids["NORMAL"] = add(draco::GeometryAttribute::NORMAL, s.normals, 3);
    ids["TEXCOORD_0"] = add(draco::GeometryAttribute::TEX_COORD, s.texcoords, 2);
  }
  for (size_t f = 0; f < s.faces; ++f) {
    mesh.AddFace({draco::PointIndex(s.indices[3 * f]), draco::PointIndex(s.indices[3 * f + 1]),
                  draco::PointIndex(s.indices[3 * f + 2])});
  }
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 11);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 8);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 10);
  encoder.SetSpeedOptions(3, 3);
  draco::EncoderBuffer stream;
  if (!encoder.EncodeMeshToBuffer(mesh, &stream).ok()) return {};
  draco::DecoderBuffer in;
  in.Init(stream.data(), stream.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&in);
  if (!decoded.ok()) return {};
  const draco::Mesh &out = *decoded.value();

  GltfBuilder b;
  const int view = b.View(stream.data(), stream.size());
  std::map<std::string, int> attributes;
  for (const auto &id : ids) {
    const draco::PointAttribute *a = out.GetAttributeByUniqueId(static_cast<uint32_t>(id.second));
    if (a == nullptr) return {};
    std::vector<double> min, max;
    if (id.first == "POSITION") {
      min.assign(3, 1e30);
      max.assign(3, -1e30);
      for (uint32_t v = 0; v < a->size(); ++v) {
        float xyz[3];
        a->GetValue(draco::AttributeValueIndex(v), xyz);
        for (int c = 0; c < 3; ++c) {
          min[c] = std::min<double>(min[c], xyz[c]);
          max[c] = std::max<double>(max[c], xyz[c]);
        }
      }
    }
    attributes[id.first] = b.Accessor(-1, 0, draco_iwavelet::gltf::GltfComponentType(a->data_type()),
                                      a->num_components(), out.num_points(), false, min, max);
  }
  const int indices =
      b.Accessor(-1, 0, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 3 * out.num_faces());
  gltf_model::Primitive &primitive = b.Add(indices, attributes);
  primitive.extensions[draco_iwavelet::gltf::kDracoExtension] = draco_iwavelet::gltf::DracoExtensionValue(view, ids);
  b.model.extensionsUsed = {draco_iwavelet::gltf::kDracoExtension};
  b.model.extensionsRequired = {draco_iwavelet::gltf::kDracoExtension};
  return b.model;
}

// The model transcoded (Output::kWavelet with the fallback, small settings so that the seed stays small).
gltf_model::Model Transcoded(gltf_model::Model model, draco_iwavelet::gltf::Fallback fallback, int qp,
                             draco_iwavelet::Progression progression = draco_iwavelet::Progression::kAuto) {
  draco_iwavelet::gltf::Asset asset;
  asset.model = std::move(model);
  asset.image_bytes.resize(asset.model.images.size());
  draco_iwavelet::gltf::TranscodeOptions options;
  options.output = draco_iwavelet::gltf::Output::kWavelet;
  options.fallback = fallback;
  options.encode.position_quantization_bits = qp;
  options.encode.threads = 1;
  options.encode.progression = progression;
  draco_iwavelet::gltf::TranscodeReport report;
  const draco::Status status = draco_iwavelet::gltf::Transcode(&asset, options, &report);
  if (!status.ok()) {
    std::fprintf(stderr, "transcode: %s\n", status.error_msg_string().c_str());
    return {};
  }
  return std::move(asset.model);
}

// The model as a .glb, or as a .gltf with its buffer and images as data: URIs.
std::vector<uint8_t> Serialize(const gltf_model::Model &model, bool glb) {
  gltf_model::TinyGLTF writer;
  std::ostringstream out;
  if (model.asset.version.empty() || !writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, glb)) {
    return {};
  }
  const std::string text = out.str();
  return std::vector<uint8_t>(text.begin(), text.end());
}

// Writes the model as NAME.glb and NAME.gltf (or the one asked for), each read back first as the
// fuzzer reads it.
bool WriteGltfSeed(const std::string &dir, const std::string &name, const gltf_model::Model &model, bool glb = true,
                   bool gltf = true) {
  bool ok = true;
  for (const bool binary : {true, false}) {
    if (binary ? !glb : !gltf) continue;
    const std::vector<uint8_t> bytes = Serialize(model, binary);
    const std::string path = dir + "/" + name + (binary ? ".glb" : ".gltf");
    const auto read = draco_iwavelet::gltf::ReadAssetFromBytes(bytes, path, "", false);
    if (bytes.empty() || !read.ok()) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(),
                   bytes.empty() ? "not serialized" : read.status().error_msg_string().c_str());
      ok = false;
      continue;
    }
    ok &= Write(path, bytes);
  }
  return ok;
}

bool WriteGltfSeeds(const std::string &dir) {
  using draco_iwavelet::gltf::Fallback;
  bool ok = true;
  ok &= WriteGltfSeed(dir, "triangles", SphereModel(0, false));
  ok &= WriteGltfSeed(dir, "normals_texcoords", SphereModel(1, true));
  ok &= WriteGltfSeed(dir, "interleaved_strip_points", InterleavedModel());
  ok &= WriteGltfSeed(dir, "skinned_animated", SkinnedModel(), false, true);
  ok &= WriteGltfSeed(dir, "extras", ExtrasModel(true), true, false);
  ok &= WriteGltfSeed(dir, "extras", ExtrasModel(false), false, true);
  gltf_model::Model unknown = SphereModel(0, false);
  unknown.extensionsUsed = {"EXT_unknown_to_the_transcoder"};
  unknown.meshes[0].primitives[0].extensions["EXT_unknown_to_the_transcoder"] =
      gltf_model::Value(gltf_model::Value::Object());
  ok &= WriteGltfSeed(dir, "unknown_extension", unknown, true, false);
  ok &= WriteGltfSeed(dir, "khr_draco", DracoModel(1, true));
  ok &= WriteGltfSeed(dir, "khr_draco_positions", DracoModel(0, false), true, false);
  const auto all_levels = draco_iwavelet::Progression::kAllLevels;
  ok &= WriteGltfSeed(dir, "iwavelet", Transcoded(SphereModel(1, true), Fallback::kNone, 10));
  ok &= WriteGltfSeed(dir, "iwavelet_all_levels", Transcoded(SphereModel(1, true), Fallback::kNone, 10, all_levels));
  ok &= WriteGltfSeed(dir, "iwavelet_positions", Transcoded(SphereModel(0, false), Fallback::kNone, 8), false, true);
  ok &= WriteGltfSeed(dir, "iwavelet_raw_all_levels", Transcoded(SphereModel(1, false), Fallback::kRaw, 11, all_levels),
                      true, false);
  ok &= WriteGltfSeed(dir, "iwavelet_draco", Transcoded(SphereModel(1, true), Fallback::kDraco, 11), true, false);
  ok &= WriteGltfSeed(dir, "iwavelet_interleaved", Transcoded(InterleavedModel(), Fallback::kNone, 11), true, false);
  return ok;
}

}  // namespace

int main(int argc, char **argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: %s DECODE_SEED_DIR ROUND_TRIP_SEED_DIR [GLTF_SEED_DIR]\n", argv[0]);
    return 2;
  }
  const std::string decode_dir = argv[1], round_trip_dir = argv[2];
  std::error_code ec;
  std::filesystem::create_directories(decode_dir, ec);
  std::filesystem::create_directories(round_trip_dir, ec);
  bool ok = true;
  if (argc == 4) {
    std::filesystem::create_directories(argv[3], ec);
    ok &= WriteGltfSeeds(argv[3]);
  }

  using Tuning = draco_iwavelet::Encoder::Tuning;
  draco_iwavelet::EncodeOptions plain, no_checksums, all_levels;
  no_checksums.checksums = false;
  all_levels.progression = draco_iwavelet::Progression::kAllLevels;
  Tuning v06, v05, v04, lifting, midpoint, butterfly_lifting_v04;
  v05.format_minor = 5;
  v04.format_minor = 4;
  lifting.lifting = true;
  midpoint.predictor = Tuning::Predictor::kMidpoint;
  butterfly_lifting_v04.predictor = Tuning::Predictor::kButterfly;
  butterfly_lifting_v04.lifting = true;
  butterfly_lifting_v04.format_minor = 4;

  const IndexedMesh sphere1 = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);
  const IndexedMesh irregular = testdata::SubdivideRandomly(testdata::Icosahedron(), 2, 0.6, 0.0, 7);
  const IndexedMesh open = testdata::SubdivideRandomly(testdata::IcosphereWithHole(0), 2, 0.7, 0.5, 11);
  const IndexedMesh grid = testdata::SubdivideRandomly(testdata::Grid(3), 2, 0.7, 0.7, 5);
  const IndexedMesh torus = testdata::SubdivideRandomly(testdata::Torus(4, 4, 1.0f, 0.4f), 2, 0.6, 0.0, 3);
  // Every third face turned round (0.9 on: the reversed-faces chunk, in the last level and in the base).
  const auto turned = [](IndexedMesh m) {
    for (size_t f = 0; f < m.faces.size(); f += 3) std::swap(m.faces[f][1], m.faces[f][2]);
    return m;
  };
  const std::vector<StreamSeed> seeds = {
      {"sphere1_qp8", sphere1, 8, plain, v06},
      {"torus_turned_qp12_all_levels", turned(torus), 12, all_levels, v06},
      {"icosahedron_turned_qp10", turned(testdata::Icosahedron()), 10, plain, v06},
      {"irregular_qp4", irregular, 4, plain, v06},
      {"irregular_qp11", irregular, 11, plain, v06},
      {"irregular_qp11_all_levels", irregular, 11, all_levels, v06},
      {"irregular_qp11_no_checksums", irregular, 11, no_checksums, v06},
      {"irregular_qp11_lifting", irregular, 11, all_levels, lifting},
      {"irregular_qp14_midpoint", irregular, 14, all_levels, midpoint},
      {"irregular_qp20", irregular, 20, all_levels, v06},
      {"irregular_qp11_v04", irregular, 11, all_levels, v04},
      {"open_qp12_all_levels", open, 12, all_levels, v06},
      {"open_qp12_v04_butterfly_lifting", open, 12, all_levels, butterfly_lifting_v04},
      {"open_qp18_no_checksums", open, 18, no_checksums, midpoint},
      {"grid_qp10_all_levels", grid, 10, all_levels, v06},
      {"torus_qp12_no_checksums_all_levels", torus, 12, no_checksums, v06},
      {"cone_qp9", testdata::DoubleCone(10), 9, plain, v06},
      {"irregular_qp11_v05", irregular, 11, all_levels, v05},
      {"open_qp12_no_checksums_v05", open, 12, no_checksums, v05},
  };
  for (const StreamSeed &seed : seeds) {
    const std::vector<uint8_t> bytes = Encode(seed);
    if (bytes.empty()) return 1;
    ok &= Write(decode_dir + "/" + seed.name + ".iwv", bytes);
    if (std::string(seed.name) == "irregular_qp11_all_levels" ||
        std::string(seed.name) == "torus_turned_qp12_all_levels" ||
        std::string(seed.name) == "open_qp12_v04_butterfly_lifting") {
      ok &= WriteCuts(decode_dir, seed.name, bytes);
    }
  }

  // Streams with attributes (format 0.6): the generated meshes of attribute_meshes.h at a low qp, small
  // bits and few levels where that keeps a stream to a few KB. Bits per type as draco_encoder's.
  using GA = draco::GeometryAttribute;
  const auto with_bits = [](draco_iwavelet::EncodeOptions o, int tex, int normal, int color, int other) {
    o.attribute_quantization_bits[GA::TEX_COORD] = tex;
    o.attribute_quantization_bits[GA::NORMAL] = normal;
    o.attribute_quantization_bits[GA::COLOR] = color;
    for (const GA::Type t : {GA::GENERIC, GA::TANGENT, GA::WEIGHTS}) o.attribute_quantization_bits[t] = other;
    return o;
  };
  draco_iwavelet::EncodeOptions smallest;
  smallest.progression = draco_iwavelet::Progression::kSmallest;
  draco_iwavelet::EncodeOptions smallest_no_checksums = smallest;
  smallest_no_checksums.checksums = false;
  const std::vector<AttributeSeed> attribute_seeds = {
      {"attr_sphere_uv_seam_qp8_qt8", "sphere_uv_seam", 8, with_bits(smallest, 8, 8, 8, 8)},
      {"attr_sphere_uv_seam_qp6_qt0_all_levels", "sphere_uv_seam", 6, with_bits(all_levels, 0, 8, 8, 8)},
      {"attr_sphere_flat_normals_qp8_qn6", "sphere_flat_normals", 8, with_bits(smallest_no_checksums, 10, 6, 8, 8)},
      {"attr_sphere_flat_normals_qp6_qn2_all_levels", "sphere_flat_normals", 6, with_bits(all_levels, 10, 2, 8, 8)},
      {"attr_torus_skinned_qp6_low_bits", "torus_skinned", 6, with_bits(smallest_no_checksums, 5, 4, 4, 3)},
      {"attr_blob_rgb_border_qp6_qc5", "blob_rgb_border", 6, with_bits(smallest, 10, 8, 5, 8)},
      {"attr_blob_rgb_border_qp6_qc3_no_checksums", "blob_rgb_border", 6, with_bits(no_checksums, 10, 8, 3, 8)},
      {"attr_cube_uv_islands_qp6_qt6_qn4", "cube_uv_islands", 6, with_bits(all_levels, 6, 4, 8, 8)},
      {"attr_cube_uv_islands_qp10_qt12_no_checksums", "cube_uv_islands", 10, with_bits(no_checksums, 12, 8, 8, 8)},
  };
  for (const AttributeSeed &seed : attribute_seeds) {
    const std::unique_ptr<draco::Mesh> mesh = MakeAttributeMesh(seed.mesh);
    if (mesh == nullptr) return 1;
    draco_iwavelet::EncodeOptions options = seed.options;
    options.position_quantization_bits = seed.qp;
    const std::vector<uint8_t> bytes = EncodeMesh(seed.name, *mesh, options, v06);
    if (bytes.empty()) return 1;
    ok &= Write(decode_dir + "/" + seed.name + ".iwv", bytes);
    if (std::string(seed.name) == "attr_cube_uv_islands_qp6_qt6_qn4") ok &= WriteCuts(decode_dir, seed.name, bytes);
  }

  // The round-trip target's inputs (fuzz/round_trip_fuzzer.cc): qp byte, options byte (progression in
  // bits 0-1, no checksums bit 2, fixed level bit 3, shape bits 4-6, offset bit 7), scale byte (16: 1),
  // the offset byte (with bit 7), the attribute byte (0: none; bit 0 TEX_COORD, 1 NORMAL, 2 COLOR, 3
  // uint8 colour, 4-5 the float bits, 6 noise, 7 int16 GENERIC) and when it is not 0 the seam density and
  // seed bytes (and, with float bits 3, a bits byte), then the shape's bytes.
  const std::vector<std::pair<std::string, std::vector<uint8_t>>> inputs = {
      {"soup_int8", Concat({10, 0x00, 16, 0, 11, 15, 0}, Noise(3 * 12 + 3 * 16, 1))},
      {"soup_int16_qp16", Concat({15, 0x11, 12, 0, 40, 60, 0}, Noise(6 * 41 + 3 * 61, 2))},
      {"soup_duplicates_qp5", Concat({4, 0x25, 20, 0, 30, 40, 0}, Noise(4 * 31 + 3 * 41, 3))},
      {"grid_plain", {11, 0x30, 16, 0, 6, 0}},
      {"grid_edits_level3", Concat({10, 0x3b, 3, 16, 0, 5, 0}, Noise(4 * 20, 4))},
      {"torus_all_levels", {11, 0x41, 16, 0, 7, 9}},
      {"torus_edits_offset", Concat({13, 0xc0, 18, 5, 0, 5, 100}, Noise(4 * 24, 5))},
      {"icosphere2", {11, 0x51, 16, 0, 2, 0}},
      {"icosphere_hole_edits", Concat({8, 0x52, 16, 0, 5, 0}, Noise(4 * 16, 6))},
      {"double_cone_40", {9, 0x60, 16, 0, 37, 0}},
      {"random_subdivision_sphere", {11, 0x71, 16, 0, 4, 0x96, 7}},
      {"random_subdivision_grid_edits", Concat({12, 0x71, 16, 0, 6, 0xaa, 9}, Noise(4 * 12, 7))},
      {"random_subdivision_torus_qp20", {19, 0x75, 14, 0, 7, 0x0a, 3}},
      // With attributes.
      {"attr_icosphere2_uv_charts", {11, 0x51, 16, 0x01, 64, 3, 2, 0}},
      {"attr_torus_flat_normals_all_levels", {10, 0x41, 16, 0x02, 128, 5, 7, 9}},
      {"attr_grid_rgba8_exact", {11, 0x31, 16, 0x1c, 40, 9, 6, 0}},
      {"attr_random_subdivision_uv_normal_colour_noise", {12, 0x71, 16, 0x47, 30, 1, 4, 0x96, 7}},
      {"attr_soup_generic_low_bits", Concat({9, 0x00, 16, 0xa1, 100, 2, 30, 40, 0}, Noise(3 * 31 + 3 * 41, 8))},
      {"attr_double_cone_bits12", {9, 0x61, 16, 0x37, 200, 4, 12, 37, 0}},
      {"attr_icosphere_hole_edits_no_seams", Concat({8, 0x52, 16, 0x03, 0, 0, 5, 0}, Noise(4 * 16, 9))},
      {"attr_torus_edits_everything_bits30", Concat({13, 0xc0, 18, 5, 0xff, 90, 7, 30, 5, 100}, Noise(4 * 24, 10))},
      // Older formats (the qp byte's b / 20): 0.8, 0.6 with attributes, 0.4.
      {"v08_random_subdivision_sphere", {20 + 11, 0x71, 16, 0, 4, 0x96, 7}},
      {"v06_attr_torus_flat_normals_all_levels", {60 + 10, 0x41, 16, 0x02, 128, 5, 7, 9}},
      {"v04_soup_int8", Concat({100 + 10, 0x00, 16, 0, 11, 15, 0}, Noise(3 * 12 + 3 * 16, 1))},
  };
  for (const auto &input : inputs) ok &= Write(round_trip_dir + "/" + input.first, input.second);
  return ok ? 0 : 1;
}
