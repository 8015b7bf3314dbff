// One mesh, this codec against Draco edgebreaker, all in one process so the ratios hold on a noisy
// machine: sizes split into parts, encode and decode times, the lossless check against Draco's decode, the
// error of each decoded mesh against the original, and the rate-distortion points (this codec at every
// level of its stream, Draco at a range of quantizations).
#ifndef DRACO_IWAVELET_TOOLS_COMPARE_COMPARISON_H_
#define DRACO_IWAVELET_TOOLS_COMPARE_COMPARISON_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/metrics/surface_distance.h"

namespace draco_iwavelet {

struct CompareOptions {
  int quantization_bits = 12;  // for every codec
  int runs = 5;                // timed runs after one warm-up; times are their median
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
  size_t base_bytes = 0, connectivity_bytes = 0, geometry_bytes = 0, attribute_bytes = 0;
  double encode_ms = 0, decode_ms = 0;
  bool lossless = false;  // decoded triangles over positions equal Draco cl 10's decode at the same qp
  ErrorStats error;
};

struct RdPoint {
  std::string codec;  // "iwavelet" or "draco_cl10"
  int setting = 0;    // iwavelet: the level decoded (0 = base); Draco: qp
  size_t bytes = 0;   // iwavelet: the stream prefix a decoder reads for that level
  uint32_t vertices = 0, faces = 0;
  ErrorStats error;
};

struct MeshComparison {
  std::string name, path;
  // Positions only, as Draco's decode gives them (vertices after Draco's clean-up: the "V" of bits per vertex).
  uint32_t vertices = 0, faces = 0;
  double diagonal = 0;  // of the original's bounding box: errors are often quoted in % of it
  uint32_t levels = 0, base_faces = 0;
  std::vector<CodecResult> codecs;  // iwavelet, draco_cl7, draco_cl10
  std::vector<RdPoint> rate_distortion;
};

// Reads `path` as draco_encoder does (any format Draco reads; glTF primitives into one mesh), keeps the
// positions only (as draco_encoder --skip NORMAL --skip TEX_COORD --skip GENERIC), and measures.
draco::StatusOr<MeshComparison> CompareMesh(const std::string &path, const CompareOptions &options);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TOOLS_COMPARE_COMPARISON_H_
