// The connectivity stage's context models: the contexts and models of its flags, the key lists of swap
// rounds, and the sections they are coded in, shared by its encoding half (codec/connectivity_encoder.cc)
// and its decoding half (codec/connectivity_decoder.cc), so that the two cannot disagree. The interface of
// the stage is codec/codec_shared.h; the format is docs/bitstream.md, "Connectivity chunk".
#ifndef DRACO_IWAVELET_ENTROPY_CONNECTIVITY_MODELS_H_
#define DRACO_IWAVELET_ENTROPY_CONNECTIVITY_MODELS_H_

#include <algorithm>
#include <optional>
#include <string>

#include "draco/compression/bit_coders/direct_bit_decoder.h"
#include "draco/compression/bit_coders/direct_bit_encoder.h"
#include "draco/compression/bit_coders/rans_bit_decoder.h"
#include "draco/compression/bit_coders/rans_bit_encoder.h"
#include "draco/compression/entropy/symbol_decoding.h"
#include "draco/compression/entropy/symbol_encoding.h"
#include "draco/core/bit_utils.h"
#include "draco/core/varint_decoding.h"
#include "draco/core/varint_encoding.h"
#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/entropy/range_coder.h"
#include "draco_iwavelet/entropy/value_coding.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/hierarchy/subdivision_cases.h"
#include "draco_iwavelet/wavelet/lifting.h"

namespace draco_iwavelet {
namespace connectivity_internal {

inline draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// The edges whose split flags are coded: every edge, or only the interior ones before 0.2, in
// ForEachEdge's order; listed first (CanonicalEdgeCorners), so that the loop over them, which decodes a
// flag each, has no branch. fn(face, edge, corner opposite it).
template <class Fn>
inline void ForEachSplitFlagEdge(const FormatFeatures &features, const CornerTable &m, Fn fn) {
  std::vector<CornerIndex> edges;
  CanonicalEdgeCorners(m, features.split_boundary_edges, &edges);
  for (const CornerIndex &c : edges) fn(c.value() / 3, EdgeOppositeCorner(c), c);
}

// The sorted keys 3 f + i of a round's edges (edge i of face f) from the corners they are swapped at,
// each in the lower of its edge's two faces (UndoSwapRound picks that one).
inline void KeysOfCorners(const std::vector<CornerIndex> &corners, std::vector<uint32_t> *keys) {
  keys->clear();
  for (const CornerIndex &c : corners) keys->push_back(c.value() / 3 * 3 + EdgeOppositeCorner(c));
  std::sort(keys->begin(), keys->end());
}

// The corner of the key 3 f + i (KeysOfCorners): the one opposite edge i of face f.
inline CornerIndex CornerOfKey(uint32_t key) { return CornerIndex(key - key % 3 + (key % 3 + 2) % 3); }

inline void EncodeSortedKeys(const std::vector<uint32_t> &keys, draco::EncoderBuffer *out) {
  draco::EncodeVarint<uint32_t>(static_cast<uint32_t>(keys.size()), out);
  if (keys.empty()) return;
  const uint64_t span = uint64_t{keys.back()} + 1;
  int b = 0;
  while (b < 31 && (uint64_t{2} << b) * keys.size() <= span) ++b;
  out->Encode(static_cast<uint8_t>(b));
  draco::DirectBitEncoder bits;
  bits.StartEncoding();
  int64_t previous = -1;
  for (const uint32_t key : keys) {
    const uint64_t gap = static_cast<uint64_t>(int64_t{key} - previous - 1);
    for (uint64_t q = gap >> b; q > 0; --q) bits.EncodeBit(true);
    bits.EncodeBit(false);
    if (b > 0) bits.EncodeLeastSignificantBits32(b, static_cast<uint32_t>(gap & ((uint64_t{1} << b) - 1)));
    previous = key;
  }
  bits.EndEncoding(out);
}

inline draco::Status DecodeSortedKeys(uint32_t key_limit, draco::DecoderBuffer *in, std::vector<uint32_t> *keys) {
  keys->clear();
  uint32_t n = 0;
  if (!draco::DecodeVarint<uint32_t>(&n, in)) return Error("swap list: truncated");
  if (n > key_limit) return Error("swap list: more entries than edges");
  if (n == 0) return draco::OkStatus();
  uint8_t b;
  if (!in->Decode(&b) || b > 31) return Error("swap list: bad Rice parameter");
  draco::DirectBitDecoder bits;
  if (!bits.StartDecoding(in)) return Error("swap list: truncated");
  int64_t previous = -1;
  keys->reserve(n);
  for (uint32_t k = 0; k < n; ++k) {
    uint64_t q = 0;
    while (bits.DecodeNextBit()) {
      if (++q > key_limit) return Error("swap list: corrupt gap");
    }
    uint32_t low = 0;
    if (b > 0 && !bits.DecodeLeastSignificantBits32(b, &low)) return Error("swap list: truncated");
    const int64_t key = previous + 1 + static_cast<int64_t>((q << b) | low);
    if (key >= key_limit) return Error("swap list: key out of range");
    keys->push_back(static_cast<uint32_t>(key));
    previous = key;
  }
  return draco::OkStatus();
}

// The context of an edge's split flag: how many of the other edges of its two faces (its only face on a
// boundary), coded before it, are split (0, 1, 2 or more). Subdivision splits edges in clusters (4:1
// regions), so this predicts well. It also keeps which of them are known unsplit (0.8's contexts).
constexpr int kSplitContexts = 3;
class SplitContext {
 public:
  explicit SplitContext(const CornerTable &coarse) : coarse_(coarse), edges_(coarse.num_faces(), 0) {}
  int Of(uint32_t f, int i, CornerIndex c) const {
    const int n = SplitNeighbours(f, i, c);
    return n < kSplitContexts ? n : kSplitContexts - 1;
  }
  // The other edges of the edge's one or two faces known to be split so far, 0..4.
  int SplitNeighbours(uint32_t f, int i, CornerIndex c) const {
    int split, unsplit;
    Neighbours(f, i, c, &split, &unsplit);
    return split;
  }
  // The other edges of the edge's faces coded so far and not split, 0..4.
  int UnsplitNeighbours(uint32_t f, int i, CornerIndex c) const {
    int split, unsplit;
    Neighbours(f, i, c, &split, &unsplit);
    return unsplit;
  }
  // Both at once: *split = SplitNeighbours, *unsplit = UnsplitNeighbours.
  void Neighbours(uint32_t f, int i, CornerIndex c, int *split, int *unsplit) const {
    unsigned m = edges_[f] & ~(0x9u << i);
    const CornerIndex o = coarse_.Opposite(c);
    unsigned n = 0;
    if (o != kInvalidCornerIndex) n = edges_[o.value() / 3] & ~(0x9u << EdgeOppositeCorner(o));
    *split = Count(m & 7u) + Count(n & 7u);
    *unsplit = Count(m >> 3 & ~m) + Count(n >> 3 & ~n);
  }
  // Without branches (the flags are unpredictable): a boundary edge's other side is its own face again.
  void Record(uint32_t f, int i, CornerIndex c, bool split) {
    const unsigned bits = 8u | (split ? 1u : 0u);
    edges_[f] |= static_cast<uint8_t>(bits << i);
    const CornerIndex o = coarse_.Opposite(c);
    const bool interior = o != kInvalidCornerIndex;
    edges_[interior ? o.value() / 3 : f] |= static_cast<uint8_t>(bits << (interior ? EdgeOppositeCorner(o) : i));
  }
  // The split edges of face f known so far (bit i: edge e_i), as a subdivision case's split mask.
  uint8_t SplitEdges(uint32_t f) const { return edges_[f] & 7u; }

 private:
  static int Count(unsigned m) { return (m & 1u) + (m >> 1 & 1u) + (m >> 2 & 1u); }
  const CornerTable &coarse_;
  // Per face, bit i: edge i known split so far; bit 3 + i: edge i coded so far.
  std::vector<uint8_t> edges_;
};

// --- Geometric contexts (0.2 on) ---

// |a - b|^2 in unsigned 64-bit arithmetic: exact for Draco's quantized range [0, 2^30), and defined
// (wrapping) whatever a hostile stream puts in the values.
inline uint64_t SquaredLength(const IntPosition &a, const IntPosition &b) {
  uint64_t sum = 0;
  for (int i = 0; i < 3; ++i) {
    const uint64_t d = static_cast<uint64_t>(int64_t{a[i]} - int64_t{b[i]});
    sum += d * d;  // modulo 2^64: exact below 2^62, and the same on every platform whatever the values
  }
  return sum;
}

// The length class of the coarse edge opposite corner c, by its squared length l against the longest m of
// the other edges of its one or two faces: 3 when l >= m, 2 when l >= m / 2, 1 when l >= m / 4, else 0.
// Long edges are the ones the inverse subdivision found split (bunny_closed: 52 % of the longest edges
// are split, 6 % of the shortest class).
constexpr int kLengthClasses = 4;
constexpr int kSplitNeighbourContexts = 5;  // 0..4 split edges known nearby
// The class from the edge's squared length and the longest of the others' (EdgeClasses computes both).
inline int LengthClassOf(uint64_t length, uint64_t longest) {
  // 3, 2, 1 or 0 as a sum (no branches: the classes are unpredictable); longest - length only when positive.
  const int at_least = length >= longest ? 1 : 0;
  const int half = at_least | (length >= longest - length ? 1 : 0);  // at least half as long
  const int quarter = half | (length >= (longest >> 2) ? 1 : 0);     // at least a quarter
  return at_least + half + quarter;
}

// The angles opposite an edge a-b: x's in its first face and y's in its second (when interior), as D =
// u.w and N = |u|^2 |w|^2 of u, w the vectors from the corner to a and b. The four vectors are first shifted
// toward zero alike by max(0, bitlength(largest |component|) - 15), so |u|^2 < 2^31.6, N and D^2 (at most
// N) below 2^63.2, and |u x w|^2 = N - D^2 exactly. At Draco's usual quantizations (up to 15 bits) nothing
// is shifted.
struct AngleTerms {
  int64_t dot;
  uint64_t norms;
};
inline AngleTerms AngleTermsOf(const int64_t u[3], const int64_t w[3]) {
  const int64_t uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  return {u[0] * w[0] + u[1] * w[1] + u[2] * w[2], static_cast<uint64_t>(uu) * static_cast<uint64_t>(ww)};
}

// The angle class of an edge (0.9 on) from the angles p and q opposite it in its two faces (q = 0 degrees,
// D = N = 1, for a boundary edge): 2 when p + q >= 180 degrees (the edge is not locally Delaunay; also
// for degenerate faces), 0 when both are below 60 degrees, else 1. In integers, with X = |u x w|: p + q
// >= 180 when sin(p + q) = (X_p D_q + D_p X_q) / sqrt(N_p N_q) is at most 0: always when both D < 0; when
// both D >= 0 only if both products are 0; else, with D_p >= 0 > D_q, when D_p^2 X_q^2 <= D_q^2 X_p^2 (in
// 128 bits: GCC's and Clang's unsigned __int128), and the other way round; below 60 degrees when D > 0
// and D^2 > floor(N / 4). Every decision a select: the classes are unpredictable. A split coarse edge had
// a vertex on it that the merge removed, which leaves the faces about it flattened toward it.
constexpr int kAngleClasses = 3;
inline int AngleClassOf(const AngleTerms &p, const AngleTerms &q) {
  const uint64_t dp = Abs64(p.dot), dq = Abs64(q.dot);
  const uint64_t dp2 = dp * dp, dq2 = dq * dq, xp2 = p.norms - dp2, xq2 = q.norms - dq2;
  const int p_obtuse = p.dot < 0 ? 1 : 0, q_obtuse = q.dot < 0 ? 1 : 0;
  __extension__ typedef unsigned __int128 U128;  // GCC and Clang
  const U128 pq = static_cast<U128>(dp2) * xq2, qp = static_cast<U128>(dq2) * xp2;
  // Both at most right angles: 180 only when sin(p + q)'s two terms are both 0.
  const int right = ((xp2 == 0) | (dq == 0)) & ((dp == 0) | (xq2 == 0));
  const int straight = (p_obtuse & q_obtuse) | ((p_obtuse ^ 1) & (q_obtuse ^ 1) & right) |
                       (p_obtuse & (q_obtuse ^ 1) & (qp <= pq)) | (q_obtuse & (p_obtuse ^ 1) & (pq <= qp));
  const int acute = (p.dot > 0) & (dp2 > (p.norms >> 2)) & (q.dot > 0) & (dq2 > (q.norms >> 2));
  return straight ? 2 : 1 - acute;
}
// The same of the edge from a to b with x and (when interior) y opposite it: the terms of the vectors
// a - x, b - x (and b - y, a - y), all four shifted alike as AngleTerms says.
inline int AngleClass(const IntPosition &a, const IntPosition &b, const IntPosition &x, const IntPosition *y) {
  const IntPosition &z = y != nullptr ? *y : x;
  int64_t v[4][3];
  uint64_t big = 0;
  for (int i = 0; i < 3; ++i) {
    v[0][i] = int64_t{a[i]} - x[i];
    v[1][i] = int64_t{b[i]} - x[i];
    v[2][i] = int64_t{b[i]} - z[i];
    v[3][i] = int64_t{a[i]} - z[i];
    big |= Abs64(v[0][i]) | Abs64(v[1][i]) | Abs64(v[2][i]) | Abs64(v[3][i]);
  }
  const int s = std::max(0, draco_iwavelet::BitLength(big) - 15);
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 3; ++i) v[k][i] = ShiftTowardZero(v[k][i], s);
  }
  return AngleClassOf(AngleTermsOf(v[0], v[1]), y != nullptr ? AngleTermsOf(v[2], v[3]) : AngleTerms{1, 1});
}

// How a level's angle classes are computed: not at all (before 0.9); from the squared lengths of the
// edge and the sides about it, where every difference of the level's values is below 2^15 in magnitude
// (all values within [-2^14, 2^14): every quantization up to 14 bits; AngleClass then shifts nothing, and
// D = (|a - x|^2 + |b - x|^2 - |a - b|^2) / 2 and N = |a - x|^2 |b - x|^2 are its terms exactly); or as
// AngleClass computes them. The class is the same either way; the lengths save the dot products.
enum class AngleMode : uint8_t { kOff, kFromLengths, kFromVectors };
inline AngleMode AngleModeOf(bool angle_contexts, const std::vector<IntPosition> &values, size_t count) {
  if (!angle_contexts) return AngleMode::kOff;
  int32_t low = 0, high = 0;
  for (size_t k = 0; k < count; ++k) {
    for (int i = 0; i < 3; ++i) {
      low = std::min(low, values[k][i]);
      high = std::max(high, values[k][i]);
    }
  }
  return low >= -(1 << 14) && high < (1 << 14) ? AngleMode::kFromLengths : AngleMode::kFromVectors;
}
// AngleClass(a, b, x, y) given l = |a - b|^2, n0 = |a - x|^2, n1 = |b - x|^2, n2 = |b - y|^2, n3 = |a - y|^2
// (y = x on a boundary), in a mode other than kOff.
inline int EdgeAngleClass(AngleMode mode, const IntPosition &a, const IntPosition &b, const IntPosition &x,
                          const IntPosition *y, uint64_t l, uint64_t n0, uint64_t n1, uint64_t n2, uint64_t n3) {
  if (mode == AngleMode::kFromVectors) return AngleClass(a, b, x, y);
  // Each below 2^31.6, and n0 + n1 - l = 2 (a - x).(b - x): D without rounding.
  const AngleTerms p{(static_cast<int64_t>(n0 + n1) - static_cast<int64_t>(l)) / 2, n0 * n1};
  const AngleTerms q{(static_cast<int64_t>(n2 + n3) - static_cast<int64_t>(l)) / 2, n2 * n3};
  return AngleClassOf(p, y != nullptr ? q : AngleTerms{1, 1});
}
// Both classes of the edge from a to b with x and (when interior) y opposite it: LengthClassOf(a, b, x,
// y), and AngleClass(a, b, x, y) (0 with kOff), sharing the squared lengths.
inline void EdgeClasses(const IntPosition &a, const IntPosition &b, const IntPosition &x, const IntPosition *y,
                        AngleMode mode, int *length_class, int *angle_class) {
  const IntPosition &z = y != nullptr ? *y : x;
  const uint64_t l = SquaredLength(a, b), n0 = SquaredLength(a, x), n1 = SquaredLength(b, x);
  const uint64_t n2 = SquaredLength(b, z), n3 = SquaredLength(a, z);
  *length_class = LengthClassOf(l, std::max(std::max(n0, n1), std::max(n2, n3)));
  *angle_class = mode == AngleMode::kOff ? 0 : EdgeAngleClass(mode, a, b, x, y, l, n0, n1, n2, n3);
}

// A level's (or a swap round's) `count` models in *models: those the level (round) before left where the
// format carries them over (0.9 on: CodeModels, SwapModels), else fresh ones.
inline void PrepareModels(const FormatFeatures &features, size_t count, std::vector<BitModel> *models) {
  if (!features.carried_flag_models || models->size() != count) models->assign(count, BitModel());
}

// The model of the diagonal flag of a 3:1 face f whose edge e_k is unsplit (0.8 on; one model before):
// which of the quad's two diagonals, v_k-w (flag 0) or v_{k+1}-u (flag 1) with w and u the midpoints of
// the split edges e_{k+1} and e_{k+2} (hierarchy/subdivision_cases.h), is the shorter by the coarse
// positions: class 0 when 3/2 |v_k - w|^2 < |v_{k+1} - u|^2, 2 when the other way round, else 1. In
// integers, from the doubled vectors 2 v_k - v_{k+1} - v_{k+2} and 2 v_{k+1} - v_{k+2} - v_k, both shifted
// toward zero by max(0, bitlength(OR of their six |components|) - 29). The merge keeps the shorter
// diagonal more often: measured on the corpus at qp 12, connectivity -1.1 % (with the angle contexts
// below, since dropped; with the unsplit-neighbour bit, from 0.7's 489,318 bytes to 483,927).
constexpr int kDiagonalClasses = 3;
inline int DiagonalClass(const CornerTable &m, const std::vector<IntPosition> &v, uint32_t f, int k) {
  const IntPosition &a = v[m.Vertex(CornerIndex(3 * f + k)).value()];
  const IntPosition &b = v[m.Vertex(CornerIndex(3 * f + (k + 1) % 3)).value()];
  const IntPosition &x = v[m.Vertex(CornerIndex(3 * f + (k + 2) % 3)).value()];
  int64_t d0[3], d1[3];
  uint64_t big = 0;
  for (int i = 0; i < 3; ++i) {
    d0[i] = 2 * int64_t{a[i]} - b[i] - x[i];
    d1[i] = 2 * int64_t{b[i]} - x[i] - a[i];
    big |= Abs64(d0[i]) | Abs64(d1[i]);
  }
  const int s = std::max(0, draco_iwavelet::BitLength(big) - 29);
  uint64_t l0 = 0, l1 = 0;
  for (int i = 0; i < 3; ++i) {
    const int64_t p = ShiftTowardZero(d0[i], s), q = ShiftTowardZero(d1[i], s);
    l0 += static_cast<uint64_t>(p * p);
    l1 += static_cast<uint64_t>(q * q);
  }
  return 3 * l0 < 2 * l1 ? 0 : 3 * l1 < 2 * l0 ? 2 : 1;
}

// The models of one level's split flags and their contexts: split edges nearby (0..4) x length class
// (0..3), and from 0.3 on also x the faces about the edge's two ends together (at most 9, 11, 13, or more):
// an edge between vertices of many faces is split more often, its ends being coarse vertices about which
// the level's new vertices gather. Measured at qp 12: connectivity -2.4 % on 13 corpus meshes, -4.0 % on
// mc_gyroid_ball, -1.5 % on dragon_vrip. From 0.8 on also x whether any of the other edges of the edge's
// faces is known unsplit (0 or 1: of the edges coded so far; on 2:1 levels a split edge's faces rarely
// have another split; corpus at qp 12, measured beside the angle contexts: connectivity -0.9 %, beast
// -5.2 %, bunny_scan -3.3 %). From 0.9 on also x the angle class (AngleClass: corpus at qp 12,
// connectivity -2.1 %, the whole -0.49 %; their terms are taken from the squared lengths the length class
// needs). Fresh models every level before 0.9; from 0.9 on they carry over from the level before
// (CodeModels).
constexpr int kFanClasses = 4;
class SplitFlagModels {
 public:
  // The models are *models: the level before's where the format carries them over (0.9 on), else fresh.
  // Each context is made as its flag is coded (a pass of their coarse classes before the flags was slower:
  // bunny_closed's decode +13 %, dragon_vrip's +10 %, the classes one more pass over memory).
  SplitFlagModels(const FormatFeatures &features, const CornerTable &coarse, const std::vector<IntPosition> &values,
                  std::vector<BitModel> *models)
      : coarse_(coarse),
        values_(values),
        fans_(features.fan_split_contexts),
        unsplit_(features.unsplit_contexts),
        angle_contexts_(features.angle_contexts),
        angles_(AngleModeOf(features.angle_contexts, values, coarse.num_vertices())),
        shapes_(kLengthClasses * (fans_ ? kFanClasses : 1) * (angle_contexts_ ? kAngleClasses : 1)) {
    PrepareModels(features, kSplitNeighbourContexts * (unsplit_ ? 2 : 1) * shapes_, models);
    models_ = models->data();
    if (!fans_) return;
    faces_.assign(coarse.num_vertices(), 0);
    for (uint32_t c = 0; c < coarse.num_corners(); ++c) ++faces_[coarse.Vertex(CornerIndex(c)).value()];
  }
  // The model of the split flag of edge i of face f (opposite corner c). (How contexts map to models is the
  // coder's own: only the partition is the format. The coarse classes vary fastest.)
  BitModel *For(const SplitContext &context, uint32_t f, int i, CornerIndex c) {
    int split = 0, unsplit = 0;
    context.Neighbours(f, i, c, &split, &unsplit);
    const int known = unsplit_ ? 2 * split + (unsplit != 0 ? 1 : 0) : split;
    const CornerIndex o = coarse_.Opposite(c);
    const VertexIndex va = coarse_.Vertex(Next(c)), vb = coarse_.Vertex(Previous(c));
    const IntPosition &a = values_[va.value()], &b = values_[vb.value()], &x = values_[coarse_.Vertex(c).value()];
    const IntPosition *y = o != kInvalidCornerIndex ? &values_[coarse_.Vertex(o).value()] : nullptr;
    int shape, angle;
    EdgeClasses(a, b, x, y, angles_, &shape, &angle);
    if (fans_) {
      const uint64_t n = uint64_t{faces_[va.value()]} + faces_[vb.value()];
      shape = shape * kFanClasses + (n > 9 ? 1 : 0) + (n > 11 ? 1 : 0) + (n > 13 ? 1 : 0);
    }
    if (angle_contexts_) shape = shape * kAngleClasses + angle;
    return &models_[static_cast<size_t>(known) * shapes_ + static_cast<size_t>(shape)];
  }

 private:
  const CornerTable &coarse_;
  const std::vector<IntPosition> &values_;
  const bool fans_;
  const bool unsplit_;
  const bool angle_contexts_;
  const AngleMode angles_;
  const size_t shapes_;  // coarse classes per known-neighbour class (at most 48)
  BitModel *models_;
  std::vector<uint32_t> faces_;  // per coarse vertex, the faces about it
};

// The context of the swap flag of the interior edge opposite corner c (a swap undone turns edge a-b into
// x-y, x and y the corners opposite it): how many of a, b are new vertices of the level (0..2), how many
// of x, y (0..2), and whether the undo shortens the edge (no / by less than half / by more, squared), with
// the new vertices at their wavelet predictions (PredictLevel). Measured on bunny_closed: 88 % of the
// swaps join two old vertices across a new one, and 94 % of those shorten the edge. (A fourth factor,
// whether the swap makes the valences more regular, made the stream larger.) Models 0..17, and 18 for
// every edge between two new vertices. (Also by the angle class, AngleClass: in 0.9's drafts a further
// -0.9 % of connectivity, -0.21 % of the corpus at qp 12, but bunny_closed's decode +13 to 16 %, the rounds'
// edges being twice the split flags': left out.)
constexpr int kSwapContexts = 27;
inline int SwapContext(const CornerTable &m, const ConnectivityPositions &g, CornerIndex c) {
  const VertexIndex a = m.Vertex(Next(c)), b = m.Vertex(Previous(c)), x = m.Vertex(c), y = m.Vertex(m.Opposite(c));
  const int new_ends = (a.value() >= g.first_new_vertex) + (b.value() >= g.first_new_vertex);
  const int new_opposite = (x.value() >= g.first_new_vertex) + (y.value() >= g.first_new_vertex);
  const std::vector<IntPosition> &v = *g.fine_values;
  const uint64_t now = SquaredLength(v[a.value()], v[b.value()]), after = SquaredLength(v[x.value()], v[y.value()]);
  // 0: the swap would lengthen the edge; 1: shorten it; 2: shorten it to less than half (squared). As
  // sums and selects: the classes are unpredictable.
  const int shorter_by = now > after ? 1 : 0;
  const int shorter = shorter_by + (shorter_by & (now - after > after ? 1 : 0));
  // Edges between two new vertices are (almost) never swapped: one context.
  return new_ends == 2 ? 2 * 9 : (new_ends * 3 + new_opposite) * 3 + shorter;
}

// A flag round's edges: the interior edges in canonical order (ForEachInteriorEdge), as the corners
// opposite them, and the SwapContext of each, gathered before any flag of the round is coded (a round's
// swaps are made after its flags, so the mesh is the same throughout). Without branches: whether an edge
// is taken is unpredictable.
inline void SwapRoundEdges(const CornerTable &m, const ConnectivityPositions &g, std::vector<CornerIndex> *corners,
                           std::vector<uint8_t> *contexts) {
  CanonicalEdgeCorners(m, false, corners);
  const size_t count = corners->size();
  contexts->resize(count);
  for (size_t k = 0; k < count; ++k) (*contexts)[k] = static_cast<uint8_t>(SwapContext(m, g, (*corners)[k]));
}

// Swap flags cost the decoder a pass over every interior edge, a list only its entries: the encoder
// takes flags (0.2 on) only where they save at least a byte per this many edges. Measured on the 12
// baseline meshes at qp 12 (total bytes / bunny_closed decode against Draco's): always the smaller
// 297,504 / 4.0 x; 256 edges 298,980 / 3.6 x; 128: 300,195 / 3.2 x; 64: 303,087 / 3.0 x; 32: 311,292 /
// 2.9 x. An encoder choice only: decoders read either.
constexpr size_t kFlagPassEdgesPerByte = 64;
// At most this many rounds of a level are coded as flags (mode 0), in every version: a hostile stream
// cannot make the decoder pass over all edges once per face. On the corpus at qp 12 a level has at most 24
// rounds, at most 11 of them flags; beyond the bound the encoder writes lists.
constexpr int kMaxFlagRoundsPerLevel = 32;

// A range-coded section: one chunk (bitstream/byte_io.h).
inline void PutSection(const std::vector<uint8_t> &bytes, draco::EncoderBuffer *out) {
  PutChunk(bytes.data(), bytes.size(), out);
}

inline draco::Status GetSection(draco::DecoderBuffer *in, const char *what, const uint8_t **data, size_t *size) {
  if (!GetChunk(in, data, size)) return Error(std::string(what) + ": truncated");
  return draco::OkStatus();
}

// Details are zigzag symbols; those below kEscape are coded directly, larger ones as an escape token
// holding their bit length n and their n - 1 bits below the leading one, raw. Draco's symbol coder builds
// a table as large as the largest symbol, so this keeps its tables small at every quantization.
constexpr uint32_t kEscape = 1u << 12;
constexpr int kEscapeMinBits = 13;

inline int BitLength(uint32_t s) {
  int n = 0;
  while (s) {
    ++n;
    s >>= 1;
  }
  return n;
}

}  // namespace connectivity_internal
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_ENTROPY_CONNECTIVITY_MODELS_H_
