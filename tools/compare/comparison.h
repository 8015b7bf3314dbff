// One mesh, this codec against Draco edgebreaker, all in one process so the ratios hold on a noisy
// machine: sizes split into parts, encode and decode times, the lossless check against Draco's decode, the
// error of each decoded mesh against the original, and the rate-distortion points (this codec at every
// level of its stream, Draco at a range of quantizations, and meshoptimizer's LODs each coded by Draco:
// lod_anchor.h).
#ifndef DRACO_IWAVELET_TOOLS_COMPARE_COMPARISON_H_
#define DRACO_IWAVELET_TOOLS_COMPARE_COMPARISON_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "draco/attributes/geometry_attribute.h"
#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/metrics/surface_distance.h"
#include "tools/compare/attribute_error.h"

namespace draco_iwavelet {

struct CompareOptions {
  int quantization_bits = 12;  // for every codec
  // This codec's Draco compression level 0..10 for its base mesh, or EncodeOptions::kAutoCompressionLevel
  // (the encoder's default: the smaller of Draco's streams at 7 and 10). Draco is measured at 7 and 10.
  int compression_level = EncodeOptions::kAutoCompressionLevel;
  // This codec's update step (eq. 19-20), and its weights from the faces (Encoder::Tuning's lifting and
  // weighted_update): for the prefixes' error, whose coarse levels it smooths.
  bool lifting = false, weighted_update = true;
  // The attributes besides the positions, by draco::GeometryAttribute::Type (POSITION's entry unused), for
  // both codecs: Draco's quantization bits of float attributes (normals octahedral), as draco_encoder's
  // -qn -qc -qt -qg and draco_transcoder's -qtg -qw; 0 codes the floats exactly, a negative value drops
  // the type's attributes (from a copy of the mesh, for Draco). Defaults: this codec's (normal 8, colour 8,
  // texture coordinates 10, generic 8, tangent 8, weights 8; integer attributes are always exact).
  std::array<int, draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT> attribute_bits =
      EncodeOptions().attribute_quantization_bits;
  AttributeErrorOptions attribute_error;  // texture coordinates' errors in texels of a 1024 x 1024 texture
  int runs = 5;                           // timed runs after one warm-up; times are their median
  bool rate_distortion = true;
  int draco_rd_min_qp = 4, draco_rd_max_qp = 16;  // Draco's curve (cl 10), one point per qp
  // The error measure: every vertex, at least one sample per face, and at least 30k face samples spread
  // by area (so that coarse levels of a few large faces are sampled as densely as fine ones); on meshes
  // of more than 300k faces only every k-th face is sampled (bounds the time on the largest meshes).
  SurfaceDistanceOptions distance = {1, 30000, 300000};
  int threads = 2;  // for the error measurements only; sizes and times are measured on one thread first
};

// The error of a decoded mesh against the original, in the mesh's units (see metrics/surface_distance.h).
struct ErrorStats {
  double max = 0;        // largest distance from the decoded surface to the original one
  double rms = 0;        // the larger of the two one-sided RMS distances (decoded -> original, original -> decoded)
  double hausdorff = 0;  // symmetric Hausdorff distance
};

struct CodecResult {
  std::string codec;  // "iwavelet", "draco_cl7", "draco_cl10"
  size_t bytes = 0;
  // Parts of `bytes`. For this codec: the embedded Draco base mesh, then the levels' connectivity and
  // geometry (the header counts in `bytes` only). For Draco: connectivity is the size of the same stream
  // with every position equal (its geometry then costs next to nothing), geometry the rest.
  size_t base_bytes = 0, connectivity_bytes = 0, geometry_bytes = 0;
  double encode_ms = 0, decode_ms = 0;
  bool lossless = false;  // decoded triangles over positions equal Draco cl 10's decode at the same qp
  ErrorStats error;
  // With the attributes (everything above is positions only): the stream of the mesh with every attribute
  // the settings keep, and the sum of MeshComparison::attributes' bytes for this codec (0 without
  // attributes; for Draco the sum of the per-attribute differences, which need not add up to
  // bytes_with_attributes - bytes exactly).
  size_t bytes_with_attributes = 0;
  int64_t attribute_bytes = 0;
  // Every corner's position and attribute values (testdata::CornerTuples) of the decode with attributes
  // equal Draco cl 10's at the same settings (for a mesh without attributes: `lossless`).
  bool attributes_lossless = false;
};

// One attribute of the input besides the positions.
struct AttributeResult {
  int id = 0;  // in the mesh as read
  draco::GeometryAttribute::Type type = draco::GeometryAttribute::INVALID;
  std::string name;       // the type's name, with "_<k>" after the first of a type ("TEX_COORD_1")
  std::string values;     // data type and components, e.g. "float32 x2"
  bool is_float = false;  // float values, which `bits` quantizes; integers are coded exactly
  int bits = 0;           // CompareOptions::attribute_bits of its type
  bool dropped = false;   // bits < 0: coded by neither codec, no bytes, no error
  // Bytes per codec, in MeshComparison::codecs' order. This codec: the attribute's chunks in the base and
  // in every level (EncodeStats::attribute_bytes). Draco: its stream with every attribute minus its
  // stream with this one removed from a copy of the mesh, at the same cl and qp.
  std::vector<int64_t> bytes;
  AttributeError error;  // of this codec's decode (= Draco's where attributes_lossless)
};

struct RdPoint {
  std::string codec;  // "iwavelet", "draco_cl10", "lod_draco" or "iwavelet_cut" (lod_anchor.h)
  // iwavelet: the level decoded (0 = base); Draco: qp; lod_draco: 1/setting of the faces; iwavelet_cut:
  // the finest level decoded from the stream cut at a LOD's bytes (partial: cut short)
  int setting = 0;
  size_t bytes = 0;  // iwavelet: the stream prefix a decoder reads for that level
  uint32_t vertices = 0, faces = 0;
  ErrorStats error;
  bool sloppy = false;   // lod_draco: simplified by meshopt_simplifySloppy (meshopt_simplify stopped short)
  bool partial = false;  // iwavelet_cut: its finest level is cut short
};

struct MeshComparison {
  std::string name, path;
  // Positions only, as Draco's decode gives them (vertices after Draco's clean-up: the "V" of bits per vertex).
  uint32_t vertices = 0, faces = 0;
  double diagonal = 0;  // of the original's bounding box: errors are often quoted in % of it
  uint32_t levels = 0, base_faces = 0;
  std::vector<CodecResult> codecs;  // iwavelet, draco_cl7, draco_cl10
  std::vector<RdPoint> rate_distortion;
  // The input's attributes besides the positions, in the mesh's order (empty: a positions-only mesh),
  // and how the decoded faces were matched with the input's to measure their errors.
  std::vector<AttributeResult> attributes;
  FaceMatching attribute_faces;
};

// Reads `path` as draco_encoder does (any format Draco reads; glTF primitives into one mesh) and measures:
// the positions only (as draco_encoder --skip NORMAL --skip TEX_COORD --skip GENERIC), and when the mesh
// has other attributes, the mesh with them too (sizes, per-attribute bytes and errors).
draco::StatusOr<MeshComparison> CompareMesh(const std::string &path, const CompareOptions &options);
// The same on a mesh in memory; `name` names it in the results and in messages.
draco::StatusOr<MeshComparison> CompareMesh(const draco::Mesh &mesh, const std::string &name,
                                            const CompareOptions &options);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TOOLS_COMPARE_COMPARISON_H_
