// The codec against Draco in one process: for each mesh, this codec and Draco edgebreaker at cl 10 with
// the same quantization; bytes (split into base, connectivity, geometry), encode and decode times (median
// of 5 runs after a warm-up), and the lossless check against Draco's decode. Prints a markdown table.
//
//   iwavelet_codec_table [--qp 12] [--lifting] [--drop-coarse-levels] [--keep-boundary] MESH...
// (--keep-boundary: boundary vertices are never removed, as before format 0.2.)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/io/mesh_io.h"
#include "draco_iwavelet/codec/decoder.h"
#include "draco_iwavelet/codec/encoder.h"
#include "tools/tool_common.h"

namespace {

using namespace draco_iwavelet;

template <class Fn>
double MedianSeconds(Fn fn) {
  fn();  // warm-up
  std::vector<double> t;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[2];
}

}  // namespace

int main(int argc, char **argv) {
  draco_iwavelet::tools::TuneMemory(argv);
  int qp = 12;
  bool lifting = false, drop_coarse_levels = false, keep_boundary = false;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--qp") == 0 && i + 1 < argc) {
      qp = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--lifting") == 0) {
      lifting = true;
    } else if (std::strcmp(argv[i], "--drop-coarse-levels") == 0) {
      drop_coarse_levels = true;
    } else if (std::strcmp(argv[i], "--keep-boundary") == 0) {
      keep_boundary = true;
    } else {
      paths.push_back(argv[i]);
    }
  }
  std::printf(
      "| mesh | V | iwavelet bytes | base | connectivity | geometry | bpv (conn / geom) | Draco cl10 bytes | ratio | "
      "enc ms | Draco enc ms | dec ms | Draco dec ms | lossless |\n");
  std::printf("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n");
  size_t total = 0, total_draco = 0;
  for (const std::string &path : paths) {
    auto mesh_or = draco::ReadMeshFromFile(path);
    if (!mesh_or.ok()) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), mesh_or.status().error_msg());
      continue;
    }
    const draco::Mesh &mesh = *mesh_or.value();
    EncoderOptions options;
    options.quantization_bits = qp;
    options.lifting = lifting;
    if (drop_coarse_levels) options.drop_costly_coarse_levels = EncoderOptions::DropCoarseLevels::kAlways;
    options.hierarchy.level.remove_boundary_vertices = !keep_boundary;
    EncoderStats stats;
    std::vector<uint8_t> bytes;
    const double enc = MedianSeconds([&] { bytes = Encode(mesh, options, &stats).value(); });
    DecodedMesh decoded;
    const double dec = MedianSeconds([&] { decoded = Decode(bytes.data(), bytes.size(), DecoderOptions()).value(); });
    draco::Encoder encoder;
    encoder.SetSpeedOptions(0, 0);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, qp);
    draco::EncoderBuffer buffer;
    const double draco_enc = MedianSeconds([&] {
      buffer.Clear();
      (void)encoder.EncodeMeshToBuffer(mesh, &buffer);
    });
    std::unique_ptr<draco::Mesh> draco_mesh;
    const double draco_dec = MedianSeconds([&] {
      draco::DecoderBuffer in;
      in.Init(buffer.data(), buffer.size());
      draco_mesh = draco::Decoder().DecodeMeshFromBuffer(&in).value();
    });
    const bool lossless = CanonicalTriangles(decoded.mesh) == CanonicalTriangles(FromDracoMesh(*draco_mesh).value());
    std::string name = path.substr(path.find_last_of('/') + 1);
    name = name.substr(0, name.find('.'));
    std::printf(
        "| %s | %u | %zu | %zu | %zu | %zu | %.2f (%.2f / %.2f) | %zu | %.2f | %.1f | %.1f | %.1f | %.1f | %s |\n",
        name.c_str(), stats.vertices, stats.total_bytes, stats.base_bytes, stats.connectivity_bytes,
        stats.geometry_bytes, 8.0 * stats.total_bytes / stats.vertices, 8.0 * stats.connectivity_bytes / stats.vertices,
        8.0 * stats.geometry_bytes / stats.vertices, buffer.size(),
        static_cast<double>(stats.total_bytes) / buffer.size(), 1000 * enc, 1000 * draco_enc, 1000 * dec,
        1000 * draco_dec, lossless ? "yes" : "NO");
    total += stats.total_bytes;
    total_draco += buffer.size();
  }
  std::printf("| **total** | | %zu | | | | | %zu | %.3f | | | | | |\n", total, total_draco,
              static_cast<double>(total) / total_draco);
  return 0;
}
