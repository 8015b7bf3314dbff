// Writes the seed corpora of the fuzz targets (testdata/fuzz/decode, testdata/fuzz/round_trip): streams
// of small generated meshes at several qp and options (format 0.5 with and without checksums, 0.4, the
// update step, each predictor, all levels), a few cut short, and structured inputs of the round-trip
// target, one or two per shape it builds. Not installed; run it again only to refresh the seeds:
//   build/fuzz_make_seeds testdata/fuzz/decode testdata/fuzz/round_trip
// (the golden streams of testdata/golden are copied into the decode seeds by hand).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/iwavelet_tuning.h"
#include "testdata/generators.h"

namespace {

using draco_iwavelet::IndexedMesh;
namespace testdata = draco_iwavelet::testdata;

bool Write(const std::string &path, const std::vector<uint8_t> &bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    return false;
  }
  std::printf("%s: %zu bytes\n", path.c_str(), bytes.size());
  return true;
}

struct StreamSeed {
  const char *name;
  IndexedMesh mesh;
  int qp;
  draco_iwavelet::EncodeOptions options;
  draco_iwavelet::Encoder::Tuning tuning;
};

std::vector<uint8_t> Encode(const StreamSeed &seed) {
  draco_iwavelet::Encoder encoder;
  draco_iwavelet::EncodeOptions options = seed.options;
  options.position_quantization_bits = seed.qp;
  options.threads = 1;
  encoder.SetOptions(options);
  encoder.SetTuning(seed.tuning);
  const auto mesh = draco_iwavelet::ToDracoMesh(seed.mesh.positions, seed.mesh.faces);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &buffer);
  if (!status.ok()) {
    std::fprintf(stderr, "%s: %s\n", seed.name, status.error_msg_string().c_str());
    return {};
  }
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

// A deterministic byte sequence (xorshift) for the round-trip seeds' coordinates and indices.
std::vector<uint8_t> Noise(size_t n, uint32_t seed) {
  std::vector<uint8_t> out(n);
  uint32_t x = seed * 2654435761u + 1;
  for (uint8_t &b : out) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    b = static_cast<uint8_t>(x >> 24);
  }
  return out;
}

std::vector<uint8_t> Concat(std::vector<uint8_t> a, const std::vector<uint8_t> &b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

int main(int argc, char **argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DECODE_SEED_DIR ROUND_TRIP_SEED_DIR\n", argv[0]);
    return 2;
  }
  const std::string decode_dir = argv[1], round_trip_dir = argv[2];
  std::error_code ec;
  std::filesystem::create_directories(decode_dir, ec);
  std::filesystem::create_directories(round_trip_dir, ec);
  bool ok = true;

  using Tuning = draco_iwavelet::Encoder::Tuning;
  draco_iwavelet::EncodeOptions plain, no_checksums, all_levels;
  no_checksums.checksums = false;
  all_levels.progression = draco_iwavelet::Progression::kAllLevels;
  Tuning v05, v04, lifting, midpoint, butterfly_lifting_v04;
  v04.format_minor = 4;
  lifting.lifting = true;
  midpoint.predictor = Tuning::Predictor::kMidpoint;
  butterfly_lifting_v04.predictor = Tuning::Predictor::kButterfly;
  butterfly_lifting_v04.lifting = true;
  butterfly_lifting_v04.format_minor = 4;

  const IndexedMesh sphere1 = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);
  const IndexedMesh irregular = testdata::SubdivideRandomly(testdata::Icosahedron(), 2, 0.6, 0.0, 7);
  const IndexedMesh open = testdata::SubdivideRandomly(testdata::IcosphereWithHole(0), 2, 0.7, 0.5, 11);
  const IndexedMesh grid = testdata::SubdivideRandomly(testdata::Grid(3), 2, 0.7, 0.7, 5);
  const IndexedMesh torus = testdata::SubdivideRandomly(testdata::Torus(4, 4, 1.0f, 0.4f), 2, 0.6, 0.0, 3);
  const std::vector<StreamSeed> seeds = {
      {"sphere1_qp8", sphere1, 8, plain, v05},
      {"irregular_qp4", irregular, 4, plain, v05},
      {"irregular_qp11", irregular, 11, plain, v05},
      {"irregular_qp11_all_levels", irregular, 11, all_levels, v05},
      {"irregular_qp11_no_checksums", irregular, 11, no_checksums, v05},
      {"irregular_qp11_lifting", irregular, 11, all_levels, lifting},
      {"irregular_qp14_midpoint", irregular, 14, all_levels, midpoint},
      {"irregular_qp20", irregular, 20, all_levels, v05},
      {"irregular_qp11_v04", irregular, 11, all_levels, v04},
      {"open_qp12_all_levels", open, 12, all_levels, v05},
      {"open_qp12_v04_butterfly_lifting", open, 12, all_levels, butterfly_lifting_v04},
      {"open_qp18_no_checksums", open, 18, no_checksums, midpoint},
      {"grid_qp10_all_levels", grid, 10, all_levels, v05},
      {"torus_qp12_no_checksums_all_levels", torus, 12, no_checksums, v05},
      {"cone_qp9", testdata::DoubleCone(10), 9, plain, v05},
  };
  for (const StreamSeed &seed : seeds) {
    const std::vector<uint8_t> bytes = Encode(seed);
    if (bytes.empty()) return 1;
    ok &= Write(decode_dir + "/" + seed.name + ".iwv", bytes);
    if (std::string(seed.name) == "irregular_qp11_all_levels" ||
        std::string(seed.name) == "open_qp12_v04_butterfly_lifting") {
      // Cut short: inside the header, inside the base, inside the last level, and one byte too many.
      draco_iwavelet::StreamError error;
      const auto info = draco_iwavelet::Inspect(bytes.data(), bytes.size(), &error);
      if (!info.ok() || info.value().levels.empty()) return 1;
      const size_t cuts[3] = {info.value().header_bytes - 3, info.value().base_end / 2 + 1,
                              info.value().levels.back().begin + 7};
      const char *names[3] = {"_cut_header", "_cut_base", "_cut_last_level"};
      for (int i = 0; i < 3; ++i) {
        ok &= Write(decode_dir + "/" + seed.name + names[i] + ".iwv",
                    std::vector<uint8_t>(bytes.begin(), bytes.begin() + cuts[i]));
      }
      std::vector<uint8_t> trailing = bytes;
      trailing.push_back(0);
      ok &= Write(decode_dir + "/" + seed.name + "_trailing_byte.iwv", trailing);
    }
  }

  // The round-trip target's inputs (fuzz/round_trip_fuzzer.cc): qp byte, options byte (progression in
  // bits 0-1, no checksums bit 2, fixed level bit 3, shape bits 4-6, offset bit 7), scale byte (16: 1).
  const std::vector<std::pair<std::string, std::vector<uint8_t>>> inputs = {
      {"soup_int8", Concat({10, 0x00, 16, 11, 15, 0}, Noise(3 * 12 + 3 * 16, 1))},
      {"soup_int16_qp16", Concat({15, 0x11, 12, 40, 60, 0}, Noise(6 * 41 + 3 * 61, 2))},
      {"soup_duplicates_qp5", Concat({4, 0x25, 20, 30, 40, 0}, Noise(4 * 31 + 3 * 41, 3))},
      {"grid_plain", {11, 0x30, 16, 6, 0}},
      {"grid_edits_level3", Concat({10, 0x3b, 3, 16, 5, 0}, Noise(4 * 20, 4))},
      {"torus_all_levels", {11, 0x41, 16, 7, 9}},
      {"torus_edits_offset", Concat({13, 0xc0, 18, 5, 5, 100}, Noise(4 * 24, 5))},
      {"icosphere2", {11, 0x51, 16, 2, 0}},
      {"icosphere_hole_edits", Concat({8, 0x52, 16, 5, 0}, Noise(4 * 16, 6))},
      {"double_cone_40", {9, 0x60, 16, 37, 0}},
      {"random_subdivision_sphere", {11, 0x71, 16, 4, 0x96, 7}},
      {"random_subdivision_grid_edits", Concat({12, 0x71, 16, 6, 0xaa, 9}, Noise(4 * 12, 7))},
      {"random_subdivision_torus_qp20", {19, 0x75, 14, 7, 0x0a, 3}},
  };
  for (const auto &input : inputs) ok &= Write(round_trip_dir + "/" + input.first, input.second);
  return ok ? 0 : 1;
}
