#include <algorithm>
#include <optional>
#include <string>

#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/entropy/connectivity_models.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"

// The encoding half of the connectivity stage (codec_shared.h), and format 0.1's detail writer.

namespace draco_iwavelet {
using namespace connectivity_internal;
namespace {

// 0.2 on: split flags (contexts: SplitFlagModels), then diagonal flags, one range-coded section.
draco::Status EncodeCodesWithContexts(const FormatFeatures &features, const CornerTable &coarse,
                                      const std::vector<uint8_t> &codes, const std::vector<IntPosition> &values,
                                      draco::EncoderBuffer *out, CodeModels *models) {
  std::vector<uint8_t> bytes;
  RangeEncoder coder(&bytes);
  CodeModels fresh;
  CodeModels &state = models != nullptr ? *models : fresh;
  SplitFlagModels splits(features, coarse, values, &state.split);
  PrepareModels(features, kDiagonalClasses, &state.diagonal);
  BitModel *diagonal = state.diagonal.data();
  SplitContext context(coarse);
  ForEachSplitFlagEdge(features, coarse, [&](uint32_t f, int i, CornerIndex c) {
    const bool split = (SplitMask(codes[f]) >> i & 1u) != 0;
    coder.EncodeBit(splits.For(context, f, i, c), split);
    context.Record(f, i, c, split);
  });
  for (uint32_t f = 0; f < codes.size(); ++f) {
    if (NumFineFaces(codes[f]) != 3) continue;
    const int k = (codes[f] - 4) / 2;  // the unsplit edge
    const int model = features.diagonal_contexts ? DiagonalClass(coarse, values, f, k) : 0;
    coder.EncodeBit(&diagonal[model], Diagonal(codes[f]) != 0);
  }
  coder.Finish();
  PutSection(bytes, out);
  return draco::OkStatus();
}

}  // namespace

draco::Status EncodeLevelCodes(const FormatFeatures &features, const CornerTable &coarse,
                               const std::vector<uint8_t> &codes, const std::vector<IntPosition> *coarse_values,
                               draco::EncoderBuffer *out, CodeModels *models) {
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
    return EncodeCodesWithContexts(features, coarse, codes, *coarse_values, out, models);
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
                                      const ConnectivityPositions &geometry, draco::EncoderBuffer *out,
                                      CodeModels *models, SwapModels *swap_models) {
  DRACO_RETURN_IF_ERROR(EncodeLevelCodes(features, coarse, level.codes, geometry.coarse_values, out, models));
  return EncodeLevelSwaps(features, subdivided, level.swap_rounds, geometry, out, swap_models);
}

draco::Status EncodeLevelSwaps(const FormatFeatures &features, const CornerTable &subdivided,
                               const std::vector<std::vector<std::array<VertexIndex, 2>>> &swap_rounds,
                               const ConnectivityPositions &geometry, draco::EncoderBuffer *out, SwapModels *models) {
  CornerTable mesh = subdivided;
  std::vector<std::vector<CornerIndex>> corners(swap_rounds.size());
  for (size_t r = swap_rounds.size(); r-- > 0;)
    DRACO_RETURN_IF_ERROR(UndoSwapRound(swap_rounds[r], &mesh, &corners[r]));
  return EncodeUndoneLevelSwaps(features, mesh, corners, geometry, out, models);
}

draco::Status EncodeUndoneLevelSwaps(const FormatFeatures &features, const CornerTable &undone,
                                     const std::vector<std::vector<CornerIndex>> &swap_corners,
                                     const ConnectivityPositions &geometry, draco::EncoderBuffer *out,
                                     SwapModels *models) {
  SwapModels fresh;
  SwapModels &state = models != nullptr ? *models : fresh;
  SwapModels trial;  // a flag round's models, kept only when the round is coded as flags
  if (features.geometric_contexts &&
      (geometry.fine_values == nullptr || geometry.fine_values->size() < undone.num_vertices())) {
    return Error("the connectivity contexts need the level's positions");
  }
  draco::EncodeVarint<uint32_t>(static_cast<uint32_t>(swap_corners.size()), out);
  // The mesh as a round's flags see it (the rounds after it undone, that round and the earlier ones not
  // yet), made only for rounds whose flags are coded: rounds from undone_from on are undone on it.
  std::optional<CornerTable> mesh;
  size_t undone_from = swap_corners.size();
  std::vector<uint8_t> marked, contexts;
  std::vector<CornerIndex> round_edges;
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
        trial = state;
        PrepareModels(features, kSwapContexts, &trial);
        SwapRoundEdges(*mesh, geometry, &round_edges, &contexts);
        for (size_t k = 0; k < round_edges.size(); ++k) {
          coder.EncodeBit(&trial[contexts[k]], marked[round_edges[k].value()] != 0);
        }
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
    if (!list && features.geometric_contexts) state.swap(trial);
    out->Encode(static_cast<uint8_t>(list ? 1 : 0));
    const draco::EncoderBuffer &chosen = list ? as_list : as_flags;
    out->Encode(chosen.data(), chosen.size());
  }
  return draco::OkStatus();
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
}  // namespace draco_iwavelet
