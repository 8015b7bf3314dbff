// Writes the seed corpora of the fuzz targets (testdata/fuzz/decode, testdata/fuzz/round_trip): streams
// of small generated meshes at several qp and options (format 0.6 with and without checksums, 0.5, 0.4,
// the update step, each predictor, all levels), streams of the generated meshes with attributes
// (testdata/attribute_meshes.h: texture seams, flat normals, a skinned torus, a colour border, UV
// islands; 0.6) at several attribute bits, a few of either cut short, and structured inputs of the
// round-trip target, one or two per shape it builds, with and without attributes. Not installed; run it again only to
// refresh the seeds:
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
#include "testdata/attribute_meshes.h"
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

// A generated mesh with attributes (attribute_meshes.h), encoded at qp with the given attribute bits.
struct AttributeSeed {
  const char *name;
  const char *mesh;  // an AttributeMeshGenerators() name
  int qp;
  draco_iwavelet::EncodeOptions options;  // attribute_quantization_bits among them
};

std::vector<uint8_t> EncodeMesh(const char *name, const draco::Mesh &mesh, draco_iwavelet::EncodeOptions options,
                                const draco_iwavelet::Encoder::Tuning &tuning) {
  draco_iwavelet::Encoder encoder;
  options.threads = 1;
  encoder.SetOptions(options);
  encoder.SetTuning(tuning);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  if (!status.ok()) {
    std::fprintf(stderr, "%s: %s\n", name, status.error_msg_string().c_str());
    return {};
  }
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

std::unique_ptr<draco::Mesh> MakeAttributeMesh(const std::string &name) {
  for (const auto &g : draco_iwavelet::testdata::AttributeMeshGenerators()) {
    if (name == g.name) return g.make();
  }
  std::fprintf(stderr, "no generated mesh %s\n", name.c_str());
  return nullptr;
}

struct StreamSeed {
  const char *name;
  IndexedMesh mesh;
  int qp;
  draco_iwavelet::EncodeOptions options;
  draco_iwavelet::Encoder::Tuning tuning;
};

std::vector<uint8_t> Encode(const StreamSeed &seed) {
  draco_iwavelet::EncodeOptions options = seed.options;
  options.position_quantization_bits = seed.qp;
  const auto mesh = draco_iwavelet::ToDracoMesh(seed.mesh.positions, seed.mesh.faces);
  return EncodeMesh(seed.name, *mesh, options, seed.tuning);
}

// Cut short: inside the header, inside the base, inside the last level, and one byte too many.
bool WriteCuts(const std::string &dir, const std::string &name, const std::vector<uint8_t> &bytes) {
  draco_iwavelet::StreamError error;
  const auto info = draco_iwavelet::Inspect(bytes.data(), bytes.size(), &error);
  if (!info.ok() || info.value().levels.empty()) {
    std::fprintf(stderr, "%s: no level to cut\n", name.c_str());
    return false;
  }
  bool ok = true;
  const size_t cuts[3] = {info.value().header_bytes - 3, info.value().base_end / 2 + 1,
                          info.value().levels.back().begin + 7};
  const char *names[3] = {"_cut_header", "_cut_base", "_cut_last_level"};
  for (int i = 0; i < 3; ++i) {
    ok &= Write(dir + "/" + name + names[i] + ".iwv", std::vector<uint8_t>(bytes.begin(), bytes.begin() + cuts[i]));
  }
  std::vector<uint8_t> trailing = bytes;
  trailing.push_back(0);
  ok &= Write(dir + "/" + name + "_trailing_byte.iwv", trailing);
  return ok;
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
  Tuning v06, v05, v04, lifting, midpoint, butterfly_lifting_v04;
  v05.format_minor = 5;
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
      {"sphere1_qp8", sphere1, 8, plain, v06},
      {"irregular_qp4", irregular, 4, plain, v06},
      {"irregular_qp11", irregular, 11, plain, v06},
      {"irregular_qp11_all_levels", irregular, 11, all_levels, v06},
      {"irregular_qp11_no_checksums", irregular, 11, no_checksums, v06},
      {"irregular_qp11_lifting", irregular, 11, all_levels, lifting},
      {"irregular_qp14_midpoint", irregular, 14, all_levels, midpoint},
      {"irregular_qp20", irregular, 20, all_levels, v06},
      {"irregular_qp11_v04", irregular, 11, all_levels, v04},
      {"open_qp12_all_levels", open, 12, all_levels, v06},
      {"open_qp12_v04_butterfly_lifting", open, 12, all_levels, butterfly_lifting_v04},
      {"open_qp18_no_checksums", open, 18, no_checksums, midpoint},
      {"grid_qp10_all_levels", grid, 10, all_levels, v06},
      {"torus_qp12_no_checksums_all_levels", torus, 12, no_checksums, v06},
      {"cone_qp9", testdata::DoubleCone(10), 9, plain, v06},
      {"irregular_qp11_v05", irregular, 11, all_levels, v05},
      {"open_qp12_no_checksums_v05", open, 12, no_checksums, v05},
  };
  for (const StreamSeed &seed : seeds) {
    const std::vector<uint8_t> bytes = Encode(seed);
    if (bytes.empty()) return 1;
    ok &= Write(decode_dir + "/" + seed.name + ".iwv", bytes);
    if (std::string(seed.name) == "irregular_qp11_all_levels" ||
        std::string(seed.name) == "open_qp12_v04_butterfly_lifting") {
      ok &= WriteCuts(decode_dir, seed.name, bytes);
    }
  }

  // Streams with attributes (format 0.6): the generated meshes of attribute_meshes.h at a low qp, small
  // bits and few levels where that keeps a stream to a few KB. Bits per type as draco_encoder's.
  using GA = draco::GeometryAttribute;
  const auto with_bits = [](draco_iwavelet::EncodeOptions o, int tex, int normal, int color, int other) {
    o.attribute_quantization_bits[GA::TEX_COORD] = tex;
    o.attribute_quantization_bits[GA::NORMAL] = normal;
    o.attribute_quantization_bits[GA::COLOR] = color;
    for (const GA::Type t : {GA::GENERIC, GA::TANGENT, GA::WEIGHTS}) o.attribute_quantization_bits[t] = other;
    return o;
  };
  draco_iwavelet::EncodeOptions smallest;
  smallest.progression = draco_iwavelet::Progression::kSmallest;
  draco_iwavelet::EncodeOptions smallest_no_checksums = smallest;
  smallest_no_checksums.checksums = false;
  const std::vector<AttributeSeed> attribute_seeds = {
      {"attr_sphere_uv_seam_qp8_qt8", "sphere_uv_seam", 8, with_bits(smallest, 8, 8, 8, 8)},
      {"attr_sphere_uv_seam_qp6_qt0_all_levels", "sphere_uv_seam", 6, with_bits(all_levels, 0, 8, 8, 8)},
      {"attr_sphere_flat_normals_qp8_qn6", "sphere_flat_normals", 8, with_bits(smallest_no_checksums, 10, 6, 8, 8)},
      {"attr_sphere_flat_normals_qp6_qn2_all_levels", "sphere_flat_normals", 6, with_bits(all_levels, 10, 2, 8, 8)},
      {"attr_torus_skinned_qp6_low_bits", "torus_skinned", 6, with_bits(smallest_no_checksums, 5, 4, 4, 3)},
      {"attr_blob_rgb_border_qp6_qc5", "blob_rgb_border", 6, with_bits(smallest, 10, 8, 5, 8)},
      {"attr_blob_rgb_border_qp6_qc3_no_checksums", "blob_rgb_border", 6, with_bits(no_checksums, 10, 8, 3, 8)},
      {"attr_cube_uv_islands_qp6_qt6_qn4", "cube_uv_islands", 6, with_bits(all_levels, 6, 4, 8, 8)},
      {"attr_cube_uv_islands_qp10_qt12_no_checksums", "cube_uv_islands", 10, with_bits(no_checksums, 12, 8, 8, 8)},
  };
  for (const AttributeSeed &seed : attribute_seeds) {
    const std::unique_ptr<draco::Mesh> mesh = MakeAttributeMesh(seed.mesh);
    if (mesh == nullptr) return 1;
    draco_iwavelet::EncodeOptions options = seed.options;
    options.position_quantization_bits = seed.qp;
    const std::vector<uint8_t> bytes = EncodeMesh(seed.name, *mesh, options, v06);
    if (bytes.empty()) return 1;
    ok &= Write(decode_dir + "/" + seed.name + ".iwv", bytes);
    if (std::string(seed.name) == "attr_cube_uv_islands_qp6_qt6_qn4") ok &= WriteCuts(decode_dir, seed.name, bytes);
  }

  // The round-trip target's inputs (fuzz/round_trip_fuzzer.cc): qp byte, options byte (progression in
  // bits 0-1, no checksums bit 2, fixed level bit 3, shape bits 4-6, offset bit 7), scale byte (16: 1),
  // the offset byte (with bit 7), the attribute byte (0: none; bit 0 TEX_COORD, 1 NORMAL, 2 COLOR, 3
  // uint8 colour, 4-5 the float bits, 6 noise, 7 int16 GENERIC) and when it is not 0 the seam density and
  // seed bytes (and, with float bits 3, a bits byte), then the shape's bytes.
  const std::vector<std::pair<std::string, std::vector<uint8_t>>> inputs = {
      {"soup_int8", Concat({10, 0x00, 16, 0, 11, 15, 0}, Noise(3 * 12 + 3 * 16, 1))},
      {"soup_int16_qp16", Concat({15, 0x11, 12, 0, 40, 60, 0}, Noise(6 * 41 + 3 * 61, 2))},
      {"soup_duplicates_qp5", Concat({4, 0x25, 20, 0, 30, 40, 0}, Noise(4 * 31 + 3 * 41, 3))},
      {"grid_plain", {11, 0x30, 16, 0, 6, 0}},
      {"grid_edits_level3", Concat({10, 0x3b, 3, 16, 0, 5, 0}, Noise(4 * 20, 4))},
      {"torus_all_levels", {11, 0x41, 16, 0, 7, 9}},
      {"torus_edits_offset", Concat({13, 0xc0, 18, 5, 0, 5, 100}, Noise(4 * 24, 5))},
      {"icosphere2", {11, 0x51, 16, 0, 2, 0}},
      {"icosphere_hole_edits", Concat({8, 0x52, 16, 0, 5, 0}, Noise(4 * 16, 6))},
      {"double_cone_40", {9, 0x60, 16, 0, 37, 0}},
      {"random_subdivision_sphere", {11, 0x71, 16, 0, 4, 0x96, 7}},
      {"random_subdivision_grid_edits", Concat({12, 0x71, 16, 0, 6, 0xaa, 9}, Noise(4 * 12, 7))},
      {"random_subdivision_torus_qp20", {19, 0x75, 14, 0, 7, 0x0a, 3}},
      // With attributes.
      {"attr_icosphere2_uv_charts", {11, 0x51, 16, 0x01, 64, 3, 2, 0}},
      {"attr_torus_flat_normals_all_levels", {10, 0x41, 16, 0x02, 128, 5, 7, 9}},
      {"attr_grid_rgba8_exact", {11, 0x31, 16, 0x1c, 40, 9, 6, 0}},
      {"attr_random_subdivision_uv_normal_colour_noise", {12, 0x71, 16, 0x47, 30, 1, 4, 0x96, 7}},
      {"attr_soup_generic_low_bits", Concat({9, 0x00, 16, 0xa1, 100, 2, 30, 40, 0}, Noise(3 * 31 + 3 * 41, 8))},
      {"attr_double_cone_bits12", {9, 0x61, 16, 0x37, 200, 4, 12, 37, 0}},
      {"attr_icosphere_hole_edits_no_seams", Concat({8, 0x52, 16, 0x03, 0, 0, 5, 0}, Noise(4 * 16, 9))},
      {"attr_torus_edits_everything_bits30", Concat({13, 0xc0, 18, 5, 0xff, 90, 7, 30, 5, 100}, Noise(4 * 24, 10))},
  };
  for (const auto &input : inputs) ok &= Write(round_trip_dir + "/" + input.first, input.second);
  return ok ? 0 : 1;
}
