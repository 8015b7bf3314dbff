// One attribute through the hierarchy (format 0.6; docs/bitstream.md, "Attribute chunk"). At every level
// the attribute's values live on the corners: a vertex has one value per wedge, the fan of its corners
// between two seam edges (edges whose faces disagree on the value at either end) or boundary edges. A
// level's chunk holds, range coded (entropy/range_coder.h):
//  1. a seam flag per interior edge of the level, in the context of what the edge was one level down (a
//     half or the whole of a coarse seam edge, of a coarse edge that was no seam, an edge inside a coarse
//     face), so that seams that persist from level to level cost little;
//  2. per wedge, in the order of its first corner: for a vertex of the coarser level, whether the wedge
//     keeps the value that vertex had in the coarse face around it (else the difference from it); for a
//     new vertex, its value's difference from the prediction of its parents in that coarse face, through
//     the affine map that takes the coarse triangle's positions to its values, applied to the new
//     vertex's position (a texture atlas, a colour gradient or a normal field is locally affine in the
//     surface; all in integers).
// The base is coded the same way, every vertex new and predicted from the wedges decoded before it.
// Encoder and decoder run the same template, so they cannot disagree.
#ifndef DRACO_IWAVELET_ATTRIBUTES_ATTRIBUTE_CODER_H_
#define DRACO_IWAVELET_ATTRIBUTES_ATTRIBUTE_CODER_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco/compression/attributes/normal_compression_utils.h"
#include "draco/core/status.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/entropy/range_coder.h"
#include "draco_iwavelet/entropy/value_coding.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/mesh/int_position.h"

namespace draco_iwavelet {

// The vector of L1 norm octahedron.center_value() whose octahedral coordinates (Draco's
// IntegerVectorToQuantizedOctahedralCoords) are (s, t): Draco's map is one to one on those vectors, and
// this is its inverse. False for coordinates no vector has. (Normals are coded in the frame of their
// prediction, which needs the vector back.)
bool OctahedralToVector(const draco::OctahedronToolBox &octahedron, int32_t s, int32_t t, int32_t *v);

// What both sides know of a level before its attribute chunks.
struct AttributeLevel {
  const CornerTable *coarse = nullptr;  // level j - 1; null for the base
  const CornerTable *fine = nullptr;    // level j (the base itself for the base)
  // Per face of `fine`, the coarse face it came from (FaceParents); null for the base.
  const std::vector<uint32_t> *face_parent = nullptr;
  // The coarse edge each new vertex splits (SubdivisionResult::parents); null for the base.
  const std::vector<std::array<VertexIndex, 2>> *parents = nullptr;
  // Level j's positions as the decoder has them once the level's positions are decoded.
  const std::vector<IntPosition> *positions = nullptr;
};

// The coder of one attribute, its models carried from the base through every level: one per attribute
// and stream, used for the base, then levels 1, 2, ... in order by the encoder and the decoder alike.
class AttributeCoder {
 public:
  explicit AttributeCoder(const AttributeDescriptor &descriptor);

  // Codes level.fine's values: fine_value[c] for every corner c of level.fine, coarse_value[c] every
  // corner of level.coarse (null for the base), both indices into `values` (coded_components() integers
  // each, no value twice). Appends the chunk to *out.
  draco::Status Encode(const AttributeLevel &level, const uint32_t *coarse_value, const uint32_t *fine_value,
                       const std::vector<int32_t> &values, std::vector<uint8_t> *out);
  // Reads exactly `size` bytes: *corner_value holds the coarse level's value per corner (empty for the
  // base) and gets the fine level's; the new values are appended to *values. Safe for untrusted input.
  draco::Status Decode(const AttributeLevel &level, const uint8_t *data, size_t size,
                       std::vector<uint32_t> *corner_value, std::vector<int32_t> *values);

  static constexpr int kSeamContexts = 5;
  static constexpr int kValueClasses = 18;
  static constexpr int kMaxComponents = 4;

 private:
  template <class Side>
  bool Code(const AttributeLevel &level, Side *side);

  struct Models {
    BitModel tree[8], zero_one, extra[8], mantissa[kMaxValueBitLength + 1], sign_one, sign_more;
  };

  AttributeDescriptor descriptor_;
  int components_;
  int mode_ = 1;                               // the prediction mode of the chunk being coded (its first two bits)
  BitModel seam_models_[kSeamContexts][3][3];  // [context][dihedral class][ends on a coarse seam]
  BitModel keep_models_[2];                    // a coarse vertex's wedge keeps its value: [the coarse face holds it]
  BitModel face_value_models_[2];
  BitModel orientation_models_[2];  // texture coordinates by shape: the other side [the guess had a face] // a
                                    // one-corner wedge has another corner's value: [base]
  // [component][class][rounding][previous component's residual: 0, +-1, larger]
  Models models_[kMaxComponents][kValueClasses][2][3];
  // Per level, reused: coarse seams per coarse corner, fine seams per fine corner, each fine corner's
  // wedge's value (kUnset until its wedge is coded).
  draco::OctahedronToolBox octahedron_;  // normals only
  std::vector<uint8_t> coarse_seam_, seam_, seam_done_, on_seam_;
  std::vector<std::array<int32_t, 3>> face_normals_;
  std::vector<CornerIndex> lowest_corner_;  // per coarse vertex  // of the level's faces, each component below 2^13
  int64_t last_[kMaxComponents] = {0, 0, 0, 0};  // the last value coded (the base's first prediction)
  std::vector<uint32_t> wedge_corners_, coarse_copy_, deferred_;
  std::vector<size_t> deferred_ends_;
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_ATTRIBUTES_ATTRIBUTE_CODER_H_
