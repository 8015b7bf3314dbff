// iwavelet_encoder: encodes a mesh into the progressive iwavelet stream, where draco_encoder is used.
//
//   iwavelet_encoder -i IN -o OUT [-qp N] [-qt N] [-qn N] [-qc N] [-qg N] [-qtg N] [-qw N]
//                    [--skip NORMAL|TEX_COORD|COLOR|GENERIC|TANGENT|WEIGHTS|JOINTS|MATERIAL]
//                    [-cl N|auto] [--lifting] [--update-weights uniform|faces]
//                    [--coarse-levels all|auto|fewest] [--predictor auto|butterfly|midpoint]
//                    [--near-midpoints auto|never|always] [--threads N] [--part-faces N] [--no-checksums]
//                    [--format 0.4|0.5|0.6|0.7|0.8|0.9] [--json]
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/iwavelet_tuning.h"
#include "nlohmann/json.hpp"
#include "tools/tool_common.h"

namespace {

using namespace draco_iwavelet;

void Usage(FILE *out) {
  std::fprintf(
      out,
      "Usage: iwavelet_encoder -i IN -o OUT [-qp N] [-qt N] [-qn N] [-qc N] [-qg N] [-qtg N] [-qw N]\n"
      "                        [--skip NORMAL|TEX_COORD|COLOR|GENERIC|TANGENT|WEIGHTS|JOINTS|MATERIAL]\n"
      "                        [-cl N|auto]\n"
      "                        [--lifting] [--update-weights uniform|faces] [--coarse-levels all|auto|fewest]\n"
      "                        [--predictor auto|butterfly|midpoint] [--near-midpoints auto|never|always]\n"
      "                        [--threads N] [--part-faces N] [--no-checksums] [--format 0.4|0.5|0.6|0.7|0.8|0.9]\n"
      "                        [--json]\n"
      "\n"
      "Encodes a mesh (PLY, OBJ, STL, glTF, GLB: what Draco reads) as an irregular wavelet\n"
      "hierarchy: a Draco edgebreaker base mesh, then per level one chunk of connectivity, one\n"
      "of wavelet details and one per attribute, lossless at the quantization: every level\n"
      "decodes with all its attributes, equal to Draco's decode at the same settings.\n"
      "\n"
      "  -i IN      input mesh\n"
      "  -o OUT     output stream (written only when complete)\n"
      "  -qp N      position quantization bits, 1 to 30 (default 11, as draco_encoder)\n");
  std::fputs(tools::AttributeFlagsHelp(13).c_str(), out);
  std::fprintf(out,
               "  -cl N|auto Draco's compression level 0 to 10 for the base mesh; auto (default): the\n"
               "             smaller of Draco's streams at 7 and at 10\n"
               "  --lifting  add the wavelet update step (eq. 19-20): coarse levels and prefixes about\n"
               "             25 percent more accurate, for about 1.5 percent more bytes; off by default\n"
               "  --update-weights uniform|faces\n"
               "             with --lifting: weighted by the faces about each child and its parents\n"
               "             (faces, eq. 9's K(tau): default; formats before 0.7 have uniform only), or\n"
               "             each child's detail shared alike (uniform)\n"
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
               "             smaller stream is kept, or the progressive one (4 levels or more, a base of\n"
               "             at most 5 percent of the faces) where only one is and it costs at most\n"
               "             6 percent more (not with --coarse-levels fewest)\n"
               "  --threads N  1 to 64 (default 2): 1 runs on one thread; 2 or more code the levels\n"
               "             with each predictor on a thread of its own while the levels are rebuilt,\n"
               "             and coarsen the parts of large levels side by side; the stream is the same\n"
               "             for any N\n"
               "  --part-faces N  levels of more than N faces (0 to 2^31 - 1; default 131072) are coarsened\n"
               "             in parts of at most N faces (where at least 30 percent of their vertices are\n"
               "             irregular); 0: every level whole, on one thread (on the corpus's large\n"
               "             meshes 0.3 to 0.9 percent smaller, the hierarchy ~1.4 x slower)\n"
               "  --no-checksums  leave out the CRC-32 of the base and of each level (4 bytes each):\n"
               "             a damaged stream may then decode to another mesh\n"
               "  --format 0.4|0.5|0.6|0.7|0.8|0.9  the format written (default 0.9; 0.8 codes the\n"
               "             split flags without the angle classes and the flags with fresh models\n"
               "             every level, 0.7 also predicts every level's positions in one way and\n"
               "             has fewer connectivity contexts, 0.6 also predicts tangents from their\n"
               "             parents only, 0.5 and 0.4 carry no attributes,\n"
               "             0.4 no checksums and no level frames, for decoders of those versions)\n"
               "  --json     print the statistics as one JSON object\n"
               "  -h         this help\n");
}

int Fail(const std::string &message) { return tools::Fail("iwavelet_encoder", message); }

}  // namespace

int main(int argc, char **argv) {
  draco_iwavelet::tools::TuneMemory(argv);
  std::string input, output;
  bool json = false;
  EncodeOptions options;
  Encoder::Tuning tuning;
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
      if (!tools::ParseInt(argv[++i], 1, 30, &options.position_quantization_bits)) return Fail("-qp must be 1 to 30");
    } else if (arg == "-cl" && has_value) {
      const std::string v = argv[++i];
      if (v == "auto") {
        options.compression_level = EncodeOptions::kAutoCompressionLevel;
      } else if (!tools::ParseInt(v.c_str(), 0, 10, &options.compression_level)) {
        return Fail("-cl must be 0 to 10 or auto");
      }
    } else if (std::string error;
               tools::ParseAttributeFlag(argc, argv, &i, &options.attribute_quantization_bits, &error)) {
      if (!error.empty()) return Fail(error);
    } else if (arg == "--lifting") {
      tuning.lifting = true;
    } else if (arg == "--update-weights" && has_value) {
      if (!tools::ParseUpdateWeights(argv[++i], &tuning.weighted_update)) {
        return Fail("--update-weights must be uniform or faces");
      }
    } else if (arg == "--coarse-levels" && has_value) {
      if (!tools::ParseChoice(
              argv[++i],
              {{"all", Progression::kAllLevels}, {"auto", Progression::kAuto}, {"fewest", Progression::kSmallest}},
              &options.progression)) {
        return Fail("--coarse-levels must be all, auto or fewest");
      }
    } else if (arg == "--predictor" && has_value) {
      using P = Encoder::Tuning::Predictor;
      if (!tools::ParseChoice(argv[++i], {{"auto", P::kAuto}, {"butterfly", P::kButterfly}, {"midpoint", P::kMidpoint}},
                              &tuning.predictor)) {
        return Fail("--predictor must be auto, butterfly or midpoint");
      }
    } else if (arg == "--near-midpoints" && has_value) {
      using Near = Encoder::Tuning::NearMidpoints;
      if (!tools::ParseChoice(argv[++i], {{"auto", Near::kAuto}, {"never", Near::kNever}, {"always", Near::kAlways}},
                              &tuning.near_midpoints)) {
        return Fail("--near-midpoints must be auto, never or always");
      }
    } else if (arg == "--threads" && has_value) {
      if (!tools::ParseInt(argv[++i], 1, 64, &options.threads)) return Fail("--threads must be 1 to 64");
    } else if (arg == "--part-faces" && has_value) {
      int part_faces = 0;
      if (!tools::ParseInt(argv[++i], 0, INT32_MAX, &part_faces)) return Fail("--part-faces must be 0 to 2^31 - 1");
      tuning.part_faces = part_faces;
    } else if (arg == "--no-checksums") {
      options.checksums = false;
    } else if (arg == "--format" && has_value) {
      if (!tools::ParseChoice(argv[++i], {{"0.4", 4}, {"0.5", 5}, {"0.6", 6}, {"0.7", 7}, {"0.8", 8}, {"0.9", 9}},
                              &tuning.format_minor)) {
        return Fail("--format must be 0.4, 0.5, 0.6, 0.7, 0.8 or 0.9");
      }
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
  auto mesh = ReadMeshFile(input);
  if (!mesh.ok()) return Fail(mesh.status().error_msg_string());
  const double read_seconds = tools::Seconds(t_read);
  const auto t0 = std::chrono::steady_clock::now();
  // About the heap the encoding will use, faulted in on the spare core (tools::HeapPrefault): the heap
  // grows by 156 to 226 bytes a face beyond what the reader left (gyroid2m, dragon_vrip, mc_gyroid_ball),
  // and the blocks take what the reader freed first. Peak memory without -> with: dragon_vrip 265 -> 280
  // MiB, mc_gyroid_ball 186 -> 231, gyroid2m 434 -> 590; 200 a face left dragon_vrip's encode slower.
  constexpr size_t kHeapBytesPerFace = 250;
  const tools::HeapPrefault prefault(options.threads > 1 ? kHeapBytesPerFace * mesh.value()->num_faces() : 0);
  Encoder encoder;
  encoder.SetOptions(options);
  encoder.SetTuning(tuning);
  draco::EncoderBuffer buffer;
  const draco::Status encoded = encoder.EncodeMeshToBuffer(*mesh.value(), &buffer);
  if (!encoded.ok()) return Fail("'" + input + "': " + encoded.error_msg_string());
  const double seconds = tools::Seconds(t0);
  const EncodeStats &stats = encoder.last_stats();
  if (!tools::WriteFileAtomically(output, buffer.data(), buffer.size())) return Fail("cannot write '" + output + "'");
  if (json) {
    nlohmann::json out;
    out["input"] = input;
    out["output"] = output;
    out["qp"] = options.position_quantization_bits;
    out["format"] = "0." + std::to_string(tuning.format_minor);
    out["checksums"] = options.checksums && tuning.format_minor >= 5;
    if (options.compression_level == EncodeOptions::kAutoCompressionLevel) {
      out["cl"] = "auto";
    } else {
      out["cl"] = options.compression_level;
    }
    out["base_cl"] = stats.base_compression_level;
    out["threads"] = options.threads;
    out["part_faces"] = stats.part_faces;
    out["far_split_percent"] = stats.far_split_percent;
    out["near_midpoints"] = stats.near_midpoints;
    out["vertices"] = stats.vertices;
    out["faces"] = stats.faces;
    out["levels"] = stats.levels;
    out["predictor"] = stats.predictor;
    out["base_vertices"] = stats.base_vertices;
    out["base_faces"] = stats.base_faces;
    out["bytes"] = {{"total", stats.total_bytes},       {"header", stats.header_bytes},
                    {"base", stats.base_bytes},         {"connectivity", stats.connectivity_bytes},
                    {"geometry", stats.geometry_bytes}, {"reversed_faces", stats.reversed_faces_bytes}};
    out["bits_per_vertex"] = 8.0 * stats.total_bytes / stats.vertices;
    out["cleanup"] = {
        {"input_faces", stats.input_faces},       {"input_positions", stats.input_positions},
        {"dropped_faces", stats.dropped_faces},   {"unreferenced_positions", stats.unreferenced_positions},
        {"split_vertices", stats.split_vertices}, {"reversed_faces", stats.reversed_faces}};
    out["level_end_bytes"] = stats.level_end_bytes;
    nlohmann::json attributes = nlohmann::json::array(), dropped = nlohmann::json::array();
    for (size_t a = 0; a < stats.attribute_types.size(); ++a) {
      attributes.push_back(
          {{"type", AttributeTypeName(stats.attribute_types[a])}, {"bytes", stats.attribute_bytes[a]}});
    }
    for (const auto type : stats.dropped_attributes) dropped.push_back(AttributeTypeName(type));
    out["attributes"] = attributes;
    out["dropped_attributes"] = dropped;
    out["encode_seconds"] = seconds;
    out["stage_seconds"] = {
        {"cleanup", stats.cleanup_seconds}, {"hierarchy", stats.hierarchy_seconds}, {"coding", stats.coding_seconds}};
    out["read_seconds"] = read_seconds;
    out["peak_memory_bytes"] = tools::PeakMemoryBytes();
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("Encoder options:\n  Compression level = %d%s (base mesh)\n  Positions: Quantization = %d bits\n\n",
                stats.base_compression_level,
                options.compression_level == EncodeOptions::kAutoCompressionLevel ? " (auto)" : "",
                options.position_quantization_bits);
    std::printf("Encoded mesh saved to %s (%.0f ms to encode).\n", output.c_str(), 1000 * seconds);
    std::printf(
        "Encoded size = %zu bytes (%.2f bits per vertex: base %zu, connectivity %zu, geometry %zu, "
        "header %zu; %u levels, base %u faces%s)\n",
        stats.total_bytes, 8.0 * stats.total_bytes / stats.vertices, stats.base_bytes, stats.connectivity_bytes,
        stats.geometry_bytes, stats.header_bytes, stats.levels, stats.base_faces,
        stats.near_midpoints ? "; splits near midpoints only" : "");
    for (size_t a = 0; a < stats.attribute_types.size(); ++a) {
      std::printf("  %s: %zu bytes\n", AttributeTypeName(stats.attribute_types[a]).c_str(), stats.attribute_bytes[a]);
    }
    for (const auto type : stats.dropped_attributes)
      std::printf("Dropped the %s attribute\n", AttributeTypeName(type).c_str());
    const EncodeStats &c = stats;
    if (c.dropped_faces + c.unreferenced_positions + c.split_vertices > 0) {
      std::printf(
          "As Draco's edgebreaker does: dropped %u faces with a repeated vertex and %u unused positions, "
          "split %u vertices at non-manifold edges or vertices\n",
          c.dropped_faces, c.unreferenced_positions, c.split_vertices);
    }
    if (c.reversed_faces > 0) {
      std::printf("Turned %u faces round to agree with their neighbours (the decoder turns them back)\n",
                  c.reversed_faces);
    }
  }
  return 0;
}
