// The per-level stages of the codec. A level of the hierarchy (level j - 1 subdivided into level j) is
// coded by an ordered list of stages, connectivity first, then positions; the encoder and the decoder
// drive the same list over every level, and a level's frame holds one chunk per stage, in the list's
// order (docs/bitstream.md, "Level j"). A further attribute joins as one more stage (and one more chunk
// in a new format version), without a change to either driver.
//
// The connectivity stage (S^{j-1}: split and diagonal flags, subdivision, swaps; codec_shared.h) gives
// the later stages the fine level and the wavelet prediction of its new vertices from the coarse values
// (PredictLevel, wavelet/lifting.h); the position stage codes the details against that prediction
// (geometry_coder.h) and, on decoding, undoes the update step and makes the new vertices' values. An
// attribute stage (0.6 on, one per attribute of the header) codes the attribute's seams and values at the
// level (attributes/attribute_coder.h); it codes the base's values too, in the base's attribute chunk.
#ifndef DRACO_IWAVELET_CODEC_LEVEL_STAGES_H_
#define DRACO_IWAVELET_CODEC_LEVEL_STAGES_H_

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "draco/core/status.h"
#include "draco_iwavelet/bitstream/format.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/entropy/geometry_coder.h"
#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/mesh/int_position.h"
#include "draco_iwavelet/wavelet/lifting.h"

namespace draco_iwavelet {

// One attribute as the decoder holds it: per corner of its current level the index of its value, and the
// values (coded_components() integers each).
struct AttributeState {
  std::vector<uint32_t> corner_value;
  std::vector<int32_t> values;
};

// One attribute at one level as the encoder gives it: its distinct values, and per corner of the coarse
// and the fine level the index of its value (coarse_value null for the base).
struct AttributeLevelValues {
  const std::vector<int32_t> *values = nullptr;
  const uint32_t *coarse_value = nullptr;
  const uint32_t *fine_value = nullptr;
};

// One level as its stages see it. The driver sets the first group for every level; the decoder's
// connectivity stage makes the subdivision (into `subdivided`) and points the second group at it, where
// the encoder, which has the level already, points them at its own; the prediction is made by the
// connectivity stage on either side.
struct LevelState {
  const FormatFeatures *features = nullptr;
  Predictor predictor = Predictor::kButterfly;
  bool lifting = false;                                     // the update step of eq. 19-20
  bool weighted_update = false;                             // with lifting: UpdateSupports' weights
  uint32_t base_vertices = 0;                               // the update never changes them
  const CornerTable *coarse = nullptr;                      // level j - 1
  const std::vector<IntPosition> *coarse_values = nullptr;  // as the decoder holds them before level j

  // The subdivision: the new vertices' coarse edges and their corners, the new vertex of each coarse
  // corner's edge (SubdivisionResult), and level j itself, its swaps undone.
  const std::vector<std::array<VertexIndex, 2>> *parents = nullptr;
  const std::vector<CornerIndex> *parent_corners = nullptr;
  const std::vector<VertexIndex> *edge_vertex = nullptr;
  const CornerTable *fine = nullptr;
  // The coarse faces' subdivision cases (the weighted update's K(tau)).
  const std::vector<uint8_t> *codes = nullptr;
  // With attributes: the coarse face of each fine face (FaceParents), and level j's positions as the
  // decoder has them after the position stage (the decoder points it at `values`). For the base: coarse,
  // parents and face_parent null, fine the base, fine_positions its positions.
  const std::vector<uint32_t> *face_parent = nullptr;
  const std::vector<IntPosition> *fine_positions = nullptr;

  // PredictLevel of the coarse values (the coarse values, then each new vertex's prediction) and its
  // rounding bits (with rounding contexts).
  std::vector<IntPosition> *predicted = nullptr;
  std::vector<uint8_t> *rounding = nullptr;

  // Encoder only. swap_corners: the corners the rounds were undone at (RebuiltLevel::swap_corners);
  // split_codes: gives the split and diagonal flags as coded (EncodeLevelCodes; the encoder makes them
  // once for both predictors); fine_values: level j's values, to take the details from (without the
  // update step), else `details` are given.
  const std::vector<std::vector<CornerIndex>> *swap_corners = nullptr;
  std::function<draco::StatusOr<const std::vector<uint8_t> *>()> split_codes;
  const std::vector<IntPosition> *fine_values = nullptr;
  std::vector<IntPosition> *details = nullptr;
  // Per attribute of the header.
  const std::vector<AttributeLevelValues> *attribute_values = nullptr;

  // Decoder only: the header's counts, which no level may exceed; the level's values (in: the coarse
  // ones, out: level j's); where the connectivity stage keeps the subdivision it makes.
  uint64_t max_faces = 0, max_vertices = 0;
  std::vector<IntPosition> *values = nullptr;
  SubdivisionResult *subdivided = nullptr;
  std::vector<uint32_t> *face_parent_out = nullptr;   // where the connectivity stage puts face_parent
  std::vector<AttributeState> *attributes = nullptr;  // per attribute of the header: in coarse, out fine
};

// A stage's two halves, each in the library of its side (level_stages_encoder.cc in the encoder's,
// level_stages_decoder.cc in the decoder's, so that a decoder links none of the encoder's code).
class LevelStageEncoder {
 public:
  virtual ~LevelStageEncoder() = default;
  // Codes the stage's part of a level (every field of `level` set but the decoder's) into *chunk.
  virtual draco::Status Encode(LevelState *level, std::vector<uint8_t> *chunk) = 0;
  // Stages that code the base too (the attributes') do it here, before any level; the others leave
  // *chunk empty (the base's connectivity and positions are the embedded Draco stream).
  virtual draco::Status EncodeBase(LevelState * /*base*/, std::vector<uint8_t> *chunk) {
    chunk->clear();
    return draco::OkStatus();
  }
};

class LevelStageDecoder {
 public:
  virtual ~LevelStageDecoder() = default;
  // Reads the stage's chunk, all of its bytes and no more. Safe for untrusted input.
  virtual draco::Status Decode(LevelState *level, const uint8_t *chunk, size_t size) = 0;
  // What EncodeBase wrote; false from stages without a base part (they must not be given one).
  virtual bool CodesBase() const { return false; }
  virtual draco::Status DecodeBase(LevelState * /*base*/, const uint8_t * /*chunk*/, size_t /*size*/) {
    return draco::OkStatus();
  }
  // A level cut short (a stream's prefix): the bytes of the chunk that are there. Only the position stage
  // takes one (its exactly decoded details, the other new vertices at their prediction; *exact the
  // number decoded exactly); the others refuse it.
  virtual draco::Status DecodePrefix(LevelState * /*level*/, const uint8_t * /*chunk*/, size_t /*size*/,
                                     size_t * /*exact*/) {
    return draco::Status(draco::Status::DRACO_ERROR, "this stage does not decode a level cut short");
  }
};

// The stages of a stream, in chunk order: connectivity, positions, then one per attribute. One set per
// stream and side (a stage may carry state from level to level, as the position stage's adaptive models
// do). As many as a level has chunks (kLevelChunks plus the attributes); the drivers check it.
std::vector<std::unique_ptr<LevelStageEncoder>> MakeLevelStageEncoders(
    const FormatFeatures &features, const std::vector<AttributeDescriptor> &attributes);
std::vector<std::unique_ptr<LevelStageDecoder>> MakeLevelStageDecoders(
    const FormatFeatures &features, const std::vector<AttributeDescriptor> &attributes);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_LEVEL_STAGES_H_
