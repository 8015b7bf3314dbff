// The decoding halves of the level stages (level_stages.h).
#include <string>

#include "draco/core/decoder_buffer.h"
#include "draco_iwavelet/attributes/attribute_coder.h"
#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/codec/level_stages.h"
#include "draco_iwavelet/hierarchy/subdivision_cases.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// Whether the stream's connectivity contexts or geometry coder read the new vertices' predictions (0.2 on).
bool UsesPredictions(const FormatFeatures &features) {
  return features.geometric_contexts || features.context_geometry;
}

// S^{j-1}: the split and diagonal flags, the subdivision they give, the prediction of the new vertices,
// then the swaps undone on the subdivided mesh.
class ConnectivityStageDecoder final : public LevelStageDecoder {
 public:
  draco::Status Decode(LevelState *level, const uint8_t *chunk, size_t size) override {
    const FormatFeatures &features = *level->features;
    const CornerTable &coarse = *level->coarse;
    draco::DecoderBuffer in = DracoDecoderBuffer(chunk, size);
    ConnectivityPositions positions = {level->coarse_values, nullptr, coarse.num_vertices()};
    DRACO_RETURN_IF_ERROR(DecodeCodes(features, coarse, positions, &in, &codes_, &code_models_));
    uint64_t fine_faces = 0;
    for (const uint8_t code : codes_) fine_faces += NumFineFaces(code);
    if (fine_faces > level->max_faces) {
      return Error("grows beyond the declared " + std::to_string(level->max_faces) + " faces");
    }
    DRACO_RETURN_IF_ERROR(Subdivide(coarse, codes_, level->subdivided));
    if (level->face_parent_out != nullptr) {
      FaceParents(codes_, level->face_parent_out);
      level->face_parent = level->face_parent_out;
    }
    SubdivisionResult &sub = *level->subdivided;
    if (sub.mesh.num_vertices() > level->max_vertices) return Error("more vertices than declared");
    level->parents = &sub.parents;
    level->parent_corners = &sub.parent_corners;
    level->edge_vertex = &sub.edge_vertex;
    level->fine = &sub.mesh;
    level->codes = &codes_;
    // The swaps, with contexts from the coarse positions and the predictions of the new vertices.
    if (UsesPredictions(features)) {
      PredictLevel(level->predictor, coarse, *level->coarse_values, sub.parents, sub.parent_corners, level->predicted,
                   features.rounding_contexts ? level->rounding : nullptr);
      positions.fine_values = level->predicted;
    }
    DRACO_RETURN_IF_ERROR(DecodeAndUndoSwaps(features, positions, &in, &sub.mesh, &swap_models_));
    if (in.remaining_size() != 0) {
      return Error("the connectivity chunk has " + std::to_string(in.remaining_size()) + " bytes after its flags");
    }
    return draco::OkStatus();
  }

 private:
  std::vector<uint8_t> codes_;
  CodeModels code_models_;  // carried from level to level (0.9 on)
  SwapModels swap_models_;  // likewise
};

// The details of the new vertices, the update step undone on the coarse values, the new values made.
class PositionStageDecoder final : public LevelStageDecoder {
 public:
  explicit PositionStageDecoder(const FormatFeatures &features)
      : coder_(features.rounding_contexts, features.geometry_modes) {}

  draco::Status Decode(LevelState *level, const uint8_t *chunk, size_t size) override {
    return Run(level, chunk, size, nullptr);
  }
  draco::Status DecodePrefix(LevelState *level, const uint8_t *chunk, size_t size, size_t *exact) override {
    // With the update step, the update of the details it holds is undone (the others' is unknown: 0).
    if (!level->features->context_geometry) return Error("a level cut short decodes only with 0.2's details");
    return Run(level, chunk, size, exact);
  }

 private:
  // With `exact`, the chunk may be cut short (DecodePrefix).
  draco::Status Run(LevelState *level, const uint8_t *chunk, size_t size, size_t *exact) {
    const FormatFeatures &features = *level->features;
    const CornerTable &coarse = *level->coarse;
    std::vector<IntPosition> &values = *level->values;
    const bool predictions = UsesPredictions(features);
    if (!features.context_geometry) {
      // 0.1: Draco's symbol coder, no context.
      draco::DecoderBuffer buffer = DracoDecoderBuffer(chunk, size);
      DRACO_RETURN_IF_ERROR(DecodeDetails(level->parents->size(), &buffer, &details_));
    } else {
      const LevelGeometry geometry = {&coarse,
                                      &values,
                                      level->parents,
                                      level->parent_corners,
                                      level->edge_vertex,
                                      level->fine,
                                      level->predictor,
                                      predictions ? level->predicted : nullptr,
                                      predictions ? level->rounding : nullptr};
      if (exact != nullptr) {
        DRACO_RETURN_IF_ERROR(coder_.DecodePrefix(geometry, chunk, size, &details_, exact));
      } else {
        DRACO_RETURN_IF_ERROR(coder_.Decode(geometry, chunk, size, &details_));
      }
    }
    if (level->lifting) {
      if (!ComputeLevelUpdate(level->weighted_update, coarse, level->codes, *level->fine, *level->parents, details_,
                              level->base_vertices, &supports_, &update_)) {
        return Error("the update's supports do not match the level");
      }
      if (!SubtractUpdate(update_, &values)) return Error("a value leaves the 32-bit range");
    }
    values.resize(level->fine->num_vertices());
    if (features.context_geometry && !level->lifting) {
      // Every new vertex is predicted from these same values already (the connectivity stage's).
      const uint32_t first_new = coarse.num_vertices();
      const std::vector<IntPosition> &predicted = *level->predicted;
      if (predicted.size() != first_new + details_.size() || values.size() != first_new + details_.size()) {
        return Error("inconsistent level");
      }
      for (size_t k = 0; k < details_.size(); ++k) {
        for (int i = 0; i < 3; ++i) {
          const int64_t v = int64_t{predicted[first_new + k][i]} + details_[k][i];
          if (v < INT32_MIN || v > INT32_MAX) return Error("a detail leaves the 32-bit range");
          values[first_new + k][i] = static_cast<int32_t>(v);
        }
      }
    } else if (!SynthesizeLevel(level->predictor, coarse, *level->parents, *level->parent_corners, details_, &values)) {
      return Error("a detail leaves the 32-bit range");
    }
    return draco::OkStatus();
  }

  GeometryCoder coder_;  // its models carry over from level to level
  std::vector<IntPosition> details_, update_;
  UpdateSupports supports_;
};

// One attribute's seams and values at the level, and at the base.
class AttributeStageDecoder final : public LevelStageDecoder {
 public:
  AttributeStageDecoder(size_t index, const std::vector<AttributeDescriptor> &descriptors,
                        const FormatFeatures &features)
      : index_(index), descriptor_(descriptors[index]), coder_(descriptor_, features) {
    if (descriptor_.normal_reference != 0) normal_bits_ = descriptors[descriptor_.normal_reference - 1].bits;
  }

  draco::Status Decode(LevelState *level, const uint8_t *chunk, size_t size) override {
    AttributeLevel at = {level->coarse, level->fine, level->face_parent, level->parents, level->fine_positions, {}, {}};
    DRACO_RETURN_IF_ERROR(AddSources(*level, &at));
    AttributeState &state = (*level->attributes)[index_];
    return coder_.Decode(at, chunk, size, &state.corner_value, &state.values);
  }
  bool CodesBase() const override { return true; }
  draco::Status DecodeBase(LevelState *base, const uint8_t *chunk, size_t size) override {
    AttributeLevel at = {nullptr, base->fine, nullptr, nullptr, base->fine_positions, {}, {}};
    DRACO_RETURN_IF_ERROR(AddSources(*base, &at));
    AttributeState &state = (*base->attributes)[index_];
    state.corner_value.clear();
    state.values.clear();
    return coder_.Decode(at, chunk, size, &state.corner_value, &state.values);
  }

 private:
  // The fine level's values of the attributes this one is predicted with (the header puts them before
  // it, so their chunks of the level are decoded).
  draco::Status AddSources(const LevelState &level, AttributeLevel *at) const {
    const auto source = [&](uint8_t reference, int bits, AttributeSource *out) {
      const AttributeState &state = (*level.attributes)[reference - 1];
      if (state.corner_value.size() != level.fine->num_corners()) return Error("a referenced attribute is missing");
      *out = {state.corner_value.data(), state.values.data(), bits};
      return draco::OkStatus();
    };
    if (descriptor_.uv_reference != 0) DRACO_RETURN_IF_ERROR(source(descriptor_.uv_reference, 0, &at->uv));
    if (descriptor_.normal_reference != 0) {
      DRACO_RETURN_IF_ERROR(source(descriptor_.normal_reference, normal_bits_, &at->normal));
    }
    return draco::OkStatus();
  }

  const size_t index_;
  const AttributeDescriptor descriptor_;
  int normal_bits_ = 0;
  AttributeCoder coder_;  // its models carry over from the base through every level
};

}  // namespace

std::vector<std::unique_ptr<LevelStageDecoder>> MakeLevelStageDecoders(
    const FormatFeatures &features, const std::vector<AttributeDescriptor> &attributes) {
  std::vector<std::unique_ptr<LevelStageDecoder>> stages;
  stages.push_back(std::make_unique<ConnectivityStageDecoder>());
  stages.push_back(std::make_unique<PositionStageDecoder>(features));
  for (size_t i = 0; i < attributes.size(); ++i) {
    stages.push_back(std::make_unique<AttributeStageDecoder>(i, attributes, features));
  }
  return stages;
}

}  // namespace draco_iwavelet
