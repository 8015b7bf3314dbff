// iwavelet_decoder: decodes an iwavelet stream into a PLY or OBJ file, where draco_decoder is used.
//
//   iwavelet_decoder -i IN -o OUT.ply|OUT.obj [--level K] [--bytes N [--whole-levels]] [--json]
//   iwavelet_decoder -i IN --info
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "draco_iwavelet/iwavelet.h"
#include "nlohmann/json.hpp"
#include "tools/tool_common.h"

namespace {

using namespace draco_iwavelet;

void Usage(FILE *out) {
  std::fprintf(out,
               "Usage: iwavelet_decoder -i IN -o OUT.ply|OUT.obj [--level K] [--bytes N [--whole-levels]]\n"
               "                        [--json]\n"
               "       iwavelet_decoder -i IN --info\n"
               "\n"
               "Decodes an iwavelet stream. Positions come out as Draco's decoder returns them for the\n"
               "same input and quantization.\n"
               "\n"
               "  -i IN       input stream\n"
               "  -o OUT      output mesh, .ply or .obj (written only when complete)\n"
               "  --level K   stop after level K (0 = the base mesh); default: all levels\n"
               "  --bytes N   decode only the first N bytes of the stream, as a progressive loader that\n"
               "              has fetched them (they must hold the base): the finest level they hold whole,\n"
               "              and, for streams of positions alone, the level they cut short where\n"
               "              they hold its connectivity (the new vertices whose details are there exact,\n"
               "              the others at the wavelet's prediction)\n"
               "  --whole-levels  with --bytes: only the levels the bytes hold whole\n"
               "  --info      print the stream's header and the byte range of each level as JSON, without\n"
               "              decoding it\n"
               "  --json      print the statistics as one JSON object\n"
               "  -h          this help\n");
}

int Fail(const std::string &message) { return tools::Fail("iwavelet_decoder", message); }

int PrintInfo(const std::string &input, const std::vector<uint8_t> &bytes) {
  StreamError error = StreamError::kNone;
  auto info_or = Inspect(bytes.data(), bytes.size(), &error);
  if (!info_or.ok()) {
    return Fail("'" + input + "': " + info_or.status().error_msg_string() + " (" + StreamErrorName(error) + ")");
  }
  const StreamInfo &info = info_or.value();
  nlohmann::json out;
  out["input"] = input;
  out["bytes"] = bytes.size();
  out["version"] = std::to_string(info.version_major) + "." + std::to_string(info.version_minor);
  out["qp"] = info.quantization_bits;
  out["origin"] = {info.origin[0], info.origin[1], info.origin[2]};
  out["range"] = info.range;
  out["predictor"] = info.predictor;
  out["lifting"] = info.lifting;
  out["checksums"] = info.checksums;
  out["reversed_faces"] = info.reversed_faces;
  out["reversed_faces_bytes"] = info.reversed_faces_bytes;
  out["vertices"] = info.num_vertices;
  out["faces"] = info.num_faces;
  out["levels"] = info.num_levels;
  out["header_bytes"] = info.header_bytes;
  out["base_complete"] = info.base_complete;
  out["base_end"] = info.base_end;
  nlohmann::json levels = nlohmann::json::array();
  for (size_t j = 0; j < info.levels.size(); ++j) {
    const LevelRange &l = info.levels[j];
    levels.push_back({{"level", j + 1},
                      {"begin", l.begin},
                      {"end", l.end},
                      {"connectivity_bytes", l.connectivity_bytes},
                      {"geometry_bytes", l.geometry_bytes},
                      {"attribute_bytes", l.attribute_bytes}});
  }
  out["whole_levels"] = levels;
  nlohmann::json attributes = nlohmann::json::array();
  for (const StreamAttribute &a : info.attributes) {
    attributes.push_back({{"type", AttributeTypeName(a.type)},
                          {"data_type", a.data_type},
                          {"components", a.components},
                          {"normalized", a.normalized},
                          {"unique_id", a.unique_id},
                          {"transform", a.transform},
                          {"bits", a.bits}});
  }
  out["attributes"] = attributes;
  out["next_part_end"] = info.next_part_end;
  out["trailing_bytes"] = info.trailing_bytes;
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  draco_iwavelet::tools::TuneMemory(argv);
  std::string input, output;
  bool json = false, info = false;
  int max_level = -1;
  int64_t prefix_bytes = -1;
  bool whole_levels = false;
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
      if (!tools::ParseInt(argv[++i], 0, 1000, &max_level)) return Fail("--level must be 0 to 1000");
    } else if (arg == "--whole-levels") {
      whole_levels = true;
    } else if (arg == "--bytes" && has_value) {
      int bytes = 0;
      if (!tools::ParseInt(argv[++i], 0, INT32_MAX, &bytes)) return Fail("--bytes must be 0 to 2^31 - 1");
      prefix_bytes = bytes;
    } else if (arg == "--info") {
      info = true;
    } else if (arg == "--json") {
      json = true;
    } else {
      Usage(stderr);
      return Fail("unknown or incomplete argument '" + arg + "'");
    }
  }
  if (input.empty() || (output.empty() && !info)) {
    Usage(stderr);
    return Fail(info ? "-i is required" : "-i and -o are required");
  }
  if (!output.empty() && !tools::EndsWith(output, ".ply") && !tools::EndsWith(output, ".obj")) {
    return Fail("cannot write '" + output + "': the extension must be .ply or .obj");
  }
  std::vector<uint8_t> bytes;
  const std::string read_error = tools::ReadFile(input, &bytes);
  if (!read_error.empty()) return Fail(read_error);
  if (info) return PrintInfo(input, bytes);
  const auto t0 = std::chrono::steady_clock::now();
  const size_t size = prefix_bytes < 0 ? bytes.size() : std::min(bytes.size(), static_cast<size_t>(prefix_bytes));
  // About the heap the decoding will use, faulted in on the spare core while it runs (tools::HeapPrefault;
  // the decoder itself runs on one): in a fresh process the kernel's page clearing took a quarter of
  // dragon_vrip's decode. The decode's heap peaks at about 100 bytes a face of the finest level (dragon_vrip
  // 86 MB, beast 13 MB); the stream's declared faces are its word, so no more than 200 bytes for each
  // byte of the stream are faulted in.
  constexpr size_t kHeapBytesPerFace = 100, kHeapBytesPerStreamByte = 200;
  const auto stream_info = Inspect(bytes.data(), size);
  const size_t declared_faces = stream_info.ok() ? static_cast<size_t>(stream_info.value().num_faces) : 0;
  const tools::HeapPrefault prefault(std::min(kHeapBytesPerFace * declared_faces, kHeapBytesPerStreamByte * size));
  Decoder decoder;
  DecodeOptions decode_options;
  decode_options.max_level = max_level;
  decode_options.partial_level = !whole_levels;
  decoder.SetOptions(decode_options);
  auto decoded = prefix_bytes < 0 ? decoder.Decode(bytes.data(), size) : decoder.DecodePrefix(bytes.data(), size);
  if (!decoded.ok()) {
    return Fail("'" + input + "': " + decoded.status().error_msg_string() + " (" +
                StreamErrorName(decoder.last_info().error) + ")");
  }
  const double seconds = tools::Seconds(t0);
  const draco::Mesh &mesh = *decoded.value();
  const std::string write_error = tools::WriteMeshFile(output, mesh);
  if (!write_error.empty()) return Fail(write_error);
  const DecodeInfo &result = decoder.last_info();
  if (json) {
    nlohmann::json out;
    out["input"] = input;
    out["output"] = output;
    out["bytes"] = bytes.size();
    out["bytes_used"] = result.bytes_used;
    out["next_level_end"] = result.next_level_end;
    out["level"] = result.level;
    out["partial"] = result.partial;
    if (result.partial) {
      out["partial_vertices"] = result.partial_vertices;
      out["partial_exact"] = result.partial_exact;
    }
    out["levels"] = result.num_levels;
    out["vertices"] = mesh.num_points();
    out["faces"] = mesh.num_faces();
    out["decode_seconds"] = seconds;
    out["peak_memory_bytes"] = tools::PeakMemoryBytes();
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("Decoded geometry saved to %s (%.0f ms to decode; level %d of %d, %u vertices, %u faces).\n",
                output.c_str(), 1000 * seconds, result.level, result.num_levels, mesh.num_points(), mesh.num_faces());
    if (result.partial) {
      std::printf(
          "Level %d is cut short: %zu of its %zu new vertices have their details, the others sit at the "
          "wavelet's prediction.\n",
          result.level, result.partial_exact, result.partial_vertices);
    }
    if (prefix_bytes >= 0 && result.partial && result.next_level_end > 0) {
      std::printf("Level %d is whole with the first %zu bytes of the stream.\n", result.level, result.next_level_end);
    } else if (prefix_bytes >= 0 && result.level < result.num_levels && result.next_level_end > 0) {
      std::printf("The next level needs the first %zu bytes of the stream.\n", result.next_level_end);
    }
  }
  return 0;
}
