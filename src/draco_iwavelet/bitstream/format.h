// The format's identity and its versions: the magic, the version an encoder writes, the oldest a decoder
// reads, and what each version codes differently. FeaturesOfVersion is the only place in the project
// that branches on the version number; everything else asks the FormatFeatures it returns.
// The bitstream is specified in docs/bitstream.md.
#ifndef DRACO_IWAVELET_BITSTREAM_FORMAT_H_
#define DRACO_IWAVELET_BITSTREAM_FORMAT_H_

#include <cstddef>
#include <cstdint>

#include "draco/core/status_or.h"

namespace draco_iwavelet {

constexpr char kMagic[4] = {'I', 'W', 'V', 'L'};
constexpr uint8_t kVersionMajor = 0;
// The version the encoder writes by default. A decoder reads 0.1 to 0.9.
constexpr uint8_t kVersionMinor = 9;
constexpr uint8_t kOldestVersionMinor = 1;
constexpr uint32_t kMaxLevels = 64;
// No stream has more faces, whatever a decoder's limit: Draco and the corner tables count corners in
// 32-bit integers (3 faces + 3 stays below 2^31).
constexpr uint64_t kMaxStreamFaces = 0x7fffffff / 3 - 1;
// The chunks of a level, one per stage of codec/level_stages.h: connectivity, then positions, then (0.6
// on) one per attribute of the header.
constexpr size_t kLevelChunks = 2;
// Attributes besides the positions a stream may declare (0.6 on).
constexpr size_t kMaxAttributes = 32;
// The embedded Draco base stream carries positions at no more than this many bits (Draco's symbol coder
// slows down sharply on larger values); the bits below follow in a chunk of their own.
constexpr int kBaseDracoBits = 16;
inline int BaseLowBits(int quantization_bits) {
  return quantization_bits > kBaseDracoBits ? quantization_bits - kBaseDracoBits : 0;
}

struct FormatFeatures {
  // 0.2 on: the split flags cover every edge, boundary edges included; 0.1 codes interior edges only
  // (its encoder never split a boundary edge).
  bool split_boundary_edges = true;
  // 0.2 on: split, diagonal and swap flags go through the adaptive binary range coder
  // (entropy/range_coder.h) with contexts from the geometry the decoder already has (the coarse positions
  // for the split flags, the new level's positions for the swaps); 0.1 uses Draco's rANS bit coders.
  bool geometric_contexts = true;
  // 0.2 on: the geometry chunk is entropy/geometry_coder's (tangent-plane, neighbour and ring predictions,
  // range-coded); 0.1 uses Draco's symbol coder (DecodeDetails in codec_shared.h).
  bool context_geometry = true;
  // 0.3 on: the split flags' contexts also count the faces about the edge's ends (SplitFlagModels).
  bool fan_split_contexts = true;
  // 0.4 on: the details' bit lengths and signs in the context of the prediction's rounding bit
  // (GeometryCoder's rounding_contexts).
  bool rounding_contexts = true;
  // 0.5 on: a flags byte in the header (bit 0: checksums), each level framed as one chunk holding its
  // connectivity and geometry chunks (so a loader knows a level's size from its first bytes), and, when
  // the checksum flag is set, a CRC-32 after the base and after every level (bitstream/checksum.h).
  bool level_frames = true;
  // 0.6 on: the header lists the attributes besides the positions (bitstream/header.h), the base has one
  // more chunk with their base values, and each level frame one more chunk per attribute
  // (attributes/attribute_coder.h).
  bool attributes = true;
  // 0.7 on: a TANGENT attribute's header entry names the texture coordinates and the normals it is
  // predicted with (attributes earlier in the list), and its chunks may predict the tangent's direction
  // from them and the level's positions (prediction mode 3, attributes/attribute_coder.h).
  bool attribute_references = true;
  // 0.7 on: the header's lifting byte may be 2, the update step weighted by the faces of eq. 9's K(tau)
  // (wavelet/lifting.h, UpdateSupports).
  bool weighted_update = true;
  // 0.7 on: a new vertex's normal residuals in the context of its parents' distance from its prediction
  // (attributes/attribute_coder.h).
  bool normal_parent_contexts = true;
  // 0.7 on: an attribute value's residual class, for an affine prediction from its parents, by how far
  // the prediction lies from the parents' midpoint (else by the parents' difference).
  bool affine_deviation_contexts = true;
  // 0.8 on: each level's geometry chunk starts with a mode byte, the share of the ring prediction and
  // whether the neighbour prediction is used (entropy/geometry_coder.h, GeometryMode); before, every level
  // has 7/8 and the neighbours.
  bool geometry_modes = true;
  // 0.8 on: a 3:1 face's diagonal flag by which of its two diagonals is the shorter (DiagonalClass).
  bool diagonal_contexts = true;
  // 0.8 on: the split flags' contexts also by whether a neighbouring edge is known unsplit (SplitFlagModels).
  bool unsplit_contexts = true;
  // 0.9 on: the split flags' contexts also by the angles opposite the edge (AngleClass).
  bool angle_contexts = true;
  // 0.9 on: the split, diagonal and swap flags' models carry over from one level to the next, the swap
  // flags' also from one flag round to the next (CodeModels); before, every level and round starts with
  // fresh ones.
  bool carried_flag_models = true;
  // 0.9 on: the header's flag bit 1, faces of the finest level turned round: the encoder orients the
  // input's faces consistently (mesh/face_orientation.h) and the stream records which it turned, in one
  // more chunk of the finest level (codec/reversed_faces.h), so that the decoder turns them back.
  bool reversed_faces = true;
};

// The features of version major.minor; an error naming the version for one this decoder does not read.
draco::StatusOr<FormatFeatures> FeaturesOfVersion(uint8_t major, uint8_t minor);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_BITSTREAM_FORMAT_H_
