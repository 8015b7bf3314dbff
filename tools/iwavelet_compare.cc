// iwavelet_compare: this codec against Draco edgebreaker (cl 7 and cl 10) on the same meshes, in one
// process: sizes, bits per vertex by part, times, the lossless check, the error against the original, and
// the rate-distortion curves (positions only) with meshoptimizer's LODs coded by Draco as the anchor
// (tools/compare/lod_anchor.h); for meshes with attributes also the streams with them, the bytes per
// attribute and each attribute's error. Writes a report directory (tables, CSV, JSON, SVG plots, index.html).
//
//   iwavelet_compare IN... [--corpus DIR] [--qp 12] [-qt N] [-qn N] [-qc N] [-qg N] [-qtg N] [-qw N]
//                    [--skip T] [-cl N|auto] [--lifting] [--update-weights uniform|faces] [--out DIR]
//                    [--runs N] [--no-rd] [--face-samples N]
//                    [--threads N]
#include <dirent.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "tools/compare/comparison.h"
#include "tools/compare/report.h"
#include "tools/tool_common.h"

namespace {

using namespace draco_iwavelet;

void Usage(FILE *out) {
  std::fprintf(out,
               "Usage: iwavelet_compare IN... [--corpus DIR] [--qp N] [-qt N] [-qn N] [-qc N] [-qg N]\n"
               "                        [-qtg N] [-qw N] [--skip T] [-cl N|auto] [--out DIR] [--runs N]\n"
               "                        [--lifting] [--update-weights uniform|faces] [--no-rd]\n"
               "                        [--face-samples N] [--threads N]\n"
               "\n"
               "Compares this codec with Draco edgebreaker at cl 7 and cl 10 (positions only, the same\n"
               "quantization, all in this process): bytes and bits per vertex by part, encode and decode\n"
               "times (median of N runs after a warm-up), the lossless check against Draco's decode, the\n"
               "error against the original (max and RMS point-to-surface distance, symmetric Hausdorff),\n"
               "and the rate-distortion curves (this codec at every level of its stream, Draco cl 10 at\n"
               "qp 4 to 16, and the anchor: meshoptimizer's LODs of 1/64, 1/16 and 1/4 of the faces, from\n"
               "the original positions, each coded by Draco cl 10 at the qp, against this codec's best\n"
               "prefix of at most the LOD's bytes, not for meshes under 256 faces; and at every budget from\n"
               "this codec's base to its whole stream, its best prefix against the best Draco qp that\n"
               "fits). For a mesh with\n"
               "attributes besides its positions, then the mesh with them, at the same settings on both\n"
               "codecs: the streams' bytes, the bytes of each attribute (this codec: its chunks; Draco:\n"
               "its stream minus its stream without that attribute), the check against Draco's decode and\n"
               "the error of each attribute against the input (normals in degrees, texture coordinates in\n"
               "texels of a 1024 x 1024 texture, the rest per component). Prints the summary tables;\n"
               "writes the report to the output directory.\n"
               "\n"
               "  IN...             meshes (what Draco reads: PLY, OBJ, STL, glTF, GLB; a glTF asset's\n"
               "                    primitives as one mesh, as Draco's reader merges them; iwavelet_transcoder\n"
               "                    --compare compares an asset primitive by primitive)\n"
               "  --corpus DIR      also every mesh of DIR/manifest.tsv (its 'file' column), or, without a\n"
               "                    manifest, every .ply .obj .stl .glb .gltf file directly in DIR\n"
               "  --qp N, -qp N     position quantization bits, 1 to 30 (default 12)\n");
  std::fputs(tools::AttributeFlagsHelp(20).c_str(), out);
  std::fputs("                    (both codecs take the same bits, as draco_encoder and draco_transcoder do)\n", out);
  std::fprintf(out,
               "  -cl N|auto        this codec's Draco compression level 0 to 10 for its base mesh; auto\n"
               "                    (default, the encoder's): the smaller of Draco's streams at 7 and 10.\n"
               "                    Draco is measured at cl 7 and cl 10 whatever this says\n"
               "  --lifting         this codec with the wavelet update step (eq. 19-20: smoother coarse\n"
               "                    levels, so more accurate prefixes; iwavelet_encoder's --lifting)\n"
               "  --update-weights uniform|faces\n"
               "                    with --lifting: the update's weights (iwavelet_encoder's; default faces)\n"
               "  --out DIR         report directory (default compare_report): index.html, summary.md,\n"
               "                    results.csv, attributes.csv, rd.csv, results.json, rd_<mesh>.svg\n"
               "  --runs N          timed runs per measurement, after one warm-up (default 5)\n"
               "  --no-rd           skip the rate-distortion curves (and the LOD anchor)\n"
               "  --face-samples N  error samples: at least N * N per face, at least 30k over the mesh spread\n"
               "                    by area, plus every vertex (default 1)\n"
               "  --threads N       threads for the error measurements (default 2); sizes and times are\n"
               "                    measured before, on one thread\n"
               "  -h                this help\n");
}

int Fail(const std::string &message) { return tools::Fail("iwavelet_compare", message); }

// The meshes of a corpus directory: its manifest's 'file' column, or its mesh files in name order.
bool CorpusMeshes(const std::string &dir, std::vector<std::string> *paths) {
  std::ifstream manifest(dir + "/manifest.tsv");
  if (manifest.good()) {
    std::string line;
    std::getline(manifest, line);
    std::vector<std::string> columns;
    for (size_t at = 0;;) {
      const size_t tab = line.find('\t', at);
      columns.push_back(line.substr(at, tab == std::string::npos ? std::string::npos : tab - at));
      if (tab == std::string::npos) break;
      at = tab + 1;
    }
    const auto file_column = std::find(columns.begin(), columns.end(), "file") - columns.begin();
    if (file_column == static_cast<long>(columns.size())) return false;
    while (std::getline(manifest, line)) {
      size_t at = 0;
      for (long c = 0; c < file_column && at != std::string::npos; ++c) {
        at = line.find('\t', at);
        if (at != std::string::npos) ++at;
      }
      if (at == std::string::npos) continue;
      const std::string file = line.substr(at, line.find('\t', at) - at);
      if (!file.empty()) paths->push_back(dir + "/" + file);
    }
    return true;
  }
  std::vector<std::string> found;
  // No manifest: list the directory through the shell-free POSIX API.
  if (DIR *d = opendir(dir.c_str())) {
    while (const dirent *e = readdir(d)) {
      const std::string name = e->d_name;
      for (const char *ext : {".ply", ".obj", ".stl", ".glb", ".gltf"}) {
        if (tools::EndsWith(name, ext)) found.push_back(dir + "/" + name);
      }
    }
    closedir(d);
  } else {
    return false;
  }
  std::sort(found.begin(), found.end());
  paths->insert(paths->end(), found.begin(), found.end());
  return true;
}

}  // namespace

int main(int argc, char **argv) {
  draco_iwavelet::tools::TuneMemory(argv);
  CompareOptions options;
  std::string out_dir = "compare_report";
  std::vector<std::string> paths;
  int face_samples = options.distance.face_subdivisions;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "-h" || arg == "--help") {
      Usage(stdout);
      return 0;
    } else if ((arg == "--qp" || arg == "-qp") && has_value) {
      if (!tools::ParseInt(argv[++i], 1, 30, &options.quantization_bits)) return Fail(arg + " must be 1 to 30");
    } else if (std::string error; tools::ParseAttributeFlag(argc, argv, &i, &options.attribute_bits, &error)) {
      if (!error.empty()) return Fail(error);
    } else if (arg == "-cl" && has_value) {
      const std::string v = argv[++i];
      if (v == "auto") {
        options.compression_level = EncodeOptions::kAutoCompressionLevel;
      } else if (!tools::ParseInt(v.c_str(), 0, 10, &options.compression_level)) {
        return Fail("-cl must be 0 to 10 or auto");
      }
    } else if (arg == "--lifting") {
      options.lifting = true;
    } else if (arg == "--update-weights" && has_value) {
      if (!tools::ParseUpdateWeights(argv[++i], &options.weighted_update)) {
        return Fail("--update-weights must be uniform or faces");
      }
    } else if (arg == "--runs" && has_value) {
      if (!tools::ParseInt(argv[++i], 1, 1000, &options.runs)) return Fail("--runs must be 1 to 1000");
    } else if (arg == "--face-samples" && has_value) {
      if (!tools::ParseInt(argv[++i], 1, SurfaceDistanceOptions::kMaxFaceSubdivisions, &face_samples)) {
        return Fail("--face-samples must be 1 to " + std::to_string(SurfaceDistanceOptions::kMaxFaceSubdivisions));
      }
    } else if (arg == "--threads" && has_value) {
      if (!tools::ParseInt(argv[++i], 1, 64, &options.threads)) return Fail("--threads must be 1 to 64");
    } else if (arg == "--out" && has_value) {
      out_dir = argv[++i];
    } else if (arg == "--corpus" && has_value) {
      const std::string dir = argv[++i];
      if (!CorpusMeshes(dir, &paths)) return Fail("cannot read the corpus directory '" + dir + "'");
    } else if (arg == "--no-rd") {
      options.rate_distortion = false;
    } else if (!arg.empty() && arg[0] == '-') {
      Usage(stderr);
      return Fail("unknown option or missing value: " + arg);
    } else {
      paths.push_back(arg);
    }
  }
  options.distance.face_subdivisions = face_samples;
  if (paths.empty()) {
    Usage(stderr);
    return Fail("no input mesh");
  }

  std::vector<MeshComparison> results;
  int failures = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const std::string &path : paths) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = CompareMesh(path, options);
    if (!r.ok()) {
      Fail(r.status().error_msg_string());
      ++failures;
      continue;
    }
    const MeshComparison &m = r.value();
    if (m.attributes.empty()) {
      std::fprintf(stderr, "iwavelet_compare: %s: %zu bytes against Draco cl10's %zu (%.1f s)\n", m.name.c_str(),
                   m.codecs[0].bytes, m.codecs[2].bytes, tools::Seconds(t0));
    } else {
      std::fprintf(stderr,
                   "iwavelet_compare: %s: %zu bytes against Draco cl10's %zu; with its %zu attribute%s %zu against %zu "
                   "(%.1f s)\n",
                   m.name.c_str(), m.codecs[0].bytes, m.codecs[2].bytes, m.attributes.size(),
                   m.attributes.size() == 1 ? "" : "s", m.codecs[0].bytes_with_attributes,
                   m.codecs[2].bytes_with_attributes, tools::Seconds(t0));
    }
    results.push_back(std::move(r).value());
  }
  if (!results.empty()) {
    std::fputs(SummaryMarkdown(results, options).c_str(), stdout);
    const draco::Status written = WriteReport(out_dir, results, options);
    if (!written.ok()) return Fail(written.error_msg_string());
    std::fprintf(stderr, "iwavelet_compare: %zu meshes in %.1f s; report in %s/index.html\n", results.size(),
                 tools::Seconds(start), out_dir.c_str());
  }
  if (failures > 0) return Fail(std::to_string(failures) + " of " + std::to_string(paths.size()) + " meshes failed");
  return 0;
}
