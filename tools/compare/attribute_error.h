// The error of a decoded mesh's attributes against the input's, corner by corner, for iwavelet_compare.
//
// The decoded faces are a renumbering of the input's triangles (after Draco's clean-up: the faces with a
// repeated position value dropped; non-manifold vertices split), over positions quantized on the codec's
// grid. So both sides' positions are put on that grid (the input's quantized as the codec quantizes them;
// each decoded float looked up among the dequantized input values, which it is one of), and a face is
// identified by its three grid points in their least rotation (orientation kept). Faces with the same
// three grid points (duplicated faces, or faces that quantization made equal) are paired by the least
// attribute difference; faces left over are tried again with either orientation (counted as flipped),
// and what still has no partner is counted as unmatched on either side. Within a matched pair the corners
// are taken in the rotation (or, flipped, the permutation) that maps the grid points onto each other, the
// one of least attribute difference where two corners share a grid point.
//
// Per attribute: normals as the angle in degrees between the input's and the decoded normal (both
// normalized; corners whose normal has length 0 are skipped); texture coordinates (floats) as the distance
// in texels of a texture_size x texture_size texture; every other attribute as the absolute difference of
// each component, as stored (integers in their own units, e.g. 0..255 for uint8 colours).
#ifndef DRACO_IWAVELET_TOOLS_COMPARE_ATTRIBUTE_ERROR_H_
#define DRACO_IWAVELET_TOOLS_COMPARE_ATTRIBUTE_ERROR_H_

#include <cstdint>
#include <string>
#include <vector>

#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/wavelet/quantization.h"

namespace draco_iwavelet {

enum class AttributeErrorUnit {
  kDegrees,   // normals: the angle between input and decoded direction
  kTexels,    // texture coordinates: the distance times texture_size
  kAbsolute,  // the rest: the absolute difference per component, as stored
};
// "degrees", "texels", "absolute".
const char *AttributeErrorUnitName(AttributeErrorUnit unit);

struct AttributeError {
  AttributeErrorUnit unit = AttributeErrorUnit::kAbsolute;
  double mean = 0, max = 0;               // over the corners measured (kAbsolute: mean over their components too)
  std::vector<double> max_per_component;  // the largest absolute difference of each component, as stored
  uint64_t corners = 0;                   // measured
  uint64_t skipped_corners = 0;           // normals of length 0 on either side: no direction to compare
};

struct FaceMatching {
  uint64_t input_faces = 0;    // the input's faces without a repeated position value (those Draco keeps)
  uint64_t decoded_faces = 0;  // all of the decoded mesh's
  uint64_t matched_faces = 0;
  uint64_t flipped_faces = 0;    // of matched_faces: matched with the other orientation only
  uint64_t ambiguous_faces = 0;  // of matched_faces: one of several on the same three grid points
  uint64_t unmatched_input_faces = 0, unmatched_decoded_faces = 0;
};

struct AttributeErrors {
  FaceMatching faces;
  std::vector<AttributeError> errors;  // one per entry of `attribute_ids`
};

struct AttributeErrorOptions {
  int texture_size = 1024;
};

// The errors of the input's attributes `attribute_ids` (ids in `input`, not POSITION) as `decoded` holds
// them. The decoded attribute of an input attribute is the one with its unique id, else the one of its
// type at the same place among the attributes of that type. `grid`: the quantization of the positions
// that `decoded` went through. Fails when `decoded` lacks one of the attributes, or a side has no
// positions.
draco::StatusOr<AttributeErrors> MeasureAttributeErrors(const draco::Mesh &input, const draco::Mesh &decoded,
                                                        const QuantizationParams &grid,
                                                        const std::vector<int> &attribute_ids,
                                                        const AttributeErrorOptions &options = {});

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TOOLS_COMPARE_ATTRIBUTE_ERROR_H_
