// iwavelet_compare's attribute measurements on generated meshes: the bytes per attribute of both codecs,
// the check against Draco's decode, the face matching and the errors (0 where the floats are coded
// exactly, within half a quantization step otherwise); positions-only meshes as before.
#include "tools/compare/comparison.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "draco/io/obj_encoder.h"
#include "gtest/gtest.h"
#include "testdata/attribute_meshes.h"
#include "testdata/generators.h"
#include "tools/compare/attribute_error.h"

namespace draco_iwavelet {
namespace {

using GA = draco::GeometryAttribute;

CompareOptions QuickOptions() {
  CompareOptions options;
  options.runs = 1;
  options.rate_distortion = false;
  options.distance = {1, 2000, 300000};
  return options;
}

const AttributeResult *FindAttribute(const MeshComparison &m, const std::string &name) {
  for (const AttributeResult &a : m.attributes) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

// Every attribute kept has bytes on all three codecs, every stream with attributes is larger than the
// positions-only one, all three decode to the same corners, and every face was matched.
void ExpectAttributesMeasured(const MeshComparison &m) {
  ASSERT_EQ(m.codecs.size(), 3u);
  for (const AttributeResult &a : m.attributes) {
    SCOPED_TRACE(a.name);
    if (a.dropped) continue;
    ASSERT_EQ(a.bytes.size(), 3u);
    for (size_t c = 0; c < 3; ++c) EXPECT_GT(a.bytes[c], 0) << m.codecs[c].codec;
    EXPECT_GT(a.error.corners, 0u);
  }
  for (const CodecResult &c : m.codecs) {
    SCOPED_TRACE(c.codec);
    EXPECT_GT(c.bytes_with_attributes, c.bytes);
    EXPECT_GT(c.attribute_bytes, 0);
    EXPECT_TRUE(c.attributes_lossless);
    EXPECT_TRUE(c.lossless);
  }
  EXPECT_EQ(m.attribute_faces.matched_faces, m.faces);
  EXPECT_EQ(m.attribute_faces.input_faces, m.faces);
  EXPECT_EQ(m.attribute_faces.unmatched_input_faces, 0u);
  EXPECT_EQ(m.attribute_faces.unmatched_decoded_faces, 0u);
  EXPECT_EQ(m.attribute_faces.flipped_faces, 0u);
}

// The largest error quantization at `bits` can make on a component of range `range`: half a step.
double HalfStep(double range, int bits) { return 0.5 * range / ((1 << bits) - 1); }

// A generated mesh with UV islands and creased normals, written with Draco's OBJ writer to a file of
// this test's own, through the command line's path: both codecs report bytes for both attributes.
TEST(CompareAttributesTest, GeneratedObjFileReportsAttributeBytesForBothCodecs) {
  const std::string dir = ::testing::TempDir() + "iwavelet_compare_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/cube_uv_islands.obj";
  {
    draco::EncoderBuffer buffer;
    ASSERT_TRUE(draco::ObjEncoder().EncodeToBuffer(*testdata::CubeWithUvIslands(), &buffer));
    std::ofstream(path, std::ios::binary).write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  }
  auto result = CompareMesh(path, QuickOptions());
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(result.ok()) << result.status().error_msg_string();
  const MeshComparison &m = result.value();
  EXPECT_EQ(m.name, "cube_uv_islands");
  ASSERT_EQ(m.attributes.size(), 2u);
  ExpectAttributesMeasured(m);
  const AttributeResult *uv = FindAttribute(m, "TEX_COORD"), *normal = FindAttribute(m, "NORMAL");
  ASSERT_NE(uv, nullptr);
  ASSERT_NE(normal, nullptr);
  EXPECT_EQ(uv->values, "float32 x2");
  EXPECT_EQ(uv->bits, 10);
  EXPECT_EQ(uv->error.unit, AttributeErrorUnit::kTexels);
  // The atlas spans [0, 1] at most: within half a step of 1/1023 per component.
  EXPECT_GT(uv->error.max, 0);
  EXPECT_LE(uv->error.max, 1024 * std::sqrt(2.0) * HalfStep(1.0, 10) * 1.0001);
  EXPECT_LE(uv->error.mean, uv->error.max);
  // The cube's face normals are axis-aligned, which the octahedral quantization keeps (nearly) exactly.
  EXPECT_EQ(normal->error.unit, AttributeErrorUnit::kDegrees);
  EXPECT_LT(normal->error.max, 0.01);
}

// Tangents, joints and weights (which Draco's encoder quantizes by their in-memory types) with texture
// coordinates and normals, from memory.
TEST(CompareAttributesTest, SkinnedMeshHasEveryAttributeOnBothCodecs) {
  auto result = CompareMesh(*testdata::SkinnedTorus(), "skinned_torus", QuickOptions());
  ASSERT_TRUE(result.ok()) << result.status().error_msg_string();
  const MeshComparison &m = result.value();
  ExpectAttributesMeasured(m);
  for (const char *name : {"TEX_COORD", "NORMAL", "TANGENT", "JOINTS", "WEIGHTS"}) {
    EXPECT_NE(FindAttribute(m, name), nullptr) << name;
  }
  const AttributeResult *joints = FindAttribute(m, "JOINTS"), *weights = FindAttribute(m, "WEIGHTS");
  const AttributeResult *normal = FindAttribute(m, "NORMAL");
  ASSERT_TRUE(joints != nullptr && weights != nullptr && normal != nullptr);
  EXPECT_FALSE(joints->is_float);
  EXPECT_EQ(joints->error.max, 0);  // integers: exact
  EXPECT_EQ(weights->error.unit, AttributeErrorUnit::kAbsolute);
  ASSERT_EQ(weights->error.max_per_component.size(), 4u);
  EXPECT_GT(weights->error.max, 0);
  EXPECT_LE(weights->error.max, HalfStep(1.0, 8) * 1.0001);  // weights lie in [0, 1]
  EXPECT_GT(normal->error.max, 0);
  EXPECT_LT(normal->error.max, 2.0);  // 8-bit octahedral normals: about a degree at most
}

// Bits 0 code the floats exactly on both codecs: every error of every generated mesh is 0 (which also
// says the corners were matched right).
TEST(CompareAttributesTest, ExactFloatsHaveNoError) {
  CompareOptions options = QuickOptions();
  for (int type = GA::POSITION + 1; type < GA::NAMED_ATTRIBUTES_COUNT; ++type) options.attribute_bits[type] = 0;
  for (const testdata::AttributeMeshGenerator &generator : testdata::AttributeMeshGenerators()) {
    SCOPED_TRACE(generator.name);
    auto result = CompareMesh(*generator.make(), generator.name, options);
    ASSERT_TRUE(result.ok()) << result.status().error_msg_string();
    ExpectAttributesMeasured(result.value());
    for (const AttributeResult &a : result.value().attributes) {
      EXPECT_EQ(a.error.max, 0) << a.name;
      EXPECT_EQ(a.error.skipped_corners, 0u) << a.name;
    }
  }
}

// At the default bits, on every generated mesh: every attribute measured on all three codecs, and each
// quantized float component within half a step of Draco's quantization (its range: the largest of the
// components' ranges) of the input value.
TEST(CompareAttributesTest, DefaultBitsOnEveryGeneratedMesh) {
  for (const testdata::AttributeMeshGenerator &generator : testdata::AttributeMeshGenerators()) {
    SCOPED_TRACE(generator.name);
    const auto mesh = generator.make();
    auto result = CompareMesh(*mesh, generator.name, QuickOptions());
    ASSERT_TRUE(result.ok()) << result.status().error_msg_string();
    ExpectAttributesMeasured(result.value());
    for (const AttributeResult &a : result.value().attributes) {
      if (!a.is_float || a.type == GA::NORMAL) continue;
      SCOPED_TRACE(a.name);
      const draco::PointAttribute &in = *mesh->attribute(a.id);
      double range = 0;
      for (int c = 0; c < in.num_components(); ++c) {
        float lo = 0, hi = 0;
        for (uint32_t v = 0; v < in.size(); ++v) {
          float value[4];
          in.GetValue(draco::AttributeValueIndex(v), value);
          lo = v == 0 ? value[c] : std::min(lo, value[c]);
          hi = v == 0 ? value[c] : std::max(hi, value[c]);
        }
        range = std::max(range, static_cast<double>(hi) - lo);
      }
      for (const double d : a.error.max_per_component) EXPECT_LE(d, HalfStep(range, a.bits) * 1.001 + 1e-7);
    }
  }
}

// A negative bit count drops the type on both codecs: listed, without bytes; the rest as before.
TEST(CompareAttributesTest, NegativeBitsDropTheType) {
  CompareOptions options = QuickOptions();
  options.attribute_bits[GA::TEX_COORD] = -1;
  auto result = CompareMesh(*testdata::SkinnedTorus(), "skinned_torus", options);
  ASSERT_TRUE(result.ok()) << result.status().error_msg_string();
  const MeshComparison &m = result.value();
  const AttributeResult *uv = FindAttribute(m, "TEX_COORD");
  ASSERT_NE(uv, nullptr);
  EXPECT_TRUE(uv->dropped);
  for (const int64_t b : uv->bytes) EXPECT_EQ(b, 0);
  ExpectAttributesMeasured(m);
}

// A mesh of positions only: no attribute results, the streams with attributes are the positions-only ones.
TEST(CompareAttributesTest, PositionsOnlyMeshIsAsBefore) {
  const IndexedMesh torus = testdata::Torus(24, 12, 1.0f, 0.35f);
  auto result = CompareMesh(*ToDracoMesh(torus.positions, torus.faces), "torus", QuickOptions());
  ASSERT_TRUE(result.ok()) << result.status().error_msg_string();
  const MeshComparison &m = result.value();
  EXPECT_TRUE(m.attributes.empty());
  EXPECT_EQ(m.attribute_faces.matched_faces, 0u);
  for (const CodecResult &c : m.codecs) {
    EXPECT_EQ(c.bytes_with_attributes, c.bytes);
    EXPECT_EQ(c.attribute_bytes, 0);
    EXPECT_EQ(c.attributes_lossless, c.lossless);
    EXPECT_TRUE(c.lossless);
  }
}

// The matching alone: the same mesh with its faces renumbered and their corners rotated matches face for
// face with no error; faces turned over match as flipped, a face left out is unmatched.
TEST(MeasureAttributeErrorsTest, MatchesRenumberedRotatedFlippedFaces) {
  const auto input = testdata::SphereWithUvSeam();
  std::vector<int> ids;
  for (int i = 0; i < input->num_attributes(); ++i) {
    if (input->attribute(i)->attribute_type() != GA::POSITION) ids.push_back(i);
  }
  ASSERT_FALSE(ids.empty());
  auto grid = ComputeQuantization(*input, 12);
  ASSERT_TRUE(grid.ok());

  draco::Mesh decoded;
  decoded.Copy(*input);
  const uint32_t n = input->num_faces();
  for (uint32_t f = 0; f < n; ++f) {
    const draco::Mesh::Face &face = input->face(draco::FaceIndex(n - 1 - f));
    const int r = static_cast<int>(f % 3);
    draco::Mesh::Face out = {face[r], face[(r + 1) % 3], face[(r + 2) % 3]};
    if (f % 97 == 5) std::swap(out[1], out[2]);  // turned over
    decoded.SetFace(draco::FaceIndex(f), out);
  }
  auto same = MeasureAttributeErrors(*input, decoded, grid.value(), ids);
  ASSERT_TRUE(same.ok()) << same.status().error_msg_string();
  const uint64_t flipped = (n + 91) / 97;  // f = 5, 102, ... below n
  EXPECT_EQ(same.value().faces.matched_faces, n);
  EXPECT_EQ(same.value().faces.flipped_faces, flipped);
  EXPECT_EQ(same.value().faces.unmatched_input_faces, 0u);
  EXPECT_EQ(same.value().faces.unmatched_decoded_faces, 0u);
  ASSERT_EQ(same.value().errors.size(), ids.size());
  for (const AttributeError &e : same.value().errors) {
    EXPECT_EQ(e.max, 0);
    EXPECT_EQ(e.corners, 3u * n);
  }

  decoded.SetNumFaces(n - 1);  // the last face gone
  auto fewer = MeasureAttributeErrors(*input, decoded, grid.value(), ids);
  ASSERT_TRUE(fewer.ok());
  EXPECT_EQ(fewer.value().faces.matched_faces, n - 1);
  EXPECT_EQ(fewer.value().faces.unmatched_input_faces, 1u);
  EXPECT_EQ(fewer.value().faces.unmatched_decoded_faces, 0u);
  for (const AttributeError &e : fewer.value().errors) EXPECT_EQ(e.max, 0);
}

}  // namespace
}  // namespace draco_iwavelet
