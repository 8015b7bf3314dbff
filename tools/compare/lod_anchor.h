// The anchor of the rate-distortion comparison (issue 19): what Draco's users do for levels of detail,
// separately simplified meshes each coded with Draco, against which this codec's stream prefixes are
// measured.
//
// Contract:
//  - SimplifyLod: meshoptimizer's meshopt_simplify (edge collapses onto existing vertices, topology kept)
//    on the given positions (iwavelet_compare passes the original's, not quantized ones) to faces / divisor
//    faces, its error cap `target_error` high so that the face count stops it; where it stops above
//    max_overshoot times the target (topology, borders), meshopt_simplifySloppy (vertex clustering, asked
//    for the target and for max_overshoot times it) instead, whichever result lands nearest the target. The
//    result's vertices are the used ones only, at their input positions, in first-use order. Fails on a mesh
//    without faces or one of fewer than min_faces faces.
//  - CodeLod: SimplifyLod, then draco::Encoder (edgebreaker, positions only, qp bits, cl 10: the settings of
//    the tool's Draco qp ladder), then Draco's decode of that stream, the mesh whose error is measured.
//  - CompareLodsWithPrefixes: per LOD point of a rate-distortion list (codec "lod_draco"), this codec's best
//    prefix of at most the LOD's bytes (the finest level, codec "iwavelet", whose prefix bytes fit; none when
//    even the base is larger) and the ratios of its RMS and Hausdorff errors to the LOD's.
// Deterministic (meshoptimizer and Draco are); no shared state: calls from several threads at once are safe.
#ifndef DRACO_IWAVELET_TOOLS_COMPARE_LOD_ANCHOR_H_
#define DRACO_IWAVELET_TOOLS_COMPARE_LOD_ANCHOR_H_

#include <cstdint>
#include <string>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "tools/compare/comparison.h"

namespace draco_iwavelet {

struct LodAnchorOptions {
  std::vector<int> divisors = {64, 16, 4};  // one LOD per divisor, of faces / divisor faces (coarsest first)
  uint32_t min_faces = 256;                 // smaller meshes get no LODs
  // meshopt_simplify's error cap, relative to the mesh's extent (0.01: 1 %). 1: no cap in practice, the face
  // count decides.
  float target_error = 1.0f;
  double max_overshoot = 1.5;  // meshopt_simplify's faces above this times the target: try meshopt_simplifySloppy
};

inline constexpr const char *kLodCodec = "lod_draco";  // RdPoint::codec of the LODs; setting: the divisor
// RdPoint::codec of this codec's stream cut at a LOD's bytes (a level cut short decoded as far as they
// go, DecodeOptions::partial_level); setting: the finest level decoded.
inline constexpr const char *kCutCodec = "iwavelet_cut";

struct Lod {
  int divisor = 0;
  uint32_t target_faces = 0;   // the input's faces / divisor (at least 1)
  bool sloppy = false;         // by meshopt_simplifySloppy
  float simplifier_error = 0;  // meshoptimizer's own error estimate, relative to the extent
  IndexedMesh mesh;            // the used vertices only, at their input positions
};

draco::StatusOr<Lod> SimplifyLod(const IndexedMesh &mesh, int divisor, const LodAnchorOptions &options);

struct CodedLod {
  Lod lod;
  std::vector<char> draco;  // Draco's stream of lod.mesh, positions at qp bits, cl 10
  IndexedMesh decoded;      // Draco's decode of it
};

draco::StatusOr<CodedLod> CodeLod(const IndexedMesh &mesh, int divisor, int quantization_bits,
                                  const LodAnchorOptions &options);

struct LodPrefixComparison {
  RdPoint lod;
  bool prefix_fits = false;  // false: even this codec's base needs more bytes than the LOD
  // This codec's best mesh within lod.bytes: of its whole levels whose prefix fits and its stream cut at
  // lod.bytes (kCutCodec), the one of the smaller RMS error.
  RdPoint prefix;
  // prefix error / LOD error (RMS, Hausdorff); NaN without a prefix or when the LOD's error is 0.
  double rms_ratio = 0, hausdorff_ratio = 0;
};

// One entry per kLodCodec point of `points`, in their order.
std::vector<LodPrefixComparison> CompareLodsWithPrefixes(const std::vector<RdPoint> &points);
// The same against the points of another codec (e.g. "draco_cl10", Draco's qp ladder): per point, this
// codec's best prefix within its bytes. Issue 19's second test: at every byte budget the prefix errs less
// than the best Draco stream that fits (Draco's error is constant between two of its points while the
// prefix's only falls, so the ladder's points are the budgets to check).
std::vector<LodPrefixComparison> ComparePointsWithPrefixes(const std::vector<RdPoint> &points,
                                                           const std::string &codec);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TOOLS_COMPARE_LOD_ANCHOR_H_
