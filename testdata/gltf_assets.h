// Generated glTF assets for the transcoder's tests (src/draco_iwavelet/gltf/transcoder_test.cc): models
// built in memory with every kind of primitive and the rest of a scene around them, so that the tests
// need no files. testdata/gltf/mixed_primitives.glb (the ctest of iwavelet_transcoder's input when the
// corpus is missing) is MixedAsset(FixtureOptions()) written by gltf::WriteAsset; the gtest
// GltfFixture.IsTheGeneratedAsset checks that it still is, and rewrites it when the environment variable
// IWAVELET_WRITE_GLTF_FIXTURE names the file to write.
#ifndef DRACO_IWAVELET_TESTDATA_GLTF_ASSETS_H_
#define DRACO_IWAVELET_TESTDATA_GLTF_ASSETS_H_

#include <string>
#include <vector>

#include "third_party/tinygltf/tinygltf_private.h"

namespace draco_iwavelet {
namespace testdata {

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
