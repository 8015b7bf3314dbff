// iwavelet_decoder: decodes an iwavelet stream into a PLY or OBJ file, where draco_decoder is used.
//
//   iwavelet_decoder -i IN -o OUT.ply|OUT.obj [--level K] [--json]
#include <chrono>
#include <cstdio>
#include <string>

#include "draco_iwavelet/codec/decoder.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "nlohmann/json.hpp"
#include "tools/tool_common.h"

namespace {

using namespace draco_iwavelet;

void Usage(FILE *out) {
  std::fprintf(out,
               "Usage: iwavelet_decoder -i IN -o OUT.ply|OUT.obj [--level K] [--json]\n"
               "\n"
               "Decodes an iwavelet stream. Positions come out as Draco's decoder returns them for the\n"
               "same input and quantization.\n"
               "\n"
               "  -i IN       input stream\n"
               "  -o OUT      output mesh, .ply or .obj (written only when complete)\n"
               "  --level K   stop after level K (0 = the base mesh); default: all levels\n"
               "  --json      print the statistics as one JSON object\n"
               "  -h          this help\n");
}

int Fail(const std::string &message) { return tools::Fail("iwavelet_decoder", message); }

}  // namespace

int main(int argc, char **argv) {
  draco_iwavelet::tools::TuneMemory(argv);
  std::string input, output;
  bool json = false;
  DecoderOptions options;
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
    } else if (arg == "--level" && has_value) {
      if (!tools::ParseInt(argv[++i], 0, 1000, &options.max_level)) return Fail("--level must be 0 or more");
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
  std::vector<uint8_t> bytes;
  if (!tools::ReadFile(input, &bytes)) return Fail("cannot read '" + input + "'");
  const auto t0 = std::chrono::steady_clock::now();
  auto decoded = Decode(bytes.data(), bytes.size(), options);
  if (!decoded.ok()) return Fail("'" + input + "': " + decoded.status().error_msg_string());
  const double seconds = tools::Seconds(t0);
  const draco::Status written = WriteIndexedMesh(output, decoded.value().mesh.positions, decoded.value().mesh.faces);
  if (!written.ok()) return Fail(written.error_msg_string());
  if (json) {
    nlohmann::json out;
    out["input"] = input;
    out["output"] = output;
    out["bytes"] = bytes.size();
    out["level"] = decoded.value().level;
    out["levels"] = decoded.value().num_levels;
    out["vertices"] = decoded.value().mesh.positions.size();
    out["faces"] = decoded.value().mesh.faces.size();
    out["decode_seconds"] = seconds;
    out["peak_memory_bytes"] = tools::PeakMemoryBytes();
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("Decoded geometry saved to %s (%.0f ms to decode; level %d of %d, %zu vertices, %zu faces).\n",
                output.c_str(), 1000 * seconds, decoded.value().level, decoded.value().num_levels,
                decoded.value().mesh.positions.size(), decoded.value().mesh.faces.size());
  }
  return 0;
}
