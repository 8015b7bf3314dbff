// iwavelet_hierarchy: builds the irregular subdivision hierarchy of a mesh and prints its levels.
//
//   iwavelet_hierarchy -i IN [-o PREFIX] [--json] [--max-levels N] [--no-swaps] [-qp N] [--encoder-stop]
//   iwavelet_hierarchy --generate NAME [...]     (icosphereN, torus, genus3, blob, gyroidN instead of -i)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "draco/compression/encode.h"
#include "draco/io/mesh_io.h"
#include "draco_iwavelet/codec/encoder.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/mesh/draco_cleanup.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "draco_iwavelet/wavelet/quantization.h"
#include "nlohmann/json.hpp"
#include "testdata/generators.h"
#include "tools/tool_common.h"

namespace {

using namespace draco_iwavelet;

void Usage(FILE *out) {
  std::fprintf(out,
               "Usage: iwavelet_hierarchy -i IN [-o PREFIX] [--json] [--max-levels N] [--no-swaps] [-qp N]\n"
               "                          [--encoder-stop] [--part-faces N] [--threads N]\n"
               "       iwavelet_hierarchy --generate icosphereN|torus|genus3|blob|gyroid2m|gyroidN [options]\n"
               "\n"
               "Builds the irregular subdivision hierarchy of a triangle mesh (any file Draco reads:\n"
               "PLY, OBJ, STL, glTF, GLB) down to a base mesh and prints, per level K (0 = base), its\n"
               "vertices and faces, and for the subdivision S^K that takes it to level K+1: the ratio r,\n"
               "the count of each of the 11 cases (0 = 1:1, 1-3 = 2:1, 4-9 = 3:1, 10 = 4:1), the edge\n"
               "swaps, and the order-0 entropy of the code (cases and swaps) in bits per face of level K+1.\n"
               "\n"
               "  -i IN            input mesh\n"
               "  -o PREFIX        write every level, rebuilt from the base by forward subdivision, as\n"
               "                   PREFIX_level<K>.ply (positions of the input's vertices)\n"
               "  --json           print one JSON object instead of the table\n"
               "  --max-levels N   build at most N levels\n"
               "  --no-swaps       do not swap edges while merging\n"
               "  -qp N            the merge follows the positions quantized to N bits, as the encoder's\n"
               "                   does at -qp N (default 11, as iwavelet_encoder); 0: connectivity only\n"
               "  --encoder-stop   stop where iwavelet_encoder stops: at the first level that would remove\n"
               "                   fewer than a fifth of its faces, without retrying it (default: as deep\n"
               "                   as the merge goes, retrying small stalled levels), and cut large levels\n"
               "                   into parts as it does\n"
               "  --part-faces N   coarsen levels of more than N faces in parts of at most N faces, where\n"
               "                   at least 30 percent of their vertices are irregular (0, the default\n"
               "                   without --encoder-stop: whole levels)\n"
               "  --threads N      threads for the parts, 1 to 64 (default 2; the result is the same)\n"
               "  --generate NAME  use a generated mesh instead of -i (gyroid2m: 2M faces, the large-mesh test's;\n"
               "                   gyroidN: the same gyroid ball on a grid of N cells a side, 8 to 400;\n"
               "                   icosphereN: the icosahedron 1:4 subdivided N times onto the sphere,\n"
               "                   N from 0 to 8, 20 x 4^N faces)\n"
               "  --write-input OUT  write the input as the hierarchy sees it (after Draco's clean-up) to OUT\n"
               "                   (.ply or .obj), e.g. to save a generated mesh\n"
               "  -h, --help       this help\n");
}

int Fail(const std::string &message) { return tools::Fail("iwavelet_hierarchy", message); }

}  // namespace

int main(int argc, char **argv) {
  draco_iwavelet::tools::TuneMemory(argv);
  std::string input, prefix, generate, write_input;
  bool json = false;
  int qp = 11;
  HierarchyOptions options;
  options.level.threads = 2;
  int64_t part_faces = -1;  // --part-faces, applied after the loop whatever --encoder-stop sets
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char *name) -> const char * {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "iwavelet_hierarchy: %s needs a value\n", name);
        std::exit(1);
      }
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      Usage(stdout);
      return 0;
    } else if (arg == "-i") {
      input = value("-i");
    } else if (arg == "-o") {
      prefix = value("-o");
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--no-swaps") {
      options.level.allow_swaps = false;
    } else if (arg == "--encoder-stop") {
      const HierarchyOptions encoder = CodecHierarchyOptions();
      options.min_merged_fraction = encoder.min_merged_fraction;
      options.stall_retries = encoder.stall_retries;
      options.level.part_faces = encoder.level.part_faces;
    } else if (arg == "--part-faces") {
      const char *v = value("--part-faces");
      int n = 0;
      if (!tools::ParseInt(v, 0, INT32_MAX, &n)) return Fail(std::string("bad --part-faces '") + v + "'");
      part_faces = n;
    } else if (arg == "--threads") {
      const char *v = value("--threads");
      if (!tools::ParseInt(v, 1, 64, &options.level.threads)) return Fail(std::string("bad --threads '") + v + "' (1 to 64)");
    } else if (arg == "--max-levels") {
      const char *v = value("--max-levels");
      char *end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (*end != '\0' || n < 0 || n > 1000) return Fail(std::string("bad --max-levels '") + v + "'");
      options.max_levels = static_cast<int>(n);
    } else if (arg == "-qp") {
      const char *v = value("-qp");
      if (!tools::ParseInt(v, 0, 30, &qp)) return Fail(std::string("bad -qp '") + v + "' (0 to 30)");
    } else if (arg == "--generate") {
      generate = value("--generate");
    } else if (arg == "--write-input") {
      write_input = value("--write-input");
    } else {
      Usage(stderr);
      return Fail("unknown argument '" + arg + "'");
    }
  }
  if (input.empty() == generate.empty()) {
    Usage(stderr);
    return Fail("give exactly one of -i IN and --generate NAME");
  }
  if (part_faces >= 0) options.level.part_faces = static_cast<uint32_t>(part_faces);

  IndexedMesh mesh;
  GuidePositions guide;
  if (!generate.empty()) {
    if (generate.rfind("icosphere", 0) == 0) {
      int times = 0;
      if (!tools::ParseInt(generate.c_str() + 9, 0, 8, &times)) {
        return Fail("bad generated mesh '" + generate + "': icosphereN takes N from 0 to 8");
      }
      mesh = testdata::SubdivideUniformly(testdata::Icosahedron(), times, true);
    } else if (generate == "torus") {
      mesh = testdata::Torus(48, 24, 1.0f, 0.35f);
    } else if (generate == "genus3") {
      mesh = testdata::GenusSurface(3, 72);
    } else if (generate == "blob") {
      mesh = testdata::Blob(48);
    } else if (generate == "gyroid2m") {
      mesh = testdata::GyroidBall(testdata::kGyroid2mCells, 2.0f);
    } else if (generate.rfind("gyroid", 0) == 0) {
      int cells = 0;
      if (!tools::ParseInt(generate.c_str() + 6, 8, 400, &cells)) {
        return Fail("bad generated mesh '" + generate + "': gyroidN takes N from 8 to 400 (or gyroid2m)");
      }
      mesh = testdata::GyroidBall(cells, 2.0f);
    } else {
      return Fail("unknown generated mesh '" + generate + "'");
    }
    input = "generated:" + generate;
  }
  // What the codec codes: Draco's edgebreaker clean-up of the input (mesh/draco_cleanup.h).
  {
    std::unique_ptr<draco::Mesh> draco_mesh;
    if (generate.empty()) {
      auto read = draco::ReadMeshFromFile(input);
      if (!read.ok()) return Fail("cannot read '" + input + "': " + read.status().error_msg_string());
      draco_mesh = std::move(read).value();
    } else {
      draco_mesh = ToDracoMesh(mesh.positions, mesh.faces);
    }
    auto clean = CleanUpAsDraco(*draco_mesh, nullptr);
    if (!clean.ok()) return Fail("'" + input + "': " + clean.status().error_msg_string());
    mesh = std::move(clean).value();
    if (qp > 0) {
      auto params = ComputeQuantization(*draco_mesh, qp);
      auto quantized = params.ok() ? Quantize(params.value(), mesh.positions) : params.status();
      if (!quantized.ok()) return Fail("'" + input + "': " + quantized.status().error_msg_string());
      guide = std::move(quantized).value();
    }
  }
  auto table = CornerTable::Create(static_cast<uint32_t>(mesh.positions.size()), mesh.faces);
  if (!table.ok()) return Fail("'" + input + "': " + table.status().error_msg_string());
  if (!write_input.empty()) {
    const draco::Status s = WriteIndexedMesh(write_input, mesh.positions, mesh.faces);
    if (!s.ok()) return Fail(s.error_msg_string());
  }

  const auto t0 = std::chrono::steady_clock::now();
  const Hierarchy hierarchy = BuildHierarchy(table.value(), options, qp > 0 ? &guide : nullptr);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<LevelStats> stats = ComputeLevelStats(hierarchy);

  // Rebuild from the base (as a decoder would), check the finest level against the input, write levels.
  bool exact = false;
  std::string write_error;
  const draco::Status rebuilt = RebuildLevels(hierarchy, [&](const RebuiltLevel &level) {
    if (level.level == static_cast<int>(hierarchy.levels.size())) {
      exact = SameOrientedTriangles(InputFaces(level), mesh.faces);
    }
    if (prefix.empty() || !write_error.empty()) return;
    std::vector<Position> positions(level.input_vertex.size());
    for (size_t v = 0; v < positions.size(); ++v) positions[v] = mesh.positions[level.input_vertex[v].value()];
    const std::string path = prefix + "_level" + std::to_string(level.level) + ".ply";
    const draco::Status s = WriteIndexedMesh(path, positions, level.mesh.Faces());
    if (!s.ok()) write_error = s.error_msg_string();
  });
  if (!rebuilt.ok()) return Fail("rebuilding the levels failed: " + rebuilt.error_msg_string());
  if (!write_error.empty()) return Fail(write_error);

  // The base mesh goes into the stream as Draco edgebreaker; its size with 1-bit positions bounds what
  // its connectivity costs.
  size_t base_bytes = 0;
  {
    std::vector<Face> base_faces = hierarchy.base_faces;
    std::vector<uint32_t> compact(mesh.positions.size(), UINT32_MAX);
    std::vector<Position> base_positions;
    for (Face &t : base_faces) {
      for (VertexIndex &v : t) {
        if (compact[v.value()] == UINT32_MAX) {
          compact[v.value()] = static_cast<uint32_t>(base_positions.size());
          base_positions.push_back(mesh.positions[v.value()]);
        }
        v = VertexIndex(compact[v.value()]);
      }
    }
    const std::unique_ptr<draco::Mesh> base = ToDracoMesh(base_positions, base_faces);
    draco::Encoder encoder;
    encoder.SetSpeedOptions(0, 0);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 1);
    draco::EncoderBuffer buffer;
    if (encoder.EncodeMeshToBuffer(*base, &buffer).ok()) base_bytes = buffer.size();
  }
  double total_code_bits = 0, total_swap_bits = 0;
  for (const LevelStats &s : stats) {
    total_code_bits += s.code_bits;
    total_swap_bits += s.swap_bits;
  }
  if (json) {
    nlohmann::json out;
    out["input"] = input;
    out["input_vertices"] = mesh.positions.size();
    out["input_faces"] = mesh.faces.size();
    out["seconds"] = seconds;
    out["exact"] = exact;
    out["stop_reason"] = hierarchy.stop_reason;
    out["code_bits"] = total_code_bits;
    out["swap_bits"] = total_swap_bits;
    out["base_edgebreaker_bytes"] = base_bytes;
    out["connectivity_bits_per_vertex"] = (total_code_bits + 8.0 * base_bytes) / mesh.positions.size();
    nlohmann::json levels = nlohmann::json::array();
    for (size_t k = 0; k < stats.size(); ++k) {
      const LevelStats &s = stats[k];
      nlohmann::json l;
      l["level"] = k;
      l["vertices"] = s.vertices;
      l["faces"] = s.faces;
      l["swaps"] = s.swaps;
      if (k + 1 < stats.size()) {
        l["ratio"] = s.ratio;
        l["cases"] = s.cases;
        l["code_bits_per_fine_face"] = s.code_bits_per_fine_face;
        l["case_bits"] = s.case_bits;
        l["swap_bits"] = s.swap_bits;
        l["swap_rounds"] = s.swap_rounds;
      }
      levels.push_back(l);
    }
    out["levels"] = levels;
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%s: %zu vertices, %zu faces", input.c_str(), mesh.positions.size(), mesh.faces.size());
    std::printf("\n");
    std::printf("%5s %9s %9s %6s %6s  %-62s %8s\n", "level", "vertices", "faces", "r", "swaps",
                "cases 0..10 (1:1 | 2:1 x3 | 3:1 x6 | 4:1)", "bits/f");
    for (size_t k = 0; k < stats.size(); ++k) {
      const LevelStats &s = stats[k];
      std::printf("%5zu %9u %9u", k, s.vertices, s.faces);
      if (k + 1 < stats.size()) {
        std::string cases;
        for (uint32_t c : s.cases) cases += std::to_string(c) + " ";
        std::printf(" %6.3f %6u  %-62s %8.4f\n", s.ratio, s.swaps, cases.c_str(), s.code_bits_per_fine_face);
      } else {
        std::printf("\n");
      }
    }
    std::printf("levels: %zu, base faces: %zu, code: %.0f bits (%.3f bits per input vertex, %.0f%% of them for "
                "swaps), %.3f s\n",
                hierarchy.levels.size(), hierarchy.base_faces.size(), total_code_bits,
                total_code_bits / mesh.positions.size(), total_code_bits > 0 ? 100 * total_swap_bits / total_code_bits : 0.0,
                seconds);
    std::printf("base mesh as Draco edgebreaker (1-bit positions): %zu bytes; connectivity in all: %.3f bits per "
                "input vertex\n",
                base_bytes, (total_code_bits + 8.0 * base_bytes) / mesh.positions.size());
    std::printf("stopped: %s\n", hierarchy.stop_reason.c_str());
    std::printf("finest level rebuilt from the base equals the input: %s\n", exact ? "yes" : "NO");
    if (!prefix.empty()) std::printf("levels written to %s_level<K>.ply\n", prefix.c_str());
  }
  return exact ? 0 : 2;
}
