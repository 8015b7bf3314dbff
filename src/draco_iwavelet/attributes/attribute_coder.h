// One attribute through the hierarchy (format 0.6 on; docs/bitstream.md, "Attribute chunk"). At every level
// the attribute's values live on the corners: a vertex has one value per wedge, the fan of its corners
// between two seam edges (edges whose faces disagree on the value at either end) or boundary edges. A
// level's chunk holds, range coded (entropy/range_coder.h), after two bits of prediction mode:
//  1. a seam flag per interior edge of the level, in the context of what the edge was one level down (a
//     half or the whole of a coarse seam edge, of a coarse edge that was no seam, an edge inside a coarse
//     face), of the angle between its faces and of whether its ends lie on coarse seams;
//  2. per wedge, in three passes: the coarse vertices' wedges, each with whether it keeps the value the
//     vertex had in the coarse face around it; the new vertices', each as its difference from the
//     prediction of its parents' values in its own faces through the affine map that takes the coarse
//     triangle's positions to its values, applied to the new vertex's position (a texture atlas, a colour
//     gradient is locally affine in the surface; all in integers); then the coarse wedges that did not
//     keep their value (a seam new at the level), from the values coded around them.
// Normals are predicted from the geometry of their wedge instead, in the frame of that prediction;
// tangents (0.7 on, prediction mode 3) from the direction in which their texture coordinates grow over
// the wedge's faces, orthogonal to the wedge's normal (both attributes coded before them). 0.7 also
// classes a new vertex's residuals by how far its affine prediction lies from its parents' midpoint, and a
// new normal's by how far its parents' normals lie from its prediction. The
// base is coded as one pass, every vertex predicted from the wedges decoded before it. Encoder and decoder
// run the same template, so they cannot disagree.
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

// Another attribute's values at the fine level, decoded before this one's (a tangent's texture coordinates
// and normals): per fine corner the index of its value, and the values.
struct AttributeSource {
  const uint32_t *corner_value = nullptr;
  const int32_t *values = nullptr;
  int bits = 0;  // normals: their octahedral quantization bits
};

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
  // 0.7 on, a tangent's references (AttributeDescriptor::uv_reference, normal_reference): null when none.
  AttributeSource uv, normal;
};

// The coder of one attribute, its models carried from the base through every level: one per attribute
// and stream, used for the base, then levels 1, 2, ... in order by the encoder and the decoder alike.
class AttributeCoder {
 public:
  // `features`: the stream's version's (0.7's contexts: normal_parent_contexts, affine_deviation_contexts).
  AttributeCoder(const AttributeDescriptor &descriptor, const FormatFeatures &features);

  // Codes level.fine's values: fine_value[c] for every corner c of level.fine, coarse_value[c] every
  // corner of level.coarse (null for the base), both indices into `values` (coded_components() integers
  // each, no value twice). *out gets the chunk (its old bytes are replaced).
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
  FormatFeatures features_;
  int mode_ = 1;  // the prediction mode of the chunk being coded (its first two bits)
  // Tangents with texture coordinates (mode 3): the map of a unit direction's components to coded
  // integers, q = round((scale d + offset[k]) / 2^kTangentFixedBits), from the header's quantization;
  // tangent_scale_ 0 when the mode is not open to the attribute.
  static constexpr int kTangentFixedBits = 20;
  int64_t tangent_scale_ = 0;
  int64_t tangent_offset_[3] = {0, 0, 0};
  draco::OctahedronToolBox normal_octahedron_;  // the referenced normals' (tangents only)
  BitModel seam_models_[kSeamContexts][3][3];   // [context][dihedral class][ends on a coarse seam]
  BitModel keep_models_[2];                     // a coarse vertex's wedge keeps its value: [the coarse face holds it]
  BitModel face_value_models_[2];               // a one-corner wedge has another corner's value: [base]
  BitModel orientation_models_[2];              // texture coordinates by shape: the other side [the guess had a face]
  // [component][class][rounding][previous component's residual: 0, +-1, larger]
  Models models_[kMaxComponents][kValueClasses][2][3];
  draco::OctahedronToolBox octahedron_;  // normals only
  // Per level, reused: coarse seams per coarse corner, fine seams per fine corner, each fine corner's
  // state (0 in no wedge yet, 2 in the wedge being coded, 3 deferred, 1 coded), which fine vertices lie
  // on a coarse seam, the level's face normals (each component below 2^13), each coarse vertex's lowest
  // corner.
  std::vector<uint8_t> coarse_seam_, seam_, corner_state_, on_seam_;
  std::vector<std::array<int32_t, 3>> face_normals_;
  std::vector<CornerIndex> lowest_corner_;
  int64_t last_[kMaxComponents] = {0, 0, 0, 0};  // the last value coded (the base's first prediction)
  std::vector<uint32_t> wedge_corners_, coarse_copy_, deferred_;
  std::vector<size_t> deferred_ends_;
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_ATTRIBUTES_ATTRIBUTE_CODER_H_
