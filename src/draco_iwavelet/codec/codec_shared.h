// What the encoder and the decoder must agree on (beside bitstream/): the canonical order of edges, and the per-level
// connectivity code (split flags, diagonal flags, swap rounds) with its entropy coding. The bitstream is specified in
// docs/bitstream.md.
#ifndef DRACO_IWAVELET_CODEC_CODEC_SHARED_H_
#define DRACO_IWAVELET_CODEC_CODEC_SHARED_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco/core/decoder_buffer.h"
#include "draco/core/encoder_buffer.h"
#include "draco/core/status.h"
#include "draco/core/status_or.h"
#include "draco_iwavelet/bitstream/format.h"
#include "draco_iwavelet/entropy/range_coder.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/wavelet/lifting.h"
#include "draco_iwavelet/wavelet/quantization.h"

namespace draco_iwavelet {

// Every edge in canonical order: faces in order, then edges e0, e1, e2 of the face (edge i is opposite
// corner i + 2), each edge from its face of lower index, a boundary edge from its only face.
// fn(face, edge, corner opposite it).
template <class Fn>
void ForEachEdge(const CornerTable &m, Fn fn) {
  for (uint32_t f = 0; f < m.num_faces(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const CornerIndex c(3 * f + (i + 2) % 3);
      const CornerIndex o = m.Opposite(c);
      if (o != kInvalidCornerIndex && o.value() / 3 < f) continue;
      fn(f, i, c);
    }
  }
}

// The interior edges among them, in the same order.
template <class Fn>
void ForEachInteriorEdge(const CornerTable &m, Fn fn) {
  ForEachEdge(m, [&](uint32_t f, int i, CornerIndex c) {
    if (m.Opposite(c) != kInvalidCornerIndex) fn(f, i, c);
  });
}

// The edge e_i of its face that corner c is opposite (e_i is opposite corner i + 2).
inline int EdgeOppositeCorner(CornerIndex c) { return static_cast<int>((c.value() % 3 + 1) % 3); }

// The corners opposite the edges ForEachEdge (with_boundary) or ForEachInteriorEdge visits, in the same
// order, gathered without branches (whether an edge is taken from a face is unpredictable) for loops that
// then run over them without any.
inline void CanonicalEdgeCorners(const CornerTable &m, bool with_boundary, std::vector<CornerIndex> *corners) {
  // Every interior edge has two corners opposite it, a boundary edge one.
  const uint32_t n = m.num_corners();
  uint32_t boundary = 0;
  for (uint32_t c = 0; c < n; ++c) boundary += m.Opposite(CornerIndex(c)) == kInvalidCornerIndex ? 1 : 0;
  const uint32_t count = (n - boundary) / 2 + (with_boundary ? boundary : 0);
  corners->resize(count + 1);  // and a spare entry, written for the last edge if it is not taken
  CornerIndex *out = corners->data();
  uint32_t k = 0;
  for (uint32_t f = 0; f < m.num_faces(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const CornerIndex c(3 * f + (i + 2) % 3);
      const uint32_t o = m.Opposite(c).value();
      out[k < count ? k : count] = c;  // never past the spare entry, whatever the table
      // kInvalidCornerIndex / 3 is above every face: a boundary edge is taken unless interior ones only.
      k += static_cast<uint32_t>(o / 3 > f) & static_cast<uint32_t>(with_boundary || o != kInvalidCornerIndex.value());
    }
  }
  corners->resize(k < count ? k : count);  // k == count on a valid table
}

// The connectivity code of one level in the decoder's order: S^j of `coarse` (one case code per face)
// and the swap rounds undone on `subdivided` (= Subdivide(coarse, codes).mesh), round r as vertex pairs.
struct LevelConnectivity {
  std::vector<uint8_t> codes;
  std::vector<std::vector<std::array<VertexIndex, 2>>> swap_rounds;
};

// The positions a level's connectivity contexts read (0.2 on), as the decoder has them when it decodes:
// the coarse level's (before this level's update step is undone), and for the swaps PredictLevel of
// them (wavelet/lifting.h), in the numbering of `subdivided` (vertices from first_new_vertex on are the new ones).
struct ConnectivityPositions {
  const std::vector<IntPosition> *coarse_values = nullptr;
  const std::vector<IntPosition> *fine_values = nullptr;
  uint32_t first_new_vertex = 0;
};

// The adaptive models of the split and diagonal flags (0.2 on). From 0.9 on (carried_flag_models) they
// carry over from one level to the next: the encoder and the decoder each keep one CodeModels per stream
// and hand it to every level in order; before 0.9 (or given none) every level starts from fresh ones.
// The swap flags' models (SwapModels) likewise, kept apart: an encoder codes the split flags once for
// every predictor it tries, the swaps (whose contexts read the predictions) once per predictor.
struct CodeModels {
  std::vector<BitModel> split;
  std::vector<BitModel> diagonal;
};
// From 0.9 on carried from one flag round to the next and from level to level (rounds coded as lists
// leave them as they are); before, fresh for every flag round.
using SwapModels = std::vector<BitModel>;

// Writes the split flags of every coarse edge (of every interior one only, unless
// features.split_boundary_edges; a split boundary edge is then an error), the diagonal flag of every 3:1
// face, the number of swap rounds and, from the last round to the first, one flag per interior edge of
// the mesh as it is before that round is undone; each kind with its own adaptive binary rANS coder.
draco::Status EncodeLevelConnectivity(const FormatFeatures &features, const CornerTable &coarse,
                                      const CornerTable &subdivided, const LevelConnectivity &level,
                                      const ConnectivityPositions &geometry, draco::EncoderBuffer *out,
                                      CodeModels *models = nullptr, SwapModels *swap_models = nullptr);
// Its two parts: the split and diagonal flags (which read only the coarse values and the models the
// levels before left, so an encoder that codes the levels twice with the same coarse values can code them
// once), then the swap rounds. `models`: the stream's CodeModels, updated; null: fresh ones.
draco::Status EncodeLevelCodes(const FormatFeatures &features, const CornerTable &coarse,
                               const std::vector<uint8_t> &codes, const std::vector<IntPosition> *coarse_values,
                               draco::EncoderBuffer *out, CodeModels *models = nullptr);
draco::Status EncodeLevelSwaps(const FormatFeatures &features, const CornerTable &subdivided,
                               const std::vector<std::vector<std::array<VertexIndex, 2>>> &swap_rounds,
                               const ConnectivityPositions &geometry, draco::EncoderBuffer *out,
                               SwapModels *models = nullptr);
// The same from the level with every round undone (`undone`) and the corners the rounds were undone at
// (RebuiltLevel::swap_corners, trusted: they come from the encoder's own rebuild), with no lookups; only
// for rounds whose flags are coded is the level copied and the rounds up to them redone on it.
draco::Status EncodeUndoneLevelSwaps(const FormatFeatures &features, const CornerTable &undone,
                                     const std::vector<std::vector<CornerIndex>> &swap_corners,
                                     const ConnectivityPositions &geometry, draco::EncoderBuffer *out,
                                     SwapModels *models = nullptr);

// Reads what EncodeLevelConnectivity wrote for `coarse` with the same features: first the codes
// (DecodeCodes; one per face, their split flags consistent across interior edges by construction), then,
// once the caller has subdivided, the swaps, undone in place on *mesh (DecodeAndUndoSwaps). Safe for
// untrusted input: every failure is a Status.
// With geometric contexts, geometry's values must have the sizes the meshes need (checked); a parent out
// of range is the caller's to check (Subdivide's parents are in range).
// `models`: as for EncodeLevelCodes (the same sequence of states on both sides).
draco::Status DecodeCodes(const FormatFeatures &features, const CornerTable &coarse,
                          const ConnectivityPositions &geometry, draco::DecoderBuffer *in, std::vector<uint8_t> *codes,
                          CodeModels *models = nullptr);
draco::Status DecodeAndUndoSwaps(const FormatFeatures &features, const ConnectivityPositions &geometry,
                                 draco::DecoderBuffer *in, CornerTable *mesh, SwapModels *models = nullptr);

// Format 0.1's geometry chunk: the details of one level, three signed components per new vertex, as
// Draco's symbol coder codes them. Decoders still read it; encoders write format 0.2's geometry coder
// (geometry_coder.h). EncodeDetails is kept to test the reader.
draco::Status EncodeDetails(const std::vector<IntPosition> &details, draco::EncoderBuffer *out);
draco::Status DecodeDetails(size_t count, draco::DecoderBuffer *in, std::vector<IntPosition> *details);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_CODEC_SHARED_H_
