// The binarization of a signed integer that the range-coded stages share (the geometry coder, the
// attribute coder): its bit length through a small tree of adaptive models, the bits below the leading
// one, then the sign. Specified in docs/bitstream.md ("Geometry chunk").
#ifndef DRACO_IWAVELET_ENTROPY_VALUE_CODING_H_
#define DRACO_IWAVELET_ENTROPY_VALUE_CODING_H_

#include <cstdint>

#include "draco_iwavelet/entropy/range_coder.h"

namespace draco_iwavelet {

// A coded magnitude has fewer bits than this.
constexpr int kMaxValueBitLength = 40;

inline int BitLength(uint64_t x) {
#if defined(__GNUC__)
  return x == 0 ? 0 : 64 - __builtin_clzll(x);
#else
  int n = 0;
  while (x) {
    ++n;
    x >>= 1;
  }
  return n;
#endif
}

// |x| without a branch (unsigned arithmetic throughout).
inline uint64_t Abs64(int64_t x) {
  const uint64_t u = static_cast<uint64_t>(x), mask = 0 - (u >> 63);
  return (u ^ mask) - mask;
}

// x / 2^s rounded toward zero (sign and magnitude), the same on every platform: how the coders reduce
// differences before they multiply them. Without a branch (the signs are unpredictable): the magnitude
// shifted, then negated back in unsigned arithmetic where x < 0.
inline int64_t ShiftTowardZero(int64_t x, int s) {
  const uint64_t negative = 0 - (static_cast<uint64_t>(x) >> 63);
  return static_cast<int64_t>(((Abs64(x) >> s) ^ negative) - negative);
}

// The models one value is coded with.
struct ValueModels {
  BitModel *tree;       // the bit-length tree's nodes 1..7
  BitModel *zero_one;   // in place of tree[4], the node that tells bit length 0 from 1
  BitModel *extra;      // the unary bins beyond bit length 7
  BitModel *mantissa;   // per bit length, the bit below the leading one
  BitModel *sign_one;   // the sign of magnitude 1; nullptr: a direct bit
  BitModel *sign_more;  // the sign of larger magnitudes; nullptr: a direct bit
};

// One signed value: its magnitude's bit length L (0..39) as S = min(L, 7) in a three-level binary tree
// (most significant bit first, node models tree[1..7]: node 1, then 2 + first bit, then 4 + first two
// bits; node 4 is zero_one), for S = 7 then L - 7 in unary (bin i: "L > 7 + i", models extra[min(i, 7)]);
// for L >= 2 the bit below the leading one with mantissa[L] and the L - 2 bits below it direct in runs of
// at most 16 (the first run the top ((L - 3) mod 16) + 1 bits); then for a nonzero value its sign (1:
// negative, xor flip).
inline void EncodeValue(RangeEncoder *rc, const ValueModels &models, int64_t value, int flip = 0) {
  const uint64_t m = Abs64(value);
  const int len = BitLength(m);
  const int sym = len < 7 ? len : 7;
  int node = 1;
  for (int b = 2; b >= 0; --b) {
    const int bit = (sym >> b) & 1;
    rc->EncodeBit(node == 4 ? models.zero_one : &models.tree[node], bit);
    node = 2 * node + bit;
  }
  if (sym == 7) {
    for (int i = 0; 7 + i <= len; ++i) rc->EncodeBit(&models.extra[i < 7 ? i : 7], 7 + i < len ? 1 : 0);
  }
  if (len >= 2) {
    const int below = len - 2;
    rc->EncodeBit(&models.mantissa[len], static_cast<int>((m >> below) & 1u));
    for (int left = below; left > 0;) {
      const int run = left > 16 ? left - 16 * ((left - 1) / 16) : left;
      left -= run;
      rc->EncodeDirectBits(static_cast<uint32_t>(m >> left) & ((1u << run) - 1), run);
    }
  }
  if (m != 0) {
    BitModel *sign = m == 1 ? models.sign_one : models.sign_more;
    if (sign != nullptr) {
      rc->EncodeBit(sign, (value < 0 ? 1 : 0) ^ flip);
    } else {
      rc->EncodeDirectBit(value < 0 ? 1 : 0);
    }
  }
}

// What EncodeValue wrote; false on a bit length of kMaxBitLength or more (the terminating 0 never came).
inline bool DecodeValue(RangeDecoder *rc, const ValueModels &models, int64_t *out, int flip = 0) {
  int node = 1;
  node = 2 * node + rc->DecodeBit(&models.tree[node]);
  node = 2 * node + rc->DecodeBit(&models.tree[node]);
  node = 2 * node + rc->DecodeBit(node == 4 ? models.zero_one : &models.tree[node]);
  int len = node - 8;
  if (len == 7) {
    for (int i = 0; rc->DecodeBit(&models.extra[i < 7 ? i : 7]); ++i) {
      if (++len == kMaxValueBitLength) return false;
    }
  }
  uint64_t mag = static_cast<uint64_t>(len);  // 0 or 1 when len < 2
  if (len >= 2) {
    const int below = len - 2;
    const uint64_t top = static_cast<uint64_t>(rc->DecodeBit(&models.mantissa[len]));
    uint64_t rest = 0;
    if (below <= 16) {
      if (below > 0) rest = rc->DecodeDirectBits(below);
    } else {
      for (int left = below; left > 0;) {
        const int run = left > 16 ? left - 16 * ((left - 1) / 16) : left;
        left -= run;
        rest = (rest << run) | rc->DecodeDirectBits(run);
      }
    }
    mag = (uint64_t{1} << (len - 1)) | (top << below) | rest;
  }
  BitModel *sign = mag == 1 ? models.sign_one : models.sign_more;
  const int negative = mag == 0 ? 0 : sign != nullptr ? rc->DecodeBit(sign) ^ flip : rc->DecodeDirectBit();
  *out = negative ? -static_cast<int64_t>(mag) : static_cast<int64_t>(mag);
  return true;
}

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_ENTROPY_VALUE_CODING_H_
