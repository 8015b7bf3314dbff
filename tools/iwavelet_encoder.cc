// iwavelet_encoder: encodes a mesh into the progressive iwavelet stream, where draco_encoder is used.
//
//   iwavelet_encoder -i IN -o OUT [-qp N] [-cl N|auto] [--lifting] [--coarse-levels all|auto|fewest]
//                    [--predictor auto|butterfly|midpoint] [--near-midpoints auto|never|always]
//                    [--threads N] [--part-faces N] [--json]
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "draco/io/mesh_io.h"
#include "draco_iwavelet/codec/encoder.h"
#include "nlohmann/json.hpp"
#include "tools/tool_common.h"

namespace {

using namespace draco_iwavelet;

void Usage(FILE *out) {
  std::fprintf(out,
               "Usage: iwavelet_encoder -i IN -o OUT [-qp N] [-cl N|auto] [--lifting] [--coarse-levels all|auto|fewest]\n"
               "                        [--predictor auto|butterfly|midpoint] [--near-midpoints auto|never|always]\n"
               "                        [--threads N] [--part-faces N] [--json]\n"
               "\n"
               "Encodes the positions and triangles of a mesh (PLY, OBJ, STL, glTF, GLB: what Draco\n"
               "reads) as an irregular wavelet hierarchy: a Draco edgebreaker base mesh, then one chunk\n"
               "of connectivity and one of wavelet details per level, lossless at the quantization.\n"
               "\n"
               "  -i IN      input mesh\n"
               "  -o OUT     output stream (written only when complete)\n"
               "  -qp N      position quantization bits, 1 to 30 (default 11, as draco_encoder)\n"
               "  -cl N|auto Draco's compression level 0 to 10 for the base mesh; auto (default): the\n"
               "             smaller of Draco's streams at 7 and at 10\n"
               "  --lifting  add the wavelet update step (eq. 19-20): smoother coarse levels; for\n"
               "             lossless size it does not pay (measured +0.01 percent), so it is off by default\n"
               "  --coarse-levels all|auto|fewest\n"
               "             all: every level the merge finds, down to the smallest base (small stalled\n"
               "             levels retried); otherwise the hierarchy stops at the first level that removes\n"
               "             less than a fifth of its faces (such levels cost more than they save); fewest:\n"
               "             also leave out the coarse levels wherever Draco codes a finer level as the\n"
               "             base in fewer bytes (smaller, less progressive); auto (default): fewest for\n"
               "             meshes of at most 1024 faces\n"
               "  --predictor auto|butterfly|midpoint\n"
               "             the wavelet's prediction of each new vertex: butterfly (smooth surfaces) or\n"
               "             the edge midpoint (flat CAD parts, uneven sampling); auto (default): the\n"
               "             levels are coded with both and the smaller stream is kept\n"
               "  --near-midpoints auto|never|always\n"
               "             always: a vertex splits an edge of the coarser level only near its midpoint\n"
               "             (within 1/16 of its length), else it stays in a coarser level or the base;\n"
               "             never: anywhere; auto (default): where at least 8 percent of the splits lie\n"
               "             outside the sphere over their edge (CAD parts), both are coded and the\n"
               "             smaller stream is kept\n"
               "  --threads N  1 to 64 (default 2): 1 runs on one thread; 2 or more code the levels\n"
               "             with each predictor on a thread of its own while the levels are rebuilt,\n"
               "             and coarsen the parts of large levels side by side; the stream is the same\n"
               "             for any N\n"
               "  --part-faces N  levels of more than N faces (0 to 2^31 - 1; default 131072) are coarsened\n"
               "             in parts of at most N faces (where at least 30 percent of their vertices are\n"
               "             irregular); 0: every level whole, on one thread (on the corpus's large\n"
               "             meshes 0.3 to 0.9 percent smaller, the hierarchy ~1.4 x slower)\n"
               "  --json     print the statistics as one JSON object\n"
               "  -h         this help\n");
}

int Fail(const std::string &message) { return tools::Fail("iwavelet_encoder", message); }

}  // namespace

int main(int argc, char **argv) {
  draco_iwavelet::tools::TuneMemory(argv);
  std::string input, output;
  bool json = false;
  EncoderOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "-h" || arg == "--help") {
      Usage(stdout);
      return 0;
    } else if (arg == "-i" && has_value) {
      input = argv[++i];
    } else if (arg == "-o" && has_value) {
      output = argv[++i];
    } else if (arg == "-qp" && has_value) {
      if (!tools::ParseInt(argv[++i], 1, 30, &options.quantization_bits)) return Fail("-qp must be 1 to 30");
    } else if (arg == "-cl" && has_value) {
      const std::string v = argv[++i];
      if (v == "auto") {
        options.compression_level = EncoderOptions::kAutoCompressionLevel;
      } else if (!tools::ParseInt(v.c_str(), 0, 10, &options.compression_level)) {
        return Fail("-cl must be 0 to 10 or auto");
      }
    } else if (arg == "--lifting") {
      options.lifting = true;
    } else if (arg == "--coarse-levels" && has_value) {
      using Drop = EncoderOptions::DropCoarseLevels;
      if (!tools::ParseChoice(argv[++i], {{"all", Drop::kNever}, {"auto", Drop::kSmallMeshes}, {"fewest", Drop::kAlways}},
                              &options.drop_costly_coarse_levels)) {
        return Fail("--coarse-levels must be all, auto or fewest");
      }
      // Every level the merge finds: the hierarchy's own (deepest) stop, not the encoder's (a fifth).
      // Levels are still cut into parts as the encoder cuts them (--part-faces, before or after this).
      if (options.drop_costly_coarse_levels == Drop::kNever) {
        const uint32_t part_faces = options.hierarchy.level.part_faces;
        options.hierarchy = HierarchyOptions();
        options.hierarchy.level.part_faces = part_faces;
      }
    } else if (arg == "--predictor" && has_value) {
      const std::string v = argv[++i];
      options.choose_predictor = v == "auto";  // both coded, the default (butterfly) first
      if (!options.choose_predictor &&
          !tools::ParseChoice(v, {{"butterfly", Predictor::kButterfly}, {"midpoint", Predictor::kMidpoint}},
                              &options.predictor)) {
        return Fail("--predictor must be auto, butterfly or midpoint");
      }
    } else if (arg == "--near-midpoints" && has_value) {
      using Near = EncoderOptions::NearMidpoints;
      if (!tools::ParseChoice(argv[++i], {{"auto", Near::kAuto}, {"never", Near::kNever}, {"always", Near::kAlways}},
                              &options.near_midpoints)) {
        return Fail("--near-midpoints must be auto, never or always");
      }
    } else if (arg == "--threads" && has_value) {
      if (!tools::ParseInt(argv[++i], 1, 64, &options.threads)) return Fail("--threads must be 1 to 64");
    } else if (arg == "--part-faces" && has_value) {
      int part_faces = 0;
      if (!tools::ParseInt(argv[++i], 0, INT32_MAX, &part_faces)) return Fail("--part-faces must be 0 to 2^31 - 1");
      options.hierarchy.level.part_faces = static_cast<uint32_t>(part_faces);
    } else if (arg == "--json") {
      json = true;
    } else {
      Usage(stderr);
      return Fail("unknown or incomplete argument '" + arg + "'");
    }
  }
  if (input.empty() || output.empty()) {
    Usage(stderr);
    return Fail("-i and -o are required");
  }
  const auto t_read = std::chrono::steady_clock::now();
  auto mesh = draco::ReadMeshFromFile(input);
  if (!mesh.ok()) return Fail("cannot read '" + input + "': " + mesh.status().error_msg_string());
  const double read_seconds = tools::Seconds(t_read);
  const auto t0 = std::chrono::steady_clock::now();
  // About the heap the encoding will use, faulted in on the spare core (tools::HeapPrefault): the heap
  // grows by 156 to 226 bytes a face beyond what the reader left (gyroid2m, dragon_vrip, mc_gyroid_ball),
  // and the blocks take what the reader freed first. Peak memory without -> with: dragon_vrip 265 -> 280
  // MiB, mc_gyroid_ball 186 -> 231, gyroid2m 434 -> 590; 200 a face left dragon_vrip's encode slower.
  constexpr size_t kHeapBytesPerFace = 250;
  const tools::HeapPrefault prefault(options.threads > 1 ? kHeapBytesPerFace * mesh.value()->num_faces() : 0);
  EncodeStats stats;
  auto bytes = Encode(*mesh.value(), options, &stats);
  if (!bytes.ok()) return Fail("'" + input + "': " + bytes.status().error_msg_string());
  const double seconds = tools::Seconds(t0);
  if (!tools::WriteFileAtomically(output, bytes.value())) return Fail("cannot write '" + output + "'");
  if (json) {
    nlohmann::json out;
    out["input"] = input;
    out["output"] = output;
    out["qp"] = options.quantization_bits;
    if (options.compression_level == EncoderOptions::kAutoCompressionLevel) {
      out["cl"] = "auto";
    } else {
      out["cl"] = options.compression_level;
    }
    out["base_cl"] = stats.base_compression_level;
    out["threads"] = options.threads;
    out["part_faces"] = options.hierarchy.level.part_faces;
    out["far_split_percent"] = stats.far_split_percent;
    out["near_midpoints"] = stats.near_midpoints;
    out["vertices"] = stats.vertices;
    out["faces"] = stats.faces;
    out["levels"] = stats.levels;
    out["predictor"] = stats.predictor == Predictor::kMidpoint ? "midpoint" : "butterfly";
    out["base_vertices"] = stats.base_vertices;
    out["base_faces"] = stats.base_faces;
    out["bytes"] = {{"total", stats.total_bytes}, {"header", stats.header_bytes}, {"base", stats.base_bytes},
                    {"connectivity", stats.connectivity_bytes}, {"geometry", stats.geometry_bytes}};
    out["bits_per_vertex"] = 8.0 * stats.total_bytes / stats.vertices;
    out["cleanup"] = {{"input_faces", stats.cleanup.input_faces},
                      {"input_positions", stats.cleanup.input_values},
                      {"dropped_faces", stats.cleanup.dropped_faces},
                      {"unreferenced_positions", stats.cleanup.unreferenced_values},
                      {"split_vertices", stats.cleanup.split_vertices}};
    out["encode_seconds"] = seconds;
    out["stage_seconds"] = {{"cleanup", stats.cleanup_seconds}, {"hierarchy", stats.hierarchy_seconds},
                            {"coding", stats.coding_seconds}};
    out["read_seconds"] = read_seconds;
    out["peak_memory_bytes"] = tools::PeakMemoryBytes();
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("Encoder options:\n  Compression level = %d%s (base mesh)\n  Positions: Quantization = %d bits\n\n",
                stats.base_compression_level,
                options.compression_level == EncoderOptions::kAutoCompressionLevel ? " (auto)" : "",
                options.quantization_bits);
    std::printf("Encoded mesh saved to %s (%.0f ms to encode).\n", output.c_str(), 1000 * seconds);
    std::printf("Encoded size = %zu bytes (%.2f bits per vertex: base %zu, connectivity %zu, geometry %zu, "
                "header %zu; %u levels, base %u faces%s)\n",
                stats.total_bytes, 8.0 * stats.total_bytes / stats.vertices, stats.base_bytes,
                stats.connectivity_bytes, stats.geometry_bytes, stats.header_bytes, stats.levels, stats.base_faces,
                stats.near_midpoints ? "; splits near midpoints only" : "");
    const CleanupStats &c = stats.cleanup;
    if (c.dropped_faces + c.unreferenced_values + c.split_vertices > 0) {
      std::printf("As Draco's edgebreaker does: dropped %u faces with a repeated vertex and %u unused positions, "
                  "split %u vertices at non-manifold edges or vertices\n",
                  c.dropped_faces, c.unreferenced_values, c.split_vertices);
    }
  }
  return 0;
}
