// iwavelet_transcoder: compresses every triangle primitive of a glTF asset with the IWAVELET_mesh_compression
// extension, where draco_transcoder is used; decodes such an asset back into plain glTF; compares the
// extension with KHR_draco_mesh_compression on the same asset.
//
//   iwavelet_transcoder -i IN.gltf|IN.glb -o OUT.gltf|OUT.glb [-qp N] [-qt N] [-qn N] [-qc N] [-qtg N]
//                       [-qw N] [-qg N] [--skip TYPE] [-cl N] [--fallback none|raw|draco]
//                       [--coarse-levels all|auto|fewest] [--threads N] [--json]
//   iwavelet_transcoder --decode -i IN -o OUT [--level K]
//   iwavelet_transcoder --compare -i IN [-o OUT] [flags as above]
#include <cstdio>
#include <string>

#include "draco_iwavelet/gltf/gltf_asset.h"
#include "draco_iwavelet/gltf/transcoder.h"
#include "nlohmann/json.hpp"
#include "tools/tool_common.h"

namespace {

using namespace draco_iwavelet;

void Usage(FILE *out) {
  std::fprintf(out,
               "Usage: iwavelet_transcoder -i IN.gltf|IN.glb -o OUT.gltf|OUT.glb [-qp N] [-qt N] [-qn N] [-qc N]\n"
               "                           [-qtg N] [-qw N] [-qg N] [--skip TYPE] [-cl N]\n"
               "                           [--fallback none|raw|draco] [--coarse-levels all|auto|fewest]\n"
               "                           [--threads N] [--json]\n"
               "       iwavelet_transcoder --decode -i IN -o OUT [--level K]\n"
               "       iwavelet_transcoder --compare -i IN [-o OUT] [the flags above]\n"
               "\n"
               "Compresses every triangle primitive of every mesh of a glTF asset into a progressive\n"
               "IWAVELET_mesh_compression stream (docs/extensions/IWAVELET_mesh_compression), keeping the\n"
               "rest of the asset as it was (scene, nodes, materials, textures, animations, skins, extras,\n"
               "other extensions). Points, lines, morph targets and sparse accessors pass through\n"
               "uncompressed, with a message. The output has one buffer (a .glb's BIN chunk, or OUT.bin\n"
               "beside OUT.gltf) with the images embedded; it is written only when complete.\n"
               "\n"
               "  -i IN       input asset (.gltf with its files, or .glb)\n"
               "  -o OUT      output asset (.gltf or .glb)\n"
               "  -qp N       position quantization bits, 1 to 30 (default 11, as draco_transcoder)\n");
  std::fputs(tools::AttributeFlagsHelp(14).c_str(), out);
  std::fprintf(out,
               "  -cl N       Draco's compression level 0 to 10 for KHR_draco_mesh_compression streams\n"
               "              (default 7, as draco_transcoder) and the wavelet stream's base (default: the\n"
               "              smaller of 7 and 10)\n"
               "  --fallback none|raw|draco\n"
               "              none (default): the accessors without data, the extension required;\n"
               "              raw: the accessors with the decoded data, for loaders without the extension;\n"
               "              draco: KHR_draco_mesh_compression beside, at the same quantization (required),\n"
               "              so that standard loaders take Draco and loaders with the extension the wavelets\n"
               "  --decode    turn an asset with IWAVELET_mesh_compression or KHR_draco_mesh_compression\n"
               "              into plain glTF (every primitive decoded into accessors with data)\n"
               "  --level K   with --decode: each wavelet stream decoded up to level K only (0: the\n"
               "              base mesh), a coarse level of detail of the whole asset\n"
               "  --compare   write the asset with KHR_draco_mesh_compression (Draco at the same settings)\n"
               "              and with the extension, and print both sizes per primitive and in total;\n"
               "              OUT (default: IN's name with .iwavelet.glb in the current folder) is the\n"
               "              extension's, Draco's goes beside it with .draco before the extension\n"
               "  --coarse-levels all|auto|fewest\n"
               "              how progressive each stream is (as iwavelet_encoder's): all, every level the\n"
               "              hierarchy finds; auto (default), every level worth its bytes; fewest, only\n"
               "              the levels that make the stream smaller (smallest, fewest prefixes)\n"
               "  --threads N 1 to 64 (default 2)\n"
               "  --json      print the report as one JSON object\n"
               "  -h          this help\n");
}

int Fail(const std::string &message) { return tools::Fail("iwavelet_transcoder", message); }

std::string Stem(const std::string &path) {
  const size_t slash = path.find_last_of('/');
  const std::string name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

std::string Extension(const std::string &path) {
  const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  return dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
}

std::string Where(const gltf::PrimitiveReport &p) {
  return "mesh " + std::to_string(p.mesh) + (p.mesh_name.empty() ? "" : " '" + p.mesh_name + "'") + " primitive " +
         std::to_string(p.primitive);
}

nlohmann::json ReportJson(const gltf::TranscodeReport &report) {
  nlohmann::json out;
  out["primitives"] = nlohmann::json::array();
  for (const auto &p : report.primitives) {
    out["primitives"].push_back({{"mesh", p.mesh},
                                 {"primitive", p.primitive},
                                 {"name", p.mesh_name},
                                 {"compressed", p.compressed},
                                 {"transcoded", p.transcoded},
                                 {"shared", p.shared},
                                 {"message", p.message},
                                 {"vertices", p.vertices},
                                 {"faces", p.faces},
                                 {"levels", p.levels},
                                 {"stream_bytes", p.stream_bytes},
                                 {"draco_bytes", p.draco_bytes}});
  }
  out["notes"] = report.notes;
  out["stream_bytes"] = report.stream_bytes;
  out["draco_bytes"] = report.draco_bytes;
  return out;
}

// The passed-through primitives and the notes, on stderr: nothing is left out silently.
void PrintMessages(const gltf::TranscodeReport &report) {
  for (const auto &p : report.primitives) {
    if (!p.transcoded && !p.message.empty() && p.message != "not compressed") {
      std::fprintf(stderr, "iwavelet_transcoder: %s kept uncompressed: %s\n", Where(p).c_str(), p.message.c_str());
    }
  }
  for (const auto &note : report.notes) std::fprintf(stderr, "iwavelet_transcoder: %s\n", note.c_str());
}

// The bytes of a written asset: the .glb, or the .gltf with its .bin.
draco::StatusOr<size_t> AssetSize(const std::string &path) {
  std::vector<uint8_t> bytes;
  DRACO_RETURN_IF_ERROR(ReadRegularFile(path, &bytes));
  size_t size = bytes.size();
  if (!gltf::IsGlbPath(path) && ReadRegularFile(gltf::BinPathOf(path), &bytes).ok()) size += bytes.size();
  return size;
}

}  // namespace

int main(int argc, char **argv) {
  tools::TuneMemory(argv);
  std::string input, output;
  bool json = false, decode = false, compare = false;
  gltf::TranscodeOptions options;
  int compression_level = -1;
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
      if (!tools::ParseInt(argv[++i], 1, 30, &options.encode.position_quantization_bits)) {
        return Fail("-qp must be 1 to 30");
      }
    } else if (arg == "-cl" && has_value) {
      if (!tools::ParseInt(argv[++i], 0, 10, &compression_level)) return Fail("-cl must be 0 to 10");
    } else if (std::string error;
               tools::ParseAttributeFlag(argc, argv, &i, &options.encode.attribute_quantization_bits, &error)) {
      if (!error.empty()) return Fail(error);
    } else if (arg == "--fallback" && has_value) {
      using F = gltf::Fallback;
      if (!tools::ParseChoice(argv[++i], {{"none", F::kNone}, {"raw", F::kRaw}, {"draco", F::kDraco}},
                              &options.fallback)) {
        return Fail("--fallback must be none, raw or draco");
      }
    } else if (arg == "--coarse-levels" && has_value) {
      if (!tools::ParseChoice(
              argv[++i],
              {{"all", Progression::kAllLevels}, {"auto", Progression::kAuto}, {"fewest", Progression::kSmallest}},
              &options.encode.progression)) {
        return Fail("--coarse-levels must be all, auto or fewest");
      }
    } else if (arg == "--threads" && has_value) {
      if (!tools::ParseInt(argv[++i], 1, 64, &options.encode.threads)) return Fail("--threads must be 1 to 64");
    } else if (arg == "--level" && has_value) {
      if (!tools::ParseInt(argv[++i], 0, 1 << 20, &options.decode_level)) return Fail("--level must be 0 or more");
    } else if (arg == "--decode") {
      decode = true;
    } else if (arg == "--compare") {
      compare = true;
    } else if (arg == "--json") {
      json = true;
    } else {
      Usage(stderr);
      return Fail("unknown or incomplete argument '" + arg + "'");
    }
  }
  if (decode && compare) return Fail("--decode and --compare exclude each other");
  if (options.decode_level >= 0 && !decode) return Fail("--level goes with --decode");
  if (input.empty()) {
    Usage(stderr);
    return Fail("-i is required");
  }
  const bool default_output = compare && output.empty();
  if (default_output) output = Stem(input) + ".iwavelet.glb";
  if (output.empty()) {
    Usage(stderr);
    return Fail("-o is required");
  }
  if (compression_level >= 0) {
    options.draco_compression_level = compression_level;
    options.encode.compression_level = compression_level;
  }
  if (decode) options.output = gltf::Output::kPlain;

  const auto run = [&](const gltf::TranscodeOptions &run_options, const std::string &path,
                       gltf::TranscodeReport *report) -> draco::Status {
    DRACO_ASSIGN_OR_RETURN(std::unique_ptr<gltf::Asset> asset, gltf::ReadAsset(input));
    DRACO_RETURN_IF_ERROR(gltf::Transcode(asset.get(), run_options, report));
    return gltf::WriteAsset(&asset->model, path);
  };
  gltf::TranscodeReport report;
  const draco::Status status = run(options, output, &report);
  if (!status.ok()) return Fail(status.error_msg_string());
  PrintMessages(report);
  if (!compare) {
    if (json) {
      std::printf("%s\n", ReportJson(report).dump().c_str());
    } else {
      size_t compressed = 0;
      for (const auto &p : report.primitives) compressed += p.transcoded ? 1 : 0;
      std::printf("%s: %zu of %zu primitives %s, streams %zu bytes\n", output.c_str(), compressed,
                  report.primitives.size(), decode ? "decoded" : "compressed", report.stream_bytes);
    }
    return 0;
  }

  // --compare: the same asset with KHR_draco_mesh_compression alone.
  const std::string draco_output =
      output.substr(0, output.size() - Extension(output).size()) + ".draco" + Extension(output);
  gltf::TranscodeOptions draco_options = options;
  draco_options.output = gltf::Output::kDraco;
  gltf::TranscodeReport draco_report;
  const draco::Status draco_status = run(draco_options, draco_output, &draco_report);
  if (!draco_status.ok()) return Fail(draco_status.error_msg_string());
  const auto wavelet_file = AssetSize(output), draco_file = AssetSize(draco_output);
  if (!wavelet_file.ok() || !draco_file.ok()) return Fail("cannot read back the outputs");
  if (json) {
    nlohmann::json out = {{"wavelet", ReportJson(report)},
                          {"draco", ReportJson(draco_report)},
                          {"wavelet_file", output},
                          {"draco_file", draco_output},
                          {"wavelet_file_bytes", wavelet_file.value()},
                          {"draco_file_bytes", draco_file.value()}};
    std::printf("%s\n", out.dump().c_str());
    return 0;
  }
  std::printf("%-40s %8s %8s %12s %12s %7s\n", "primitive", "vertices", "faces", "KHR_draco", "IWAVELET", "ratio");
  for (size_t i = 0; i < report.primitives.size() && i < draco_report.primitives.size(); ++i) {
    const auto &w = report.primitives[i], &d = draco_report.primitives[i];
    if (!w.compressed) {
      std::printf("%-40s %s\n", Where(w).c_str(), w.message.c_str());
      continue;
    }
    if (w.shared) {
      std::printf("%-40s (the same data as an earlier primitive)\n", Where(w).c_str());
      continue;
    }
    std::printf("%-40s %8llu %8llu %12zu %12zu %7.3f\n", Where(w).c_str(), static_cast<unsigned long long>(w.vertices),
                static_cast<unsigned long long>(w.faces), d.stream_bytes, w.stream_bytes,
                d.stream_bytes == 0 ? 0.0 : static_cast<double>(w.stream_bytes) / static_cast<double>(d.stream_bytes));
  }
  std::printf("%-40s %8s %8s %12zu %12zu %7.3f\n", "streams", "", "", draco_report.stream_bytes, report.stream_bytes,
              draco_report.stream_bytes == 0
                  ? 0.0
                  : static_cast<double>(report.stream_bytes) / static_cast<double>(draco_report.stream_bytes));
  std::printf("%-40s %8s %8s %12zu %12zu %7.3f\n", "whole assets", "", "", draco_file.value(), wavelet_file.value(),
              static_cast<double>(wavelet_file.value()) / static_cast<double>(draco_file.value()));
  std::printf("wrote %s and %s\n", draco_output.c_str(), output.c_str());
  return 0;
}
