// The public facade (iwavelet.h) as a program uses it: Draco-shaped calls, lossless against Draco's own
// decode, streaming decode of every prefix, Inspect, error kinds, concurrent calls.
#include "draco_iwavelet/iwavelet.h"

#include <fstream>
#include <thread>

#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/io/mesh_io.h"
#include "draco/io/ply_encoder.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "gtest/gtest.h"
#include "testdata/corpus.h"
#include "testdata/draco_reference.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

std::unique_ptr<draco::Mesh> Generated(const IndexedMesh &m) { return ToDracoMesh(m.positions, m.faces); }

std::vector<uint8_t> EncodeOrDie(const draco::Mesh &mesh, int qp) {
  Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, qp);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  EXPECT_TRUE(status.ok()) << status.error_msg_string();
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

std::vector<PositionTriangle> TrianglesOf(const draco::Mesh &mesh) {
  auto indexed = FromDracoMesh(mesh);
  EXPECT_TRUE(indexed.ok());
  return indexed.ok() ? CanonicalTriangles(indexed.value()) : std::vector<PositionTriangle>();
}

TEST(FacadeTest, DracoShapedCallsAreLosslessAgainstDraco) {
  const auto mesh = Generated(testdata::GenusSurface(2, 30));
  for (const int qp : {8, 12, 20}) {
    SCOPED_TRACE("qp " + std::to_string(qp));
    Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, qp);
    encoder.SetSpeedOptions(0, 0);  // cl 10 for the base
    draco::EncoderBuffer buffer;
    ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
    EXPECT_EQ(encoder.last_stats().total_bytes, buffer.size());
    EXPECT_EQ(encoder.last_stats().base_compression_level, 10);
    EXPECT_EQ(encoder.last_stats().faces, mesh->num_faces());
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&in);
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_EQ(in.remaining_size(), 0);  // the buffer is consumed, as Draco's decoder leaves it
    const draco::Mesh &m = *decoded.value();
    ASSERT_NE(m.GetNamedAttribute(draco::GeometryAttribute::POSITION), nullptr);
    auto reference = testdata::DracoRoundTrip(*mesh, qp);
    ASSERT_TRUE(reference.ok());
    EXPECT_TRUE(TrianglesOf(m) == CanonicalTriangles(reference.value()));
    // Draco's own writers take the decoded mesh.
    draco::EncoderBuffer ply;
    EXPECT_TRUE(draco::PlyEncoder().EncodeToBuffer(m, &ply));
  }
}

TEST(FacadeTest, OptionsOutOfRangeAreRefusedByName) {
  const auto mesh = Generated(testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true));
  draco::EncoderBuffer buffer;
  Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 31);
  draco::Status s = encoder.EncodeMeshToBuffer(*mesh, &buffer);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error_msg_string().find("quantization"), std::string::npos);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 11);
  encoder.SetThreads(0);
  s = encoder.EncodeMeshToBuffer(*mesh, &buffer);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error_msg_string().find("threads"), std::string::npos);
  encoder.SetThreads(1);
  encoder.SetSpeedOptions(-1, 0);  // cl 11
  s = encoder.EncodeMeshToBuffer(*mesh, &buffer);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error_msg_string().find("compression level"), std::string::npos);
  EXPECT_EQ(buffer.size(), 0u);  // nothing half written
}

TEST(FacadeTest, InspectGivesEveryLevelsByteRange) {
  const auto mesh = Generated(testdata::GenusSurface(3, 40));
  Encoder encoder;
  draco::EncoderBuffer buffer;
  ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
  const EncodeStats &stats = encoder.last_stats();
  const uint8_t *data = reinterpret_cast<const uint8_t *>(buffer.data());
  auto info = Inspect(data, buffer.size());
  ASSERT_TRUE(info.ok()) << info.status().error_msg_string();
  EXPECT_EQ(info.value().version_minor, kFormatVersionMinor);
  EXPECT_TRUE(info.value().checksums);
  EXPECT_EQ(info.value().num_faces, mesh->num_faces());
  EXPECT_EQ(info.value().num_levels, stats.levels);
  ASSERT_GE(stats.levels, 4u);
  ASSERT_EQ(info.value().levels.size(), stats.levels);
  ASSERT_EQ(stats.level_end_bytes.size(), stats.levels + 1);
  EXPECT_EQ(info.value().base_end, stats.level_end_bytes[0]);
  for (size_t j = 0; j < info.value().levels.size(); ++j) {
    EXPECT_EQ(info.value().levels[j].begin, stats.level_end_bytes[j]);
    EXPECT_EQ(info.value().levels[j].end, stats.level_end_bytes[j + 1]);
  }
  EXPECT_EQ(info.value().trailing_bytes, 0u);
  // One byte short of the base: truncated, and last_info says where the base ends (its checksum included).
  Decoder decoder;
  EXPECT_FALSE(decoder.DecodePrefix(data, info.value().base_end - 1).ok());
  EXPECT_EQ(decoder.last_info().error, StreamError::kTruncated);
  EXPECT_EQ(decoder.last_info().next_level_end, info.value().base_end);
  // From a prefix that holds only the header: nothing whole yet, and no error.
  auto header_only = Inspect(data, info.value().header_bytes);
  ASSERT_TRUE(header_only.ok());
  EXPECT_FALSE(header_only.value().base_complete);
  StreamError error;
  EXPECT_FALSE(Inspect(data, 5, &error).ok());
  EXPECT_EQ(error, StreamError::kTruncated);
}

// Faces turned round (0.9 on): Inspect says so and how long their chunk is, apart from the levels' parts.
TEST(FacadeTest, InspectSaysWhereFacesWereTurned) {
  IndexedMesh m = testdata::GenusSurface(3, 24);
  for (size_t f = 0; f < m.faces.size(); f += 3) std::swap(m.faces[f][1], m.faces[f][2]);
  for (const bool turned : {false, true}) {
    SCOPED_TRACE(turned ? "every third face turned" : "as generated");
    const auto mesh = Generated(turned ? m : testdata::GenusSurface(3, 24));
    Encoder encoder;
    draco::EncoderBuffer buffer;
    ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
    EXPECT_EQ(encoder.last_stats().reversed_faces, turned ? (m.faces.size() + 2) / 3 : 0u);
    auto info = Inspect(reinterpret_cast<const uint8_t *>(buffer.data()), buffer.size());
    ASSERT_TRUE(info.ok());
    EXPECT_EQ(info.value().reversed_faces, turned);
    EXPECT_EQ(info.value().reversed_faces_bytes > 0, turned);
    EXPECT_EQ(info.value().reversed_faces_bytes, encoder.last_stats().reversed_faces_bytes);
    ASSERT_FALSE(info.value().levels.empty());
    const LevelRange &last = info.value().levels.back();
    EXPECT_EQ(last.attribute_bytes, 0u);  // the chunk is not an attribute's
    EXPECT_GT(last.end - last.begin, last.connectivity_bytes + last.geometry_bytes + info.value().reversed_faces_bytes);
  }
}

TEST(FacadeTest, CallsOnDifferentMeshesRunConcurrently) {
  const auto a = Generated(testdata::GenusSurface(2, 30));
  const auto b = Generated(testdata::Torus(40, 20, 1.0f, 0.3f));
  const std::vector<uint8_t> alone_a = EncodeOrDie(*a, 12), alone_b = EncodeOrDie(*b, 12);
  std::vector<uint8_t> together_a, together_b;
  bool decoded_a = false, decoded_b = false;
  const auto run = [](const draco::Mesh &mesh, std::vector<uint8_t> *bytes, bool *decoded) {
    *bytes = EncodeOrDie(mesh, 12);
    *decoded = Decoder().Decode(bytes->data(), bytes->size()).ok();
  };
  std::thread ta(run, std::cref(*a), &together_a, &decoded_a), tb(run, std::cref(*b), &together_b, &decoded_b);
  ta.join();
  tb.join();
  EXPECT_EQ(together_a, alone_a);
  EXPECT_EQ(together_b, alone_b);
  EXPECT_TRUE(decoded_a && decoded_b);
}

// Every prefix of a stream, from 0 bytes to all of it, decodes to the last level it holds whole (equal to
// that level decoded from the whole stream), or fails as truncated when it holds not even the base.
void ExpectEveryPrefixDecodes(const std::vector<uint8_t> &bytes) {
  auto info = Inspect(bytes.data(), bytes.size());
  ASSERT_TRUE(info.ok());
  const int num_levels = static_cast<int>(info.value().num_levels);
  std::vector<size_t> level_end = {info.value().base_end};
  for (const LevelRange &l : info.value().levels) level_end.push_back(l.end);
  ASSERT_EQ(level_end.back(), bytes.size());
  std::vector<std::vector<PositionTriangle>> levels;
  std::vector<uint32_t> level_points;
  for (int k = 0; k <= num_levels; ++k) {
    Decoder decoder;
    decoder.SetMaxLevel(k);
    auto decoded = decoder.Decode(bytes.data(), bytes.size());
    ASSERT_TRUE(decoded.ok());
    levels.push_back(TrianglesOf(*decoded.value()));
    level_points.push_back(decoded.value()->num_points());
  }
  int expected = -1;
  size_t partial_prefixes = 0;
  const size_t stride = bytes.size() / 400 + 1;
  DecodeOptions whole_levels;
  whole_levels.partial_level = false;
  for (size_t n = 0; n <= bytes.size(); ++n) {
    while (expected < num_levels && level_end[expected + 1] <= n) ++expected;
    const std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + n);  // its own allocation
    Decoder decoder;
    decoder.SetOptions(whole_levels);
    auto decoded = decoder.DecodePrefix(prefix.data(), prefix.size());
    // By default the same prefix also gives the level it cuts short (positions-only streams), with the
    // faces of that level, or else the same level (checked on about 400 prefixes a stream: a level cut
    // short is decoded whole).
    if (n % stride == 0) {
      Decoder streaming;
      auto best = streaming.DecodePrefix(prefix.data(), prefix.size());
      ASSERT_EQ(best.ok(), decoded.ok()) << n << " bytes";
      const DecodeInfo &got = streaming.last_info();
      if (best.ok() && got.partial) {
        ASSERT_LT(expected, num_levels) << n << " bytes";
        ASSERT_EQ(got.level, expected + 1) << n << " bytes";
        ASSERT_EQ(best.value()->num_faces(), levels[expected + 1].size()) << n << " bytes";
        ASSERT_LE(got.partial_exact, got.partial_vertices) << n << " bytes";
        ++partial_prefixes;
      } else if (best.ok()) {
        ASSERT_EQ(got.level, expected) << n << " bytes";
      }
    }
    if (expected < 0) {
      ASSERT_FALSE(decoded.ok()) << n << " bytes";
      ASSERT_EQ(decoder.last_info().error, StreamError::kTruncated) << n << " bytes";
      // Where the base ends, once its size fields are there (0 before).
      if (decoder.last_info().next_level_end != 0) {
        ASSERT_EQ(decoder.last_info().next_level_end, level_end[0]) << n;
      }
      continue;
    }
    ASSERT_TRUE(decoded.ok()) << n << " bytes: " << decoded.status().error_msg_string();
    ASSERT_EQ(decoder.last_info().level, expected) << n << " bytes";
    ASSERT_EQ(decoder.last_info().bytes_used, level_end[expected]);
    if (expected < num_levels && decoder.last_info().next_level_end != 0) {
      ASSERT_EQ(decoder.last_info().next_level_end, level_end[expected + 1]) << n << " bytes";
    }
    // Every prefix gives the level's size; its triangles (the expensive comparison) are compared once,
    // at the level's first prefix.
    ASSERT_EQ(decoded.value()->num_faces(), levels[expected].size()) << n << " bytes";
    ASSERT_EQ(decoded.value()->num_points(), level_points[expected]) << n << " bytes";
    if (n == level_end[expected]) {
      ASSERT_TRUE(TrianglesOf(*decoded.value()) == levels[expected]) << n;
    }
  }
  // Streams of positions alone cut inside a level decode that level by default.
  auto inspected = Inspect(bytes.data(), bytes.size());
  ASSERT_TRUE(inspected.ok());
  if (num_levels > 0 && inspected.value().attributes.empty()) {
    EXPECT_GT(partial_prefixes, 0u);
    // Damage in the level a prefix cuts short never costs the whole levels before it: wherever the whole
    // levels decode, so does the default, the level cut short or (where that fails) the last whole one.
    // (Damage to the frame's own size fields is refused by both.)
    const size_t begin = level_end[num_levels - 1], n = std::min(bytes.size() - 1, begin + 48);
    int fell_back = 0;
    for (size_t at = begin; at < n; ++at) {
      std::vector<uint8_t> damaged(bytes.begin(), bytes.begin() + n);
      damaged[at] ^= 0xA5;
      Decoder whole_only;
      whole_only.SetOptions(whole_levels);
      const bool whole_ok = whole_only.DecodePrefix(damaged.data(), damaged.size()).ok();
      Decoder streaming;
      auto best = streaming.DecodePrefix(damaged.data(), damaged.size());
      ASSERT_EQ(best.ok(), whole_ok) << "byte " << at << ": " << best.status().error_msg_string();
      if (!best.ok()) continue;
      ASSERT_GE(streaming.last_info().level, num_levels - 1) << "byte " << at;
      if (!streaming.last_info().partial) {
        ++fell_back;
        EXPECT_EQ(best.value()->num_faces(), levels[num_levels - 1].size()) << "byte " << at;
      }
    }
    EXPECT_GT(fell_back, 0) << "some damage fails the level cut short";
  }
  // A stream cut inside a level is a coarser mesh for DecodePrefix, an error for Decode.
  if (num_levels > 0) {
    Decoder decoder;
    EXPECT_FALSE(decoder.Decode(bytes.data(), bytes.size() - 1).ok());
    EXPECT_EQ(decoder.last_info().error, StreamError::kTruncated);
    // Corruption inside a level the prefix holds whole stays an error.
    std::vector<uint8_t> damaged(bytes.begin(), bytes.begin() + level_end[1]);
    damaged[level_end[1] - 6] ^= 0x10;
    EXPECT_FALSE(decoder.DecodePrefix(damaged.data(), damaged.size()).ok());
    EXPECT_EQ(decoder.last_info().error, StreamError::kCorrupt);
  }
}

TEST(FacadeTest, EveryPrefixOfGeneratedStreamsDecodes) {
  for (const int qp : {11, 20}) {  // 20: the base carries a low-bits chunk
    SCOPED_TRACE("qp " + std::to_string(qp));
    ExpectEveryPrefixDecodes(EncodeOrDie(*Generated(testdata::GenusSurface(2, 16)), qp));
  }
}

class CorpusPrefixTest : public ::testing::TestWithParam<const char *> {};

TEST_P(CorpusPrefixTest, EveryPrefixDecodesToTheLastWholeLevel) {
  const std::string path = testdata::CorpusDir() + "/" + GetParam();
  if (!std::ifstream(path).good()) GTEST_SKIP() << path << " not found";
  auto mesh = draco::ReadMeshFromFile(path);
  ASSERT_TRUE(mesh.ok());
  ExpectEveryPrefixDecodes(EncodeOrDie(*mesh.value(), 12));
}

// Five corpus meshes of 3k to 6k faces and 8 to 11 levels (streams of 4.6 to 8.8 KB).
INSTANTIATE_TEST_SUITE_P(FiveMeshes, CorpusPrefixTest,
                         ::testing::Values("mushroom.ply", "blobby_3cc.ply", "blobby.ply", "elephant.ply",
                                           "knot1.ply"));

}  // namespace
}  // namespace draco_iwavelet
