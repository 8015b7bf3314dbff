#include "draco_iwavelet/codec/attribute_encoder.h"

#include <memory>
#include <string>

#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/codec/level_stages.h"
#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/mesh/corner_matching.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

}  // namespace

void CoarseCornerValues(const CornerTable &coarse, const CornerTable &fine, const std::vector<uint32_t> &face_parent,
                        const std::vector<uint32_t> &fine_value, std::vector<uint32_t> *coarse_value) {
  coarse_value->assign(coarse.num_corners(), UINT32_MAX);
  const uint32_t first_new = coarse.num_vertices();
  for (uint32_t f = 0; f < fine.num_faces(); ++f) {
    const CornerIndex first = FirstCorner(FaceIndex(face_parent[f]));
    for (uint32_t k = 0; k < 3; ++k) {
      const VertexIndex v = fine.Vertex(CornerIndex(3 * f + k));
      if (v.value() >= first_new) continue;
      for (uint32_t i = 0; i < 3; ++i) {
        uint32_t &value = (*coarse_value)[first.value() + i];
        if (coarse.Vertex(first + i) == v && value == UINT32_MAX) value = fine_value[3 * f + k];
      }
    }
  }
  for (uint32_t c = 0; c < coarse.num_corners(); ++c) {
    uint32_t &value = (*coarse_value)[c];
    if (value == UINT32_MAX) value = fine_value[fine.VertexCorner(coarse.Vertex(CornerIndex(c))).value()];
  }
}

draco::StatusOr<std::vector<uint32_t>> FinestInputCorners(const CornerTable &finest,
                                                          const std::vector<VertexIndex> &input_vertex,
                                                          const CornerTable &input) {
  std::vector<Face> finest_faces = finest.Faces();
  for (Face &t : finest_faces) {
    for (VertexIndex &v : t) v = input_vertex[v.value()];
  }
  return MatchCorners(finest_faces, input.Faces());
}

draco::StatusOr<AttributeChunks> EncodeAttributes(const EncoderAttributes &attributes, const FormatFeatures &features,
                                                  const AttributeLevels &levels) {
  const size_t num_attributes = attributes.descriptors.size();
  const size_t num_levels = levels.meshes.size() - 1;  // after the base
  AttributeChunks out;
  out.bytes.assign(num_attributes, 0);
  out.levels.resize(num_levels);
  if (num_attributes == 0) return out;
  // The finest level's corners as the input's, then every level's values from the finest down:
  // corner_values[a][j], attribute a's value per corner of level j.
  if (levels.finest_input_corners == nullptr) return Error("the finest level's input corners are missing");
  const std::vector<uint32_t> &match = *levels.finest_input_corners;
  std::vector<std::vector<uint32_t>> face_parents(num_levels);
  for (size_t j = 0; j < num_levels; ++j) FaceParents(*levels.codes[j], &face_parents[j]);
  std::vector<std::vector<std::vector<uint32_t>>> corner_values(num_attributes);
  for (size_t a = 0; a < num_attributes; ++a) {
    std::vector<std::vector<uint32_t>> &values = corner_values[a];
    values.resize(num_levels + 1);
    values[num_levels].resize(match.size());
    for (size_t c = 0; c < match.size(); ++c) values[num_levels][c] = attributes.corner_values[a][match[c]];
    for (size_t j = num_levels; j-- > 0;) {
      CoarseCornerValues(*levels.meshes[j], *levels.meshes[j + 1], face_parents[j], values[j + 1], &values[j]);
    }
  }

  // The chunks, through the attribute stages: the base's first (their coders carry on from there).
  std::vector<std::unique_ptr<LevelStageEncoder>> stages = MakeLevelStageEncoders(features, attributes.descriptors);
  if (stages.size() != kLevelChunks + num_attributes) return Error("the level stages do not match the attributes");
  std::vector<AttributeLevelValues> level_values(num_attributes);
  LevelState base;
  base.features = &features;
  base.fine = levels.meshes[0];
  base.fine_positions = levels.positions[0];
  base.attribute_values = &level_values;
  ByteWriter base_chunks;
  std::vector<uint8_t> chunk;
  for (size_t a = 0; a < num_attributes; ++a) {
    level_values[a] = {&attributes.values[a], nullptr, corner_values[a][0].data()};
    DRACO_RETURN_IF_ERROR(stages[kLevelChunks + a]->EncodeBase(&base, &chunk));
    base_chunks.PutChunk(chunk);
    out.bytes[a] += chunk.size();
  }
  out.base = base_chunks.data();
  for (size_t j = 0; j < num_levels; ++j) {
    LevelState level;
    level.features = &features;
    level.coarse = levels.meshes[j];
    level.fine = levels.meshes[j + 1];
    level.parents = levels.parents[j];
    level.face_parent = &face_parents[j];
    level.fine_positions = levels.positions[j + 1];
    level.attribute_values = &level_values;
    for (size_t a = 0; a < num_attributes; ++a) {
      level_values[a] = {&attributes.values[a], corner_values[a][j].data(), corner_values[a][j + 1].data()};
      DRACO_RETURN_IF_ERROR(stages[kLevelChunks + a]->Encode(&level, &chunk));
      out.bytes[a] += chunk.size();
      out.levels[j].push_back(chunk);
    }
  }
  return out;
}

}  // namespace draco_iwavelet
