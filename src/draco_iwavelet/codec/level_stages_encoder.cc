// The encoding halves of the level stages (level_stages.h).
#include <string>

#include "draco/core/encoder_buffer.h"
#include "draco_iwavelet/attributes/attribute_coder.h"
#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/codec/level_stages.h"

namespace draco_iwavelet {
namespace {

// S^{j-1}: the prediction of the new vertices (for the swap contexts, and for the later stages), the
// swap rounds from the level with all of them undone, then the split and diagonal flags before them.
class ConnectivityStageEncoder final : public LevelStageEncoder {
 public:
  draco::Status Encode(LevelState *level, std::vector<uint8_t> *chunk) override {
    const FormatFeatures &features = *level->features;
    const CornerTable &coarse = *level->coarse;
    PredictLevel(level->predictor, coarse, *level->coarse_values, *level->parents, *level->parent_corners,
                 level->predicted, features.rounding_contexts ? level->rounding : nullptr);
    draco::EncoderBuffer swaps;
    const ConnectivityPositions positions = {level->coarse_values, level->predicted, coarse.num_vertices()};
    DRACO_RETURN_IF_ERROR(
        EncodeUndoneLevelSwaps(features, *level->fine, *level->swap_corners, positions, &swaps, &swap_models_));
    if (!level->split_codes) {
      return draco::Status(draco::Status::DRACO_ERROR, "the connectivity stage needs the level's split codes");
    }
    DRACO_ASSIGN_OR_RETURN(const std::vector<uint8_t> *codes, level->split_codes());
    chunk->assign(codes->begin(), codes->end());
    chunk->insert(chunk->end(), swaps.data(), swaps.data() + swaps.size());
    return draco::OkStatus();
  }

 private:
  SwapModels swap_models_;  // carried from level to level (0.9 on)
};

// The details of the new vertices against the connectivity stage's prediction (without the update
// step: level j's values minus it, which spares a second prediction of every new vertex). From 0.8 on
// each level is coded in every mode of kTriedGeometryModes, each with a copy of the coder, and the
// smallest chunk is kept with its copy.
class PositionStageEncoder final : public LevelStageEncoder {
 public:
  explicit PositionStageEncoder(const FormatFeatures &features)
      : coder_(features.rounding_contexts, features.geometry_modes), level_modes_(features.geometry_modes) {}

  draco::Status Encode(LevelState *level, std::vector<uint8_t> *chunk) override {
    const CornerTable &coarse = *level->coarse;
    std::vector<IntPosition> &details = *level->details;
    if (level->fine_values != nullptr) {
      const uint32_t first_new = coarse.num_vertices();
      const std::vector<IntPosition> &fine = *level->fine_values, &predicted = *level->predicted;
      details.resize(level->parents->size());
      for (size_t k = 0; k < details.size(); ++k) {
        const IntPosition &v = fine[first_new + k], &p = predicted[first_new + k];
        for (int i = 0; i < 3; ++i) details[k][i] = static_cast<int32_t>(int64_t{v[i]} - p[i]);
      }
    }
    const LevelGeometry geometry = {
        &coarse,     level->coarse_values, level->parents,   level->parent_corners, level->edge_vertex,
        level->fine, level->predictor,     level->predicted, level->rounding};
    chunk->clear();
    if (!level_modes_) return coder_.Encode(geometry, details, chunk);
    bool first = true;
    for (const GeometryMode &mode : kTriedGeometryModes) {
      GeometryCoder trial = coder_;
      trial_chunk_.clear();
      DRACO_RETURN_IF_ERROR(trial.Encode(geometry, details, &trial_chunk_, mode));
      if (first || trial_chunk_.size() < chunk->size()) {
        chunk->swap(trial_chunk_);
        best_ = std::move(trial);
        first = false;
      }
    }
    coder_ = std::move(best_);
    return draco::OkStatus();
  }

 private:
  // The modes tried per level: 7/8 of the ring (every level before 0.8) and 3/8, each with the neighbour
  // prediction, and neither (flat CAD parts). Measured on the 43 corpus meshes at qp 12, positions only:
  // 2,103,385 bytes with 7/8 alone, 2,037,608 with these three, 2,037,598 with 4/8 and 0/8 with the
  // neighbours instead of 3/8, 2,037,011 with nine modes; one mode per stream (the best of 0 and 7/8):
  // 2,084,154; two modes ({7/8}, neither) 2,030,742 against 2,029,011 with the final contexts. Each
  // level's geometry is coded three times: the coding stage about twice as long, the whole encode +2 to
  // +20 % (the coding runs beside the rebuild of the levels; dragon_vrip +8 %, bunny_closed +20 %).
  static constexpr GeometryMode kTriedGeometryModes[] = {{7, true}, {3, true}, {0, false}};
  GeometryCoder coder_, best_;  // the models carry over from level to level
  const bool level_modes_;
  std::vector<uint8_t> trial_chunk_;
};

// One attribute's seams and values at the level, and at the base.
class AttributeStageEncoder final : public LevelStageEncoder {
 public:
  AttributeStageEncoder(size_t index, const std::vector<AttributeDescriptor> &descriptors,
                        const FormatFeatures &features)
      : index_(index), descriptor_(descriptors[index]), coder_(descriptor_, features) {
    if (descriptor_.normal_reference != 0) normal_bits_ = descriptors[descriptor_.normal_reference - 1].bits;
  }

  draco::Status Encode(LevelState *level, std::vector<uint8_t> *chunk) override {
    AttributeLevel at = {level->coarse, level->fine, level->face_parent, level->parents, level->fine_positions, {}, {}};
    AddSources(*level, &at);
    const AttributeLevelValues &v = (*level->attribute_values)[index_];
    return coder_.Encode(at, v.coarse_value, v.fine_value, *v.values, chunk);
  }
  draco::Status EncodeBase(LevelState *base, std::vector<uint8_t> *chunk) override {
    AttributeLevel at = {nullptr, base->fine, nullptr, nullptr, base->fine_positions, {}, {}};
    AddSources(*base, &at);
    const AttributeLevelValues &v = (*base->attribute_values)[index_];
    return coder_.Encode(at, nullptr, v.fine_value, *v.values, chunk);
  }

 private:
  // The fine level's values of the attributes this one is predicted with (coded before it).
  void AddSources(const LevelState &level, AttributeLevel *at) const {
    const auto source = [&](uint8_t reference, int bits) {
      const AttributeLevelValues &v = (*level.attribute_values)[reference - 1];
      return AttributeSource{v.fine_value, v.values->data(), bits};
    };
    if (descriptor_.uv_reference != 0) at->uv = source(descriptor_.uv_reference, 0);
    if (descriptor_.normal_reference != 0) at->normal = source(descriptor_.normal_reference, normal_bits_);
  }

  const size_t index_;
  const AttributeDescriptor descriptor_;
  int normal_bits_ = 0;
  AttributeCoder coder_;  // its models carry over from the base through every level
};

}  // namespace

std::vector<std::unique_ptr<LevelStageEncoder>> MakeLevelStageEncoders(
    const FormatFeatures &features, const std::vector<AttributeDescriptor> &attributes) {
  std::vector<std::unique_ptr<LevelStageEncoder>> stages;
  stages.push_back(std::make_unique<ConnectivityStageEncoder>());
  stages.push_back(std::make_unique<PositionStageEncoder>(features));
  for (size_t i = 0; i < attributes.size(); ++i) {
    stages.push_back(std::make_unique<AttributeStageEncoder>(i, attributes, features));
  }
  return stages;
}

}  // namespace draco_iwavelet
