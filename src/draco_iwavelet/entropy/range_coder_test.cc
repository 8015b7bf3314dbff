#include "draco_iwavelet/entropy/range_coder.h"

#include <algorithm>
#include <random>

#include "gtest/gtest.h"

namespace draco_iwavelet {
namespace {

// A mix of modelled bits (skewed, fair, constant runs) and direct bits of every width, from one seed.
struct Op {
  int model;  // -1: direct bits
  uint32_t value;
  int count;
};

std::vector<Op> RandomOps(uint32_t seed, size_t n) {
  std::mt19937 rng(seed);
  std::vector<Op> ops;
  for (size_t i = 0; i < n; ++i) {
    const int kind = static_cast<int>(rng() % 10);
    if (kind < 7) {
      const int model = static_cast<int>(rng() % 8);
      // Model m sees ones with probability about m / 8 (0: never, 7: mostly).
      ops.push_back({model, (rng() % 8) < static_cast<uint32_t>(model) ? 1u : 0u, 1});
    } else {
      const int count = 1 + static_cast<int>(rng() % 16);
      const uint32_t value = static_cast<uint32_t>(rng()) & ((1u << count) - 1);
      ops.push_back({-1, value, count});
    }
  }
  return ops;
}

std::vector<uint8_t> EncodeOps(const std::vector<Op> &ops) {
  std::vector<uint8_t> bytes;
  RangeEncoder enc(&bytes);
  BitModel models[8];
  for (const Op &op : ops) {
    if (op.model < 0) {
      enc.EncodeDirectBits(op.value, op.count);
    } else {
      enc.EncodeBit(&models[op.model], static_cast<int>(op.value));
    }
  }
  enc.Finish();
  return bytes;
}

// Decodes ops' shape from bytes; true when every value matches and the decoder ends exactly at the end.
bool DecodeOps(const std::vector<Op> &ops, const uint8_t *data, size_t size) {
  RangeDecoder dec(data, size);
  BitModel models[8];
  bool same = true;
  for (const Op &op : ops) {
    const uint32_t v =
        op.model < 0 ? dec.DecodeDirectBits(op.count) : static_cast<uint32_t>(dec.DecodeBit(&models[op.model]));
    same &= v == op.value;
  }
  return dec.Finish() && same;
}

TEST(RangeCoderTest, RoundTripsModelledAndDirectBits) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const std::vector<Op> ops = RandomOps(seed, seed * 500);
    const std::vector<uint8_t> bytes = EncodeOps(ops);
    EXPECT_TRUE(DecodeOps(ops, bytes.data(), bytes.size())) << "seed " << seed;
    EXPECT_EQ(bytes, EncodeOps(ops)) << "the encoder is deterministic";
  }
}

TEST(RangeCoderTest, AdaptationShiftIsFloorLog2OfCountPlusTwo) {
  for (int n = 0; n <= kAdaptationCountLimit; ++n) {
    int log = 0;
    while ((n + 2) >> (log + 1)) ++log;
    EXPECT_EQ(BitModel::kShift[n], std::min(log, kMaxAdaptationShift)) << n;
  }
}

TEST(RangeCoderTest, ExtremeRunsKeepProbabilitiesInRangeAndCompress) {
  // 200000 zeros then 200000 ones through one model: the probability saturates at both ends without
  // leaving 1..32767, and a long constant run costs far less than a bit each.
  std::vector<uint8_t> bytes;
  RangeEncoder enc(&bytes);
  BitModel model;
  for (int i = 0; i < 400000; ++i) {
    enc.EncodeBit(&model, i >= 200000);
    ASSERT_GE(model.p, 1);
    ASSERT_LT(model.p, kProbabilityOne);
  }
  enc.Finish();
  EXPECT_LT(bytes.size(), 400000u / 8 / 10);
  RangeDecoder dec(bytes.data(), bytes.size());
  BitModel back;
  for (int i = 0; i < 400000; ++i) ASSERT_EQ(dec.DecodeBit(&back), i >= 200000 ? 1 : 0) << i;
  EXPECT_TRUE(dec.Finish());
  // The empty stream: four bytes, nothing more.
  std::vector<uint8_t> empty;
  RangeEncoder none(&empty);
  none.Finish();
  EXPECT_EQ(empty.size(), 4u);
  RangeDecoder empty_dec(empty.data(), empty.size());
  EXPECT_TRUE(empty_dec.Finish());
}

TEST(RangeCoderTest, CarriesPropagateThroughRunsOfFF) {
  // Direct bits of all ones push low towards the top of its window, so that carries run through many
  // pending 0xFF bytes; then a zero, then more ones.
  std::vector<Op> ops;
  for (int i = 0; i < 4000; ++i) ops.push_back({-1, 0xFFFFu, 16});
  ops.push_back({-1, 0, 1});
  for (int i = 0; i < 300; ++i) ops.push_back({7, 1, 1});
  for (int i = 0; i < 4000; ++i) ops.push_back({-1, 0xFFFFu, 16});
  const std::vector<uint8_t> bytes = EncodeOps(ops);
  EXPECT_TRUE(DecodeOps(ops, bytes.data(), bytes.size()));
}

TEST(RangeCoderTest, TruncatedOrLongerStreamsAreDetected) {
  const std::vector<Op> ops = RandomOps(7, 3000);
  const std::vector<uint8_t> bytes = EncodeOps(ops);
  ASSERT_TRUE(DecodeOps(ops, bytes.data(), bytes.size()));
  for (size_t n = 0; n < bytes.size(); ++n) {
    // Each prefix in its own allocation, so that a read past its end would be an ASan error.
    const std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + n);
    EXPECT_FALSE(DecodeOps(ops, prefix.data(), prefix.size())) << "prefix of " << n << " bytes";
  }
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(DecodeOps(ops, longer.data(), longer.size()));
}

}  // namespace
}  // namespace draco_iwavelet
