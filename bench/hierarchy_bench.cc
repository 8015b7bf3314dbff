// Micro-benchmarks of the hierarchy's hot paths, with Draco's edgebreaker encoder on the same mesh in the
// same run for scale. Run: tools/bench.sh [--benchmark_filter=...]
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include "benchmark/benchmark.h"
#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco_iwavelet/bitstream/checksum.h"
#include "draco_iwavelet/bitstream/layout.h"
#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/codec/decoder.h"
#include "draco_iwavelet/codec/encoder.h"
#include "draco_iwavelet/entropy/geometry_coder.h"
#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/hierarchy/level_parts.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "draco_iwavelet/mesh/face_orientation.h"
#include "draco_iwavelet/metrics/surface_distance.h"
#include "draco_iwavelet/wavelet/lifting.h"
#include "testdata/attribute_meshes.h"
#include "testdata/corpus.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

// The bench meshes: generated ones always, bunny_closed from the corpus when it is there.
const IndexedMesh &Mesh(int which) {
  static const IndexedMesh blob = testdata::Blob(48);
  static const IndexedMesh icosphere = testdata::SubdivideUniformly(testdata::Icosahedron(), 6, true);
  static const IndexedMesh bunny = [] {
    const std::string path = testdata::CorpusDir() + "/bunny_closed.ply";
    auto read = ReadIndexedMesh(path);
    return read.ok() ? read.value() : testdata::Blob(64);
  }();
  return which == 0 ? blob : which == 1 ? icosphere : bunny;
}
const char *kNames[] = {"blob48", "icosphere6", "bunny_closed"};

CornerTable Table(const IndexedMesh &m) {
  return CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
}

// Positions in units of 1/4096, as the encoder guides the hierarchy by its quantized ones.
std::vector<IntPosition> Guide(const IndexedMesh &m) {
  std::vector<IntPosition> guide(m.positions.size());
  for (size_t v = 0; v < guide.size(); ++v) {
    for (int i = 0; i < 3; ++i) guide[v][i] = static_cast<int32_t>(std::lround(m.positions[v][i] * 4096.0f));
  }
  return guide;
}

void BM_CornerTableCreate(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces));
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * m.faces.size());
}
BENCHMARK(BM_CornerTableCreate)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// The clean-up's first step (mesh/face_orientation.h): every third face turned, then turned back.
void BM_OrientFaces(benchmark::State &state) {
  IndexedMesh m = Mesh(static_cast<int>(state.range(0)));
  for (size_t f = 0; f < m.faces.size(); f += 3) std::swap(m.faces[f][1], m.faces[f][2]);
  std::vector<uint8_t> reversed;
  for (auto _ : state) {
    benchmark::DoNotOptimize(OrientFaces(static_cast<uint32_t>(m.positions.size()), m.faces, &reversed));
  }
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * m.faces.size());
}
BENCHMARK(BM_OrientFaces)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_InverseSubdivideOneLevel(benchmark::State &state) {
  const CornerTable input = Table(Mesh(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    state.PauseTiming();
    CornerTable fine = input;
    state.ResumeTiming();
    benchmark::DoNotOptimize(InverseSubdivide(&fine, InverseSubdivisionOptions()));
  }
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * input.num_faces());
}
BENCHMARK(BM_InverseSubdivideOneLevel)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_BuildHierarchy(benchmark::State &state) {
  const CornerTable input = Table(Mesh(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(BuildHierarchy(input, HierarchyOptions()));
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * input.num_faces());
}
BENCHMARK(BM_BuildHierarchy)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// As the encoder builds it: guided by the positions.
void BM_BuildHierarchyGuided(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  const CornerTable input = Table(m);
  const std::vector<IntPosition> guide = Guide(m);
  for (auto _ : state) benchmark::DoNotOptimize(BuildHierarchy(input, HierarchyOptions(), &guide));
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * input.num_faces());
}
BENCHMARK(BM_BuildHierarchyGuided)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// A large irregular level as the encoder coarsens it (guided): whole, in parts of at most 2^17 faces on
// one thread, and in parts on two (the gyroid ball of 100 cells a side, 330k faces, in 4 parts).
const IndexedMesh &LargeMesh() {
  static const IndexedMesh gyroid = testdata::GyroidBall(100, 2.0f);
  return gyroid;
}
void BM_InverseSubdivideLargeLevel(benchmark::State &state) {
  const IndexedMesh &m = LargeMesh();
  const CornerTable input = Table(m);
  const std::vector<IntPosition> guide = Guide(m);
  InverseSubdivisionOptions options;
  options.part_faces = state.range(0) == 0 ? 0 : kCodecPartFaces;
  options.threads = state.range(0) == 2 ? 2 : 1;
  InverseSubdivisionWorkspace workspace;
  for (auto _ : state) {
    state.PauseTiming();
    CornerTable fine = input;
    state.ResumeTiming();
    benchmark::DoNotOptimize(InverseSubdivide(&fine, options, &guide, &workspace));
  }
  const char *labels[] = {"whole", "parts, 1 thread", "parts, 2 threads"};
  state.SetLabel(labels[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * input.num_faces());
}
BENCHMARK(BM_InverseSubdivideLargeLevel)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Cutting that level into its parts and making every part's table.
void BM_LevelPartition(benchmark::State &state) {
  const IndexedMesh &m = LargeMesh();
  const CornerTable input = Table(m);
  const std::vector<IntPosition> guide = Guide(m);
  for (auto _ : state) {
    LevelPartition partition(input, kCodecPartFaces, &guide, 0);
    for (uint32_t p = 0; p < partition.num_parts(); ++p) benchmark::DoNotOptimize(partition.TakePart(p));
  }
  state.SetItemsProcessed(state.iterations() * input.num_faces());
}
BENCHMARK(BM_LevelPartition)->Unit(benchmark::kMillisecond);

// Forward subdivision and swap undo of every level, as a decoder does it.
void BM_RebuildLevels(benchmark::State &state) {
  const CornerTable input = Table(Mesh(static_cast<int>(state.range(0))));
  const Hierarchy h = BuildHierarchy(input, HierarchyOptions());
  for (auto _ : state) benchmark::DoNotOptimize(RebuildLevels(h, [](const RebuiltLevel &) {}));
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * input.num_faces());
}
BENCHMARK(BM_RebuildLevels)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_SubdivideUniform(benchmark::State &state) {
  const CornerTable coarse = Table(testdata::SubdivideUniformly(testdata::Icosahedron(), 5, true));
  const std::vector<uint8_t> codes(coarse.num_faces(), 10);
  for (auto _ : state) benchmark::DoNotOptimize(Subdivide(coarse, codes));
  state.SetItemsProcessed(state.iterations() * coarse.num_faces() * 4);
}
BENCHMARK(BM_SubdivideUniform)->Unit(benchmark::kMillisecond);

// One wavelet level of a sphere: icosphere 5 (20k faces) split 1:4 to 82k faces, 12-bit values on the unit
// sphere; the analysis (details) and synthesis of the butterfly and midpoint predictors, and the coding of
// the details.
struct WaveletLevel {
  CornerTable coarse;
  SubdivisionResult sub;
  std::vector<IntPosition> values, details;
};
const WaveletLevel &SphereLevel() {
  static const WaveletLevel level = [] {
    WaveletLevel w;
    const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 5, true);
    w.coarse = Table(m);
    w.sub = Subdivide(w.coarse, std::vector<uint8_t>(w.coarse.num_faces(), 10)).value();
    std::vector<Position> p = m.positions;
    for (const auto &ab : w.sub.parents) {
      Position q;
      for (int i = 0; i < 3; ++i) q[i] = 0.5f * (p[ab[0].value()][i] + p[ab[1].value()][i]);
      const float n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
      p.push_back({q[0] / n, q[1] / n, q[2] / n});
    }
    for (const Position &q : p) {
      IntPosition v;
      for (int i = 0; i < 3; ++i) v[i] = static_cast<int32_t>(std::lround((q[i] + 1) * 2047));
      w.values.push_back(v);
    }
    AnalyzeLevel(Predictor::kButterfly, w.coarse, w.sub.parents, w.values, &w.details);
    return w;
  }();
  return level;
}

void BM_AnalyzeLevel(benchmark::State &state) {
  const WaveletLevel &w = SphereLevel();
  const Predictor predictor = state.range(0) ? Predictor::kButterfly : Predictor::kMidpoint;
  std::vector<IntPosition> details;
  for (auto _ : state) {
    AnalyzeLevel(predictor, w.coarse, w.sub.parents, w.values, &details);
    benchmark::DoNotOptimize(details.data());
  }
  state.SetItemsProcessed(state.iterations() * w.sub.parents.size());
}
BENCHMARK(BM_AnalyzeLevel)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_SynthesizeLevel(benchmark::State &state) {
  const WaveletLevel &w = SphereLevel();
  std::vector<IntPosition> values = w.values;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SynthesizeLevel(Predictor::kButterfly, w.coarse, w.sub.parents, w.details, &values));
  }
  state.SetItemsProcessed(state.iterations() * w.sub.parents.size());
}
BENCHMARK(BM_SynthesizeLevel)->Unit(benchmark::kMicrosecond);

void BM_EncodeDetails(benchmark::State &state) {
  const WaveletLevel &w = SphereLevel();
  size_t bytes = 0;
  for (auto _ : state) {
    draco::EncoderBuffer out;
    benchmark::DoNotOptimize(EncodeDetails(w.details, &out));
    bytes = out.size();
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.SetItemsProcessed(state.iterations() * w.details.size());
}
BENCHMARK(BM_EncodeDetails)->Unit(benchmark::kMicrosecond);

void BM_DecodeDetails(benchmark::State &state) {
  const WaveletLevel &w = SphereLevel();
  draco::EncoderBuffer encoded;
  if (!EncodeDetails(w.details, &encoded).ok()) state.SkipWithError("EncodeDetails failed");
  std::vector<IntPosition> details;
  for (auto _ : state) {
    draco::DecoderBuffer in;
    in.Init(encoded.data(), encoded.size(), draco::kDracoMeshBitstreamVersion);
    benchmark::DoNotOptimize(DecodeDetails(w.details.size(), &in, &details));
  }
  state.SetItemsProcessed(state.iterations() * w.details.size());
}
BENCHMARK(BM_DecodeDetails)->Unit(benchmark::kMicrosecond);

// The geometry coder on the same level as format 0.8 runs it (rounding contexts, a mode byte, the default
// mode: the ring at 7/8 and the neighbour prediction), a fresh coder each time, as for a level 1.
LevelGeometry SphereLevelGeometry(const WaveletLevel &w) {
  return {&w.coarse,          &w.values,   &w.sub.parents,       &w.sub.parent_corners,
          &w.sub.edge_vertex, &w.sub.mesh, Predictor::kButterfly};
}

void BM_GeometryCoderEncode(benchmark::State &state) {
  const WaveletLevel &w = SphereLevel();
  std::vector<uint8_t> bytes;
  for (auto _ : state) {
    GeometryCoder coder(true, true);
    bytes.clear();
    if (!coder.Encode(SphereLevelGeometry(w), w.details, &bytes).ok()) state.SkipWithError("Encode failed");
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
  state.SetItemsProcessed(state.iterations() * w.details.size());
}
BENCHMARK(BM_GeometryCoderEncode)->Unit(benchmark::kMicrosecond);

void BM_GeometryCoderDecode(benchmark::State &state) {
  const WaveletLevel &w = SphereLevel();
  std::vector<uint8_t> bytes;
  GeometryCoder encoder(true, true);
  if (!encoder.Encode(SphereLevelGeometry(w), w.details, &bytes).ok()) state.SkipWithError("Encode failed");
  std::vector<IntPosition> details;
  for (auto _ : state) {
    GeometryCoder coder(true, true);
    if (!coder.Decode(SphereLevelGeometry(w), bytes.data(), bytes.size(), &details).ok()) {
      state.SkipWithError("Decode failed");
    }
  }
  if (details != w.details) state.SkipWithError("decoded details differ");
  state.SetItemsProcessed(state.iterations() * w.details.size());
}
BENCHMARK(BM_GeometryCoderDecode)->Unit(benchmark::kMicrosecond);

// The comparison tool's error measure: a mesh against itself (tree build and one query per sample).
void BM_SurfaceDistance(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  SurfaceDistanceOptions options;
  for (auto _ : state) benchmark::DoNotOptimize(ComputeSurfaceDistance(m, m, options));
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * m.faces.size());
}
BENCHMARK(BM_SurfaceDistance)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// Quality, not speed: a subdivided icosahedron (1280 faces) subdivided once more by random cases (each
// edge split with probability 2/3, random diagonals), then one level of inverse subdivision. r_true is
// the ratio of the known answer, r_found what the greedy finds; odd_found the share of the true new
// vertices it finds as new vertices.
void BM_InverseOfRandomSubdivision(benchmark::State &state) {
  const CornerTable coarse = Table(testdata::SubdivideUniformly(testdata::Icosahedron(), 3, true));
  uint32_t seed = 12345;
  double fine_faces = 0, found_faces = 0, odd_true = 0, odd_found = 0, swaps = 0;
  int trials = 0;
  for (auto _ : state) {
    const std::vector<uint8_t> codes = testdata::RandomSubdivisionCodes(coarse, 2.0 / 3.0, seed++);
    CornerTable fine = Subdivide(coarse, codes).value().mesh;
    const uint32_t fine_count = fine.num_faces(), vertices = fine.num_vertices();
    const LevelCode code = InverseSubdivide(&fine, InverseSubdivisionOptions()).value();
    std::vector<uint8_t> odd(vertices, 0);
    for (const CoarseFace &cf : code.faces) {
      for (const VertexIndex &m : cf.midpoint) {
        if (m != kInvalidVertexIndex) odd[m.value()] = 1;
      }
    }
    for (uint32_t v = coarse.num_vertices(); v < vertices; ++v) odd_found += odd[v];
    odd_true += vertices - coarse.num_vertices();
    fine_faces += fine_count;
    found_faces += code.faces.size();
    swaps += code.swaps.size();
    ++trials;
  }
  state.counters["r_true"] = fine_faces / (trials * coarse.num_faces());
  state.counters["r_found"] = fine_faces / found_faces;
  state.counters["odd_found"] = odd_found / odd_true;
  state.counters["swaps"] = swaps / trials;
}
BENCHMARK(BM_InverseOfRandomSubdivision)->Iterations(20)->Unit(benchmark::kMillisecond);

// The codec end to end at qp 11 (Draco's default), against Draco's encoder and decoder below.
void BM_IwaveletEncode(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  const std::unique_ptr<draco::Mesh> mesh = ToDracoMesh(m.positions, m.faces);
  for (auto _ : state) benchmark::DoNotOptimize(Encode(*mesh, EncoderOptions(), nullptr));
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * m.faces.size());
}
BENCHMARK(BM_IwaveletEncode)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_IwaveletDecode(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  const std::vector<uint8_t> bytes = Encode(*ToDracoMesh(m.positions, m.faces), EncoderOptions(), nullptr).value();
  for (auto _ : state) benchmark::DoNotOptimize(Decode(bytes.data(), bytes.size(), DecoderOptions()));
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * m.faces.size());
}
BENCHMARK(BM_IwaveletDecode)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// The facade as a program calls it (iwavelet.h): the same decode into a draco::Mesh, with the checksums.
void BM_FacadeDecodeMeshFromBuffer(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  draco_iwavelet::Encoder encoder;
  draco::EncoderBuffer buffer;
  (void)encoder.EncodeMeshToBuffer(*ToDracoMesh(m.positions, m.faces), &buffer);
  for (auto _ : state) {
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    benchmark::DoNotOptimize(draco_iwavelet::Decoder().DecodeMeshFromBuffer(&in));
  }
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * m.faces.size());
}
BENCHMARK(BM_FacadeDecodeMeshFromBuffer)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// The meshes the decode-speed targets name (bunny_closed, dragon_vrip, beast), positions only at qp 12,
// decoded by this codec and by Draco cl 10 in the same run: the ratio of the two is the one quoted.
// Corpus meshes only; without the corpus these report an error and skip.
const char *kSpeedMeshes[] = {"bunny_closed.ply", "dragon_vrip.ply", "beast.obj"};

const std::unique_ptr<draco::Mesh> &SpeedMesh(int which) {
  static std::unique_ptr<draco::Mesh> meshes[3];
  if (meshes[which] == nullptr) {
    auto read = ReadIndexedMesh(testdata::CorpusDir() + "/" + kSpeedMeshes[which]);
    if (read.ok()) meshes[which] = ToDracoMesh(read.value().positions, read.value().faces);
  }
  return meshes[which];
}

void BM_DecodeSpeedMesh(benchmark::State &state) {
  const std::unique_ptr<draco::Mesh> &mesh = SpeedMesh(static_cast<int>(state.range(0)));
  if (mesh == nullptr) return state.SkipWithError("no corpus");
  EncoderOptions options;
  options.quantization_bits = 12;
  const std::vector<uint8_t> bytes = Encode(*mesh, options, nullptr).value();
  for (auto _ : state) benchmark::DoNotOptimize(Decode(bytes.data(), bytes.size(), DecoderOptions()));
  state.SetLabel(kSpeedMeshes[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * mesh->num_faces());
}
BENCHMARK(BM_DecodeSpeedMesh)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_DracoDecodeSpeedMesh(benchmark::State &state) {
  const std::unique_ptr<draco::Mesh> &mesh = SpeedMesh(static_cast<int>(state.range(0)));
  if (mesh == nullptr) return state.SkipWithError("no corpus");
  draco::Encoder encoder;
  encoder.SetSpeedOptions(0, 0);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 12);
  draco::EncoderBuffer buffer;
  if (!encoder.EncodeMeshToBuffer(*mesh, &buffer).ok()) return state.SkipWithError("cannot encode");
  for (auto _ : state) {
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    benchmark::DoNotOptimize(draco::Decoder().DecodeMeshFromBuffer(&in));
  }
  state.SetLabel(kSpeedMeshes[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * mesh->num_faces());
}
BENCHMARK(BM_DracoDecodeSpeedMesh)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// The framing of a whole stream (bitstream/layout.h), which every decode and DecodePrefix reads first.
void BM_ReadLayout(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  const std::vector<uint8_t> bytes = Encode(*ToDracoMesh(m.positions, m.faces), EncoderOptions(), nullptr).value();
  StreamLayout layout;
  StreamError error;
  for (auto _ : state) benchmark::DoNotOptimize(ReadLayout(bytes.data(), bytes.size(), &layout, &error));
  state.SetLabel(kNames[state.range(0)]);
  state.SetBytesProcessed(state.iterations() * bytes.size());
}
BENCHMARK(BM_ReadLayout)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

// The checksum of format 0.5 (bitstream/checksum.h), over 1 MiB.
void BM_Crc32(benchmark::State &state) {
  std::vector<uint8_t> bytes(1 << 20);
  std::mt19937 rng(1);
  for (uint8_t &b : bytes) b = static_cast<uint8_t>(rng());
  for (auto _ : state) benchmark::DoNotOptimize(Crc32(bytes.data(), bytes.size()));
  state.SetBytesProcessed(state.iterations() * bytes.size());
}
BENCHMARK(BM_Crc32)->Unit(benchmark::kMicrosecond);

// Meshes with attributes: beast (texture coordinates, 64k faces) and CesiumMilkTruck (normals and
// texture coordinates, all in the base) from the corpus when it is there, else generated ones.
const draco::Mesh &AttributeMesh(int which) {
  static const std::unique_ptr<draco::Mesh> meshes[2] = {
      [] {
        auto read = ReadMeshFile(testdata::CorpusDir() + "/beast.obj");
        return read.ok() ? std::move(read).value() : testdata::SphereWithUvSeam();
      }(),
      [] {
        auto read = ReadMeshFile(testdata::CorpusDir() + "/CesiumMilkTruck/CesiumMilkTruck.gltf");
        return read.ok() ? std::move(read).value() : testdata::SkinnedTorus();
      }()};
  return *meshes[which];
}
const char *kAttributeNames[] = {"beast", "CesiumMilkTruck"};

// The facade's decode of a mesh at qp 12 (cl 10) with every attribute (range 1 = 1) or positions only (0):
// the difference is what the attributes cost; Draco's decode of the same below.
void BM_FacadeDecodeAttributes(benchmark::State &state) {
  const draco::Mesh &mesh = AttributeMesh(static_cast<int>(state.range(0)));
  draco_iwavelet::Encoder encoder;
  EncodeOptions options;
  options.position_quantization_bits = 12;
  options.compression_level = 10;
  if (state.range(1) == 0) {
    for (int type = 1; type < draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT; ++type) {
      options.attribute_quantization_bits[type] = -1;
    }
  }
  encoder.SetOptions(options);
  draco::EncoderBuffer buffer;
  if (!encoder.EncodeMeshToBuffer(mesh, &buffer).ok()) state.SkipWithError("cannot encode");
  for (auto _ : state) {
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    benchmark::DoNotOptimize(draco_iwavelet::Decoder().DecodeMeshFromBuffer(&in));
  }
  state.SetLabel(std::string(kAttributeNames[state.range(0)]) + (state.range(1) ? " all attributes" : " positions"));
  state.SetItemsProcessed(state.iterations() * mesh.num_faces());
}
BENCHMARK(BM_FacadeDecodeAttributes)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_DracoDecodeAttributes(benchmark::State &state) {
  const draco::Mesh &mesh = AttributeMesh(static_cast<int>(state.range(0)));
  draco::Encoder encoder;
  encoder.SetSpeedOptions(0, 0);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 12);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 10);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 8);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::GENERIC, 8);
  draco::Mesh copy;
  copy.Copy(mesh);
  if (state.range(1) == 0) {
    for (int i = copy.num_attributes() - 1; i >= 0; --i) {
      if (copy.attribute(i)->attribute_type() != draco::GeometryAttribute::POSITION) copy.DeleteAttribute(i);
    }
  }
  draco::EncoderBuffer buffer;
  if (!encoder.EncodeMeshToBuffer(copy, &buffer).ok()) state.SkipWithError("cannot encode");
  for (auto _ : state) {
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    benchmark::DoNotOptimize(draco::Decoder().DecodeMeshFromBuffer(&in));
  }
  state.SetLabel(std::string(kAttributeNames[state.range(0)]) + (state.range(1) ? " all attributes" : " positions"));
  state.SetItemsProcessed(state.iterations() * mesh.num_faces());
}
BENCHMARK(BM_DracoDecodeAttributes)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_DracoEdgebreakerDecode(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  const std::unique_ptr<draco::Mesh> mesh = ToDracoMesh(m.positions, m.faces);
  draco::Encoder encoder;
  encoder.SetSpeedOptions(0, 0);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 11);
  draco::EncoderBuffer buffer;
  (void)encoder.EncodeMeshToBuffer(*mesh, &buffer);
  for (auto _ : state) {
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    benchmark::DoNotOptimize(draco::Decoder().DecodeMeshFromBuffer(&in));
  }
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * m.faces.size());
}
BENCHMARK(BM_DracoEdgebreakerDecode)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// Draco 1.5.5 edgebreaker (positions at 11 bits, compression level 10) on the same meshes, for scale.
void BM_DracoEdgebreakerEncode(benchmark::State &state) {
  const IndexedMesh &m = Mesh(static_cast<int>(state.range(0)));
  const std::unique_ptr<draco::Mesh> mesh = ToDracoMesh(m.positions, m.faces);
  draco::Encoder encoder;
  encoder.SetSpeedOptions(0, 0);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 11);
  for (auto _ : state) {
    draco::EncoderBuffer buffer;
    benchmark::DoNotOptimize(encoder.EncodeMeshToBuffer(*mesh, &buffer));
  }
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(state.iterations() * m.faces.size());
}
BENCHMARK(BM_DracoEdgebreakerEncode)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace draco_iwavelet
