// draco_iwavelet's diagnostic interface: the irregular subdivision hierarchy of a mesh as the encoder
// builds it, level by level (counts, the 11 subdivision cases, swaps, estimated code size), its levels
// as meshes, and the check that the finest level rebuilt from the base is the input. For studying the
// hierarchy (the iwavelet_hierarchy tool); coding a mesh needs only iwavelet.h.
#ifndef DRACO_IWAVELET_IWAVELET_ANALYSIS_H_
#define DRACO_IWAVELET_IWAVELET_ANALYSIS_H_

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"

namespace draco_iwavelet {

struct HierarchyAnalysisOptions {
  // The merge follows the positions quantized to this many bits, as the encoder's at the same qp; 0:
  // connectivity alone.
  int quantization_bits = 11;
  // Stop where the encoder stops (the first level that removes less than a fifth of its faces, no
  // retries) and cut large levels into parts as it does; else as deep as the merge goes.
  bool encoder_stop = false;
  bool allow_swaps = true;  // false: never swap (the hierarchy then stalls on irregular meshes)
  int max_levels = 0;       // at most this many levels (0: no limit)
  // Levels of more than this many faces are coarsened in parts; -1: the encoder's cut with
  // encoder_stop, else whole levels.
  int64_t part_faces = -1;
  int threads = 2;                 // 1..64; the hierarchy is the same for any number
  bool keep_level_meshes = false;  // fill HierarchyReport::level_meshes
};

struct LevelReport {
  uint32_t vertices = 0, faces = 0;
  // Of the subdivision S^K that takes this level to the next (all 0 for the finest level): faces of the
  // next over faces of this one, the count of each case (0: 1:1; 1-3: 2:1; 4-9: 3:1; 10: 4:1), the swaps
  // and their rounds, and order-0 entropy estimates of the cases and swaps, in all and per face of K+1.
  double ratio = 0;
  std::array<uint32_t, 11> cases{};
  uint32_t swaps = 0, swap_rounds = 0;
  double case_bits = 0, swap_bits = 0, code_bits = 0, code_bits_per_fine_face = 0;
};

struct HierarchyReport {
  uint32_t input_vertices = 0, input_faces = 0;  // after Draco's clean-up
  std::vector<LevelReport> levels;               // level 0 (the base) first, the input last
  std::string stop_reason;                       // why no coarser level was built
  double seconds = 0;                            // building the hierarchy
  bool exact = false;                   // the finest level rebuilt from the base has the input's oriented triangles
  double code_bits = 0, swap_bits = 0;  // in all levels
  // The base as a Draco edgebreaker stream with 1-bit positions: about what its connectivity costs.
  size_t base_edgebreaker_bytes = 0;
  // With keep_level_meshes: every level, rebuilt from the base by forward subdivision, over the input's
  // positions (level 0 first).
  std::vector<std::unique_ptr<draco::Mesh>> level_meshes;
  std::unique_ptr<draco::Mesh> input;  // the input as the hierarchy sees it (after Draco's clean-up)
};

// Builds and checks the hierarchy of a mesh (positions and triangles). Fails with a message on a mesh
// the encoder refuses too.
draco::StatusOr<HierarchyReport> AnalyzeHierarchy(const draco::Mesh &mesh, const HierarchyAnalysisOptions &options);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_IWAVELET_ANALYSIS_H_
