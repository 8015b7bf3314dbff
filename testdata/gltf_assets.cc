#include "testdata/gltf_assets.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include "testdata/generators.h"

namespace draco_iwavelet {
namespace testdata {
namespace {

using gltf_model::Value;

constexpr double kPi = 3.14159265358979323846;

Value Object(std::initializer_list<std::pair<const std::string, Value>> items) { return Value(Value::Object(items)); }

gltf_model::Primitive Primitive(int mode, int indices, std::map<std::string, int> attributes, int material = -1) {
  gltf_model::Primitive primitive;
  primitive.mode = mode;
  primitive.indices = indices;
  primitive.attributes = std::move(attributes);
  primitive.material = material;
  return primitive;
}

uint16_t Unorm16(double v) { return static_cast<uint16_t>(std::lround(std::clamp(v, 0.0, 1.0) * 65535.0)); }

}  // namespace

MixedAssetOptions FixtureOptions() {
  MixedAssetOptions options;
  options.sphere_subdivisions = 0;
  options.torus_u = 3;
  options.torus_v = 3;
  options.ribbon = 6;
  options.grid = 2;
  return options;
}

const std::vector<unsigned char> &TinyPng() {
  static const std::vector<unsigned char> png = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00,
      0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72, 0xb6, 0x0d, 0x24, 0x00, 0x00, 0x00, 0x12, 0x49,
      0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0xf8, 0xcf, 0xc0, 0xf0, 0x1f, 0x04, 0xc0, 0x24, 0x88, 0x0d, 0x00, 0x69, 0xa8,
      0x0b, 0xf5, 0xc2, 0xd7, 0x00, 0x38, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  return png;
}

gltf_model::Model MixedAsset(const MixedAssetOptions &options) {
  gltf_model::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "draco_iwavelet testdata/gltf_assets.cc";
  model.asset.extras = Object({{"purpose", Value(std::string("transcoder tests"))}});
  GltfViews b(&model);

  // The sphere: POSITION and NORMAL interleaved in one view (stride 24), TEXCOORD_0 float, indices u16.
  const IndexedMesh sphere = SubdivideUniformly(Icosahedron(), options.sphere_subdivisions, /*to_sphere=*/true);
  std::vector<float> interleaved, uv;
  for (const Position &p : sphere.positions) {
    const float length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int c = 0; c < 3; ++c) interleaved.push_back(p[c]);
    for (int c = 0; c < 3; ++c) interleaved.push_back(p[c] / length);
    uv.push_back(static_cast<float>(std::atan2(p[1], p[0]) / (2 * kPi) + 0.5));
    uv.push_back(static_cast<float>(std::acos(std::clamp(p[2] / length, -1.0f, 1.0f)) / kPi));
  }
  std::vector<uint16_t> sphere_indices;
  for (const Face &f : sphere.faces) {
    for (int c = 0; c < 3; ++c) sphere_indices.push_back(static_cast<uint16_t>(f[c].value()));
  }
  const int sphere_view = b.View(interleaved.data(), interleaved.size() * 4, 24, TINYGLTF_TARGET_ARRAY_BUFFER);
  const int sphere_position = b.Positions(interleaved, 6, sphere_view, 0);
  const int sphere_normal =
      b.Accessor(sphere_view, 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, sphere.positions.size());
  const int sphere_uv = b.Packed(uv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
  const int sphere_index = b.Packed(sphere_indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                                    TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  const std::map<std::string, int> sphere_attributes = {
      {"POSITION", sphere_position}, {"NORMAL", sphere_normal}, {"TEXCOORD_0", sphere_uv}};

  gltf_model::Mesh sphere_mesh;
  sphere_mesh.name = "sphere";
  sphere_mesh.extras = Object({{"lod", Value(0)}});
  sphere_mesh.primitives.push_back(Primitive(TINYGLTF_MODE_TRIANGLES, sphere_index, sphere_attributes, 0));
  sphere_mesh.primitives.back().extras = Object({{"side", Value(std::string("front"))}});
  sphere_mesh.primitives.push_back(Primitive(TINYGLTF_MODE_TRIANGLES, sphere_index, sphere_attributes, 1));
  model.meshes.push_back(sphere_mesh);
  gltf_model::Mesh again;
  again.name = "sphere_again";
  again.primitives.push_back(Primitive(TINYGLTF_MODE_TRIANGLES, sphere_index, sphere_attributes, 0));
  model.meshes.push_back(again);

  // The non-indexed torus, one colour per face.
  {
    const IndexedMesh torus = Torus(options.torus_u, options.torus_v, 1.0f, 0.35f);
    std::vector<float> xyz, temperature, float_texcoords;
    std::vector<uint8_t> colors;
    std::vector<uint16_t> texcoords;
    for (size_t f = 0; f < torus.faces.size(); ++f) {
      for (int c = 0; c < 3; ++c) {
        const Position &p = torus.positions[torus.faces[f][c].value()];
        for (int k = 0; k < 3; ++k) xyz.push_back(p[k]);
        colors.push_back(static_cast<uint8_t>(37 * f % 256));
        colors.push_back(static_cast<uint8_t>(91 * f % 256));
        colors.push_back(static_cast<uint8_t>(200 - f % 100));
        colors.push_back(255);
        texcoords.push_back(Unorm16(0.5 + std::atan2(p[1], p[0]) / (2 * kPi)));
        texcoords.push_back(Unorm16(0.5 + 1.4 * p[2]));
        float_texcoords.push_back(static_cast<float>(texcoords[texcoords.size() - 2]) / 65535.0f);
        float_texcoords.push_back(static_cast<float>(texcoords.back()) / 65535.0f);
        temperature.push_back(20.0f + 5.0f * p[0] - 3.0f * p[1] + static_cast<float>(f % 7));
      }
    }
    gltf_model::Mesh mesh;
    mesh.name = "torus_unindexed";
    mesh.primitives.push_back(Primitive(
        TINYGLTF_MODE_TRIANGLES, -1,
        {{"POSITION", b.Positions(xyz)},
         {"COLOR_0", b.Packed(colors, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4,
                              TINYGLTF_TARGET_ARRAY_BUFFER, /*normalized=*/true)},
         {"TEXCOORD_0", options.integer_tex_coords
                            ? b.Packed(texcoords, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC2,
                                       TINYGLTF_TARGET_ARRAY_BUFFER, /*normalized=*/true)
                            : b.Packed(float_texcoords, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2,
                                       TINYGLTF_TARGET_ARRAY_BUFFER)},
         {"_TEMPERATURE",
          b.Packed(temperature, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ARRAY_BUFFER)}},
        1));
    model.meshes.push_back(mesh);
  }

  // A ribbon as a TRIANGLE_STRIP (u8 indices, with NORMAL) and a disk as a non-indexed TRIANGLE_FAN.
  if (!options.triangles_only) {
    const int n = options.ribbon;
    std::vector<float> xyz, normals;
    std::vector<uint8_t> strip;
    for (int i = 0; i <= n; ++i) {
      for (int row = 0; row < 2; ++row) {
        xyz.insert(xyz.end(),
                   {0.25f * static_cast<float>(i), static_cast<float>(row), 0.1f * static_cast<float>(i % 3)});
        normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
        strip.push_back(static_cast<uint8_t>(2 * i + row));
      }
    }
    std::vector<float> fan = {0.0f, 0.0f, 0.5f};
    for (int i = 0; i <= n; ++i) {
      const double a = 2 * kPi * (i % n) / n;
      fan.insert(fan.end(), {static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f});
    }
    gltf_model::Mesh mesh;
    mesh.name = "strip_and_fan";
    mesh.primitives.push_back(Primitive(TINYGLTF_MODE_TRIANGLE_STRIP,
                                        b.Packed(strip, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_SCALAR,
                                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                        {{"POSITION", b.Positions(xyz)},
                                         {"NORMAL", b.Packed(normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                                             TINYGLTF_TARGET_ARRAY_BUFFER)}}));
    mesh.primitives.push_back(Primitive(TINYGLTF_MODE_TRIANGLE_FAN, -1, {{"POSITION", b.Positions(fan)}}));
    model.meshes.push_back(mesh);
  }

  // The skinned grid: joint 0 on the left, joint 1 on the right; a few vertices have joint 1 at a weight of
  // 1/1024, which Draco's 8-bit quantization makes 0 (as others have a weight of 0 there), a few joint 0
  // alone.
  {
    const IndexedMesh grid = Grid(options.grid);
    std::vector<float> xyz;
    std::vector<uint8_t> joints;
    std::vector<float> weights;
    std::vector<uint32_t> indices;
    for (size_t v = 0; v < grid.positions.size(); ++v) {
      const Position &p = grid.positions[v];
      xyz.insert(xyz.end(), {p[0], p[1], p[2]});
      const int step = static_cast<int>(std::lround(p[0] * 14)) + 1;  // 1 to 15 sixteenths
      const float w1 = v % 7 == 3 ? 0.0f : v % 5 == 2 ? 1.0f / 1024 : static_cast<float>(step) / 16;
      joints.insert(joints.end(), {0, static_cast<uint8_t>(w1 > 0 ? 1 : 0), 0, 0});  // unweighted joints 0
      weights.insert(weights.end(), {1.0f - w1, w1, 0.0f, 0.0f});
    }
    for (const Face &f : grid.faces) indices.insert(indices.end(), {f[0].value(), f[1].value(), f[2].value()});
    gltf_model::Mesh mesh;
    mesh.name = "skinned_grid";
    mesh.primitives.push_back(Primitive(TINYGLTF_MODE_TRIANGLES,
                                        b.Packed(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                        {{"POSITION", b.Positions(xyz)},
                                         {"JOINTS_0", b.Packed(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                               TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER)},
                                         {"WEIGHTS_0", b.Packed(weights, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                                TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER)}},
                                        1));
    model.meshes.push_back(mesh);
  }

  // POINTS and indexed LINES.
  if (!options.triangles_only) {
    std::vector<float> points;
    for (int i = 0; i < 10; ++i) {
      points.insert(points.end(), {static_cast<float>(i % 4), static_cast<float>(i / 4), 0.5f * static_cast<float>(i)});
    }
    gltf_model::Mesh point_mesh;
    point_mesh.name = "points";
    point_mesh.primitives.push_back(Primitive(TINYGLTF_MODE_POINTS, -1, {{"POSITION", b.Positions(points)}}));
    model.meshes.push_back(point_mesh);
    const std::vector<float> polyline = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 1, 1, 1, 1};
    const std::vector<uint16_t> segments = {0, 1, 1, 2, 2, 3, 3, 0, 3, 4, 4, 5};
    gltf_model::Mesh line_mesh;
    line_mesh.name = "lines";
    line_mesh.primitives.push_back(Primitive(TINYGLTF_MODE_LINE,
                                             b.Packed(segments, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                      TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                             {{"POSITION", b.Positions(polyline)}}));
    model.meshes.push_back(line_mesh);
  }
  const int skinned_mesh = options.triangles_only ? 3 : static_cast<int>(kSkinned);

  // The skin: two joints with identity inverse bind matrices; the animation moves joint 1.
  std::vector<float> matrices;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 16; ++i) matrices.push_back(i % 5 == 0 ? 1.0f : 0.0f);
  }
  const int ibm = b.Packed(matrices, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 0);
  const std::vector<float> times = {0.0f, 0.5f, 1.0f};
  const int time_view = b.View(times.data(), times.size() * 4, 0, 0);
  const int time_accessor =
      b.Accessor(time_view, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 3, false, {0.0}, {1.0});
  const std::vector<float> moves = {0, 0, 0, 0, 0.5f, 0, 0, 0, 0};
  const int move_accessor = b.Packed(moves, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 0);

  // The image, texture, sampler and materials.
  gltf_model::Image image;
  image.name = "checker";
  image.mimeType = "image/png";
  if (options.image_data_uri) {
    static const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const std::vector<unsigned char> &png = TinyPng();
    std::string text;
    for (size_t i = 0; i < png.size(); i += 3) {
      const uint32_t v = uint32_t{png[i]} << 16 | (i + 1 < png.size() ? uint32_t{png[i + 1]} << 8 : 0) |
                         (i + 2 < png.size() ? uint32_t{png[i + 2]} : 0);
      text.push_back(kBase64[v >> 18 & 63]);
      text.push_back(kBase64[v >> 12 & 63]);
      text.push_back(i + 1 < png.size() ? kBase64[v >> 6 & 63] : '=');
      text.push_back(i + 2 < png.size() ? kBase64[v & 63] : '=');
    }
    image.uri = "data:image/png;base64," + text;
    image.mimeType.clear();
  } else {
    image.bufferView = b.View(TinyPng().data(), TinyPng().size(), 0, 0);
  }
  model.images.push_back(image);
  gltf_model::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
  model.samplers.push_back(sampler);
  gltf_model::Texture texture;
  texture.name = "checker_texture";
  texture.source = 0;
  texture.sampler = 0;
  model.textures.push_back(texture);
  gltf_model::Material textured;
  textured.name = "textured";
  textured.pbrMetallicRoughness.baseColorTexture.index = 0;
  textured.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  textured.extras = Object({{"kind", Value(std::string("textured"))}});
  model.materials.push_back(textured);
  gltf_model::Material plain;
  plain.name = "plain";
  plain.doubleSided = true;
  plain.pbrMetallicRoughness.baseColorFactor = {0.2, 0.6, 0.9, 1.0};
  plain.pbrMetallicRoughness.metallicFactor = 0.0;
  model.materials.push_back(plain);

  // Nodes: 0 the root of the static meshes, one child per mesh but the skinned one; the skinned node
  // and the skeleton at the root.
  gltf_model::Node root;
  root.name = "root";
  root.extras = Object({{"tag", Value(std::string("root"))}, {"answer", Value(42)}});
  if (options.unknown_extension) {
    root.extensions["EXT_foo_bar"] =
        Object({{"answer", Value(42)}, {"names", Value(Value::Array{Value(std::string("a"))})}});
    model.extensionsUsed.push_back("EXT_foo_bar");
  }
  model.nodes.push_back(root);
  for (int m = 0; m < static_cast<int>(model.meshes.size()); ++m) {
    if (m == skinned_mesh) continue;
    gltf_model::Node node;
    node.name = model.meshes[static_cast<size_t>(m)].name + "_node";
    node.mesh = m;
    node.translation = {3.0 * m, 0.0, 0.0};
    if (m == 1) node.scale = {0.5, 0.5, 0.5};
    model.nodes[0].children.push_back(static_cast<int>(model.nodes.size()));
    model.nodes.push_back(node);
  }
  const int joint0 = static_cast<int>(model.nodes.size());
  gltf_model::Node j0;
  j0.name = "joint0";
  j0.children = {joint0 + 1};
  gltf_model::Node j1;
  j1.name = "joint1";
  j1.translation = {0.5, 0.0, 0.0};
  model.nodes.push_back(j0);
  model.nodes.push_back(j1);
  gltf_model::Node skinned;
  skinned.name = "skinned_node";
  skinned.mesh = skinned_mesh;
  skinned.skin = 0;
  model.nodes.push_back(skinned);
  gltf_model::Skin skin;
  skin.name = "skeleton";
  skin.joints = {joint0, joint0 + 1};
  skin.skeleton = joint0;
  skin.inverseBindMatrices = ibm;
  model.skins.push_back(skin);
  gltf_model::Animation animation;
  animation.name = "wave";
  gltf_model::AnimationSampler animation_sampler;
  animation_sampler.input = time_accessor;
  animation_sampler.output = move_accessor;
  animation_sampler.interpolation = "LINEAR";
  animation.samplers.push_back(animation_sampler);
  gltf_model::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = joint0 + 1;
  channel.target_path = "translation";
  animation.channels.push_back(channel);
  model.animations.push_back(animation);

  gltf_model::Scene scene;
  scene.name = "scene";
  scene.nodes = {0, joint0, joint0 + 2};
  scene.extras = Object({{"units", Value(std::string("m"))}});
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

}  // namespace testdata
}  // namespace draco_iwavelet
