// Generated glTF assets for the transcoder's tests (src/draco_iwavelet/gltf/transcoder_test.cc): models
// built in memory with every kind of primitive and the rest of a scene around them, so that the tests
// need no files. testdata/gltf/mixed_primitives.glb (the ctest of iwavelet_transcoder's input when the
// corpus is missing) is MixedAsset(FixtureOptions()) written by gltf::WriteAsset; the gtest
// GltfFixture.IsTheGeneratedAsset checks that it still is, and rewrites it when the environment variable
// IWAVELET_WRITE_GLTF_FIXTURE names the file to write.
#ifndef DRACO_IWAVELET_TESTDATA_GLTF_ASSETS_H_
#define DRACO_IWAVELET_TESTDATA_GLTF_ASSETS_H_

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "third_party/tinygltf/tinygltf_private.h"

namespace draco_iwavelet {
namespace testdata {

// Appends bufferViews (4-byte aligned) and accessors on them to buffer 0 of a model (made on first use):
// the generated assets' builder, and the glTF fuzz seeds'. Holds the model's address only.
class GltfViews {
 public:
  explicit GltfViews(gltf_model::Model *model) : model_(model) {}

  int View(const void *data, size_t size, size_t stride = 0, int target = 0) {
    if (model_->buffers.empty()) model_->buffers.emplace_back();
    std::vector<unsigned char> &bytes = model_->buffers[0].data;
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    gltf_model::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = size;
    view.byteStride = stride;
    view.target = target;
    const auto *p = static_cast<const unsigned char *>(data);
    bytes.insert(bytes.end(), p, p + size);
    model_->bufferViews.push_back(view);
    return static_cast<int>(model_->bufferViews.size() - 1);
  }

  int Accessor(int view, size_t byte_offset, int component_type, int type, size_t count, bool normalized = false,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    gltf_model::Accessor accessor;
    accessor.bufferView = view;
    accessor.byteOffset = byte_offset;
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = count;
    accessor.normalized = normalized;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_->accessors.push_back(accessor);
    return static_cast<int>(model_->accessors.size() - 1);
  }

  // A tightly packed accessor of its own view.
  template <typename T>
  int Packed(const std::vector<T> &values, int component_type, int type, int target, bool normalized = false) {
    const int components = gltf_model::GetNumComponentsInType(static_cast<uint32_t>(type));
    const int view = View(values.data(), values.size() * sizeof(T), 0, target);
    return Accessor(view, 0, component_type, type, values.size() / static_cast<size_t>(components), normalized);
  }

  // A float VEC3 POSITION accessor with its exact bounds.
  int Positions(const std::vector<float> &xyz, size_t stride_floats = 3, int view = -1, size_t offset = 0) {
    std::vector<double> min(3, std::numeric_limits<double>::infinity());
    std::vector<double> max(3, -std::numeric_limits<double>::infinity());
    const size_t count = xyz.size() / stride_floats;
    for (size_t i = 0; i < count; ++i) {
      for (size_t c = 0; c < 3; ++c) {
        min[c] = std::min<double>(min[c], xyz[stride_floats * i + offset / 4 + c]);
        max[c] = std::max<double>(max[c], xyz[stride_floats * i + offset / 4 + c]);
      }
    }
    if (view < 0) view = View(xyz.data(), xyz.size() * 4, 0, TINYGLTF_TARGET_ARRAY_BUFFER);
    return Accessor(view, offset, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count, false, min, max);
  }

 private:
  gltf_model::Model *model_;
};

struct MixedAssetOptions {
  int sphere_subdivisions = 3;     // the sphere: 20 * 4^n triangles (n = 3: 1280, enough for several levels)
  int torus_u = 12, torus_v = 6;   // the non-indexed torus: 2 * u * v triangles, 6 * u * v vertices
  int ribbon = 12;                 // the strip: 2 * ribbon triangles (at most 127)
  int grid = 6;                    // the skinned grid: 2 * grid^2 triangles
  bool unknown_extension = false;  // EXT_foo_bar on node 0 and in extensionsUsed
  bool image_data_uri = false;     // the PNG as a data URI instead of a bufferView
  bool triangles_only = false;     // leave out the POINTS, LINES, strip and fan meshes
  bool integer_tex_coords = true;  // the torus' TEXCOORD_0 unsigned short normalized, else float
};
// The options of testdata/gltf/mixed_primitives.glb (small: a few KB).
MixedAssetOptions FixtureOptions();

// The meshes of MixedAsset, by index (triangles_only keeps 0, 1, 2 and 4, renumbered 0 to 3).
enum MixedMesh {
  kSphere = 0,       // 2 primitives on the same accessors (POSITION and NORMAL interleaved, byteStride 24;
                     // TEXCOORD_0 float; unsigned short indices), materials 0 (textured) and 1
  kSphereAgain = 1,  // 1 primitive on those accessors again, material 0
  kTorus = 2,        // non-indexed TRIANGLES: COLOR_0 (unsigned byte normalized VEC4, one colour per
                     // face), TEXCOORD_0 (unsigned short normalized, or float), _TEMPERATURE (float SCALAR)
  kStripAndFan = 3,  // a TRIANGLE_STRIP (unsigned byte indices, NORMAL) and a non-indexed TRIANGLE_FAN
  kSkinned = 4,      // a grid with JOINTS_0 (unsigned byte) and WEIGHTS_0 (float), unsigned int indices;
                     // some weights quantize to 0 at 8 bits (their joints then become 0 in plain data)
  kPoints = 5,       // POINTS
  kLines = 6,        // indexed LINES
};

// A glTF 2.0 asset, valid for the Khronos validator: the meshes above, a material with a texture (a 2 x 2
// PNG, its bytes only), a second material, a sampler, a skin with two joints and inverse bind matrices,
// an animation of a joint's translation, a scene of nodes with names, transforms and extras, and extras
// on the asset, meshes, primitives and materials. One buffer, every bufferView 4-byte aligned, POSITION
// bounds exact.
gltf_model::Model MixedAsset(const MixedAssetOptions &options = MixedAssetOptions());

// The PNG's bytes (75: a valid 2 x 2 RGBA image).
const std::vector<unsigned char> &TinyPng();

}  // namespace testdata
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TESTDATA_GLTF_ASSETS_H_
