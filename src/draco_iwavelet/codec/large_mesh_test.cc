// Large meshes (ctest label "large"): a generated 2M-face gyroid ball round-trips exactly against Draco's
// decode. The corpus's large meshes (dragon_vrip, 871k faces; mc_gyroid_ball, 648k) are in the corpus test of
// codec_test.cc. Times and peak memory are measured by the tools and reported in the notes, not asserted.
#include "draco_iwavelet/codec/decoder.h"
#include "draco_iwavelet/codec/encoder.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "gtest/gtest.h"
#include "testdata/draco_reference.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

TEST(LargeMeshTest, TwoMillionFaceGyroidIsLosslessAgainstDraco) {
  const IndexedMesh generated = testdata::GyroidBall(testdata::kGyroid2mCells, 2.0f);
  ASSERT_GE(generated.faces.size(), 2000000u);
  const std::unique_ptr<draco::Mesh> mesh = ToDracoMesh(generated.positions, generated.faces);
  EncoderOptions options;
  options.quantization_bits = 11;
  EncoderStats stats;
  auto bytes = Encode(*mesh, options, &stats);
  ASSERT_TRUE(bytes.ok()) << bytes.status().error_msg_string();
  EXPECT_EQ(stats.faces, generated.faces.size());
  EXPECT_GT(stats.levels, 10u);
  // Simplified, not left in the base (the encoder stops at the first level that removes less than a fifth
  // of its faces: here 2,468 base faces at qp 11).
  EXPECT_LT(stats.base_faces, generated.faces.size() / 500);
  DecoderOptions decoder_options;
  decoder_options.max_faces = uint64_t{1} << 22;
  auto decoded = Decode(bytes.value().data(), bytes.value().size(), decoder_options);
  ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  auto reference = testdata::DracoRoundTrip(*mesh, 11);
  ASSERT_TRUE(reference.ok()) << reference.status().error_msg_string();
  EXPECT_TRUE(CanonicalTriangles(decoded.value().mesh) == CanonicalTriangles(reference.value()));
}

}  // namespace
}  // namespace draco_iwavelet
