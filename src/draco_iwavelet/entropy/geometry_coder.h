// The geometry code of formats 0.2 on: the details of each level through an adaptive binary range coder
// (entropy/range_coder.h), in a per-vertex order taken from the coarse mesh, which the decoder has before
// it reads them. Specified in docs/bitstream.md ("Geometry chunk").
//
// The butterfly's error on a smooth surface is mostly tangential (measured on bunny_closed at qp 12: mean
// |component| 14 along the split edge, 15 across it, 4.5 along the normal), so per new vertex, with n the
// normal of the split edge's faces and z the axis where |n| is largest: the two other components x, y are
// coded as they are, then z as its difference from the value that puts the detail into the tangent plane,
// round(-(n_x x + n_y y) / n_z), all in integers, so it inverts exactly. The magnitudes are binarized as
// bit length (a binary tree up to 7, unary beyond) plus mantissa plus sign; the bit-length bins of each role have their
// own models per bit length of the split edge's L1 length in quantized units (longer edges, larger details).
// Two predictions are subtracted before: from the details already coded nearby, and from the vertex's ring
// of neighbours; from 0.8 on each level's mode byte sets them (GeometryMode).
#ifndef DRACO_IWAVELET_ENTROPY_GEOMETRY_CODER_H_
#define DRACO_IWAVELET_ENTROPY_GEOMETRY_CODER_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco/core/status.h"
#include "draco_iwavelet/entropy/range_coder.h"
#include "draco_iwavelet/entropy/value_coding.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/wavelet/lifting.h"
#include "draco_iwavelet/wavelet/quantization.h"

namespace draco_iwavelet {

// What both sides know of one level before its details.
struct LevelGeometry {
  const CornerTable *coarse = nullptr;
  // The coarse values as the decoder has them before this level (at least coarse->num_vertices()).
  const std::vector<IntPosition> *values = nullptr;
  // parents[k]: the coarse edge new vertex coarse->num_vertices() + k splits.
  const std::vector<std::array<VertexIndex, 2>> *parents = nullptr;
  // parent_corners[k]: the corner at parents[k][0] in the face holding parents[k][0] -> parents[k][1]
  // (SubdivisionResult::parent_corners). Split edges are interior, so it exists.
  const std::vector<CornerIndex> *parent_corners = nullptr;
  // edge_vertex[c]: the new vertex on the coarse edge from corner c to Next(c), or kInvalidVertexIndex
  // (SubdivisionResult::edge_vertex).
  const std::vector<VertexIndex> *edge_vertex = nullptr;
  // The level itself (after its swaps are undone): its vertices are the coarse ones, then the new ones.
  const CornerTable *fine = nullptr;
  // The wavelet's predictor (the header's), for the predictions of the new vertices not read yet.
  Predictor predictor = Predictor::kButterfly;
  // Optional: PredictLevel of the above (the coarse values, then the new vertices' predictions) when the
  // caller has it already; the coder computes it otherwise.
  const std::vector<IntPosition> *predicted = nullptr;
  // Optional, with `predicted` (and read only with rounding contexts): PredictLevel's rounding bits of it.
  const std::vector<uint8_t> *rounding = nullptr;
};

// The choices of one level's predictions (0.8 on: the first byte of its chunk, ring_eighths in bits 0-3,
// bit 4 set when neighbours is false, the other bits 0; before 0.8 every level has the defaults). The ring
// prediction (Laplacian smoothing in the tangent plane) pays on evenly sampled surfaces and costs on flat
// CAD parts, whose vertices sit at feature lines rather than at their neighbours' centroid (measured at
// qp 12: without it featuretype's details take 610 bytes instead of 1,947, bunny_closed's 63,897
// instead of 60,615), so the encoder picks it per level.
struct GeometryMode {
  int ring_eighths = 7;    // the ring prediction's share of the way to the ring's centroid, 0..8 eighths
  bool neighbours = true;  // the neighbour prediction from the details already coded nearby
  static constexpr int kMaxRingEighths = 8;
  uint8_t Byte() const { return static_cast<uint8_t>(ring_eighths | (neighbours ? 0 : 0x10)); }
  // False for a byte no encoder writes.
  static bool FromByte(uint8_t byte, GeometryMode *mode) {
    if ((byte & 0xe0) != 0 || (byte & 0x0f) > kMaxRingEighths) return false;
    *mode = {byte & 0x0f, (byte & 0x10) == 0};
    return true;
  }
  bool operator==(const GeometryMode &o) const { return ring_eighths == o.ring_eighths && neighbours == o.neighbours; }
};

// The coder's probabilities, carried from one level to the next: one coder per stream, used for levels
// 1, 2, ... in order by the encoder and the decoder alike.
class GeometryCoder {
 public:
  // rounding_contexts (format 0.4 on): per role, the bit-length node of 0 against 1 and the sign of a
  // magnitude 1 are coded in the context of the rounding bit of the wavelet's prediction on the role's
  // axis (RoundingBits), and the signs of roles 0 and 1 through models instead of direct bits. A
  // prediction rounded down by half a unit or more leaves a detail that leans positive: on blade (a
  // subdivision surface whose new vertices sit at the rounded midpoints) the detail is 0 where a + b is
  // even and 0 or 1 where it is odd.
  // level_modes (format 0.8 on): each chunk starts with its GeometryMode's byte; without, every level
  // has the default mode.
  explicit GeometryCoder(bool rounding_contexts = false, bool level_modes = false)
      : rounding_contexts_(rounding_contexts), level_modes_(level_modes) {}

  // Appends the range-coded details of one level to *out (after the mode's byte with level modes). Fails
  // on a level whose tables do not match, and on a mode other than the default without level modes.
  // The models carry over to the next level: an encoder that tries several modes codes each with a copy
  // of the coder and keeps the copy of the one it writes.
  draco::Status Encode(const LevelGeometry &level, const std::vector<IntPosition> &details, std::vector<uint8_t> *out,
                       GeometryMode mode = {});
  // Reads exactly `size` bytes: the details of one level, one per parent. Safe for untrusted input:
  // truncated, over-long or inconsistent data is an error, never a read outside the buffer.
  draco::Status Decode(const LevelGeometry &level, const uint8_t *data, size_t size, std::vector<IntPosition> *details);
  // A prefix of a level's chunk (a stream cut short): the details that the bytes hold exactly, the first
  // *exact of them in coding order, the others 0 (their vertices at the wavelet's prediction). The same
  // as Decode when the bytes hold the whole chunk. Safe for untrusted input.
  draco::Status DecodePrefix(const LevelGeometry &level, const uint8_t *data, size_t size,
                             std::vector<IntPosition> *details, size_t *exact);

  static constexpr int kRoles = 3;  // first tangential axis, second, then the normal-axis residual
  static constexpr int kLengthClasses = 24;
  static constexpr int kMaxBitLength = kMaxValueBitLength;  // of a coded magnitude

 private:
  draco::Status Prepare(const LevelGeometry &level, size_t num_details);
  template <class Side>
  bool CodeLevel(const LevelGeometry &level, const GeometryMode &mode, Side *side, std::vector<IntPosition> *details);
  // Reads the chunk's mode (level modes) or gives the default; moves data and size past it.
  draco::Status ReadMode(const uint8_t **data, size_t *size, GeometryMode *mode) const;

  bool rounding_contexts_;
  bool level_modes_;
  BitModel tree_[kRoles][kLengthClasses][8];  // bit-length tree nodes 1..7
  BitModel extra_[kRoles][8];                 // unary bins of bit lengths beyond 7
  BitModel mantissa_[kRoles][kMaxBitLength + 1];
  BitModel sign_[2];  // of role 2, on a concave / convex edge
  // With rounding contexts (else unused): in place of tree node 4, [role][rounding bit][length class]; the
  // sign of magnitude 1 of roles 0 and 1 [role][rounding bit] and of role 2 [convex][rounding bit]; the
  // sign of larger magnitudes of roles 0 and 1 (without: direct bits).
  BitModel rounded_zero_one_[kRoles][2][kLengthClasses];
  BitModel plane_sign_one_[2][2];
  BitModel convex_sign_one_[2][2];
  BitModel plane_sign_more_[2];
  std::vector<IntPosition> own_predicted_;  // PredictLevel, when the caller gives none
  std::vector<uint8_t> own_rounding_;       // its rounding bits, likewise
  const IntPosition *predicted_ = nullptr;  // the coarse values, then the new vertices' predictions
  const uint8_t *rounding_ = nullptr;       // per new vertex, RoundingBits of its prediction
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_ENTROPY_GEOMETRY_CODER_H_
