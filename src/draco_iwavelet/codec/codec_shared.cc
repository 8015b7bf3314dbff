#include "draco_iwavelet/codec/codec_shared.h"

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
#include "draco_iwavelet/entropy/range_coder.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/hierarchy/subdivision_cases.h"
#include "draco_iwavelet/wavelet/lifting.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) {
  return draco::Status(draco::Status::DRACO_ERROR, message);
}

// The edges whose split flags are coded: every edge, or only the interior ones before 0.2.
template <class Fn>
void ForEachSplitFlagEdge(const FormatFeatures &features, const CornerTable &m, Fn fn) {
  if (features.split_boundary_edges) {
    ForEachEdge(m, fn);
  } else {
    ForEachInteriorEdge(m, fn);
  }
}

// The sorted keys 3 f + i of a round's edges (edge i of face f) from the corners they are swapped at,
// each in the lower of its edge's two faces (UndoSwapRound picks that one).
void KeysOfCorners(const std::vector<CornerIndex> &corners, std::vector<uint32_t> *keys) {
  keys->clear();
  for (const CornerIndex &c : corners) keys->push_back(c.value() / 3 * 3 + (c.value() % 3 + 1) % 3);
  std::sort(keys->begin(), keys->end());
}

// The corner of the key 3 f + i (KeysOfCorners): the one opposite edge i of face f.
CornerIndex CornerOfKey(uint32_t key) { return CornerIndex(key - key % 3 + (key % 3 + 2) % 3); }

void EncodeSortedKeys(const std::vector<uint32_t> &keys, draco::EncoderBuffer *out) {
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

draco::Status DecodeSortedKeys(uint32_t key_limit, draco::DecoderBuffer *in, std::vector<uint32_t> *keys) {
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
// regions), so this predicts well.
constexpr int kSplitContexts = 3;
class SplitContext {
 public:
  explicit SplitContext(const CornerTable &coarse) : coarse_(coarse), split_(coarse.num_faces(), 0) {}
  int Of(uint32_t f, int i, CornerIndex c) const {
    const int n = SplitNeighbours(f, i, c);
    return n < kSplitContexts ? n : kSplitContexts - 1;
  }
  // The other edges of the edge's one or two faces known to be split so far, 0..4.
  int SplitNeighbours(uint32_t f, int i, CornerIndex c) const {
    const CornerIndex o = coarse_.Opposite(c);
    int n = Count(split_[f] & ~(1u << i));
    if (o != kInvalidCornerIndex) n += Count(split_[o.value() / 3] & ~(1u << Edge(o)));
    return n;
  }
  void Record(uint32_t f, int i, CornerIndex c, bool split) {
    if (!split) return;
    const CornerIndex o = coarse_.Opposite(c);
    split_[f] |= static_cast<uint8_t>(1u << i);
    if (o != kInvalidCornerIndex) split_[o.value() / 3] |= static_cast<uint8_t>(1u << Edge(o));
  }

 private:
  static int Edge(CornerIndex opposite_corner) { return (opposite_corner.value() % 3 + 1) % 3; }
  static int Count(unsigned m) { return (m & 1u) + (m >> 1 & 1u) + (m >> 2 & 1u); }
  const CornerTable &coarse_;
  std::vector<uint8_t> split_;  // per face, the edges known to be split so far
};

// --- Geometric contexts (0.2 on) ---

// |a - b|^2 in unsigned 64-bit arithmetic: exact for Draco's quantized range [0, 2^30), and defined
// (wrapping) whatever a hostile stream puts in the values.
uint64_t SquaredLength(const IntPosition &a, const IntPosition &b) {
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
int LengthClass(const CornerTable &m, const std::vector<IntPosition> &v, CornerIndex c) {
  const IntPosition &a = v[m.Vertex(Next(c)).value()], &b = v[m.Vertex(Previous(c)).value()];
  const IntPosition &x = v[m.Vertex(c).value()];
  const uint64_t length = SquaredLength(a, b);
  uint64_t longest = std::max(SquaredLength(a, x), SquaredLength(b, x));
  const CornerIndex o = m.Opposite(c);
  if (o != kInvalidCornerIndex) {
    const IntPosition &y = v[m.Vertex(o).value()];
    longest = std::max(longest, std::max(SquaredLength(a, y), SquaredLength(b, y)));
  }
  if (length >= longest) return 3;
  if (length >= longest - length) return 2;                  // at least half as long
  return length >= (longest >> 2) ? 1 : 0;                   // at least a quarter
}

// The models of one level's split flags and their contexts: split edges nearby (0..4) x length class
// (0..3), and from 0.3 on also x the faces about the edge's two ends together (at most 9, 11, 13, or more):
// an edge between vertices of many faces is split more often, its ends being coarse vertices about which
// the level's new vertices gather. Measured at qp 12: connectivity -2.4 % on 13 corpus meshes, -4.0 % on
// mc_gyroid_ball, -1.5 % on dragon_vrip. Fresh models every level.
constexpr int kFanClasses = 4;
class SplitFlagModels {
 public:
  SplitFlagModels(const FormatFeatures &features, const CornerTable &coarse, const std::vector<IntPosition> &values)
      : coarse_(coarse), values_(values), fans_(features.fan_split_contexts),
        models_(kSplitNeighbourContexts * kLengthClasses * (fans_ ? kFanClasses : 1)) {
    if (!fans_) return;
    faces_.assign(coarse.num_vertices(), 0);
    for (uint32_t c = 0; c < coarse.num_corners(); ++c) ++faces_[coarse.Vertex(CornerIndex(c)).value()];
  }
  // The model of the split flag of edge i of face f (opposite corner c).
  BitModel *For(const SplitContext &context, uint32_t f, int i, CornerIndex c) {
    int k = context.SplitNeighbours(f, i, c) * kLengthClasses + LengthClass(coarse_, values_, c);
    if (fans_) {
      const uint64_t n = uint64_t{faces_[coarse_.Vertex(Next(c)).value()]} + faces_[coarse_.Vertex(Previous(c)).value()];
      k = k * kFanClasses + (n <= 9 ? 0 : n <= 11 ? 1 : n <= 13 ? 2 : 3);
    }
    return &models_[k];
  }

 private:
  const CornerTable &coarse_;
  const std::vector<IntPosition> &values_;
  const bool fans_;
  std::vector<uint32_t> faces_;  // per coarse vertex, the faces about it
  std::vector<BitModel> models_;
};

// The context of the swap flag of the interior edge opposite corner c (a swap undone turns edge a-b into
// x-y, x and y the corners opposite it): how many of a, b are new vertices of the level (0..2), how many
// of x, y (0..2), and whether the undo shortens the edge (no / by less than half / by more, squared), with
// the new vertices at their wavelet predictions (PredictLevel). Measured on bunny_closed: 88 % of the
// swaps join two old vertices across a new one, and 94 % of those shorten the edge. (A fourth factor,
// whether the swap makes the valences more regular, made the stream larger.) Models 0..17, and 18 for
// every edge between two new vertices.
constexpr int kSwapContexts = 27;
int SwapContext(const CornerTable &m, const ConnectivityPositions &g, CornerIndex c) {
  const VertexIndex a = m.Vertex(Next(c)), b = m.Vertex(Previous(c)), x = m.Vertex(c), y = m.Vertex(m.Opposite(c));
  const int new_ends = (a.value() >= g.first_new_vertex) + (b.value() >= g.first_new_vertex);
  const int new_opposite = (x.value() >= g.first_new_vertex) + (y.value() >= g.first_new_vertex);
  // Edges between two new vertices are (almost) never swapped: one context, no lengths to compare.
  if (new_ends == 2) return 2 * 9;
  const std::vector<IntPosition> &v = *g.fine_values;
  const uint64_t now = SquaredLength(v[a.value()], v[b.value()]), after = SquaredLength(v[x.value()], v[y.value()]);
  // 0: the swap would lengthen the edge; 1: shorten it; 2: shorten it to less than half (squared).
  const int shorter = now <= after ? 0 : (now - after > after ? 2 : 1);
  return (new_ends * 3 + new_opposite) * 3 + shorter;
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

// A range-coded section: a varint byte count, then the bytes.
void PutSection(const std::vector<uint8_t> &bytes, draco::EncoderBuffer *out) {
  draco::EncodeVarint<uint64_t>(bytes.size(), out);
  out->Encode(bytes.data(), bytes.size());
}

draco::Status GetSection(draco::DecoderBuffer *in, const char *what, const uint8_t **data, size_t *size) {
  uint64_t n = 0;
  if (!draco::DecodeVarint<uint64_t>(&n, in) || n > static_cast<uint64_t>(in->remaining_size())) {
    return Error(std::string(what) + ": truncated");
  }
  *data = reinterpret_cast<const uint8_t *>(in->data_head());
  *size = static_cast<size_t>(n);
  in->Advance(static_cast<int64_t>(n));
  return draco::OkStatus();
}

}  // namespace

draco::StatusOr<FormatFeatures> FeaturesOfVersion(uint8_t major, uint8_t minor) {
  if (major != kVersionMajor || minor < kOldestVersionMinor || minor > kVersionMinor) {
    return Error("unsupported version " + std::to_string(major) + "." + std::to_string(minor));
  }
  FormatFeatures features;
  features.split_boundary_edges = minor >= 2;
  features.geometric_contexts = minor >= 2;
  features.context_geometry = minor >= 2;
  features.fan_split_contexts = minor >= 3;
  features.rounding_contexts = minor >= 4;
  return features;
}

namespace {

// 0.2 on: split flags (contexts: SplitFlagModels), then diagonal flags, one range-coded section.
draco::Status EncodeCodesWithContexts(const FormatFeatures &features, const CornerTable &coarse,
                                      const std::vector<uint8_t> &codes, const std::vector<IntPosition> &values,
                                      draco::EncoderBuffer *out) {
  std::vector<uint8_t> bytes;
  RangeEncoder coder(&bytes);
  SplitFlagModels splits(features, coarse, values);
  BitModel diagonal;
  SplitContext context(coarse);
  ForEachSplitFlagEdge(features, coarse, [&](uint32_t f, int i, CornerIndex c) {
    const bool split = (SplitMask(codes[f]) >> i & 1u) != 0;
    coder.EncodeBit(splits.For(context, f, i, c), split);
    context.Record(f, i, c, split);
  });
  for (const uint8_t code : codes) {
    if (NumFineFaces(code) == 3) coder.EncodeBit(&diagonal, Diagonal(code) != 0);
  }
  coder.Finish();
  PutSection(bytes, out);
  return draco::OkStatus();
}

}  // namespace

draco::Status EncodeLevelCodes(const FormatFeatures &features, const CornerTable &coarse,
                               const std::vector<uint8_t> &codes, const std::vector<IntPosition> *coarse_values,
                               draco::EncoderBuffer *out) {
  if (codes.size() != coarse.num_faces()) return Error("one case code per coarse face expected");
  if (!features.split_boundary_edges) {
    for (uint32_t c = 0; c < coarse.num_corners(); ++c) {
      // Edge e_i of a face is opposite its corner i + 2.
      if (coarse.Opposite(CornerIndex(c)) == kInvalidCornerIndex &&
          (SplitMask(codes[c / 3]) >> ((c % 3 + 1) % 3) & 1u)) {
        return Error("a boundary edge is split, which format 0.1 cannot code");
      }
    }
  }
  if (features.geometric_contexts) {
    if (coarse_values == nullptr || coarse_values->size() < coarse.num_vertices()) {
      return Error("the connectivity contexts need the level's positions");
    }
    return EncodeCodesWithContexts(features, coarse, codes, *coarse_values, out);
  }
  draco::RAnsBitEncoder splits[kSplitContexts], diagonals;
  for (auto &coder : splits) coder.StartEncoding();
  SplitContext context(coarse);
  ForEachSplitFlagEdge(features, coarse, [&](uint32_t f, int i, CornerIndex c) {
    const bool split = (SplitMask(codes[f]) >> i & 1u) != 0;
    splits[context.Of(f, i, c)].EncodeBit(split);
    context.Record(f, i, c, split);
  });
  for (auto &coder : splits) coder.EndEncoding(out);
  diagonals.StartEncoding();
  for (const uint8_t code : codes) {
    if (NumFineFaces(code) == 3) diagonals.EncodeBit(Diagonal(code) != 0);
  }
  diagonals.EndEncoding(out);
  return draco::OkStatus();
}

draco::Status EncodeLevelConnectivity(const FormatFeatures &features, const CornerTable &coarse,
                                      const CornerTable &subdivided, const LevelConnectivity &level,
                                      const ConnectivityPositions &geometry, draco::EncoderBuffer *out) {
  DRACO_RETURN_IF_ERROR(EncodeLevelCodes(features, coarse, level.codes, geometry.coarse_values, out));
  return EncodeLevelSwaps(features, subdivided, level.swap_rounds, geometry, out);
}

draco::Status EncodeLevelSwaps(const FormatFeatures &features, const CornerTable &subdivided,
                               const std::vector<std::vector<std::array<VertexIndex, 2>>> &swap_rounds,
                               const ConnectivityPositions &geometry, draco::EncoderBuffer *out) {
  CornerTable mesh = subdivided;
  std::vector<std::vector<CornerIndex>> corners(swap_rounds.size());
  for (size_t r = swap_rounds.size(); r-- > 0;) DRACO_RETURN_IF_ERROR(UndoSwapRound(swap_rounds[r], &mesh, &corners[r]));
  return EncodeUndoneLevelSwaps(features, mesh, corners, geometry, out);
}

draco::Status EncodeUndoneLevelSwaps(const FormatFeatures &features, const CornerTable &undone,
                                     const std::vector<std::vector<CornerIndex>> &swap_corners,
                                     const ConnectivityPositions &geometry, draco::EncoderBuffer *out) {
  if (features.geometric_contexts &&
      (geometry.fine_values == nullptr || geometry.fine_values->size() < undone.num_vertices())) {
    return Error("the connectivity contexts need the level's positions");
  }
  draco::EncodeVarint<uint32_t>(static_cast<uint32_t>(swap_corners.size()), out);
  // The mesh as a round's flags see it (the rounds after it undone, that round and the earlier ones not
  // yet), made only for rounds whose flags are coded: rounds from undone_from on are undone on it.
  std::optional<CornerTable> mesh;
  size_t undone_from = swap_corners.size();
  std::vector<uint8_t> marked;
  std::vector<uint32_t> keys;
  int flag_rounds = 0;
  for (size_t r = swap_corners.size(); r-- > 0;) {
    // Either mode; the smaller one is written. Flags: one bit per interior edge (0.2: range-coded with
    // fresh models of SwapContext each round). List: the sorted keys 3 f + i of the flagged edges (edge i
    // of face f, f the lower of its two faces), Rice-coded gaps.
    KeysOfCorners(swap_corners[r], &keys);
    draco::EncoderBuffer as_flags, as_list;
    EncodeSortedKeys(keys, &as_list);
    // Flags only when they save a byte per kFlagPassEdgesPerByte edges (0.1 took the smaller one), so
    // where the list is no longer than that saving the flags cannot win and are not coded at all (most
    // later rounds: their swaps are few).
    const size_t threshold = features.geometric_contexts ? undone.num_faces() * 3 / 2 / kFlagPassEdgesPerByte : 0;
    const bool flags_may_win = as_list.size() > threshold && flag_rounds < kMaxFlagRoundsPerLevel;
    if (flags_may_win) {
      if (!mesh) {
        // Rounds 0 .. r redone on the level: the reverse of their undoing, the last swap undone first
        // (Unswap is Swap's exact inverse; the corners are the undoing's own: no checks).
        mesh = undone;
        for (size_t q = 0; q <= r; ++q) {
          for (auto c = swap_corners[q].rbegin(); c != swap_corners[q].rend(); ++c) mesh->Unswap(*c);
        }
        undone_from = r + 1;
      }
      // The rounds after r, undone as the rebuild undid them.
      for (; undone_from > r + 1; --undone_from) {
        for (const CornerIndex &c : swap_corners[undone_from - 1]) mesh->Swap(c);
      }
      // The flagged edges' corners, marked for the flags pass and cleared after it (all 0 between rounds).
      auto mark = [&](uint8_t value) {
        for (const uint32_t key : keys) {
          const CornerIndex c = CornerOfKey(key);
          marked[c.value()] = marked[mesh->Opposite(c).value()] = value;
        }
      };
      marked.resize(mesh->num_corners(), 0);
      mark(1);
      if (features.geometric_contexts) {
        std::vector<uint8_t> bytes;
        RangeEncoder coder(&bytes);
        BitModel models[kSwapContexts];
        ForEachInteriorEdge(*mesh, [&](uint32_t, int, CornerIndex c) {
          coder.EncodeBit(&models[SwapContext(*mesh, geometry, c)], marked[c.value()] != 0);
        });
        coder.Finish();
        PutSection(bytes, &as_flags);
      } else {
        draco::RAnsBitEncoder swaps;
        swaps.StartEncoding();
        ForEachInteriorEdge(*mesh, [&](uint32_t, int, CornerIndex c) { swaps.EncodeBit(marked[c.value()] != 0); });
        swaps.EndEncoding(&as_flags);
      }
      mark(0);
    }
    const bool list = !flags_may_win || as_list.size() <= as_flags.size() + threshold;
    flag_rounds += list ? 0 : 1;
    out->Encode(static_cast<uint8_t>(list ? 1 : 0));
    const draco::EncoderBuffer &chosen = list ? as_list : as_flags;
    out->Encode(chosen.data(), chosen.size());
  }
  return draco::OkStatus();
}

draco::Status DecodeCodes(const FormatFeatures &features, const CornerTable &coarse,
                          const ConnectivityPositions &geometry, draco::DecoderBuffer *in, std::vector<uint8_t> *codes) {
  codes->assign(coarse.num_faces(), 0);
  std::vector<uint8_t> mask(coarse.num_faces(), 0);
  const auto record = [&](uint32_t f, int i, CornerIndex c) {
    mask[f] |= static_cast<uint8_t>(1u << i);
    const CornerIndex o = coarse.Opposite(c);
    if (o == kInvalidCornerIndex) return;  // a boundary edge: no other face
    mask[o.value() / 3] |= static_cast<uint8_t>(1u << ((o.value() % 3 + 1) % 3));  // the edge in the other face
  };
  const auto two_split = [](uint8_t m) { return m == 3 || m == 5 || m == 6; };
  SplitContext context(coarse);
  if (features.geometric_contexts) {
    if (geometry.coarse_values == nullptr || geometry.coarse_values->size() < coarse.num_vertices()) {
      return Error("split flags: the coarse positions are missing");
    }
    const uint8_t *data;
    size_t size;
    DRACO_RETURN_IF_ERROR(GetSection(in, "split flags", &data, &size));
    RangeDecoder coder(data, size);
    SplitFlagModels splits(features, coarse, *geometry.coarse_values);
    BitModel diagonal;
    ForEachSplitFlagEdge(features, coarse, [&](uint32_t f, int i, CornerIndex c) {
      const bool split = coder.DecodeBit(splits.For(context, f, i, c)) != 0;
      context.Record(f, i, c, split);
      if (split) record(f, i, c);
    });
    for (uint32_t f = 0; f < coarse.num_faces(); ++f) {
      (*codes)[f] = CaseCode(mask[f], two_split(mask[f]) && coder.DecodeBit(&diagonal) ? 1 : 0);
    }
    if (!coder.Finish()) return Error("split and diagonal flags: truncated or corrupt");
    return draco::OkStatus();
  }
  draco::RAnsBitDecoder splits[kSplitContexts], diagonals;
  for (auto &coder : splits) {
    if (!coder.StartDecoding(in)) return Error("split flags: truncated or corrupt");
  }
  ForEachSplitFlagEdge(features, coarse, [&](uint32_t f, int i, CornerIndex c) {
    const bool split = splits[context.Of(f, i, c)].DecodeNextBit();
    context.Record(f, i, c, split);
    if (split) record(f, i, c);
  });
  for (auto &coder : splits) coder.EndDecoding();
  if (!diagonals.StartDecoding(in)) return Error("diagonal flags: truncated or corrupt");
  for (uint32_t f = 0; f < coarse.num_faces(); ++f) {
    (*codes)[f] = CaseCode(mask[f], two_split(mask[f]) && diagonals.DecodeNextBit() ? 1 : 0);
  }
  diagonals.EndDecoding();
  return draco::OkStatus();
}

draco::Status DecodeAndUndoSwaps(const FormatFeatures &features, const ConnectivityPositions &geometry,
                                 draco::DecoderBuffer *in, CornerTable *mesh) {
  if (features.geometric_contexts &&
      (geometry.fine_values == nullptr || geometry.fine_values->size() < mesh->num_vertices())) {
    return Error("swap flags: the level's positions are missing");
  }
  uint32_t rounds = 0;
  if (!draco::DecodeVarint<uint32_t>(&rounds, in)) return Error("swap rounds: truncated");
  if (rounds > mesh->num_faces()) return Error("swap rounds: more rounds than faces");
  // The corners opposite the edges of a round: its swaps share no face, so swapping one leaves the
  // corners of the others where they are (no search by vertex pair needed).
  std::vector<CornerIndex> edges;
  std::vector<uint32_t> keys;
  int flag_rounds = 0;
  for (uint32_t r = 0; r < rounds; ++r) {
    uint8_t mode;
    if (!in->Decode(&mode) || mode > 1) return Error("swap round: truncated or unknown mode");
    // Each flag round is a pass over every edge: a level may hold only so many (bounded decode time).
    if (mode == 0 && ++flag_rounds > kMaxFlagRoundsPerLevel) return Error("swap rounds: too many flag rounds");
    edges.clear();
    if (mode == 0 && features.geometric_contexts) {
      const uint8_t *data;
      size_t size;
      DRACO_RETURN_IF_ERROR(GetSection(in, "swap flags", &data, &size));
      RangeDecoder coder(data, size);
      BitModel models[kSwapContexts];
      ForEachInteriorEdge(*mesh, [&](uint32_t, int, CornerIndex c) {
        if (coder.DecodeBit(&models[SwapContext(*mesh, geometry, c)])) edges.push_back(c);
      });
      if (!coder.Finish()) return Error("swap flags: truncated or corrupt");
    } else if (mode == 0) {
      draco::RAnsBitDecoder flags;
      if (!flags.StartDecoding(in)) return Error("swap flags: truncated or corrupt");
      ForEachInteriorEdge(*mesh, [&](uint32_t, int, CornerIndex c) {
        if (flags.DecodeNextBit()) edges.push_back(c);
      });
      flags.EndDecoding();
    } else {
      DRACO_RETURN_IF_ERROR(DecodeSortedKeys(3 * mesh->num_faces(), in, &keys));
      for (const uint32_t key : keys) {
        const CornerIndex c(3 * (key / 3) + (key % 3 + 2) % 3);  // edge key % 3 is opposite corner + 2
        const CornerIndex o = mesh->Opposite(c);
        if (o == kInvalidCornerIndex || o.value() / 3 < key / 3) return Error("swap list: not an interior edge key");
        edges.push_back(c);
      }
    }
    for (const CornerIndex &c : edges) {
      // A hostile round may name edges that share a face; each swap is checked on the mesh as it is.
      if (!mesh->CanSwap(c)) return Error("swap round: an edge cannot be swapped");
      mesh->Swap(c);
    }
  }
  return draco::OkStatus();
}

// Details are zigzag symbols; those below kEscape are coded directly, larger ones as an escape token
// holding their bit length n and their n - 1 bits below the leading one, raw. Draco's symbol coder builds
// a table as large as the largest symbol, so this keeps its tables small at every quantization.
constexpr uint32_t kEscape = 1u << 12;
constexpr int kEscapeMinBits = 13;

int BitLength(uint32_t s) {
  int n = 0;
  while (s) {
    ++n;
    s >>= 1;
  }
  return n;
}

draco::Status EncodeDetails(const std::vector<IntPosition> &details, draco::EncoderBuffer *out) {
  if (details.empty()) return draco::OkStatus();
  std::vector<uint32_t> symbols(3 * details.size());
  draco::ConvertSignedIntsToSymbols(details[0].data(), static_cast<int>(symbols.size()), symbols.data());
  draco::DirectBitEncoder raw;
  raw.StartEncoding();
  bool escaped = false;
  for (uint32_t &s : symbols) {
    if (s < kEscape) continue;
    const int n = BitLength(s);
    raw.EncodeLeastSignificantBits32(n - 1, s - (1u << (n - 1)));
    s = kEscape + static_cast<uint32_t>(n - kEscapeMinBits);
    escaped = true;
  }
  if (!draco::EncodeSymbols(symbols.data(), static_cast<int>(symbols.size()), 3, nullptr, out)) {
    return Error("detail coding failed");
  }
  if (escaped) raw.EndEncoding(out);
  return draco::OkStatus();
}

draco::Status DecodeDetails(size_t count, draco::DecoderBuffer *in, std::vector<IntPosition> *details) {
  details->assign(count, IntPosition{});
  if (count == 0) return draco::OkStatus();
  std::vector<uint32_t> symbols(3 * count);
  if (!draco::DecodeSymbols(static_cast<uint32_t>(symbols.size()), 3, in, symbols.data())) {
    return Error("details: truncated or corrupt");
  }
  bool escaped = false;
  for (const uint32_t s : symbols) {
    if (s > kEscape + (32 - kEscapeMinBits)) return Error("details: bad escape");
    escaped |= s >= kEscape;
  }
  if (escaped) {
    draco::DirectBitDecoder raw;
    if (!raw.StartDecoding(in)) return Error("details: truncated raw bits");
    for (uint32_t &s : symbols) {
      if (s < kEscape) continue;
      const int n = static_cast<int>(s - kEscape) + kEscapeMinBits;
      uint32_t low = 0;
      if (!raw.DecodeLeastSignificantBits32(n - 1, &low)) return Error("details: truncated raw bits");
      s = (1u << (n - 1)) | low;
    }
  }
  draco::ConvertSymbolsToSignedInts(symbols.data(), static_cast<int>(symbols.size()), (*details)[0].data());
  return draco::OkStatus();
}

}  // namespace draco_iwavelet
