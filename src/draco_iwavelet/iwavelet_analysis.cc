// The diagnostic interface (iwavelet_analysis.h) on the hierarchy stage (hierarchy/hierarchy.h).
#include "draco_iwavelet/iwavelet_analysis.h"

#include <chrono>
#include <string>

#include "draco/compression/encode.h"
#include "draco_iwavelet/codec/encoder.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/mesh/draco_cleanup.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "draco_iwavelet/mesh/input_check.h"
#include "draco_iwavelet/wavelet/quantization.h"

namespace draco_iwavelet {
namespace {

draco::Status Invalid(const std::string &message) { return draco::Status(draco::Status::INVALID_PARAMETER, message); }

// Draco's edgebreaker bytes of the base with 1-bit positions.
size_t BaseEdgebreakerBytes(const Hierarchy &hierarchy, const IndexedMesh &mesh) {
  std::vector<Face> base_faces = hierarchy.base_faces;
  const std::vector<uint32_t> sources = RenumberByFirstUse(static_cast<uint32_t>(mesh.positions.size()), &base_faces);
  std::vector<Position> base_positions(sources.size());
  for (size_t v = 0; v < sources.size(); ++v) base_positions[v] = mesh.positions[sources[v]];
  const std::unique_ptr<draco::Mesh> base = ToDracoMesh(base_positions, base_faces);
  draco::Encoder encoder;
  encoder.SetSpeedOptions(0, 0);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 1);
  draco::EncoderBuffer buffer;
  return encoder.EncodeMeshToBuffer(*base, &buffer).ok() ? buffer.size() : 0;
}

}  // namespace

draco::StatusOr<HierarchyReport> AnalyzeHierarchy(const draco::Mesh &input, const HierarchyAnalysisOptions &o) {
  if (o.quantization_bits < 0 || o.quantization_bits > 30) return Invalid("quantization bits must be 0 to 30");
  if (o.threads < 1 || o.threads > 64) return Invalid("threads must be 1 to 64");
  if (o.max_levels < 0) return Invalid("max levels must be 0 or more");
  if (o.part_faces > INT32_MAX) return Invalid("part faces must be 0 to 2^31 - 1");
  DRACO_RETURN_IF_ERROR(CheckMeshForEncoding(input));
  HierarchyOptions options;
  options.level.threads = o.threads;
  options.level.allow_swaps = o.allow_swaps;
  options.max_levels = o.max_levels;
  if (o.encoder_stop) {
    const HierarchyOptions encoder = CodecHierarchyOptions();
    options.min_merged_fraction = encoder.min_merged_fraction;
    options.stall_retries = encoder.stall_retries;
    options.level.part_faces = encoder.level.part_faces;
  }
  if (o.part_faces >= 0) options.level.part_faces = static_cast<uint32_t>(o.part_faces);

  // What the codec codes: Draco's edgebreaker clean-up of the input (mesh/draco_cleanup.h).
  CleanupOptions cleanup;
  cleanup.orient_faces = true;  // as the encoder of the current format
  DRACO_ASSIGN_OR_RETURN(const CleanedMesh cleaned, CleanUpAsDraco(input, cleanup, nullptr));
  const IndexedMesh &mesh = cleaned.mesh;
  std::vector<IntPosition> guide;
  if (o.quantization_bits > 0) {
    DRACO_ASSIGN_OR_RETURN(const QuantizationParams params, ComputeQuantization(input, o.quantization_bits));
    DRACO_ASSIGN_OR_RETURN(guide, Quantize(params, mesh.positions));
  }
  DRACO_ASSIGN_OR_RETURN(const CornerTable table,
                         CornerTable::Create(static_cast<uint32_t>(mesh.positions.size()), mesh.faces));
  HierarchyReport report;
  report.input_vertices = static_cast<uint32_t>(mesh.positions.size());
  report.input_faces = static_cast<uint32_t>(mesh.faces.size());
  report.input = ToDracoMesh(mesh.positions, mesh.faces);

  const auto start = std::chrono::steady_clock::now();
  const Hierarchy hierarchy = BuildHierarchy(table, options, o.quantization_bits > 0 ? &guide : nullptr);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.stop_reason = hierarchy.stop_reason;
  for (const LevelStats &s : ComputeLevelStats(hierarchy)) {
    LevelReport l;
    l.vertices = s.vertices;
    l.faces = s.faces;
    l.ratio = s.ratio;
    l.cases = s.cases;
    l.swaps = s.swaps;
    l.swap_rounds = s.swap_rounds;
    l.case_bits = s.case_bits;
    l.swap_bits = s.swap_bits;
    l.code_bits = s.code_bits;
    l.code_bits_per_fine_face = s.code_bits_per_fine_face;
    report.code_bits += s.code_bits;
    report.swap_bits += s.swap_bits;
    report.levels.push_back(l);
  }
  // Rebuild from the base (as a decoder would) and check the finest level against the input.
  DRACO_RETURN_IF_ERROR(RebuildLevels(hierarchy, [&](const RebuiltLevel &level) {
    if (level.level == static_cast<int>(hierarchy.levels.size())) {
      report.exact = SameOrientedTriangles(InputFaces(level), mesh.faces);
    }
    if (!o.keep_level_meshes) return;
    std::vector<Position> positions(level.input_vertex.size());
    for (size_t v = 0; v < positions.size(); ++v) positions[v] = mesh.positions[level.input_vertex[v].value()];
    report.level_meshes.push_back(ToDracoMesh(positions, level.mesh.Faces()));
  }));
  report.base_edgebreaker_bytes = BaseEdgebreakerBytes(hierarchy, mesh);
  return report;
}

}  // namespace draco_iwavelet
