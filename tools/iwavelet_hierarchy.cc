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

#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/iwavelet_analysis.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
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
  HierarchyAnalysisOptions options;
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
      options.allow_swaps = false;
    } else if (arg == "--encoder-stop") {
      options.encoder_stop = true;
    } else if (arg == "--part-faces") {
      const char *v = value("--part-faces");
      int n = 0;
      if (!tools::ParseInt(v, 0, INT32_MAX, &n)) return Fail(std::string("bad --part-faces '") + v + "'");
      options.part_faces = n;
    } else if (arg == "--threads") {
      const char *v = value("--threads");
      if (!tools::ParseInt(v, 1, 64, &options.threads)) return Fail(std::string("bad --threads '") + v + "' (1 to 64)");
    } else if (arg == "--max-levels") {
      const char *v = value("--max-levels");
      char *end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (*end != '\0' || n < 0 || n > 1000) return Fail(std::string("bad --max-levels '") + v + "'");
      options.max_levels = static_cast<int>(n);
    } else if (arg == "-qp") {
      const char *v = value("-qp");
      if (!tools::ParseInt(v, 0, 30, &options.quantization_bits))
        return Fail(std::string("bad -qp '") + v + "' (0 to 30)");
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

  IndexedMesh mesh;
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
  std::unique_ptr<draco::Mesh> draco_mesh;
  if (generate.empty()) {
    auto read = ReadMeshFile(input);
    if (!read.ok()) return Fail(read.status().error_msg_string());
    draco_mesh = std::move(read).value();
  } else {
    draco_mesh = ToDracoMesh(mesh.positions, mesh.faces);
  }
  options.keep_level_meshes = !prefix.empty();
  auto report_or = AnalyzeHierarchy(*draco_mesh, options);
  if (!report_or.ok()) return Fail("'" + input + "': " + report_or.status().error_msg_string());
  const HierarchyReport &report = report_or.value();
  if (!write_input.empty()) {
    const std::string error = tools::WriteMeshFile(write_input, *report.input);
    if (!error.empty()) return Fail(error);
  }
  for (size_t k = 0; k < report.level_meshes.size(); ++k) {
    const std::string error =
        tools::WriteMeshFile(prefix + "_level" + std::to_string(k) + ".ply", *report.level_meshes[k]);
    if (!error.empty()) return Fail(error);
  }
  const std::vector<LevelReport> &stats = report.levels;
  const double seconds = report.seconds, total_code_bits = report.code_bits, total_swap_bits = report.swap_bits;
  const size_t base_bytes = report.base_edgebreaker_bytes, num_vertices = report.input_vertices;
  const bool exact = report.exact;
  const size_t num_levels = stats.size() - 1, base_faces = stats.front().faces;
  if (json) {
    nlohmann::json out;
    out["input"] = input;
    out["input_vertices"] = num_vertices;
    out["input_faces"] = size_t{report.input_faces};
    out["seconds"] = seconds;
    out["exact"] = exact;
    out["stop_reason"] = report.stop_reason;
    out["code_bits"] = total_code_bits;
    out["swap_bits"] = total_swap_bits;
    out["base_edgebreaker_bytes"] = base_bytes;
    out["connectivity_bits_per_vertex"] = (total_code_bits + 8.0 * base_bytes) / num_vertices;
    nlohmann::json levels = nlohmann::json::array();
    for (size_t k = 0; k < stats.size(); ++k) {
      const LevelReport &s = stats[k];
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
    std::printf("%s: %zu vertices, %zu faces", input.c_str(), num_vertices, size_t{report.input_faces});
    std::printf("\n");
    std::printf("%5s %9s %9s %6s %6s  %-62s %8s\n", "level", "vertices", "faces", "r", "swaps",
                "cases 0..10 (1:1 | 2:1 x3 | 3:1 x6 | 4:1)", "bits/f");
    for (size_t k = 0; k < stats.size(); ++k) {
      const LevelReport &s = stats[k];
      std::printf("%5zu %9u %9u", k, s.vertices, s.faces);
      if (k + 1 < stats.size()) {
        std::string cases;
        for (uint32_t c : s.cases) cases += std::to_string(c) + " ";
        std::printf(" %6.3f %6u  %-62s %8.4f\n", s.ratio, s.swaps, cases.c_str(), s.code_bits_per_fine_face);
      } else {
        std::printf("\n");
      }
    }
    std::printf(
        "levels: %zu, base faces: %zu, code: %.0f bits (%.3f bits per input vertex, %.0f%% of them for "
        "swaps), %.3f s\n",
        num_levels, base_faces, total_code_bits, total_code_bits / num_vertices,
        total_code_bits > 0 ? 100 * total_swap_bits / total_code_bits : 0.0, seconds);
    std::printf(
        "base mesh as Draco edgebreaker (1-bit positions): %zu bytes; connectivity in all: %.3f bits per "
        "input vertex\n",
        base_bytes, (total_code_bits + 8.0 * base_bytes) / num_vertices);
    std::printf("stopped: %s\n", report.stop_reason.c_str());
    std::printf("finest level rebuilt from the base equals the input: %s\n", exact ? "yes" : "NO");
    if (!prefix.empty()) std::printf("levels written to %s_level<K>.ply\n", prefix.c_str());
  }
  return exact ? 0 : 2;
}
