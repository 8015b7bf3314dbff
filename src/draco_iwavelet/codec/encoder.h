// The iwavelet encoder: a draco::Mesh in, the progressive stream of docs/bitstream.md out.
#ifndef DRACO_IWAVELET_CODEC_ENCODER_H_
#define DRACO_IWAVELET_CODEC_ENCODER_H_

#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/attributes/attribute_quantization.h"
#include "draco_iwavelet/bitstream/format.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/mesh/draco_cleanup.h"
#include "draco_iwavelet/wavelet/lifting.h"

namespace draco_iwavelet {

// The hierarchy the encoder builds: it keeps a level only when the level removes at least a fifth of its
// faces (coarsening ratio 1.25), and does not retry stalled levels. A level that coarsens less costs more
// bits in its code and details than Draco's coding of its faces in the base, and adds almost nothing to
// the ladder of levels of detail. Measured at qp 12, total bytes of the 38 corpus meshes: HierarchyOptions'
// default (0.5 %, four retries) 1,889,358; without retries 1,885,714; then at 5 % 1,883,988, 10 %
// 1,880,965, 20 % 1,879,418 (no mesh larger than at the default), 30 % 1,877,204 with bases half as large
// again, 40 % 1,879,673, and at 50 % the irregular meshes keep no level at all. It also bounds the work:
// each level is at most 4/5 of the one before, so all of them together are at most 5 x the input.
// Levels of more than kCodecPartFaces faces are coarsened in parts (InverseSubdivisionOptions::part_faces),
// on EncoderOptions::threads threads. Measured at qp 12 against whole levels (interleaved runs, this
// project's 2-core machine): hierarchy stage dragon_vrip (871k faces) 1.21 -> 0.82 us a face,
// mc_gyroid_ball (648k) 1.01 -> 0.73; bytes +0.26 % and +0.87 % (the cut vertices stay one level longer).
// Parts of at most 2^18 faces cost +0.10 % and +0.55 % but leave levels of up to 262k faces whole and the
// stage ~12 % slower; at most 2^16, +0.49 % and +1.3 %, for about 5 % faster.
constexpr uint32_t kCodecPartFaces = 1u << 17;
HierarchyOptions CodecHierarchyOptions();

struct EncoderOptions {
  int quantization_bits = 11;  // 1..30, as draco_encoder -qp
  // 0..10, as draco_encoder -cl: Draco's effort on the base mesh. kAutoCompressionLevel (the default):
  // the smaller of Draco's streams at 7 (parallelogram prediction) and 10 (constrained multi-parallelogram),
  // which differ little on a small base but by up to 20 % on a large one.
  static constexpr int kAutoCompressionLevel = -1;
  int compression_level = kAutoCompressionLevel;
  Predictor predictor = Predictor::kButterfly;
  // Code the levels with both predictors and keep the smaller stream; `predictor` is then the first tried.
  bool choose_predictor = true;
  // The update step of eq. 19-20: prefixes about 25 % more accurate (RMS), lossless streams about 1.5 %
  // larger (six meshes at qp 12, docs/results.md), so off by default.
  bool lifting = false;
  // With lifting: the update weighted by the faces (UpdateSupports, eq. 9's K(tau)), where the format has
  // it (0.7 on; 0.6 and older get the uniform update). Measured on six meshes at qp 12 against the
  // uniform update: lossless -0.19 %, the prefixes' RMS error 1 to 8 % lower.
  bool weighted_update = true;
  // Leave out the coarsest levels where Draco's coding of a finer level (or of the input) as the base
  // costs less than those levels (searched coarse to fine until the estimate rises twice; kept only when
  // the stream gets smaller). Measured at qp 12 (format 0.1): -18.5 % over the 12 closed baseline meshes,
  // -28 % over the 8 open ones, but the coarsest level is then most of the mesh. By default only for
  // meshes of at most kSmallMeshFaces faces, where a progressive stream saves little and the fixed cost of
  // the levels weighs most (corpus, qp 12: cube_att 135 -> 91 bytes, test_nm 687 -> 467).
  enum class DropCoarseLevels : uint8_t { kNever, kSmallMeshes, kAlways };
  static constexpr uint32_t kSmallMeshFaces = 1024;
  DropCoarseLevels drop_costly_coarse_levels = DropCoarseLevels::kSmallMeshes;
  // Which hierarchy: where many new vertices lie far from the midpoint of the edge they split (CAD parts
  // and their long thin triangles, uneven sampling), they cost more as wavelet details than Draco's
  // prediction costs for them in the base; a hierarchy that splits edges only near their midpoints
  // (hierarchy.level.split_offset_limit = kNearMidpointLimit: within 1/16 of the edge's length) then
  // leaves them in coarser levels or the base. kAuto: when at least kFarSplitPercent of the splits of the
  // first hierarchy have their new vertex outside the sphere over the edge (FarSplitPercent), the bounded
  // hierarchy is coded too and the smaller stream kept. Measured at qp 12 (see docs/hierarchy.md):
  // cheese 37,515 -> 24,997 bytes, featuretype 8,060 -> 6,159, no change on smooth meshes.
  // Of the two, a progressive stream (at least kProgressiveLevels levels and a base of at most a
  // twentieth of the faces) is kept over one that is not when it costs at most kProgressiveCostPercent
  // more, unless drop_costly_coarse_levels is kAlways (the smallest stream asked for): prefixes are what
  // the codec is for. Measured at qp 12: femur (+3.1 %: 10 levels, a base of 92 faces instead of a single
  // Draco base) and bones (+4.7 %: 6 levels, 124 faces) keep prefixes; the corpus +0.03 %.
  enum class NearMidpoints : uint8_t { kNever, kAuto, kAlways };
  static constexpr uint32_t kNearMidpointLimit = 16;
  static constexpr uint32_t kFarSplitPercent = 8;
  static constexpr uint32_t kProgressiveLevels = 4;
  // A progressive stream's base has at most 1 / kProgressiveBaseDivisor of the faces (issue 17: 5 %).
  static constexpr uint32_t kProgressiveBaseDivisor = 20;
  static constexpr uint32_t kProgressiveCostPercent = 6;
  NearMidpoints near_midpoints = NearMidpoints::kAuto;
  // 1: everything on the calling thread. 2 or more: the parts of large levels are coarsened on that many
  // threads (hierarchy.level.part_faces), and the levels' codings with each predictor run on two threads
  // of their own, each following the calling thread's rebuild of the levels level by level. The stream is
  // the same for any number.
  int threads = 2;
  HierarchyOptions hierarchy = CodecHierarchyOptions();
  // The format written: 9 (the default, kVersionMinor), 8 (split flags without angle classes, fresh flag
  // models every level), 7, 6 (tangents without references), 5 (no attributes) or 4 (no level frames, no
  // checksums, no attributes).
  int format_minor = kVersionMinor;
  // Bits per attribute type besides POSITION (attributes/attribute_quantization.h: negative drops, 0
  // carries floats exactly); formats before 0.6 drop every attribute.
  AttributeBits attribute_bits = DefaultAttributeBits();
  // 0.5: a CRC-32 after the base and after every level, so that a damaged stream is refused instead of
  // decoding to another mesh (docs/bitstream.md, "Checksums": 4 bytes a level, on by default).
  bool checksums = true;
};

struct EncoderStats {
  CleanupStats cleanup;              // what Draco's clean-up changed (see mesh/draco_cleanup.h)
  uint32_t vertices = 0, faces = 0;  // of the input as coded (after the clean-up)
  uint32_t levels = 0, base_vertices = 0, base_faces = 0;
  Predictor predictor = Predictor::kButterfly;  // the one the stream uses
  int base_compression_level = 0;               // Draco's, for the base mesh
  uint32_t far_split_percent = 0;               // FarSplitPercent of the first hierarchy
  bool near_midpoints = false;                  // whether the stream's hierarchy is the bounded one
  size_t header_bytes = 0, base_bytes = 0, connectivity_bytes = 0, geometry_bytes = 0, total_bytes = 0;
  size_t reversed_faces_bytes = 0;  // the reversed faces' chunk (0.9 on; 0 without one)
  // prefix_bytes[k]: the bytes up to the end of level k (0: header and base), all a decoder reads to
  // reconstruct level k.
  std::vector<size_t> prefix_bytes;
  // The attributes coded (their descriptors, in stream order) and each one's bytes, base and levels; the
  // types of those dropped.
  std::vector<AttributeDescriptor> attributes;
  std::vector<size_t> attribute_bytes;
  std::vector<draco::GeometryAttribute::Type> dropped_attributes;
  // Wall time of the encoder's stages: the clean-up (Draco's round trip of the stand-in, quantization,
  // corner table), building the hierarchies, and coding them (base, levels, both predictors).
  double cleanup_seconds = 0, hierarchy_seconds = 0, coding_seconds = 0;
};

// Encodes the positions and triangles of `mesh` as Draco's edgebreaker round trip at the same quantization
// keeps them (mesh/draco_cleanup.h: faces with a repeated vertex and unreferenced vertices dropped,
// non-manifold places split). Deterministic: the same mesh and options give the same bytes. Fails with a
// message when the mesh has no positions or no triangle.
draco::StatusOr<std::vector<uint8_t>> Encode(const draco::Mesh &mesh, const EncoderOptions &options,
                                             EncoderStats *stats);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_ENCODER_H_
