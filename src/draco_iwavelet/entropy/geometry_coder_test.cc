#include "draco_iwavelet/entropy/geometry_coder.h"

#include <algorithm>
#include <random>
#include <string>

#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

// A coarse mesh (closed, or with a hole), one random subdivision of it, coarse values of `bits` bits
// and details drawn by `detail`.
struct Level {
  CornerTable coarse;
  SubdivisionResult sub;
  std::vector<IntPosition> values;
  std::vector<IntPosition> details;
  std::vector<CornerIndex> parent_corners;
  LevelGeometry View() const {
    return {&coarse, &values, &sub.parents, &parent_corners, &sub.edge_vertex, &sub.mesh, Predictor::kButterfly};
  }
};

template <class Detail>
Level MakeLevel(uint32_t seed, int bits, size_t cut, Detail detail) {
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  const std::vector<Face> faces(m.faces.begin() + cut, m.faces.end());
  Level level;
  level.coarse = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), faces).value();
  level.sub = Subdivide(level.coarse, testdata::RandomSubdivisionCodes(level.coarse, 0.7, seed)).value();
  level.parent_corners = level.sub.parent_corners;
  std::mt19937 rng(seed);
  level.values.resize(level.coarse.num_vertices());
  for (size_t v = 0; v < level.values.size(); ++v) {
    for (int i = 0; i < 3; ++i) {
      level.values[v][i] =
          static_cast<int32_t>(bits == 30 && v % 5 == 0 ? (v % 2 ? (1 << 30) - 1 : 0) : rng() % (uint32_t{1} << bits));
    }
  }
  level.details.resize(level.sub.parents.size());
  for (IntPosition &d : level.details) {
    for (int32_t &x : d) x = detail(rng);
  }
  return level;
}

// rounding: the coder of format 0.4 on (rounding contexts), else that of 0.2 and 0.3.
std::vector<uint8_t> EncodeLevels(const std::vector<Level> &levels, bool rounding) {
  GeometryCoder coder(rounding);
  std::vector<uint8_t> bytes;
  for (const Level &level : levels) {
    std::vector<uint8_t> chunk;
    EXPECT_TRUE(coder.Encode(level.View(), level.details, &chunk).ok());
    bytes.push_back(static_cast<uint8_t>(chunk.size() >> 8));  // test framing: 16-bit size, then the chunk
    bytes.push_back(static_cast<uint8_t>(chunk.size()));
    bytes.insert(bytes.end(), chunk.begin(), chunk.end());
  }
  return bytes;
}

draco::Status DecodeLevels(const std::vector<Level> &levels, const std::vector<uint8_t> &bytes, bool rounding,
                           std::vector<std::vector<IntPosition>> *out) {
  GeometryCoder coder(rounding);
  out->assign(levels.size(), {});
  size_t at = 0;
  for (size_t j = 0; j < levels.size(); ++j) {
    if (bytes.size() - at < 2) return draco::Status(draco::Status::DRACO_ERROR, "framing");
    const size_t n = size_t{bytes[at]} << 8 | bytes[at + 1];
    at += 2;
    if (n > bytes.size() - at) return draco::Status(draco::Status::DRACO_ERROR, "framing");
    // Each chunk in its own allocation, so that a read past its end would be an ASan error.
    const std::vector<uint8_t> chunk(bytes.begin() + at, bytes.begin() + at + n);
    at += n;
    DRACO_RETURN_IF_ERROR(coder.Decode(levels[j].View(), chunk.data(), chunk.size(), &(*out)[j]));
  }
  return draco::OkStatus();
}

void ExpectRoundTrip(const std::vector<Level> &levels) {
  for (const bool rounding : {false, true}) {
    SCOPED_TRACE(rounding ? "rounding contexts" : "without rounding contexts");
    const std::vector<uint8_t> bytes = EncodeLevels(levels, rounding);
    std::vector<std::vector<IntPosition>> back;
    const draco::Status status = DecodeLevels(levels, bytes, rounding, &back);
    ASSERT_TRUE(status.ok()) << status.error_msg_string();
    for (size_t j = 0; j < levels.size(); ++j) EXPECT_EQ(back[j], levels[j].details) << "level " << j;
    EXPECT_EQ(bytes, EncodeLevels(levels, rounding)) << "the encoder is deterministic";
  }
}

TEST(GeometryCoderTest, SmallDetailsRoundTripOverLevelsWithBoundaries) {
  std::vector<Level> levels;
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    levels.push_back(
        MakeLevel(seed, 12, seed % 2 ? 0 : 5, [](std::mt19937 &rng) { return static_cast<int32_t>(rng() % 41) - 20; }));
  }
  ExpectRoundTrip(levels);
}

TEST(GeometryCoderTest, ThirtyBitAndExtremeDetailsRoundTrip) {
  // 30-bit coarse values with details anywhere in 32 bits, the extremes included: the normal-axis
  // residual then needs more than 32 bits, which the coder must take.
  std::vector<Level> levels;
  levels.push_back(MakeLevel(11, 30, 0, [](std::mt19937 &rng) {
    const int kind = static_cast<int>(rng() % 6);
    return kind == 0   ? INT32_MIN
           : kind == 1 ? INT32_MAX
           : kind == 2 ? static_cast<int32_t>(rng() % (1u << 30)) - (1 << 29)
           : kind == 3 ? 0
                       : static_cast<int32_t>(rng());
  }));
  levels.push_back(MakeLevel(12, 30, 3, [](std::mt19937 &rng) { return static_cast<int32_t>(rng()); }));
  ExpectRoundTrip(levels);
}

TEST(GeometryCoderTest, TruncatedAndCorruptChunksFailCleanly) {
  std::vector<Level> levels = {
      MakeLevel(21, 12, 0, [](std::mt19937 &rng) { return static_cast<int32_t>(rng() % 200) - 100; })};
  for (const bool rounding : {false, true}) {
    SCOPED_TRACE(rounding ? "rounding contexts" : "without rounding contexts");
    const std::vector<uint8_t> bytes = EncodeLevels(levels, rounding);
    std::vector<std::vector<IntPosition>> back;
    ASSERT_TRUE(DecodeLevels(levels, bytes, rounding, &back).ok());
    const std::vector<uint8_t> chunk(bytes.begin() + 2, bytes.end());
    for (size_t n = 0; n < chunk.size(); ++n) {
      GeometryCoder fresh(rounding);
      const std::vector<uint8_t> prefix(chunk.begin(), chunk.begin() + n);
      EXPECT_FALSE(fresh.Decode(levels[0].View(), prefix.data(), prefix.size(), &back[0]).ok()) << "prefix of " << n;
    }
    std::vector<uint8_t> longer = chunk;
    longer.push_back(0);
    EXPECT_FALSE(GeometryCoder(rounding).Decode(levels[0].View(), longer.data(), longer.size(), &back[0]).ok());
    // Every byte flipped: an error or other details, never a crash. (A flip in the last bytes of the flush
    // may leave the code inside the final interval, so those may pass unnoticed.)
    int failed = 0;
    for (size_t at = 0; at < chunk.size(); ++at) {
      std::vector<uint8_t> bad = chunk;
      bad[at] ^= 0x5A;
      GeometryCoder fresh(rounding);
      const draco::Status status = fresh.Decode(levels[0].View(), bad.data(), bad.size(), &back[0]);
      failed += !status.ok() || back[0] != levels[0].details;
    }
    EXPECT_GE(failed + 4, static_cast<int>(chunk.size())) << "corruption before the flush changes the result or fails";
    // All 0xFF bytes (the longest unary codes): fails, bounded work.
    const std::vector<uint8_t> ones(chunk.size(), 0xFF);
    EXPECT_FALSE(GeometryCoder(rounding).Decode(levels[0].View(), ones.data(), ones.size(), &back[0]).ok());
    // Tables that do not fit each other are refused, not followed.
    LevelGeometry wrong = levels[0].View();
    const std::vector<CornerIndex> short_corners(3);
    wrong.parent_corners = &short_corners;
    EXPECT_FALSE(GeometryCoder(rounding).Decode(wrong, chunk.data(), chunk.size(), &back[0]).ok());
  }
}

// Every mode a 0.8 chunk can name: each share of the ring, with and without the neighbour prediction.
std::vector<GeometryMode> AllModes() {
  std::vector<GeometryMode> modes;
  for (int eighths = 0; eighths <= GeometryMode::kMaxRingEighths; ++eighths) {
    for (const bool neighbours : {true, false}) modes.push_back({eighths, neighbours});
  }
  return modes;
}

TEST(GeometryCoderTest, EveryLevelModeRoundTripsAfterItsByte) {
  std::vector<Level> levels;
  for (uint32_t seed = 31; seed <= 33; ++seed) {
    levels.push_back(
        MakeLevel(seed, 12, seed % 2 ? 0 : 4, [](std::mt19937 &rng) { return static_cast<int32_t>(rng() % 61) - 30; }));
  }
  const std::vector<GeometryMode> modes = AllModes();
  for (size_t first = 0; first < modes.size(); ++first) {
    // Level j in mode first + j: the models carry over between levels of different modes.
    GeometryCoder encoder(true, true), decoder(true, true);
    for (size_t j = 0; j < levels.size(); ++j) {
      const GeometryMode mode = modes[(first + j) % modes.size()];
      SCOPED_TRACE(testing::Message() << "level " << j << " ring " << mode.ring_eighths << "/8, neighbours "
                                      << mode.neighbours);
      std::vector<uint8_t> chunk;
      ASSERT_TRUE(encoder.Encode(levels[j].View(), levels[j].details, &chunk, mode).ok());
      ASSERT_FALSE(chunk.empty());
      EXPECT_EQ(chunk[0], mode.Byte());
      GeometryMode read;
      ASSERT_TRUE(GeometryMode::FromByte(chunk[0], &read));
      EXPECT_TRUE(read == mode);
      std::vector<IntPosition> back;
      const draco::Status status = decoder.Decode(levels[j].View(), chunk.data(), chunk.size(), &back);
      ASSERT_TRUE(status.ok()) << status.error_msg_string();
      EXPECT_EQ(back, levels[j].details);
    }
  }
}

TEST(GeometryCoderTest, TheDefaultModeIsTheCodeOfEarlierFormats) {
  // 0.8's chunk in the default mode is the chunk of 0.4 to 0.7 after one byte: 7/8 of the ring and the
  // neighbours are what every level of those formats used.
  std::vector<Level> levels = {
      MakeLevel(41, 12, 0, [](std::mt19937 &rng) { return static_cast<int32_t>(rng() % 31) - 15; }),
      MakeLevel(42, 12, 5, [](std::mt19937 &rng) { return static_cast<int32_t>(rng() % 31) - 15; })};
  GeometryCoder before(true), with_modes(true, true);
  for (const Level &level : levels) {
    std::vector<uint8_t> old_chunk, chunk;
    ASSERT_TRUE(before.Encode(level.View(), level.details, &old_chunk).ok());
    ASSERT_TRUE(with_modes.Encode(level.View(), level.details, &chunk).ok());
    ASSERT_EQ(chunk.size(), old_chunk.size() + 1);
    EXPECT_EQ(chunk[0], GeometryMode().Byte());
    EXPECT_TRUE(std::equal(old_chunk.begin(), old_chunk.end(), chunk.begin() + 1));
  }
}

TEST(GeometryCoderTest, NoRingPaysWhereTheDetailsAreZero) {
  // New vertices exactly at the wavelet's prediction (a flat part subdivided at its midpoints): the ring
  // moves every prediction off them, so the modes without it code the level in fewer bytes.
  const Level level = MakeLevel(51, 12, 0, [](std::mt19937 &) { return 0; });
  std::vector<size_t> sizes;
  for (const GeometryMode mode : {GeometryMode{7, true}, GeometryMode{3, true}, GeometryMode{0, false}}) {
    GeometryCoder coder(true, true);
    std::vector<uint8_t> chunk;
    ASSERT_TRUE(coder.Encode(level.View(), level.details, &chunk, mode).ok());
    sizes.push_back(chunk.size());
  }
  EXPECT_LT(sizes[1], sizes[0]);
  EXPECT_LT(sizes[2] * 4, sizes[1]) << "without the ring the zero details cost next to nothing";
}

TEST(GeometryCoderTest, ModesTheFormatCannotCarryAreRefused) {
  const Level level = MakeLevel(61, 12, 0, [](std::mt19937 &rng) { return static_cast<int32_t>(rng() % 9) - 4; });
  std::vector<uint8_t> chunk;
  // Before 0.8 a level has the default mode only.
  EXPECT_FALSE(GeometryCoder(true).Encode(level.View(), level.details, &chunk, {0, true}).ok());
  EXPECT_FALSE(GeometryCoder(true).Encode(level.View(), level.details, &chunk, {7, false}).ok());
  for (const int eighths : {-1, 9, 16}) {
    EXPECT_FALSE(GeometryCoder(true, true).Encode(level.View(), level.details, &chunk, {eighths, true}).ok())
        << eighths;
  }
  EXPECT_TRUE(chunk.empty()) << "nothing written by a refused mode";
}

TEST(GeometryCoderTest, BadModeBytesAndChunksWithoutOneFail) {
  const Level level = MakeLevel(71, 12, 0, [](std::mt19937 &rng) { return static_cast<int32_t>(rng() % 9) - 4; });
  std::vector<uint8_t> chunk;
  ASSERT_TRUE(GeometryCoder(true, true).Encode(level.View(), level.details, &chunk, {3, true}).ok());
  std::vector<IntPosition> back;
  ASSERT_TRUE(GeometryCoder(true, true).Decode(level.View(), chunk.data(), chunk.size(), &back).ok());
  for (const uint8_t byte : {0x09, 0x0f, 0x19, 0x20, 0x40, 0x80, 0xff}) {
    std::vector<uint8_t> bad = chunk;
    bad[0] = byte;
    GeometryMode mode;
    EXPECT_FALSE(GeometryMode::FromByte(byte, &mode)) << int{byte};
    const draco::Status status = GeometryCoder(true, true).Decode(level.View(), bad.data(), bad.size(), &back);
    EXPECT_FALSE(status.ok()) << int{byte};
    EXPECT_NE(status.error_msg_string().find("mode byte"), std::string::npos) << status.error_msg_string();
  }
  EXPECT_FALSE(GeometryCoder(true, true).Decode(level.View(), chunk.data(), 0, &back).ok());
  // A stream cut before the mode byte knows no detail; cut after it, the prefix's details are exact.
  size_t exact = 99;
  ASSERT_TRUE(GeometryCoder(true, true).DecodePrefix(level.View(), chunk.data(), 0, &back, &exact).ok());
  EXPECT_EQ(exact, 0u);
  EXPECT_EQ(back, std::vector<IntPosition>(level.details.size(), IntPosition{0, 0, 0}));
  ASSERT_TRUE(GeometryCoder(true, true).DecodePrefix(level.View(), chunk.data(), chunk.size() / 2, &back, &exact).ok());
  EXPECT_GT(exact, 0u);
  EXPECT_LT(exact, level.details.size());
  for (size_t k = 0; k < exact; ++k) EXPECT_EQ(back[k], level.details[k]) << k;
}

}  // namespace
}  // namespace draco_iwavelet
