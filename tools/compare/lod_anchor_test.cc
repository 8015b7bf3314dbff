// iwavelet_compare's anchor (lod_anchor.h) on a generated mesh: meshoptimizer's LODs reach their face
// targets on the input's positions, Draco's streams of them decode, their error grows as they get coarser,
// and the comparison with this codec's prefixes picks the finest level that fits in a LOD's bytes.
#include "tools/compare/lod_anchor.h"

#include <cmath>
#include <set>
#include <vector>

#include "draco/compression/decode.h"
#include "draco_iwavelet/metrics/surface_distance.h"
#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

TEST(LodAnchorTest, LodsReachTheirTargetsDecodeAndErrMoreWhenCoarser) {
  const IndexedMesh mesh = testdata::Blob(40);
  ASSERT_GE(mesh.faces.size(), 64u * 64u);
  const std::set<Position> input(mesh.positions.begin(), mesh.positions.end());
  const LodAnchorOptions options;
  ASSERT_EQ(options.divisors, (std::vector<int>{64, 16, 4}));
  std::vector<double> rms, hausdorff;
  size_t previous_bytes = 0;
  for (const int divisor : options.divisors) {
    SCOPED_TRACE("1/" + std::to_string(divisor));
    auto coded = CodeLod(mesh, divisor, 12, options);
    ASSERT_TRUE(coded.ok()) << coded.status().error_msg_string();
    const CodedLod &c = coded.value();
    EXPECT_EQ(c.lod.divisor, divisor);
    EXPECT_EQ(c.lod.target_faces, mesh.faces.size() / divisor);
    EXPECT_FALSE(c.lod.sloppy);  // a closed manifold: meshopt_simplify gets there alone
    const double faces = static_cast<double>(c.lod.mesh.faces.size());
    EXPECT_LE(faces, 1.5 * c.lod.target_faces);
    EXPECT_GE(faces, c.lod.target_faces / 1.5);
    // The simplified mesh is over the input's own positions, its vertices all used.
    std::vector<bool> used(c.lod.mesh.positions.size(), false);
    for (const Face &f : c.lod.mesh.faces) {
      for (const VertexIndex &v : f) used.at(v.value()) = true;
    }
    for (size_t v = 0; v < used.size(); ++v) {
      EXPECT_TRUE(used[v]) << v;
      EXPECT_EQ(input.count(c.lod.mesh.positions[v]), 1u) << v;
    }
    // Draco's stream decodes, on a decoder of its own too, to the LOD's faces.
    EXPECT_EQ(c.decoded.faces.size(), c.lod.mesh.faces.size());
    draco::DecoderBuffer buffer;
    buffer.Init(c.draco.data(), c.draco.size());
    auto decoded = draco::Decoder().DecodeMeshFromBuffer(&buffer);
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_EQ(decoded.value()->num_faces(), c.lod.mesh.faces.size());
    EXPECT_GT(c.draco.size(), previous_bytes);  // finer LODs cost more
    previous_bytes = c.draco.size();
    auto d = ComputeSurfaceDistance(c.decoded, mesh, {1, 30000, 300000});
    ASSERT_TRUE(d.ok()) << d.status().error_msg_string();
    rms.push_back(std::max(d.value().a_to_b.rms, d.value().b_to_a.rms));
    hausdorff.push_back(d.value().hausdorff);
  }
  // Coarser LODs err more: 1/64 > 1/16 > 1/4.
  EXPECT_GT(rms[0], rms[1]);
  EXPECT_GT(rms[1], rms[2]);
  EXPECT_GT(hausdorff[0], hausdorff[1]);
  EXPECT_GT(hausdorff[1], hausdorff[2]);
  EXPECT_GT(rms[2], 0);
}

// A triangle soup (every face on vertices of its own) leaves meshopt_simplify nothing to collapse without
// opening the surface further: vertex clustering takes over, within 1.5 x of the target too.
TEST(LodAnchorTest, SloppyWhereTheSimplifierStopsShort) {
  const IndexedMesh sphere = testdata::SubdivideUniformly(testdata::Icosahedron(), 4, true);  // 5120 faces
  IndexedMesh soup;
  for (const Face &f : sphere.faces) {
    Face g;
    for (int k = 0; k < 3; ++k) {
      g[k] = VertexIndex(static_cast<uint32_t>(soup.positions.size()));
      soup.positions.push_back(sphere.positions[f[k].value()]);
    }
    soup.faces.push_back(g);
  }
  auto lod = SimplifyLod(soup, 16, LodAnchorOptions());
  ASSERT_TRUE(lod.ok()) << lod.status().error_msg_string();
  EXPECT_TRUE(lod.value().sloppy);
  const double faces = static_cast<double>(lod.value().mesh.faces.size());
  EXPECT_LE(faces, 1.5 * lod.value().target_faces);
  EXPECT_GE(faces, lod.value().target_faces / 1.5);
}

TEST(LodAnchorTest, SmallMeshesGetNoLods) {
  const IndexedMesh small = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);  // 80 faces
  EXPECT_FALSE(SimplifyLod(small, 4, LodAnchorOptions()).ok());
  EXPECT_FALSE(SimplifyLod(IndexedMesh(), 4, LodAnchorOptions()).ok());
}

RdPoint Point(const std::string &codec, int setting, size_t bytes, double rms, double hausdorff) {
  RdPoint p;
  p.codec = codec;
  p.setting = setting;
  p.bytes = bytes;
  p.error.rms = rms;
  p.error.hausdorff = hausdorff;
  return p;
}

// Of the levels whose prefix fits (equal bytes fit) the one of the lowest RMS error (here, as usually, the
// finest), none when the base is larger; Draco's qp points and the order of the list do not matter.
TEST(LodAnchorTest, ComparisonPicksTheFinestPrefixThatFits) {
  const std::vector<RdPoint> points = {
      Point("iwavelet", 2, 400, 0.2, 2.0),  Point("iwavelet", 0, 100, 0.8, 8.0),   Point(kLodCodec, 64, 90, 0.5, 1.0),
      Point("iwavelet", 1, 200, 0.4, 4.0),  Point("draco_cl10", 4, 150, 9.0, 9.0), Point(kLodCodec, 16, 399, 0.1, 1.0),
      Point("iwavelet", 3, 800, 0.05, 0.5), Point(kLodCodec, 4, 800, 0.025, 0.1),  Point(kLodCodec, 2, 5000, 0.0, 0.0),
  };
  const std::vector<LodPrefixComparison> c = CompareLodsWithPrefixes(points);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].lod.setting, 64);
  EXPECT_FALSE(c[0].prefix_fits);  // the base needs 100 bytes
  EXPECT_TRUE(std::isnan(c[0].rms_ratio));
  EXPECT_EQ(c[1].lod.setting, 16);
  ASSERT_TRUE(c[1].prefix_fits);
  EXPECT_EQ(c[1].prefix.setting, 1);  // level 2 needs 400 bytes, one more than the LOD's
  EXPECT_DOUBLE_EQ(c[1].rms_ratio, 4.0);
  EXPECT_DOUBLE_EQ(c[1].hausdorff_ratio, 4.0);
  ASSERT_TRUE(c[2].prefix_fits);
  EXPECT_EQ(c[2].prefix.setting, 3);  // exactly the LOD's bytes
  EXPECT_DOUBLE_EQ(c[2].rms_ratio, 2.0);
  EXPECT_DOUBLE_EQ(c[2].hausdorff_ratio, 5.0);
  ASSERT_TRUE(c[3].prefix_fits);  // the whole stream fits; the LOD's error of 0 gives no ratio
  EXPECT_EQ(c[3].prefix.setting, 3);
  EXPECT_TRUE(std::isnan(c[3].rms_ratio));
  EXPECT_TRUE(std::isnan(c[3].hausdorff_ratio));
}

// Against Draco's qp ladder the same rule: per Draco point, the best prefix within its bytes (a cut at
// exactly its bytes included); the LODs are not compared there.
TEST(LodAnchorTest, LadderComparisonPicksTheBestPrefixWithinEachDracoStream) {
  const std::vector<RdPoint> points = {
      Point("iwavelet", 0, 100, 0.8, 8.0),   Point("iwavelet", 1, 200, 0.4, 4.0), Point("draco_cl10", 4, 90, 9.0, 9.0),
      Point("draco_cl10", 5, 250, 0.5, 1.0), Point(kCutCodec, 1, 250, 0.3, 3.0),  Point(kLodCodec, 16, 300, 0.1, 1.0),
      Point("draco_cl10", 6, 320, 0.2, 0.5),
  };
  const std::vector<LodPrefixComparison> c = ComparePointsWithPrefixes(points, "draco_cl10");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_FALSE(c[0].prefix_fits);  // below the base
  ASSERT_TRUE(c[1].prefix_fits);
  EXPECT_EQ(c[1].prefix.codec, kCutCodec);  // the cut at 250 bytes errs less than level 1
  EXPECT_DOUBLE_EQ(c[1].rms_ratio, 0.6);
  ASSERT_TRUE(c[2].prefix_fits);
  EXPECT_DOUBLE_EQ(c[2].rms_ratio, 1.5);  // still the cut: 0.3 against 0.2
  EXPECT_EQ(CompareLodsWithPrefixes(points).size(), 1u);
}

// The stream cut at a LOD's bytes (kCutCodec) is this codec's prefix where it errs less than the finest
// whole level that fits, and only then; a cut larger than the LOD does not count.
TEST(LodAnchorTest, ComparisonTakesTheCutStreamWhereItErrsLess) {
  RdPoint cut = Point(kCutCodec, 2, 399, 0.15, 3.0);
  cut.partial = true;
  const std::vector<RdPoint> points = {
      Point("iwavelet", 1, 200, 0.4, 4.0),  Point("iwavelet", 2, 400, 0.2, 2.0),
      Point(kLodCodec, 16, 399, 0.1, 1.0),  cut,
      Point(kLodCodec, 4, 800, 0.05, 1.0),  Point(kCutCodec, 3, 800, 0.5, 1.0),
      Point(kCutCodec, 1, 1001, 0.0, 0.0),  Point("iwavelet", 4, 1000, 0.01, 0.1),
      Point(kLodCodec, 2, 1000, 0.02, 1.0), Point(kCutCodec, 4, 1000, 0.03, 1.0),
  };
  const std::vector<LodPrefixComparison> c = CompareLodsWithPrefixes(points);
  ASSERT_EQ(c.size(), 3u);
  ASSERT_TRUE(c[0].prefix_fits);
  EXPECT_EQ(c[0].prefix.codec, kCutCodec);
  EXPECT_TRUE(c[0].prefix.partial);
  EXPECT_DOUBLE_EQ(c[0].rms_ratio, 1.5);
  ASSERT_TRUE(c[1].prefix_fits);
  EXPECT_EQ(c[1].prefix.codec, kCutCodec);  // 0.15 at 399 bytes beats 0.5 at 800 and level 2's 0.2
  EXPECT_DOUBLE_EQ(c[1].rms_ratio, 3.0);
  ASSERT_TRUE(c[2].prefix_fits);
  EXPECT_EQ(c[2].prefix.codec, "iwavelet");  // the whole level 4 (0.01) beats the cut at 1000 (0.03)
  EXPECT_EQ(c[2].prefix.setting, 4);
  EXPECT_DOUBLE_EQ(c[2].rms_ratio, 0.5);
}

// In the comparison: three LOD points (coarsest first, bytes growing), their errors measured, with the
// rate-distortion curves; none for a mesh under the size and none without the curves.
TEST(LodAnchorTest, CompareMeshAddsTheLodPoints) {
  CompareOptions options;
  options.runs = 1;
  options.distance = {1, 2000, 300000};
  options.draco_rd_min_qp = options.draco_rd_max_qp = 12;
  const IndexedMesh blob = testdata::Blob(24);
  auto result = CompareMesh(*ToDracoMesh(blob.positions, blob.faces), "blob", options);
  ASSERT_TRUE(result.ok()) << result.status().error_msg_string();
  std::vector<RdPoint> lods;
  for (const RdPoint &p : result.value().rate_distortion) {
    if (p.codec == kLodCodec) lods.push_back(p);
  }
  ASSERT_EQ(lods.size(), 3u);
  // The stream cut at each LOD's bytes that hold the base, decoded as a loader would.
  size_t cuts = 0;
  for (const RdPoint &p : result.value().rate_distortion) {
    if (p.codec != kCutCodec) continue;
    ++cuts;
    EXPECT_GT(p.error.rms, 0);
    EXPECT_GT(p.faces, 0u);
  }
  EXPECT_GE(cuts, 1u);
  EXPECT_LE(cuts, 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(lods[k].setting, LodAnchorOptions().divisors[k]);
    EXPECT_GT(lods[k].error.rms, 0);
    EXPECT_GE(lods[k].error.hausdorff, lods[k].error.rms);
    if (k > 0) {
      EXPECT_GT(lods[k].bytes, lods[k - 1].bytes);
    }
  }
  EXPECT_EQ(CompareLodsWithPrefixes(result.value().rate_distortion).size(), 3u);

  const IndexedMesh small = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);
  auto small_result = CompareMesh(*ToDracoMesh(small.positions, small.faces), "small", options);
  ASSERT_TRUE(small_result.ok()) << small_result.status().error_msg_string();
  EXPECT_TRUE(CompareLodsWithPrefixes(small_result.value().rate_distortion).empty());
  EXPECT_FALSE(small_result.value().rate_distortion.empty());

  options.rate_distortion = false;
  auto no_rd = CompareMesh(*ToDracoMesh(blob.positions, blob.faces), "blob", options);
  ASSERT_TRUE(no_rd.ok()) << no_rd.status().error_msg_string();
  EXPECT_TRUE(no_rd.value().rate_distortion.empty());
}

}  // namespace
}  // namespace draco_iwavelet
