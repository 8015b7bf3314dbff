// The attributes through the encoder: every level's value per corner, derived from the finest level
// down, then the attribute stages' chunks (level_stages.h) of the base and of every level.
#ifndef DRACO_IWAVELET_CODEC_ATTRIBUTE_ENCODER_H_
#define DRACO_IWAVELET_CODEC_ATTRIBUTE_ENCODER_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/bitstream/format.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/mesh/int_position.h"

namespace draco_iwavelet {

// The attributes as the encoder codes them: per attribute its descriptor, its distinct values, and the
// value of every corner of the clean-up's mesh (mesh/draco_cleanup.h).
struct EncoderAttributes {
  std::vector<AttributeDescriptor> descriptors;
  std::vector<std::vector<int32_t>> values;
  std::vector<std::vector<uint32_t>> corner_values;
};

// The rebuilt hierarchy as the attribute stages read it, levels 0 (the base) to J (the input), in the
// decoder's numbering: each level's mesh and positions (as the decoder has them once the level's
// positions are decoded), and for j < J the codes S^j on level j's faces and the parents of level j + 1's
// new vertices; for every corner of level J, the corner of the clean-up's table it is (FinestInputCorners).
struct AttributeLevels {
  std::vector<const CornerTable *> meshes;
  std::vector<const std::vector<IntPosition> *> positions;
  std::vector<const std::vector<uint8_t> *> codes;
  std::vector<const std::vector<std::array<VertexIndex, 2>> *> parents;
  const std::vector<uint32_t> *finest_input_corners = nullptr;
};

// For every corner 3 f + k of `finest` (the rebuilt level J), the corner of `input` (the clean-up's
// table) it is, through the input vertex of each of its vertices; fails when the rebuilt finest level is
// not the input's faces. Both the attribute chunks and the reversed faces' chunk read the input's
// per-face and per-corner data through it.
draco::StatusOr<std::vector<uint32_t>> FinestInputCorners(const CornerTable &finest,
                                                          const std::vector<VertexIndex> &input_vertex,
                                                          const CornerTable &input);

struct AttributeChunks {
  std::vector<uint8_t> base;                              // the base's attribute chunk (one chunk each)
  std::vector<std::vector<std::vector<uint8_t>>> levels;  // levels[j][a]: level j + 1's chunk of attribute a
  std::vector<size_t> bytes;                              // per attribute, base and levels
};

// Level j's value per corner from level j + 1's: coarse corner (F, v) takes the value of v's corner in
// the first fine face that came from F and holds v (each fine face comes from one coarse face, so a
// wedge that does not change keeps its value); where swaps left no such face, the value of v's first
// fine corner. face_parent: FaceParents of S^j.
void CoarseCornerValues(const CornerTable &coarse, const CornerTable &fine, const std::vector<uint32_t> &face_parent,
                        const std::vector<uint32_t> &fine_value, std::vector<uint32_t> *coarse_value);

// The chunks of every attribute; attributes.corner_values follow the corners of the clean-up's table,
// levels.finest_input_corners maps level J's onto them.
draco::StatusOr<AttributeChunks> EncodeAttributes(const EncoderAttributes &attributes, const FormatFeatures &features,
                                                  const AttributeLevels &levels);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_ATTRIBUTE_ENCODER_H_
