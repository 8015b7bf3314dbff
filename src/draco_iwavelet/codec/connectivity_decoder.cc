#include <algorithm>
#include <string>

#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/entropy/connectivity_models.h"

// The decoding half of the connectivity stage (codec_shared.h), and format 0.1's detail reader.

namespace draco_iwavelet {
using namespace connectivity_internal;

draco::Status DecodeCodes(const FormatFeatures &features, const CornerTable &coarse,
                          const ConnectivityPositions &geometry, draco::DecoderBuffer *in, std::vector<uint8_t> *codes,
                          CodeModels *models) {
  codes->assign(coarse.num_faces(), 0);
  const auto two_split = [](uint8_t m) { return m == 3 || m == 5 || m == 6; };
  SplitContext context(coarse);
  if (features.geometric_contexts) {
    if (geometry.coarse_values == nullptr || geometry.coarse_values->size() < coarse.num_vertices()) {
      return Error("split flags: the coarse positions are missing");
    }
    const uint8_t *data = nullptr;
    size_t size = 0;
    DRACO_RETURN_IF_ERROR(GetSection(in, "split flags", &data, &size));
    RangeDecoder coder(data, size);
    CodeModels fresh;
    CodeModels &state = models != nullptr ? *models : fresh;
    SplitFlagModels splits(features, coarse, *geometry.coarse_values, &state.split);
    PrepareModels(features, kDiagonalClasses, &state.diagonal);
    BitModel *diagonal = state.diagonal.data();
    ForEachSplitFlagEdge(features, coarse, [&](uint32_t f, int i, CornerIndex c) {
      context.Record(f, i, c, coder.DecodeBit(splits.For(context, f, i, c)) != 0);
    });
    const std::vector<IntPosition> &values = *geometry.coarse_values;
    for (uint32_t f = 0; f < coarse.num_faces(); ++f) {
      const uint8_t mask = context.SplitEdges(f);
      int d = 0;
      if (two_split(mask)) {
        // The unsplit edge e_k: the zero bit of the mask.
        const int k = (mask & 1u) == 0 ? 0 : (mask & 2u) == 0 ? 1 : 2;
        d = coder.DecodeBit(&diagonal[features.diagonal_contexts ? DiagonalClass(coarse, values, f, k) : 0]);
      }
      (*codes)[f] = CaseCode(mask, static_cast<uint8_t>(d));
    }
    if (!coder.Finish()) return Error("split and diagonal flags: truncated or corrupt");
    return draco::OkStatus();
  }
  draco::RAnsBitDecoder splits[kSplitContexts], diagonals;
  for (auto &coder : splits) {
    if (!coder.StartDecoding(in)) return Error("split flags: truncated or corrupt");
  }
  ForEachSplitFlagEdge(features, coarse, [&](uint32_t f, int i, CornerIndex c) {
    context.Record(f, i, c, splits[context.Of(f, i, c)].DecodeNextBit());
  });
  for (auto &coder : splits) coder.EndDecoding();
  if (!diagonals.StartDecoding(in)) return Error("diagonal flags: truncated or corrupt");
  for (uint32_t f = 0; f < coarse.num_faces(); ++f) {
    const uint8_t mask = context.SplitEdges(f);
    (*codes)[f] = CaseCode(mask, two_split(mask) && diagonals.DecodeNextBit() ? 1 : 0);
  }
  diagonals.EndDecoding();
  return draco::OkStatus();
}

draco::Status DecodeAndUndoSwaps(const FormatFeatures &features, const ConnectivityPositions &geometry,
                                 draco::DecoderBuffer *in, CornerTable *mesh, SwapModels *models) {
  if (features.geometric_contexts &&
      (geometry.fine_values == nullptr || geometry.fine_values->size() < mesh->num_vertices())) {
    return Error("swap flags: the level's positions are missing");
  }
  uint32_t rounds = 0;
  if (!draco::DecodeVarint<uint32_t>(&rounds, in)) return Error("swap rounds: truncated");
  if (rounds > mesh->num_faces()) return Error("swap rounds: more rounds than faces");
  // The corners opposite the edges of a round: its swaps share no face, so swapping one leaves the
  // corners of the others where they are (no search by vertex pair needed).
  std::vector<CornerIndex> edges, round_edges;
  std::vector<uint32_t> keys;
  std::vector<uint8_t> contexts;
  SwapModels fresh;
  SwapModels &state = models != nullptr ? *models : fresh;
  int flag_rounds = 0;
  for (uint32_t r = 0; r < rounds; ++r) {
    uint8_t mode;
    if (!in->Decode(&mode) || mode > 1) return Error("swap round: truncated or unknown mode");
    // Each flag round is a pass over every edge: a level may hold only so many (bounded decode time).
    if (mode == 0 && ++flag_rounds > kMaxFlagRoundsPerLevel) return Error("swap rounds: too many flag rounds");
    edges.clear();
    if (mode == 0 && features.geometric_contexts) {
      const uint8_t *data = nullptr;
      size_t size = 0;
      DRACO_RETURN_IF_ERROR(GetSection(in, "swap flags", &data, &size));
      RangeDecoder coder(data, size);
      PrepareModels(features, kSwapContexts, &state);
      BitModel *round_models = state.data();
      SwapRoundEdges(*mesh, geometry, &round_edges, &contexts);
      for (size_t k = 0; k < round_edges.size(); ++k) {
        if (coder.DecodeBit(&round_models[contexts[k]])) edges.push_back(round_edges[k]);
      }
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
