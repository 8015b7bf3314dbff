#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <set>

#include "draco/compression/bit_coders/rans_bit_encoder.h"
#include "draco/compression/config/compression_shared.h"
#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/core/varint_encoding.h"
#include "draco/io/mesh_io.h"
#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/bitstream/checksum.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/bitstream/layout.h"
#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/codec/decoder.h"
#include "draco_iwavelet/codec/encoder.h"
#include "draco_iwavelet/entropy/range_coder.h"
#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "draco_iwavelet/wavelet/lifting.h"
#include "draco_iwavelet/wavelet/lifting_reference.h"
#include "draco_iwavelet/wavelet/quantization.h"
#include "gtest/gtest.h"
#include "testdata/corpus.h"
#include "testdata/draco_reference.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

using testdata::CorpusDir;

std::vector<PositionTriangle> Triangles(const IndexedMesh &m) { return CanonicalTriangles(m); }

// Draco's own round trip (edgebreaker, the same quantization): the independent reference.
IndexedMesh DracoRoundTrip(const draco::Mesh &mesh, int qp) {
  auto decoded = testdata::DracoRoundTrip(mesh, qp);
  EXPECT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  return decoded.ok() ? std::move(decoded).value() : IndexedMesh();
}

std::vector<uint8_t> EncodeOrDie(const draco::Mesh &mesh, const EncoderOptions &options) {
  auto bytes = Encode(mesh, options, nullptr);
  EXPECT_TRUE(bytes.ok()) << bytes.status().error_msg_string();
  return bytes.ok() ? bytes.value() : std::vector<uint8_t>();
}

std::vector<uint8_t> EncodeOrDie(const draco::Mesh &mesh, int qp, bool lifting = false, bool weighted = true) {
  EncoderOptions options;
  options.quantization_bits = qp;
  options.lifting = lifting;
  options.weighted_update = weighted;
  return EncodeOrDie(mesh, options);
}

void ExpectLosslessAgainstDraco(const draco::Mesh &mesh, int qp, bool lifting = false, bool weighted = true) {
  SCOPED_TRACE("qp " + std::to_string(qp) +
               (lifting ? weighted ? " with the weighted update" : " with the update step" : ""));
  const std::vector<uint8_t> bytes = EncodeOrDie(mesh, qp, lifting, weighted);
  auto decoded = Decode(bytes.data(), bytes.size(), DecoderOptions());
  ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  const IndexedMesh reference = DracoRoundTrip(mesh, qp);
  EXPECT_EQ(decoded.value().mesh.faces.size(), reference.faces.size());
  // Draco splits a vertex wherever two faces about it disagree in orientation; where the encoder turned
  // faces round (and the decoder back) fewer are split.
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  if (layout.header.reversed_faces()) {
    EXPECT_LT(decoded.value().mesh.positions.size(), reference.positions.size());
  } else {
    EXPECT_EQ(decoded.value().mesh.positions.size(), reference.positions.size());
  }
  EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(reference))
      << "decoded triangles differ from Draco's decode at the same quantization";
}

std::unique_ptr<draco::Mesh> Generated(const IndexedMesh &m) { return ToDracoMesh(m.positions, m.faces); }

// testdata/golden/<name>: its bytes (empty when it cannot be read); written first from `bytes` when
// IWAVELET_WRITE_GOLDEN is set and bytes are given (then check the new file in).
std::vector<uint8_t> Golden(const std::string &name, const std::vector<uint8_t> *bytes = nullptr) {
  const std::string path = std::string(IWAVELET_SOURCE_DIR) + "/testdata/golden/" + name;
  if (bytes != nullptr && std::getenv("IWAVELET_WRITE_GOLDEN") != nullptr) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char *>(bytes->data()), bytes->size());
  }
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The encoder's stream of `mesh` at qp 12 (with the weighted update step when `lifting`) against the
// golden `name` (rewritten with IWAVELET_WRITE_GOLDEN set): the two equal, and the golden decoding to
// Draco's round trip at qp 12. Returns the golden for the test's own checks.
std::vector<uint8_t> ExpectEncoderWritesGolden(const draco::Mesh &mesh, const std::string &name, bool lifting = false) {
  const std::vector<uint8_t> encoded = EncodeOrDie(mesh, 12, lifting);
  const std::vector<uint8_t> golden = Golden(name, &encoded);
  EXPECT_GT(golden.size(), 8u);
  auto decoded = Decode(golden.data(), golden.size(), DecoderOptions());
  EXPECT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  if (decoded.ok()) {
    EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(mesh, 12)));
  }
  EXPECT_EQ(encoded, golden);
  return golden;
}

TEST(LiftingTest, EveryPredictorIsExactlyInvertibleAtThirtyBits) {
  // A coarse mesh, its 1:4 subdivision, and random 30-bit values (with the extremes) on the fine vertices.
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  const SubdivisionResult sub = Subdivide(coarse, std::vector<uint8_t>(coarse.num_faces(), 10)).value();
  std::mt19937 rng(3);
  const int32_t top = (1 << 30) - 1;
  std::vector<IntPosition> values(sub.mesh.num_vertices());
  for (size_t v = 0; v < values.size(); ++v) {
    for (int i = 0; i < 3; ++i) {
      values[v][i] = v % 7 == 0 ? (v % 2 ? top : 0) : static_cast<int32_t>(rng() % (uint32_t{1} << 30));
    }
  }
  for (const Predictor predictor : {Predictor::kMidpoint, Predictor::kButterfly}) {
    std::vector<IntPosition> details;
    AnalyzeLevel(predictor, coarse, sub.parents, values, &details);
    std::vector<IntPosition> rebuilt(values.begin(), values.begin() + coarse.num_vertices());
    rebuilt.resize(values.size());
    ASSERT_TRUE(SynthesizeLevel(predictor, coarse, sub.parents, details, &rebuilt));
    EXPECT_EQ(rebuilt, values);
  }
  // floor((a + b) / 2), also for negative sums.
  EXPECT_EQ(PredictMidpoint({-3, 3, -1}, {0, 0, 0}), (IntPosition{-2, 1, -1}));
  EXPECT_EQ(PredictMidpoint({top, top, 0}, {top, top - 1, 1}), (IntPosition{top, top - 1, 0}));
  // The butterfly reproduces a linear field exactly: 8 + 8 + 2 + 2 - 4 = 16 parts of a plane.
  std::vector<IntPosition> linear(coarse.num_vertices());
  for (size_t v = 0; v < linear.size(); ++v)
    linear[v] = {static_cast<int32_t>(v * 16), 7, static_cast<int32_t>(-32 * v)};
  for (const auto &parents : sub.parents) {
    const IntPosition p = Predict(Predictor::kButterfly, coarse, linear, parents[0], parents[1]);
    EXPECT_EQ(p[1], 7);
  }
}

// A coarse level for the lifting tests: the icosphere subdivided twice, closed (cut 0) or with a hole
// (its first `cut` faces left out).
CornerTable CutIcosphere(size_t cut) {
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  const std::vector<Face> faces(m.faces.begin() + cut, m.faces.end());
  return CornerTable::Create(static_cast<uint32_t>(m.positions.size()), faces).value();
}

TEST(LiftingTest, FastPathEqualsTheSparseMatrixReference) {
  // Irregular levels: random consistent subdivisions of a closed mesh and of one with a hole.
  for (const size_t cut : {size_t{0}, size_t{4}}) {
    const CornerTable coarse = CutIcosphere(cut);
    for (uint32_t seed = 1; seed <= 5; ++seed) {
      const SubdivisionResult sub = Subdivide(coarse, testdata::RandomSubdivisionCodes(coarse, 0.6, seed)).value();
      std::mt19937 rng(seed);
      std::vector<IntPosition> values(sub.mesh.num_vertices());
      for (IntPosition &v : values) {
        for (int32_t &x : v) x = static_cast<int32_t>(rng() % (uint32_t{1} << 30));
      }
      for (const Predictor predictor : {Predictor::kMidpoint, Predictor::kButterfly}) {
        std::vector<IntPosition> fast, from_corners;
        AnalyzeLevel(predictor, coarse, sub.parents, values, &fast);
        AnalyzeLevel(predictor, coarse, sub.parents, sub.parent_corners, values, &from_corners);
        EXPECT_EQ(from_corners, fast) << "the analysis from known corners (the encoder's)";
        EXPECT_EQ(fast, ReferenceDetails(PredictionMatrix16(predictor, coarse, sub), values, coarse.num_vertices()))
            << "predictor " << int(predictor) << " seed " << seed << " cut " << cut;
      }
    }
  }
}

TEST(LiftingTest, RoundingBitsAreTheHalfBitOfTheReferencePrediction) {
  // RoundingBits(ScaledPredictAtCorner) against the sparse-matrix reference in sixteenths: bit i is bit 3
  // of P16 C (the fraction the floor drops is at least 1/2), and RoundDown is floor(P16 C / 16).
  for (const size_t cut : {size_t{0}, size_t{4}}) {
    const CornerTable coarse = CutIcosphere(cut);
    const SubdivisionResult sub = Subdivide(coarse, testdata::RandomSubdivisionCodes(coarse, 0.6, 7)).value();
    std::mt19937 rng(7);
    std::vector<IntPosition> values(coarse.num_vertices());
    for (IntPosition &v : values) {
      for (int32_t &x : v) x = static_cast<int32_t>(rng() % (uint32_t{1} << 30)) - (1 << 29);
    }
    for (const Predictor predictor : {Predictor::kMidpoint, Predictor::kButterfly}) {
      const Eigen::SparseMatrix<int64_t, Eigen::RowMajor> p16 = PredictionMatrix16(predictor, coarse, sub);
      int set = 0;
      for (size_t k = 0; k < sub.parents.size(); ++k) {
        const ScaledPrediction p = ScaledPredictAtCorner(predictor, coarse, values, sub.parents[k][0],
                                                         sub.parents[k][1], sub.parent_corners[k]);
        const uint8_t bits = RoundingBits(p);
        for (int i = 0; i < 3; ++i) {
          int64_t sum16 = 0;
          for (Eigen::SparseMatrix<int64_t, Eigen::RowMajor>::InnerIterator it(p16, static_cast<Eigen::Index>(k)); it;
               ++it) {
            sum16 += it.value() * values[it.col()][i];
          }
          EXPECT_EQ(bits >> i & 1, (sum16 >> 3) & 1) << "vertex " << k << " axis " << i;
          EXPECT_EQ(RoundDown(p)[i], sum16 >> 4);
          set += bits >> i & 1;
        }
      }
      EXPECT_GT(set, 0);
      EXPECT_LT(set, static_cast<int>(3 * sub.parents.size()));
    }
  }
}

TEST(LiftingTest, SynthesisFromCornersEqualsSynthesisBySearch) {
  // The decoder's synthesis takes each new vertex's corner from the subdivision instead of searching.
  for (const size_t cut : {size_t{0}, size_t{4}}) {
    const CornerTable coarse = CutIcosphere(cut);
    const SubdivisionResult sub = Subdivide(coarse, testdata::RandomSubdivisionCodes(coarse, 0.6, 9)).value();
    const std::vector<CornerIndex> &corners = sub.parent_corners;
    ASSERT_EQ(corners.size(), sub.parents.size());
    for (size_t k = 0; k < corners.size(); ++k)
      EXPECT_EQ(corners[k], coarse.FindHalfEdge(sub.parents[k][0], sub.parents[k][1]));
    std::mt19937 rng(9);
    std::vector<IntPosition> values(coarse.num_vertices() + sub.parents.size()), details(sub.parents.size());
    for (IntPosition &v : values) {
      for (int32_t &x : v) x = static_cast<int32_t>(rng() % (uint32_t{1} << 30));
    }
    for (IntPosition &d : details) {
      for (int32_t &x : d) x = static_cast<int32_t>(rng() % 2001) - 1000;
    }
    for (const Predictor predictor : {Predictor::kMidpoint, Predictor::kButterfly}) {
      std::vector<IntPosition> searched = values, fast = values;
      ASSERT_TRUE(SynthesizeLevel(predictor, coarse, sub.parents, details, &searched));
      ASSERT_TRUE(SynthesizeLevel(predictor, coarse, sub.parents, corners, details, &fast));
      EXPECT_EQ(fast, searched) << "cut " << cut;
    }
    // A corner that is not the parents' half-edge is refused.
    std::vector<CornerIndex> wrong = corners;
    wrong[0] = Next(wrong[0]);
    std::vector<IntPosition> out = values;
    EXPECT_FALSE(SynthesizeLevel(Predictor::kButterfly, coarse, sub.parents, wrong, details, &out));
  }
}

TEST(QuantizationTest, EqualsDracosOwnRoundTrip) {
  // Every position Draco's decoder returns is one this quantizer gives, and the other way round.
  const IndexedMesh m = testdata::Blob(32);
  const auto mesh = ToDracoMesh(m.positions, m.faces);
  for (const int qp : {4, 11, 16}) {
    const QuantizationParams params = ComputeQuantization(*mesh, qp).value();
    const std::vector<Position> ours = Dequantize(params, Quantize(params, m.positions).value()).value();
    const IndexedMesh draco_decoded = DracoRoundTrip(*mesh, qp);
    EXPECT_EQ(std::set<Position>(ours.begin(), ours.end()),
              std::set<Position>(draco_decoded.positions.begin(), draco_decoded.positions.end()))
        << "qp " << qp;
  }
  EXPECT_FALSE(ComputeQuantization(*mesh, 0).ok());
  EXPECT_FALSE(ComputeQuantization(*mesh, 31).ok());
}

TEST(QuantizationTest, NonFinitePositionsAreRefusedByName) {
  // Draco quantizes NaN to garbage and then crashes coding it; this codec refuses NaN and infinity with
  // the position's index, in the quantizer and in the encoder.
  for (const float bad : {std::nanf(""), std::numeric_limits<float>::infinity()}) {
    IndexedMesh m = testdata::Icosahedron();
    m.positions[5][1] = bad;
    const auto mesh = ToDracoMesh(m.positions, m.faces);
    auto params = ComputeQuantization(*mesh, 11);
    ASSERT_FALSE(params.ok());
    EXPECT_NE(params.status().error_msg_string().find("position 5 is not a finite number"), std::string::npos)
        << params.status().error_msg_string();
    QuantizationParams fine;
    fine.bits = 11;
    fine.range = 1;
    EXPECT_FALSE(Quantize(fine, m.positions).ok());
    EncoderOptions options;
    auto bytes = Encode(*mesh, options, nullptr);
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.status().error_msg_string().find("not a finite number"), std::string::npos);
  }
}

TEST(EntropyTest, DetailsRoundTripIncludingEscapes) {
  std::mt19937 rng(5);
  std::vector<IntPosition> details(5000);
  for (size_t k = 0; k < details.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      // Mostly small, some just below and above the escape, some at the 32-bit extremes.
      const int kind = static_cast<int>(rng() % 20);
      details[k][i] = kind < 16   ? static_cast<int32_t>(rng() % 64) - 32
                      : kind < 18 ? static_cast<int32_t>(rng() % 8192) - 4096
                      : kind < 19 ? INT32_MIN + static_cast<int32_t>(rng() % 3)
                                  : INT32_MAX - static_cast<int32_t>(rng() % 3);
    }
  }
  draco::EncoderBuffer out;
  ASSERT_TRUE(EncodeDetails(details, &out).ok());
  draco::DecoderBuffer in;
  in.Init(out.data(), out.size(), draco::kDracoMeshBitstreamVersion);
  std::vector<IntPosition> back;
  ASSERT_TRUE(DecodeDetails(details.size(), &in, &back).ok());
  EXPECT_EQ(back, details);
  // Truncated: an error, not a crash.
  draco::DecoderBuffer cut;
  cut.Init(out.data(), out.size() / 2, draco::kDracoMeshBitstreamVersion);
  EXPECT_FALSE(DecodeDetails(details.size(), &cut, &back).ok());
}

TEST(CodecTest, GeneratedMeshesAreLosslessAgainstDraco) {
  const IndexedMesh meshes[] = {testdata::SubdivideUniformly(testdata::Icosahedron(), 4, true),
                                testdata::Torus(48, 24, 1.0f, 0.35f),
                                testdata::GenusSurface(3, 48),
                                testdata::Blob(32),
                                testdata::IcosphereWithHole(3),
                                testdata::SubdivideRandomly(testdata::IcosphereWithHole(1), 3, 0.7, 0.7, 5)};
  const char *names[] = {"icosphere4", "torus", "genus3", "blob", "icosphere3 with a hole", "random open"};
  for (int k = 0; k < 6; ++k) {
    SCOPED_TRACE(names[k]);
    const auto mesh = Generated(meshes[k]);
    for (const int qp : {8, 11, 14, 16}) ExpectLosslessAgainstDraco(*mesh, qp);
    ExpectLosslessAgainstDraco(*mesh, 14, true, false);  // with the uniform update step
    ExpectLosslessAgainstDraco(*mesh, 14, true);         // with the update weighted by the faces (0.7)
  }
}

// The update step (eq. 19-20) is exactly invertible at every quantization from 1 to 30 bits, uniform and
// weighted by the faces (eq. 9's K(tau)): the lifted stream of an irregular surface with a boundary
// decodes to the input's positions quantized as Draco quantizes them (wavelet/quantization.h, checked
// against Draco's decode in the tests above; Draco's own coder is too slow at 30 bits to ask it 30 times).
TEST(LiftingTest, UpdateStepIsExactlyInvertibleAtEveryQuantization) {
  const IndexedMesh m = testdata::SubdivideRandomly(testdata::IcosphereWithHole(1), 3, 0.7, 0.5, 9);
  const auto mesh = Generated(m);
  for (int qp = 1; qp <= 30; ++qp) {
    const QuantizationParams params = ComputeQuantization(*mesh, qp).value();
    const std::vector<Position> expected = Dequantize(params, Quantize(params, m.positions).value()).value();
    const IndexedMesh reference{expected, m.faces};
    for (const bool weighted : {false, true}) {
      SCOPED_TRACE("qp " + std::to_string(qp) + (weighted ? ", weighted by the faces" : ", uniform"));
      EncoderOptions options;
      options.quantization_bits = qp;
      options.lifting = true;
      options.weighted_update = weighted;
      options.drop_costly_coarse_levels = EncoderOptions::DropCoarseLevels::kNever;
      EncoderStats stats;
      auto bytes = Encode(*mesh, options, &stats);
      ASSERT_TRUE(bytes.ok()) << bytes.status().error_msg_string();
      ASSERT_GE(stats.levels, 3u);
      auto decoded = Decode(bytes.value().data(), bytes.value().size(), DecoderOptions());
      ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
      EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(reference));
    }
  }
}

TEST(LiftingTest, UpdateSupportsCountTheFacesOfEquationNine) {
  // A uniform 4:1 subdivision of the icosahedron: every coarse vertex has 5 coarse faces of 4 fine faces
  // each (S_v = 20), every new vertex 6 fine faces.
  const IndexedMesh ico = testdata::Icosahedron();
  const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(ico.positions.size()), ico.faces).value();
  std::vector<uint8_t> codes(coarse.num_faces(), 10);
  SubdivisionResult sub = Subdivide(coarse, codes).value();
  UpdateSupports supports;
  ASSERT_TRUE(ComputeUpdateSupports(coarse, codes, sub.mesh, &supports));
  EXPECT_EQ(supports.coarse_support, std::vector<uint32_t>(12, 20));
  EXPECT_EQ(supports.child_support, std::vector<uint32_t>(30, 6));
  // The weighted update of a detail of 48 on every new vertex: 5 children x 6 x 48 / (2 x 20) = 36, that
  // is 1/8 of each child's detail per child where the uniform update gives 1/12 (5 x 48 / 10 = 24).
  const std::vector<IntPosition> details(sub.parents.size(), IntPosition{48, -48, 0});
  std::vector<IntPosition> weighted, uniform;
  ComputeWeightedUpdate(sub.parents, details, supports, 0, coarse.num_vertices(), &weighted);
  ComputeUpdate(sub.parents, details, 0, coarse.num_vertices(), &uniform);
  EXPECT_EQ(weighted, std::vector<IntPosition>(12, IntPosition{36, -36, 0}));
  EXPECT_EQ(uniform, std::vector<IntPosition>(12, IntPosition{24, -24, 0}));
  // Tables and codes that do not match are refused.
  codes.pop_back();
  EXPECT_FALSE(ComputeUpdateSupports(coarse, codes, sub.mesh, &supports));

  // Not uniform: every face kept 1:1 but face 0 and its neighbour across edge 0, each split 2:1 on that
  // edge. Their shared edge's ends a, b have 5 coarse faces, two of them of 2 fine faces (S = 7), their
  // third corners 5 with one of 2 (S = 6), the others 5 (S = 5); the one new vertex has 4 fine faces.
  const CornerIndex across = coarse.Opposite(CornerIndex(2));  // edge 0 of face 0 is opposite corner 2
  ASSERT_NE(across, kInvalidCornerIndex);
  const uint32_t g = across.value() / 3;
  const int j = static_cast<int>((across.value() % 3 + 1) % 3);  // the edge in the other face
  std::vector<uint8_t> two(coarse.num_faces(), 0);
  two[0] = CaseCode(1, 0);
  two[g] = CaseCode(static_cast<uint8_t>(1u << j), 0);
  const SubdivisionResult split = Subdivide(coarse, two).value();
  ASSERT_EQ(split.parents.size(), 1u);
  ASSERT_TRUE(ComputeUpdateSupports(coarse, two, split.mesh, &supports));
  const VertexIndex a = split.parents[0][0], b = split.parents[0][1];
  const VertexIndex x = coarse.Vertex(CornerIndex(2)), y = coarse.Vertex(across);
  for (uint32_t v = 0; v < coarse.num_vertices(); ++v) {
    const uint32_t want = v == a.value() || v == b.value() ? 7 : v == x.value() || v == y.value() ? 6 : 5;
    EXPECT_EQ(supports.coarse_support[v], want) << v;
  }
  EXPECT_EQ(supports.child_support, std::vector<uint32_t>(1, 4));
  // A detail of 49: 4 x 49 / (2 x 7) = 14 on each parent, nothing elsewhere; below first_updated (the base's
  // vertices) nothing either.
  const std::vector<IntPosition> one(1, IntPosition{49, -49, 7});
  ComputeWeightedUpdate(split.parents, one, supports, 0, coarse.num_vertices(), &weighted);
  for (uint32_t v = 0; v < coarse.num_vertices(); ++v) {
    const bool parent = v == a.value() || v == b.value();
    EXPECT_EQ(weighted[v], parent ? (IntPosition{14, -14, 2}) : (IntPosition{0, 0, 0})) << v;
  }
  const uint32_t first = std::max(a.value(), b.value());
  ComputeWeightedUpdate(split.parents, one, supports, first, coarse.num_vertices(), &weighted);
  EXPECT_EQ(weighted[std::min(a.value(), b.value())], (IntPosition{0, 0, 0}));
  EXPECT_EQ(weighted[first], (IntPosition{14, -14, 2}));
}

TEST(LiftingTest, WeightedUpdateNeedsFormat07AndItsHeaderModeOnly) {
  const auto mesh = Generated(testdata::Blob(16));
  EncoderOptions options;
  options.quantization_bits = 12;
  options.lifting = true;
  options.weighted_update = true;
  options.format_minor = 6;  // 0.6 has the uniform update only
  const std::vector<uint8_t> uniform = EncodeOrDie(*mesh, options);
  ASSERT_GT(uniform.size(), 8u);
  EXPECT_EQ(uniform[8], 1) << "the header's lifting mode";
  options.format_minor = kVersionMinor;
  const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, options);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[8], 2) << "the header's lifting mode";
  // A 0.6 stream with lifting mode 2 is corrupt (0.6 knows modes 0 and 1); without checksums, so that
  // the header's reader, not the base's checksum, refuses it.
  options.weighted_update = false;
  options.format_minor = 6;
  options.checksums = false;
  std::vector<uint8_t> old = EncodeOrDie(*mesh, options);
  ASSERT_GT(old.size(), 8u);
  ASSERT_EQ(old[8], 1);
  old[8] = 2;
  StreamError error = StreamError::kNone;
  const auto decoded = Decode(old.data(), old.size(), DecoderOptions(), &error);
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(error, StreamError::kCorrupt);
  EXPECT_NE(decoded.status().error_msg_string().find("lifting mode"), std::string::npos);
}

// The mesh with `count` of its faces, chosen at random (seeded), turned round.
IndexedMesh WithFacesTurned(IndexedMesh m, size_t count, uint32_t seed) {
  std::vector<uint8_t> turn(m.faces.size(), 0);
  std::fill(turn.begin(), turn.begin() + static_cast<std::ptrdiff_t>(std::min(count, turn.size())), 1);
  std::shuffle(turn.begin(), turn.end(), std::mt19937(seed));
  for (size_t f = 0; f < m.faces.size(); ++f) {
    if (turn[f]) std::swap(m.faces[f][1], m.faces[f][2]);
  }
  return m;
}

// Faces oriented at random (0.9 on): the encoder turns them to agree (mesh/face_orientation.h), codes the
// same hierarchy as for the oriented mesh plus about a bit a face, and the decoder turns them back: the
// triangles, orientation included, are Draco's decode of the input, without Draco's split vertices; every
// coarser level is the oriented mesh's. 0.8 keeps Draco's splits.
TEST(CodecTest, FacesTurnedRoundAreTurnedBack) {
  const IndexedMesh genus = testdata::GenusSurface(3, 24);
  const size_t nf = genus.faces.size();
  const std::vector<uint8_t> plain = EncodeOrDie(*Generated(genus), 12);
  auto plain_decoded = Decode(plain.data(), plain.size(), DecoderOptions());
  ASSERT_TRUE(plain_decoded.ok());
  for (const size_t k : {size_t{3}, nf / 3}) {
    SCOPED_TRACE(std::to_string(k) + " of " + std::to_string(nf) + " faces turned");
    const auto mesh = Generated(WithFacesTurned(genus, k, 7));
    ExpectLosslessAgainstDraco(*mesh, 11);
    ExpectLosslessAgainstDraco(*mesh, 14);
    EncoderStats stats;
    EncoderOptions options;
    options.quantization_bits = 12;
    auto bytes_or = Encode(*mesh, options, &stats);
    ASSERT_TRUE(bytes_or.ok()) << bytes_or.status().error_msg_string();
    const std::vector<uint8_t> &bytes = bytes_or.value();
    EXPECT_EQ(stats.cleanup.reversed_faces, k);
    EXPECT_EQ(stats.cleanup.split_vertices, 0u);
    // The oriented mesh is the generated one (fewer than half were turned): the same levels, and the
    // reversed faces' chunk, about a bit a face at most.
    EXPECT_GT(bytes.size(), plain.size());
    EXPECT_LE(bytes.size(), plain.size() + (k < 10 ? 24 : nf / 8 + 24));
    auto decoded = Decode(bytes.data(), bytes.size(), DecoderOptions());
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_EQ(decoded.value().mesh.positions.size(), genus.positions.size());
    ASSERT_EQ(decoded.value().num_levels, plain_decoded.value().num_levels);
    for (int level = 0; level < decoded.value().num_levels; ++level) {
      DecoderOptions at;
      at.max_level = level;
      auto coarse = Decode(bytes.data(), bytes.size(), at), plain_coarse = Decode(plain.data(), plain.size(), at);
      ASSERT_TRUE(coarse.ok() && plain_coarse.ok());
      EXPECT_EQ(coarse.value().mesh.faces, plain_coarse.value().mesh.faces) << "level " << level;
      EXPECT_EQ(coarse.value().mesh.positions, plain_coarse.value().mesh.positions) << "level " << level;
    }
  }
  // Format 0.8 has no reversed faces: Draco's split vertices are coded.
  const auto mesh = Generated(WithFacesTurned(genus, nf / 3, 7));
  EncoderOptions v8;
  v8.quantization_bits = 12;
  v8.format_minor = 8;
  EncoderStats stats;
  auto old = Encode(*mesh, v8, &stats);
  ASSERT_TRUE(old.ok());
  EXPECT_EQ(stats.cleanup.reversed_faces, 0u);
  EXPECT_GT(stats.cleanup.split_vertices, 0u);
  auto old_decoded = Decode(old.value().data(), old.value().size(), DecoderOptions());
  ASSERT_TRUE(old_decoded.ok());
  EXPECT_EQ(old_decoded.value().mesh.positions.size(), DracoRoundTrip(*mesh, 12).positions.size());
}

// A mesh coded as its base alone keeps the reversed faces' chunk in the base; the stream with the chunk
// fails cleanly when cut at any byte or with any byte changed, and the chunk's bits must end where it does.
TEST(CodecTest, ReversedFacesInTheBaseAndMustFailStreams) {
  for (const bool base_only : {true, false}) {
    SCOPED_TRACE(base_only ? "base only" : "levels");
    const IndexedMesh m =
        base_only ? testdata::Icosahedron() : testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
    const auto mesh = Generated(WithFacesTurned(m, m.faces.size() / 3, 3));
    ExpectLosslessAgainstDraco(*mesh, 11);
    const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 11);
    StreamLayout layout;
    StreamError error;
    ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
    ASSERT_TRUE(layout.header.reversed_faces());
    EXPECT_EQ(layout.header.num_levels == 0, base_only);
    const ChunkSpan chunk = base_only ? layout.base.reversed_faces : layout.levels.back().chunks.back();
    EXPECT_GT(chunk.size, 0u);
    for (size_t n = 0; n < bytes.size(); ++n) {
      EXPECT_FALSE(Decode(bytes.data(), n, DecoderOptions()).ok()) << "prefix of " << n << " bytes";
    }
    for (size_t at = 0; at < bytes.size(); ++at) {
      std::vector<uint8_t> b = bytes;
      b[at] ^= 0x5A;
      EXPECT_FALSE(Decode(b.data(), b.size(), DecoderOptions()).ok()) << "byte " << at << " flipped";
    }
    // Without checksums: the chunk's bytes changed decode or fail, never crash.
    EncoderOptions unchecked;
    unchecked.quantization_bits = 11;
    unchecked.checksums = false;
    const std::vector<uint8_t> plain = EncodeOrDie(*mesh, unchecked);
    StreamLayout plain_layout;
    ASSERT_TRUE(ReadLayout(plain.data(), plain.size(), &plain_layout, &error).ok());
    const ChunkSpan plain_chunk =
        base_only ? plain_layout.base.reversed_faces : plain_layout.levels.back().chunks.back();
    for (size_t at = plain_chunk.offset; at < plain_chunk.offset + plain_chunk.size; ++at) {
      std::vector<uint8_t> b = plain;
      b[at] ^= 0x5A;
      (void)Decode(b.data(), b.size(), DecoderOptions());
    }
    // The header's flag cleared: the part's chunks no longer fill it (a level's frame) or a chunk is left
    // over after the base: refused.
    StreamHeader header = plain_layout.header;
    header.flags &= static_cast<uint8_t>(~kFlagReversedFaces);
    ByteWriter without_flag;
    WriteHeader(header, &without_flag);
    without_flag.PutBytes(plain.data() + plain_layout.header_bytes, plain.size() - plain_layout.header_bytes);
    EXPECT_FALSE(Decode(without_flag.data().data(), without_flag.data().size(), DecoderOptions()).ok());
  }
  // Before 0.9 the flag is unknown.
  const auto mesh = Generated(WithFacesTurned(testdata::Icosahedron(), 5, 3));
  std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 11);
  bytes[5] = 8;
  StreamError error;
  EXPECT_FALSE(Decode(bytes.data(), bytes.size(), DecoderOptions(), &error).ok());
  EXPECT_EQ(error, StreamError::kUnsupportedVersion);
}

TEST(CodecTest, DroppingCostlyCoarseLevelsIsLosslessAndNeverLarger) {
  const IndexedMesh meshes[] = {testdata::Blob(32), testdata::IcosphereWithHole(3),
                                testdata::SubdivideRandomly(testdata::Grid(3), 3, 0.7, 0.7, 11)};
  for (const IndexedMesh &m : meshes) {
    const auto mesh = Generated(m);
    EncoderOptions options;
    options.quantization_bits = 12;
    EncoderStats progressive_stats, dropped_stats;
    const std::vector<uint8_t> progressive = Encode(*mesh, options, &progressive_stats).value();
    options.drop_costly_coarse_levels = EncoderOptions::DropCoarseLevels::kAlways;
    const std::vector<uint8_t> dropped = Encode(*mesh, options, &dropped_stats).value();
    EXPECT_LE(dropped.size(), progressive.size());
    EXPECT_LE(dropped_stats.levels, progressive_stats.levels);
    EXPECT_EQ(dropped_stats.total_bytes, dropped.size());
    auto decoded = Decode(dropped.data(), dropped.size(), DecoderOptions());
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(*mesh, 12)));
  }
}

TEST(CodecTest, ThirtyBitsRoundTripExactly) {
  // Draco's own encoder takes minutes at 30 bits, so the reference here is Draco's quantizer itself. Also
  // the near-midpoint hierarchy, whose bound multiplies squared 30-bit lengths.
  const IndexedMesh m = testdata::GenusSurface(3, 40);
  const auto mesh = Generated(m);
  using Near = EncoderOptions::NearMidpoints;
  for (const auto &[lifting, near] :
       {std::pair{false, Near::kAuto}, std::pair{true, Near::kAuto}, std::pair{false, Near::kAlways}}) {
    EncoderOptions options;
    options.quantization_bits = 30;
    options.lifting = lifting;
    options.near_midpoints = near;
    auto bytes = Encode(*mesh, options, nullptr);
    ASSERT_TRUE(bytes.ok()) << bytes.status().error_msg_string();
    auto decoded = Decode(bytes.value().data(), bytes.value().size(), DecoderOptions());
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    const QuantizationParams params = ComputeQuantization(*mesh, 30).value();
    IndexedMesh expected = m;
    expected.positions = Dequantize(params, Quantize(params, m.positions).value()).value();
    EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(expected))
        << "lifting " << lifting << ", near midpoints " << int(near);
  }
}

TEST(CodecTest, VerticesOfVeryHighValenceAreLossless) {
  // Two apexes of valence 6000: every level's faces about them fill one lookup bucket of the rebuild
  // (searched, not scanned: scanned, the 256k-face cone took 2.9 s to code instead of 0.2).
  const auto mesh = Generated(testdata::DoubleCone(6000));
  EncoderOptions options;
  options.quantization_bits = 12;
  EncoderStats stats;
  auto bytes = Encode(*mesh, options, &stats);
  ASSERT_TRUE(bytes.ok()) << bytes.status().error_msg_string();
  EXPECT_GT(stats.levels, 5u);
  auto decoded = Decode(bytes.value().data(), bytes.value().size(), DecoderOptions());
  ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(*mesh, 12)));
}

TEST(CodecTest, UnreferencedVerticesAreDroppedAsDracoDrops) {
  IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  m.positions.push_back({5, 5, 5});  // referenced by no face
  m.positions.insert(m.positions.begin(), Position{-5, 0, 0});
  for (Face &f : m.faces) {
    for (VertexIndex &v : f) v = VertexIndex(v.value() + 1);
  }
  ExpectLosslessAgainstDraco(*Generated(m), 11);
}

TEST(CodecTest, EncodingIsDeterministic) {
  const auto mesh = Generated(testdata::Blob(32));
  EXPECT_EQ(EncodeOrDie(*mesh, 11), EncodeOrDie(*mesh, 11));
}

TEST(CodecTest, StreamDoesNotDependOnTheThreads) {
  // The two predictors' codings run on two threads by default, and the parts of large levels on as many
  // as there are; one thread, or many, give the same bytes, with and without the update step (whose
  // coarse values differ by predictor), with levels whole and in parts (here of at most 1,000 faces).
  const auto mesh = Generated(testdata::Blob(32));
  for (const uint32_t part_faces : {kCodecPartFaces, 1000u}) {
    for (const bool lifting : {false, true}) {
      SCOPED_TRACE(std::string(lifting ? "with" : "without") + " lifting, parts of at most " +
                   std::to_string(part_faces) + " faces");
      auto encode = [&](int threads) {
        EncoderOptions options;
        options.quantization_bits = 12;
        options.lifting = lifting;
        options.threads = threads;
        options.hierarchy.level.part_faces = part_faces;
        return EncodeOrDie(*mesh, options);
      };
      const std::vector<uint8_t> one = encode(1);
      ASSERT_GT(one.size(), 8u);
      EXPECT_EQ(encode(2), one);
      EXPECT_EQ(encode(8), one);
      if (part_faces == 1000u) {
        // Decodes to Draco's round trip like the stream of whole levels, which it is not.
        EncoderOptions whole;
        whole.quantization_bits = 12;
        whole.lifting = lifting;
        EXPECT_NE(EncodeOrDie(*mesh, whole), one);
        auto decoded = Decode(one.data(), one.size(), DecoderOptions());
        ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
        EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(*mesh, 12)));
      }
    }
  }
  EncoderOptions none;
  none.threads = 0;
  const auto refused = Encode(*mesh, none, nullptr);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().error_msg_string().find("threads"), std::string::npos);
}

TEST(CodecTest, EveryPrefixLevelDecodesToAValidCoarserMesh) {
  const auto mesh = Generated(testdata::GenusSurface(3, 40));
  const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 12);
  auto all = Decode(bytes.data(), bytes.size(), DecoderOptions());
  ASSERT_TRUE(all.ok());
  // Where each level ends, from the stream's framing (bitstream/layout.h).
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  ASSERT_TRUE(layout.complete());
  ASSERT_EQ(layout.levels.size(), static_cast<size_t>(all.value().num_levels));
  std::vector<size_t> level_end = {layout.base.end};
  for (const LevelLayout &level : layout.levels) level_end.push_back(level.end);
  EXPECT_EQ(level_end.back(), bytes.size());
  size_t previous = 0;
  for (int level = 0; level <= all.value().num_levels; ++level) {
    DecoderOptions options;
    options.max_level = level;
    // From the stream cut right after the level's chunks: a progressive prefix.
    auto decoded = Decode(bytes.data(), level_end[level], options);
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_EQ(decoded.value().level, level);
    EXPECT_GT(decoded.value().mesh.faces.size(), previous);
    previous = decoded.value().mesh.faces.size();
    auto table =
        CornerTable::Create(static_cast<uint32_t>(decoded.value().mesh.positions.size()), decoded.value().mesh.faces);
    ASSERT_TRUE(table.ok());
    EXPECT_TRUE(table.value().Validate().ok());
  }
  EXPECT_EQ(previous, mesh->num_faces());
}

// A stream cut inside a level (DecoderOptions::partial_level): once the cut holds the level's connectivity,
// the level decodes with all its vertices and faces; its first `exact` new vertices (in the geometry
// chunk's order, their numbering) sit where the whole level has them and the others at the prediction;
// `exact` grows with the cut and reaches every vertex at the level's end. Without the option the same
// cuts give the last whole level. With the update step every cut decodes too, and the level's end is exact.
TEST(CodecTest, ALevelCutShortDecodesItsExactDetails) {
  const auto mesh = Generated(testdata::GenusSurface(3, 40));
  for (const bool lifting : {false, true}) {
    SCOPED_TRACE(lifting ? "with the update step" : "without the update step");
    const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 12, lifting);
    StreamLayout layout;
    StreamError error;
    ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
    ASSERT_GE(layout.levels.size(), 3u);
    const size_t j = layout.levels.size() - 1;  // the finest level, cut
    const LevelLayout &level = layout.levels[j];
    DecoderOptions whole_options;
    whole_options.max_level = static_cast<int>(j + 1);
    auto whole = Decode(bytes.data(), bytes.size(), whole_options);
    whole_options.max_level = static_cast<int>(j);
    auto coarse = Decode(bytes.data(), bytes.size(), whole_options);
    ASSERT_TRUE(whole.ok() && coarse.ok());
    const size_t first_new = coarse.value().mesh.positions.size();
    const size_t new_vertices = whole.value().mesh.positions.size() - first_new;
    const size_t connectivity_end = level.chunks[0].offset + level.chunks[0].size;
    DecoderOptions cut;
    cut.allow_prefix = true;
    cut.partial_level = true;
    size_t previous_exact = 0, cuts = 0;
    for (size_t end = level.begin + 1; end < level.end; end += 1 + (level.end - level.begin) / 97) {
      SCOPED_TRACE("cut at " + std::to_string(end));
      auto decoded = Decode(bytes.data(), end, cut, &error);
      ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
      const DecodedMesh &d = decoded.value();
      // A cut before the geometry chunk's size field gives the last whole level.
      if (end < connectivity_end + 1) {
        EXPECT_FALSE(d.partial);
        EXPECT_EQ(d.level, static_cast<int>(j));
        continue;
      }
      if (!d.partial) {
        EXPECT_LE(end, connectivity_end + 10) << "only a cut inside the size field gives no partial level";
        continue;
      }
      ++cuts;
      EXPECT_EQ(d.level, static_cast<int>(j + 1));
      EXPECT_EQ(d.partial_vertices, new_vertices);
      EXPECT_GE(d.partial_exact, previous_exact);
      EXPECT_LE(d.partial_exact, new_vertices);
      previous_exact = d.partial_exact;
      EXPECT_EQ(d.mesh.faces, whole.value().mesh.faces);
      ASSERT_EQ(d.mesh.positions.size(), whole.value().mesh.positions.size());
      if (!lifting) {
        for (size_t k = 0; k < d.partial_exact; ++k) {
          EXPECT_EQ(d.mesh.positions[first_new + k], whole.value().mesh.positions[first_new + k]) << k;
        }
        for (size_t v = 0; v < first_new; ++v) EXPECT_EQ(d.mesh.positions[v], coarse.value().mesh.positions[v]);
      }
      // Without the option: the last whole level.
      DecoderOptions whole_only;
      whole_only.allow_prefix = true;
      auto plain = Decode(bytes.data(), end, whole_only);
      ASSERT_TRUE(plain.ok());
      EXPECT_EQ(plain.value().level, static_cast<int>(j));
      EXPECT_EQ(plain.value().mesh.positions.size(), first_new);
    }
    EXPECT_GE(cuts, 40u);
    EXPECT_GT(previous_exact, new_vertices / 2);
    // The level's frame without its checksum: every detail is there, the level is whole but unchecked.
    auto almost = Decode(bytes.data(), level.end - 1, cut);
    ASSERT_TRUE(almost.ok());
    EXPECT_TRUE(almost.value().partial);
    EXPECT_EQ(almost.value().partial_exact, new_vertices);
    EXPECT_EQ(almost.value().mesh.positions, whole.value().mesh.positions);
  }
}

// A level cut short whose connectivity chunk is damaged fails (kCorrupt), whatever the cut.
TEST(CodecTest, ALevelCutShortWithBadConnectivityFails) {
  const auto mesh = Generated(testdata::GenusSurface(3, 40));
  std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 12);
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  const LevelLayout &level = layout.levels.back();
  const ChunkSpan connectivity = level.chunks[0];
  for (size_t i = 0; i < connectivity.size; ++i) bytes[connectivity.offset + i] ^= 0x5A;
  DecoderOptions cut;
  cut.allow_prefix = true;
  cut.partial_level = true;
  const size_t geometry = level.chunks[1].offset;
  for (const size_t end : {geometry + 1, (geometry + level.end) / 2, level.end - 5, level.end - 1}) {
    SCOPED_TRACE("cut at " + std::to_string(end));
    auto decoded = Decode(bytes.data(), end, cut, &error);
    EXPECT_FALSE(decoded.ok());
    EXPECT_EQ(error, StreamError::kCorrupt);
  }
}

TEST(CodecTest, MustFailStreamsFailCleanly) {
  const auto mesh = Generated(testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true));
  const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 11);
  ASSERT_TRUE(Decode(bytes.data(), bytes.size(), DecoderOptions()).ok());
  // Truncated at every byte.
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + n);
    EXPECT_FALSE(Decode(prefix.data(), prefix.size(), DecoderOptions()).ok()) << "prefix of " << n << " bytes";
  }
  auto corrupt = [&](size_t at, uint8_t value) {
    std::vector<uint8_t> b = bytes;
    b[at] = value;
    return Decode(b.data(), b.size(), DecoderOptions());
  };
  auto wrong_magic = corrupt(0, 'X');
  ASSERT_FALSE(wrong_magic.ok());
  EXPECT_NE(wrong_magic.status().error_msg_string().find("magic"), std::string::npos);
  auto wrong_version = corrupt(4, 9);
  ASSERT_FALSE(wrong_version.ok());
  EXPECT_NE(wrong_version.status().error_msg_string().find("version"), std::string::npos);
  for (const uint8_t minor : {0, kVersionMinor + 1}) {
    auto wrong_minor = corrupt(5, minor);
    ASSERT_FALSE(wrong_minor.ok());
    EXPECT_NE(wrong_minor.status().error_msg_string().find("version"), std::string::npos);
  }
  EXPECT_FALSE(corrupt(6, 0).ok());   // 0 quantization bits
  EXPECT_FALSE(corrupt(6, 31).ok());  // 31 quantization bits
  // Trailing bytes.
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(Decode(longer.data(), longer.size(), DecoderOptions()).ok());
  // Counts larger than the data: a face count beyond the limit, and a base chunk longer than the stream.
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  const auto with_header = [&](const StreamHeader &header, size_t rest_from) {
    ByteWriter w;
    WriteHeader(header, &w);
    w.PutBytes(bytes.data() + rest_from, bytes.size() - rest_from);
    return w.data();
  };
  {
    StreamHeader header = layout.header;
    header.num_faces = uint64_t{1} << 40;
    const std::vector<uint8_t> many_faces = with_header(header, layout.header_bytes);
    auto r = Decode(many_faces.data(), many_faces.size(), DecoderOptions(), &error);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.status().error_msg_string().find("limit"), std::string::npos) << r.status().error_msg_string();
    EXPECT_EQ(error, StreamError::kOverLimit);
  }
  ByteWriter long_chunk;
  WriteHeader(layout.header, &long_chunk);
  long_chunk.PutVarint(bytes.size());
  long_chunk.PutBytes(bytes.data() + layout.base.mesh.offset, bytes.size() - layout.base.mesh.offset);
  auto r = Decode(long_chunk.data().data(), long_chunk.data().size(), DecoderOptions(), &error);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().error_msg_string().find("truncated base"), std::string::npos) << r.status().error_msg_string();
  EXPECT_EQ(error, StreamError::kTruncated);
  // Every single byte flipped: the checksums (0.5, on by default) refuse every one; without them a flip
  // fails or decodes, never crashes.
  ASSERT_TRUE(layout.header.checksums());
  for (size_t at = 0; at < bytes.size(); ++at) {
    EXPECT_FALSE(corrupt(at, static_cast<uint8_t>(bytes[at] ^ 0x5A)).ok()) << "byte " << at << " flipped";
  }
  EncoderOptions unchecked;
  unchecked.quantization_bits = 11;
  unchecked.checksums = false;
  const std::vector<uint8_t> plain = EncodeOrDie(*mesh, unchecked);
  EXPECT_EQ(plain.size() + 4 * (layout.levels.size() + 1), bytes.size());
  for (size_t at = 0; at < plain.size(); ++at) {
    std::vector<uint8_t> b = plain;
    b[at] ^= 0x5A;
    (void)Decode(b.data(), b.size(), DecoderOptions());
  }
}

TEST(CodecTest, BaseMeshCountsAreCheckedBeforeDracosDecoderAllocates) {
  // A base chunk whose Draco connectivity header declares 2^28 faces (Draco would size its corner table by
  // it: 3 GB) is refused by its counts, in a stream without checksums (with them, its checksum fails first).
  const auto mesh = Generated(testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true));
  EncoderOptions options;
  options.quantization_bits = 11;
  options.checksums = false;
  const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, options);
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  const uint8_t *base = bytes.data() + layout.base.mesh.offset;
  ASSERT_EQ(std::string(reinterpret_cast<const char *>(base), 5), "DRACO");
  ASSERT_EQ(base[8], 1);  // edgebreaker: traversal type, vertices, faces
  ByteReader counts(base + 12, layout.base.mesh.size - 12);
  uint64_t vertices, faces;
  ASSERT_TRUE(counts.GetVarint(&vertices) && counts.GetVarint(&faces));
  ByteWriter hostile_base;
  hostile_base.PutBytes(base, 12);
  hostile_base.PutVarint(vertices);
  hostile_base.PutVarint(uint64_t{1} << 28);
  hostile_base.PutBytes(counts.position(), layout.base.mesh.size - (counts.position() - base));
  ByteWriter stream;
  WriteHeader(layout.header, &stream);
  stream.PutChunk(hostile_base.data());
  stream.PutBytes(bytes.data() + layout.base.end, bytes.size() - layout.base.end);
  auto r = Decode(stream.data().data(), stream.data().size(), DecoderOptions(), &error);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().error_msg_string().find("base mesh declares 268435456 faces"), std::string::npos)
      << r.status().error_msg_string();
  EXPECT_EQ(error, StreamError::kCorrupt);
}

// A stream re-framed from a layout with one chunk replaced (checksums recomputed): the chunk's bytes are
// `chunk` (the base's Draco stream for part 0, level j's connectivity for part j).
std::vector<uint8_t> WithChunk(const std::vector<uint8_t> &bytes, const StreamLayout &layout, size_t part,
                               const std::vector<uint8_t> &chunk) {
  ByteWriter out;
  WriteHeader(layout.header, &out);
  const auto span = [&](const ChunkSpan &c) {
    return std::vector<uint8_t>(bytes.begin() + c.offset, bytes.begin() + c.offset + c.size);
  };
  out.PutChunk(part == 0 ? chunk : span(layout.base.mesh));
  if (layout.base.low_bits.size > 0) out.PutChunk(span(layout.base.low_bits));
  out.PutU32(Crc32(out.data().data(), out.data().size()));
  for (size_t j = 0; j < layout.levels.size(); ++j) {
    ByteWriter frame;
    frame.PutChunk(part == j + 1 ? chunk : span(layout.levels[j].chunks[0]));
    frame.PutChunk(span(layout.levels[j].chunks[1]));
    const size_t begin = out.data().size();
    out.PutChunk(frame.data());
    out.PutU32(Crc32(out.data().data() + begin, out.data().size() - begin));
  }
  return out.data();
}

TEST(CodecTest, ChunksWithBytesLeftOverAreCorrupt) {
  const auto mesh = Generated(testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true));
  const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 11);
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  ASSERT_GE(layout.levels.size(), 2u);
  const auto chunk = [&](const ChunkSpan &c) {
    return std::vector<uint8_t>(bytes.begin() + c.offset, bytes.begin() + c.offset + c.size);
  };
  // Re-framed as it is, the stream is the same bytes: WithChunk frames as the encoder does.
  ASSERT_EQ(WithChunk(bytes, layout, 1, chunk(layout.levels[0].chunks[0])), bytes);
  for (size_t part : {size_t{0}, size_t{1}, layout.levels.size()}) {
    SCOPED_TRACE("part " + std::to_string(part));
    std::vector<uint8_t> padded = chunk(part == 0 ? layout.base.mesh : layout.levels[part - 1].chunks[0]);
    padded.push_back(0);
    const std::vector<uint8_t> stream = WithChunk(bytes, layout, part, padded);
    auto r = Decode(stream.data(), stream.size(), DecoderOptions(), &error);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(error, StreamError::kCorrupt) << r.status().error_msg_string();
    EXPECT_NE(r.status().error_msg_string().find("after"), std::string::npos) << r.status().error_msg_string();
  }
}

TEST(CodecTest, MalformedSizeFieldsAreCorruptNotTruncated) {
  const auto mesh = Generated(testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true));
  const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 11);
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  ASSERT_FALSE(layout.levels.empty());
  // Twelve continuation bytes where level 1's frame size starts.
  std::vector<uint8_t> b(bytes.begin(), bytes.begin() + layout.levels[0].begin);
  b.insert(b.end(), 12, 0x80);
  b.insert(b.end(), bytes.begin() + layout.levels[0].begin, bytes.end());
  EXPECT_FALSE(ReadLayout(b.data(), b.size(), &layout, &error).ok());
  EXPECT_EQ(error, StreamError::kCorrupt);
  EXPECT_FALSE(Decode(b.data(), b.size(), DecoderOptions(), &error).ok());
  EXPECT_EQ(error, StreamError::kCorrupt);
  DecoderOptions prefix;
  prefix.allow_prefix = true;
  EXPECT_FALSE(Decode(b.data(), b.size(), prefix, &error).ok());
  EXPECT_EQ(error, StreamError::kCorrupt);
  // A tenth byte with bits beyond 64.
  ByteWriter w;
  for (int i = 0; i < 9; ++i) w.PutU8(0xFF);
  w.PutU8(0x02);
  ByteReader r(w.data().data(), w.data().size());
  uint64_t v;
  EXPECT_TRUE(r.MalformedVarint());
  EXPECT_FALSE(r.GetVarint(&v));
}

TEST(CodecTest, AVeryLargeFaceLimitDoesNotOverflowTheChecks) {
  const auto mesh = Generated(testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true));
  const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 11);
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  StreamHeader header = layout.header;
  header.num_faces = uint64_t{1} << 62;
  header.num_vertices = uint64_t{1} << 63;
  ByteWriter w;
  WriteHeader(header, &w);
  w.PutBytes(bytes.data() + layout.header_bytes, bytes.size() - layout.header_bytes);
  DecoderOptions options;
  options.max_faces = UINT64_MAX;
  EXPECT_FALSE(Decode(w.data().data(), w.data().size(), options, &error).ok());
  EXPECT_EQ(error, StreamError::kOverLimit);
}

TEST(CodecTest, ErrorKindsNameWhatIsWrong) {
  const auto mesh = Generated(testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true));
  const std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 11);
  const auto kind_of = [](const std::vector<uint8_t> &b) {
    StreamError error = StreamError::kNone;
    const bool ok = Decode(b.data(), b.size(), DecoderOptions(), &error).ok();
    EXPECT_EQ(ok, error == StreamError::kNone);
    return error;
  };
  EXPECT_EQ(kind_of(bytes), StreamError::kNone);
  std::vector<uint8_t> b = bytes;
  b[1] = 'x';
  EXPECT_EQ(kind_of(b), StreamError::kBadMagic);
  b = bytes;
  b[5] = kVersionMinor + 1;
  EXPECT_EQ(kind_of(b), StreamError::kUnsupportedVersion);
  b = bytes;
  b[9] = 0x80;  // an unknown header flag
  EXPECT_EQ(kind_of(b), StreamError::kUnsupportedVersion);
  b.assign(bytes.begin(), bytes.end() - 1);
  EXPECT_EQ(kind_of(b), StreamError::kTruncated);
  b.assign(bytes.begin(), bytes.begin() + 7);
  EXPECT_EQ(kind_of(b), StreamError::kTruncated);
  b = bytes;
  b.push_back(0);
  EXPECT_EQ(kind_of(b), StreamError::kTrailingBytes);
  b = bytes;
  b[b.size() - 6] ^= 1;  // inside the last level
  EXPECT_EQ(kind_of(b), StreamError::kCorrupt);
  b = bytes;
  b[12] ^= 1;  // the header's origin
  EXPECT_EQ(kind_of(b), StreamError::kCorrupt);
}

TEST(CodecTest, SplitFlagsCountTheFansFromVersionThreeOn) {
  // Random irregular splits of a sphere: 0.2 and 0.3 both round-trip their own split flags, and 0.3's
  // extra context (the faces about the edge's ends) changes the code.
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 3, true);
  const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  LevelConnectivity level;
  level.codes = testdata::RandomSubdivisionCodes(coarse, 0.5, 0.5, 11);
  const SubdivisionResult sub = Subdivide(coarse, level.codes).value();
  std::vector<IntPosition> values;
  for (const Position &p : m.positions) {
    values.push_back({static_cast<int32_t>(1000 * (p[0] + 1)), static_cast<int32_t>(1000 * (p[1] + 1)),
                      static_cast<int32_t>(1000 * (p[2] + 1))});
  }
  std::vector<IntPosition> fine = values;
  fine.resize(sub.mesh.num_vertices());
  const ConnectivityPositions geometry = {&values, &fine, coarse.num_vertices()};
  const FormatFeatures v02 = FeaturesOfVersion(0, 2).value(), v03 = FeaturesOfVersion(0, 3).value();
  EXPECT_FALSE(v02.fan_split_contexts);
  EXPECT_TRUE(v03.fan_split_contexts);
  std::vector<uint8_t> bytes[2];
  int k = 0;
  for (const FormatFeatures &features : {v02, v03}) {
    draco::EncoderBuffer out;
    ASSERT_TRUE(EncodeLevelConnectivity(features, coarse, sub.mesh, level, geometry, &out).ok());
    draco::DecoderBuffer in;
    in.Init(out.data(), out.size(), draco::kDracoMeshBitstreamVersion);
    std::vector<uint8_t> codes;
    ASSERT_TRUE(DecodeCodes(features, coarse, geometry, &in, &codes).ok());
    EXPECT_EQ(codes, level.codes);
    bytes[k++].assign(out.data(), out.data() + out.size());
  }
  EXPECT_NE(bytes[0], bytes[1]);
}

TEST(CodecTest, FlagModelsCarryOverFromVersionNineOn) {
  // The same level coded twice in a row, as two levels of a stream would be: from 0.9 on the second coding
  // starts from the models the first left (CodeModels), so it is shorter here (the same statistics again)
  // and decodes only with those models; before 0.9 both codings are the same bytes.
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 3, true);
  const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  const std::vector<uint8_t> codes = testdata::RandomSubdivisionCodes(coarse, 0.5, 0.5, 11);
  std::vector<IntPosition> values;
  for (const Position &p : m.positions) {
    values.push_back({static_cast<int32_t>(1000 * (p[0] + 1)), static_cast<int32_t>(1000 * (p[1] + 1)),
                      static_cast<int32_t>(1000 * (p[2] + 1))});
  }
  const ConnectivityPositions geometry = {&values, nullptr, coarse.num_vertices()};
  const auto decode = [&](const FormatFeatures &features, const draco::EncoderBuffer &bytes, CodeModels *models,
                          std::vector<uint8_t> *decoded) {
    draco::DecoderBuffer in;
    in.Init(bytes.data(), bytes.size(), draco::kDracoMeshBitstreamVersion);
    return DecodeCodes(features, coarse, geometry, &in, decoded, models).ok();
  };
  for (const uint8_t minor : {8, 9}) {
    SCOPED_TRACE(int{minor});
    const FormatFeatures features = FeaturesOfVersion(0, minor).value();
    EXPECT_EQ(features.carried_flag_models, minor >= 9);
    CodeModels encoding;
    draco::EncoderBuffer first, second;
    ASSERT_TRUE(EncodeLevelCodes(features, coarse, codes, &values, &first, &encoding).ok());
    ASSERT_TRUE(EncodeLevelCodes(features, coarse, codes, &values, &second, &encoding).ok());
    CodeModels decoding;
    std::vector<uint8_t> decoded;
    ASSERT_TRUE(decode(features, first, &decoding, &decoded));
    EXPECT_EQ(decoded, codes);
    ASSERT_TRUE(decode(features, second, &decoding, &decoded));
    EXPECT_EQ(decoded, codes);
    const std::vector<uint8_t> a(first.data(), first.data() + first.size());
    const std::vector<uint8_t> b(second.data(), second.data() + second.size());
    if (minor < 9) {
      EXPECT_EQ(a, b);
      continue;
    }
    EXPECT_LT(b.size(), a.size());
    // The second level with fresh models: refused (the section does not end where the flags do) or other
    // codes.
    std::vector<uint8_t> fresh_decoded;
    const bool ok = decode(features, second, nullptr, &fresh_decoded);
    EXPECT_TRUE(!ok || fresh_decoded != codes);
  }
}

TEST(CodecTest, BoundarySplitsAreCodedFromVersionTwoOn) {
  // An open mesh whose hierarchy splits boundary edges: format 0.2 codes it, 0.1 refuses to.
  const IndexedMesh m = testdata::IcosphereWithHole(2);
  const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  LevelConnectivity level;
  level.codes.assign(coarse.num_faces(), 10);
  const CornerTable subdivided = Subdivide(coarse, level.codes).value().mesh;
  const FormatFeatures v01 = FeaturesOfVersion(0, 1).value(), v02 = FeaturesOfVersion(0, 2).value();
  EXPECT_FALSE(v01.split_boundary_edges);
  EXPECT_TRUE(v02.split_boundary_edges);
  // Positions for the 0.2 contexts: the coarse vertices, then the midpoints of the split edges.
  std::vector<IntPosition> values;
  for (const Position &p : m.positions) {
    values.push_back({static_cast<int32_t>(1000 * (p[0] + 1)), static_cast<int32_t>(1000 * (p[1] + 1)),
                      static_cast<int32_t>(1000 * (p[2] + 1))});
  }
  const SubdivisionResult sub = Subdivide(coarse, level.codes).value();
  std::vector<IntPosition> fine = values;
  for (const auto &ab : sub.parents) {
    IntPosition q;
    for (int i = 0; i < 3; ++i) q[i] = (values[ab[0].value()][i] + values[ab[1].value()][i]) / 2;
    fine.push_back(q);
  }
  const ConnectivityPositions geometry = {&values, &fine, coarse.num_vertices()};
  draco::EncoderBuffer out01, out02;
  EXPECT_FALSE(EncodeLevelConnectivity(v01, coarse, subdivided, level, geometry, &out01).ok());
  ASSERT_TRUE(EncodeLevelConnectivity(v02, coarse, subdivided, level, geometry, &out02).ok());
  EXPECT_FALSE(EncodeLevelConnectivity(v02, coarse, subdivided, level, ConnectivityPositions(), &out01).ok());
  draco::DecoderBuffer in;
  in.Init(out02.data(), out02.size(), draco::kDracoMeshBitstreamVersion);
  std::vector<uint8_t> codes;
  ASSERT_TRUE(DecodeCodes(v02, coarse, geometry, &in, &codes).ok());
  EXPECT_EQ(codes, level.codes);
  // Without the coarse positions, or with the section cut short, decoding fails with a message.
  in.Init(out02.data(), out02.size(), draco::kDracoMeshBitstreamVersion);
  EXPECT_FALSE(DecodeCodes(v02, coarse, ConnectivityPositions(), &in, &codes).ok());
  in.Init(out02.data(), 3, draco::kDracoMeshBitstreamVersion);
  EXPECT_FALSE(DecodeCodes(v02, coarse, geometry, &in, &codes).ok());
  for (const uint8_t minor : {0, kVersionMinor + 1}) EXPECT_FALSE(FeaturesOfVersion(0, minor).ok());
  EXPECT_FALSE(FeaturesOfVersion(1, 2).ok());
}

TEST(CodecTest, FlagRoundsPerLevelAreBounded) {
  // 40 separate triangles have no interior edge, so a flag round (mode 0) is an empty range-coder
  // section. 32 such rounds in a level decode; the 33rd is refused, in both versions, so that a hostile
  // stream cannot make the decoder pass over every edge once per face.
  std::vector<Face> faces;
  for (uint32_t t = 0; t < 40; ++t)
    faces.push_back({VertexIndex(3 * t), VertexIndex(3 * t + 1), VertexIndex(3 * t + 2)});
  CornerTable mesh = CornerTable::Create(120, faces).value();
  const std::vector<IntPosition> values(120, IntPosition{});
  const ConnectivityPositions positions = {&values, &values, 120};
  std::vector<uint8_t> empty_section;
  {
    RangeEncoder coder(&empty_section);
    coder.Finish();
  }
  for (const uint8_t minor : {1, 2}) {
    const FormatFeatures features = FeaturesOfVersion(0, minor).value();
    for (const int rounds : {32, 33}) {
      draco::EncoderBuffer out;
      draco::EncodeVarint<uint32_t>(rounds, &out);
      for (int r = 0; r < rounds; ++r) {
        out.Encode(static_cast<uint8_t>(0));
        if (features.geometric_contexts) {
          draco::EncodeVarint<uint64_t>(empty_section.size(), &out);
          out.Encode(empty_section.data(), empty_section.size());
        } else {
          draco::RAnsBitEncoder flags;
          flags.StartEncoding();
          flags.EndEncoding(&out);
        }
      }
      draco::DecoderBuffer in;
      in.Init(out.data(), out.size(), draco::kDracoMeshBitstreamVersion);
      const draco::Status status = DecodeAndUndoSwaps(features, positions, &in, &mesh);
      SCOPED_TRACE("version 0." + std::to_string(minor) + ", " + std::to_string(rounds) + " rounds");
      if (rounds == 32) {
        EXPECT_TRUE(status.ok()) << status.error_msg_string();
      } else {
        ASSERT_FALSE(status.ok());
        EXPECT_NE(status.error_msg_string().find("too many flag rounds"), std::string::npos)
            << status.error_msg_string();
      }
    }
  }
}

TEST(CodecTest, StreamRelabelledToAnotherVersionNeverCrashes) {
  // 0.2 codes its connectivity with geometric contexts and the range coder, 0.1 with Draco's rANS: a 0.2
  // stream relabelled 0.1 must fail with a message (or decode to some mesh), never crash.
  const auto mesh = Generated(testdata::GenusSurface(3, 40));
  std::vector<uint8_t> bytes = EncodeOrDie(*mesh, 11);
  ASSERT_EQ(bytes[5], kVersionMinor);
  ASSERT_TRUE(Decode(bytes.data(), bytes.size(), DecoderOptions()).ok());
  bytes[5] = 1;
  auto relabelled = Decode(bytes.data(), bytes.size(), DecoderOptions());
  if (!relabelled.ok()) {
    EXPECT_FALSE(relabelled.status().error_msg_string().empty());
  }
}

TEST(CodecTest, GoldenStreamKeepsDecoding) {
  // testdata/golden/icosphere2_qp11.iwv was written by format 0.1 from the icosphere below; it must keep
  // decoding to Draco's round trip of the same input.
  const std::vector<uint8_t> golden = Golden("icosphere2_qp11.iwv");
  auto decoded = Decode(golden.data(), golden.size(), DecoderOptions());
  ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  const auto mesh = Generated(testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true));
  EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(*mesh, 11)));
}

// testdata/golden/icosphere3_hole_qp11.iwv, format 0.2: the icosahedron without a face, 1:4 subdivided
// three times (testdata::IcosphereWithHole(3)), at qp 11, by the first encoder of format 0.2. Its
// hierarchy splits boundary edges. Frozen.
TEST(CodecTest, GoldenStreamWithBoundarySplitsKeepsDecoding) {
  const auto mesh = Generated(testdata::IcosphereWithHole(3));
  const std::vector<uint8_t> golden = Golden("icosphere3_hole_qp11.iwv");
  ASSERT_GT(golden.size(), 6u);
  EXPECT_EQ(golden[4], 0);
  EXPECT_EQ(golden[5], 2);
  auto decoded = Decode(golden.data(), golden.size(), DecoderOptions());
  ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(*mesh, 11)));
  // The base is no larger than the 19 faces the sphere was made from: its 24 boundary edges were split.
  DecoderOptions base_only;
  base_only.max_level = 0;
  auto base = Decode(golden.data(), golden.size(), base_only);
  ASSERT_TRUE(base.ok()) << base.status().error_msg_string();
  EXPECT_LE(base.value().mesh.faces.size(), 19u);
  EXPECT_GE(decoded.value().num_levels, 3);
}

TEST(CodecTest, EncoderKeepsThePredictorOfTheSmallerStream) {
  // Random irregular subdivision with new vertices at the edge midpoints: the midpoint predictor is
  // (up to quantization) exact there; on a smooth sphere the butterfly wins. Either way the stream is
  // the smaller of the two forced ones, names its predictor in the header (byte 7), and is lossless.
  struct Case {
    IndexedMesh mesh;
    Predictor expected;
  };
  const Case cases[] = {
      {testdata::SubdivideRandomly(testdata::Icosahedron(), 4, 0.6, 0.5, 7), Predictor::kMidpoint},
      {testdata::SubdivideUniformly(testdata::Icosahedron(), 4, true), Predictor::kButterfly},
  };
  for (const Case &c : cases) {
    const auto mesh = Generated(c.mesh);
    auto encode = [&](bool choose, Predictor first) {
      EncoderOptions options;
      options.quantization_bits = 12;
      options.predictor = first;
      options.choose_predictor = choose;
      return EncodeOrDie(*mesh, options);
    };
    const std::vector<uint8_t> chosen = encode(true, Predictor::kButterfly);
    const std::vector<uint8_t> butterfly = encode(false, Predictor::kButterfly);
    const std::vector<uint8_t> midpoint = encode(false, Predictor::kMidpoint);
    ASSERT_GT(chosen.size(), 8u);
    EXPECT_EQ(chosen[7], static_cast<uint8_t>(c.expected));
    EXPECT_EQ(chosen, c.expected == Predictor::kMidpoint ? midpoint : butterfly);
    EXPECT_LT(chosen.size(), c.expected == Predictor::kMidpoint ? butterfly.size() : midpoint.size());
    EXPECT_EQ(encode(true, Predictor::kMidpoint), chosen) << "the choice does not depend on the first try";
    auto decoded = Decode(chosen.data(), chosen.size(), DecoderOptions());
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(*mesh, 12)));
  }
}

// m with one vertex in three moved by up to `edges` mean edge lengths per axis (seeded).
IndexedMesh Jittered(IndexedMesh m, float edges, uint32_t seed) {
  double length = 0;
  for (const Face &f : m.faces) {
    for (int k = 0; k < 3; ++k) length += std::abs(m.positions[f[0].value()][k] - m.positions[f[1].value()][k]);
  }
  const float jitter = edges * static_cast<float>(length / (3.0 * m.faces.size()));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> offset(-jitter, jitter);
  for (auto &p : m.positions) {
    if (rng() % 3 != 0) continue;
    for (float &x : p) x += offset(rng);
  }
  return m;
}

TEST(CodecTest, NearMidpointHierarchyIsTriedWhereManySplitsLieFar) {
  // A smooth surface: few splits far from their edge's midpoint, so auto codes only the first hierarchy.
  // The same with vertices moved off the surface: at least kFarSplitPercent of the splits far, so auto
  // keeps the smaller of the two hierarchies' streams. Every stream is lossless.
  const IndexedMesh cases[] = {testdata::Blob(24), Jittered(testdata::Blob(24), 4, 3)};
  for (size_t k = 0; k < 2; ++k) {
    SCOPED_TRACE(k == 0 ? "smooth" : "jittered");
    const auto mesh = Generated(cases[k]);
    const IndexedMesh reference = DracoRoundTrip(*mesh, 12);
    auto encode = [&](EncoderOptions::NearMidpoints near, EncoderStats *stats) {
      EncoderOptions options;
      options.quantization_bits = 12;
      options.near_midpoints = near;
      auto bytes = Encode(*mesh, options, stats);
      EXPECT_TRUE(bytes.ok()) << bytes.status().error_msg_string();
      if (!bytes.ok()) return std::vector<uint8_t>();
      auto decoded = Decode(bytes.value().data(), bytes.value().size(), DecoderOptions());
      EXPECT_TRUE(decoded.ok() && Triangles(decoded.value().mesh) == Triangles(reference));
      return bytes.value();
    };
    using Near = EncoderOptions::NearMidpoints;
    EncoderStats never_stats, always_stats, auto_stats;
    const std::vector<uint8_t> never = encode(Near::kNever, &never_stats);
    const std::vector<uint8_t> always = encode(Near::kAlways, &always_stats);
    const std::vector<uint8_t> chosen = encode(Near::kAuto, &auto_stats);
    EXPECT_FALSE(never_stats.near_midpoints);
    EXPECT_TRUE(always_stats.near_midpoints);
    EXPECT_NE(never, always);
    EXPECT_EQ(auto_stats.far_split_percent, never_stats.far_split_percent);
    if (k == 0) {
      EXPECT_LT(auto_stats.far_split_percent, EncoderOptions::kFarSplitPercent);
      EXPECT_EQ(chosen, never);
    } else {
      EXPECT_GE(auto_stats.far_split_percent, EncoderOptions::kFarSplitPercent);
      // The smaller stream, unless only the other is progressive and costs at most
      // kProgressiveCostPercent more.
      const auto progressive = [&](const EncoderStats &s) {
        return s.levels >= EncoderOptions::kProgressiveLevels &&
               uint64_t{s.base_faces} * EncoderOptions::kProgressiveBaseDivisor <= mesh->num_faces();
      };
      bool near = always.size() < never.size();
      if (progressive(always_stats) != progressive(never_stats)) {
        const std::vector<uint8_t> &p = progressive(always_stats) ? always : never;
        const std::vector<uint8_t> &q = progressive(always_stats) ? never : always;
        if (p.size() * 100 <= q.size() * (100 + EncoderOptions::kProgressiveCostPercent)) {
          near = progressive(always_stats);
        }
      }
      EXPECT_EQ(chosen, near ? always : never);
      EXPECT_EQ(auto_stats.near_midpoints, near);
    }
  }
}

TEST(CodecTest, GoldenStreamsOfFormats02To08KeepDecoding) {
  // Written from the genus-3 surface below at qp 12 by earlier encoders: genus3_24_qp12_v0.2.iwv by format
  // 0.2's first (butterfly, 12 levels), genus3_24_qp12_v0.2_midpoint.iwv by its last (the position-guided
  // hierarchy and the midpoint predictor), genus3_24_qp12_v0.3.iwv by the last of format 0.3,
  // genus3_24_qp12_v0.4.iwv by the last of format 0.4, genus3_24_qp12_v0.5.iwv by the last of 0.5,
  // genus3_24_qp12_v0.6.iwv by the last of 0.6 (no attributes: 0.7 differs from it in its version byte),
  // genus3_24_qp12_v0.7.iwv and genus3_24_qp12_lifting_v0.7.iwv (lifting mode 2) by the last of 0.7,
  // genus3_24_qp12_v0.8.iwv and genus3_24_qp12_lifting_v0.8.iwv by the last of 0.8.
  // Frozen: they must keep decoding to Draco's round trip.
  const auto mesh = Generated(testdata::GenusSurface(3, 24));
  const std::pair<const char *, uint8_t> goldens[] = {
      {"genus3_24_qp12_v0.2.iwv", 2},        {"genus3_24_qp12_v0.2_midpoint.iwv", 2}, {"genus3_24_qp12_v0.3.iwv", 3},
      {"genus3_24_qp12_v0.4.iwv", 4},        {"genus3_24_qp12_v0.5.iwv", 5},          {"genus3_24_qp12_v0.6.iwv", 6},
      {"genus3_24_qp12_v0.7.iwv", 7},        {"genus3_24_qp12_lifting_v0.7.iwv", 7},  {"genus3_24_qp12_v0.8.iwv", 8},
      {"genus3_24_qp12_lifting_v0.8.iwv", 8}};
  for (const auto &[name, minor] : goldens) {
    SCOPED_TRACE(name);
    const std::vector<uint8_t> golden = Golden(name);
    ASSERT_GT(golden.size(), 8u);
    EXPECT_EQ(golden[5], minor) << "format 0." << int{minor};
    auto decoded = Decode(golden.data(), golden.size(), DecoderOptions());
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(*mesh, 12)));
  }
}

TEST(CodecTest, EncoderWritesTheGoldenStream) {
  // testdata/golden/genus3_24_qp12_encoder.iwv: what the encoder writes for the same surface now. Any
  // change of these bytes is either a format change (a new version, and the old golden stays) or a
  // deliberate change of the encoder's choices; then rewrite it with IWAVELET_WRITE_GOLDEN set
  // (--gtest_filter=CodecTest.EncoderWritesTheGoldenStream) and say why in the commit.
  ExpectEncoderWritesGolden(*Generated(testdata::GenusSurface(3, 24)), "genus3_24_qp12_encoder.iwv");
}

// An open, irregular surface for the goldens: the icosahedron with a hole, subdivided at random three
// times (boundary edges split too, new vertices at the midpoints), then every vertex pushed onto the unit
// sphere so that the details are not zero.
IndexedMesh OpenIrregularSphere() {
  IndexedMesh m = testdata::SubdivideRandomly(testdata::IcosphereWithHole(1), 3, 0.6, 0.5, 11);
  for (Position &p : m.positions) {
    const float n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (float &x : p) x /= n;
  }
  return m;
}

TEST(CodecTest, EncoderWritesTheGoldenOpenStream) {
  // testdata/golden/open_sphere_qp12_encoder.iwv: the encoder's stream (format 0.9) of an open irregular
  // surface, whose hierarchy splits boundary edges and swaps, so that the split flags of boundary edges
  // and the swap rounds of an open level are pinned byte for byte (the genus-3 goldens are closed).
  // Rewritten as EncoderWritesTheGoldenStream's, only for a deliberate change of the encoder's choices.
  const std::vector<uint8_t> golden =
      ExpectEncoderWritesGolden(*Generated(OpenIrregularSphere()), "open_sphere_qp12_encoder.iwv");
  ASSERT_GT(golden.size(), 8u);
  EXPECT_EQ(golden[5], 9) << "format 0.9";
  auto decoded = Decode(golden.data(), golden.size(), DecoderOptions());
  ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  EXPECT_GE(decoded.value().num_levels, 3);
  // open_sphere_qp12_v0.8.iwv, the last 0.8 encoder's stream of it (frozen), decodes to the same mesh.
  const std::vector<uint8_t> frozen = Golden("open_sphere_qp12_v0.8.iwv");
  ASSERT_GT(frozen.size(), 8u);
  EXPECT_EQ(frozen[5], 8);
  auto decoded_frozen = Decode(frozen.data(), frozen.size(), DecoderOptions());
  ASSERT_TRUE(decoded_frozen.ok()) << decoded_frozen.status().error_msg_string();
  EXPECT_TRUE(Triangles(decoded_frozen.value().mesh) == Triangles(decoded.value().mesh));
  // The base has fewer boundary edges than the surface: boundary edges were split on the way.
  DecoderOptions base_only;
  base_only.max_level = 0;
  auto base = Decode(golden.data(), golden.size(), base_only);
  ASSERT_TRUE(base.ok()) << base.status().error_msg_string();
  const auto boundary_edges = [](const IndexedMesh &m) {
    const CornerTable t = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
    int n = 0;
    for (uint32_t c = 0; c < t.num_corners(); ++c) n += t.Opposite(CornerIndex(c)) == kInvalidCornerIndex ? 1 : 0;
    return n;
  };
  EXPECT_LT(boundary_edges(base.value().mesh), boundary_edges(decoded.value().mesh));
}

TEST(CodecTest, EncoderWritesTheGoldenLiftedStream) {
  // testdata/golden/genus3_24_qp12_lifting_encoder.iwv: the same surface with the update step weighted by
  // the faces (lifting mode 2, 0.7 on), frozen, so that a change of the update's weights on either
  // side shows (encoder and decoder share them, so a round trip alone would not). Rewritten as above.
  const std::vector<uint8_t> golden =
      ExpectEncoderWritesGolden(*Generated(testdata::GenusSurface(3, 24)), "genus3_24_qp12_lifting_encoder.iwv", true);
  ASSERT_GT(golden.size(), 8u);
  EXPECT_EQ(golden[8], 2) << "lifting mode 2";
}

TEST(CodecTest, EncoderStillWritesTheFrozenFormat04To08Streams) {
  // The encoder writes 0.4 on request (no level frames, no checksums), 0.5 (level frames and checksums,
  // no attributes), 0.6 (attributes, tangents without references), 0.7 (one geometry mode for every
  // level) and 0.8 (split flags without angle classes): the streams of those formats for the hierarchy it
  // builds now, genus3_24_qp12_v0.{4,5,6,7,8}_encoder.iwv (rewritten, as
  // EncoderWritesTheGoldenStream's, only for a deliberate change of the encoder's choices: the seeds by
  // midpoint deviation changed the hierarchy).
  // genus3_24_qp12_v0.{4,5,6,7,8}.iwv, the last 0.4 to 0.8 encoders' streams, stay as decoder goldens
  // (GoldenStreamsOfFormats02To08KeepDecoding). All decode to Draco's round trip.
  const auto mesh = Generated(testdata::GenusSurface(3, 24));
  EncoderOptions options;
  options.quantization_bits = 12;
  for (const int minor : {4, 5, 6, 7, 8}) {
    SCOPED_TRACE(minor);
    options.format_minor = minor;
    const std::vector<uint8_t> encoded = EncodeOrDie(*mesh, options);
    const std::vector<uint8_t> golden = Golden("genus3_24_qp12_v0." + std::to_string(minor) + "_encoder.iwv", &encoded);
    EXPECT_EQ(encoded, golden);
    ASSERT_GT(golden.size(), 6u);
    EXPECT_EQ(golden[5], minor);
    auto decoded = Decode(golden.data(), golden.size(), DecoderOptions());
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    EXPECT_TRUE(Triangles(decoded.value().mesh) == Triangles(DracoRoundTrip(*mesh, 12)));
  }
}

TEST(CodecTest, EncoderStillWritesTheFrozenLiftedFormat07Stream) {
  // genus3_24_qp12_lifting_v0.7.iwv: the last 0.7 encoder's stream with the update weighted by the faces
  // (lifting mode 2); --format 0.7 with --lifting still writes it byte for byte (rewritten, as the other
  // encoder goldens, only for a deliberate change of the encoder's choices).
  const auto mesh = Generated(testdata::GenusSurface(3, 24));
  EncoderOptions options;
  options.quantization_bits = 12;
  options.format_minor = 7;
  options.lifting = true;
  const std::vector<uint8_t> encoded = EncodeOrDie(*mesh, options);
  const std::vector<uint8_t> golden = Golden("genus3_24_qp12_lifting_v0.7.iwv", &encoded);
  ASSERT_GT(golden.size(), 8u);
  EXPECT_EQ(golden[5], 7);
  EXPECT_EQ(golden[8], 2) << "lifting mode 2";
  EXPECT_EQ(encoded, golden);
}

// femur: most of its splits lie far from their edge's midpoint, and the near-midpoint hierarchy, 3 % smaller
// at qp 12, stalls at the input; the default keeps the progressive stream (EncoderOptions::
// kProgressiveCostPercent), the smallest-stream setting the other.
TEST(CorpusCodecTest, FemurKeepsItsPrefixesByDefault) {
  const std::string path = CorpusDir() + "/femur.ply";
  if (!std::ifstream(path).good()) GTEST_SKIP() << path << " not found";
  auto mesh = draco::ReadMeshFromFile(path);
  ASSERT_TRUE(mesh.ok());
  EncoderOptions options;
  options.quantization_bits = 12;
  EncoderStats stats, smallest_stats;
  auto bytes = Encode(*mesh.value(), options, &stats);
  ASSERT_TRUE(bytes.ok()) << bytes.status().error_msg_string();
  EXPECT_GE(stats.levels, EncoderOptions::kProgressiveLevels);
  EXPECT_LE(uint64_t{stats.base_faces} * EncoderOptions::kProgressiveBaseDivisor, mesh.value()->num_faces());
  EXPECT_FALSE(stats.near_midpoints);
  options.drop_costly_coarse_levels = EncoderOptions::DropCoarseLevels::kAlways;
  auto smallest = Encode(*mesh.value(), options, &smallest_stats);
  ASSERT_TRUE(smallest.ok());
  EXPECT_LT(smallest.value().size(), bytes.value().size());
  EXPECT_LT(smallest_stats.levels, EncoderOptions::kProgressiveLevels);
  EXPECT_LE(bytes.value().size() * 100, smallest.value().size() * (100 + EncoderOptions::kProgressiveCostPercent));
  ExpectLosslessAgainstDraco(*mesh.value(), 12);
}

// blobby_shuffled: the corpus's blobby with about half of its faces turned at random. Turned to agree
// (0.9 on), it is coded as blobby is, progressive, plus about a bit a face; Draco (and 0.8) cut it into
// patches and code one base.
TEST(CorpusCodecTest, FacesOrientedAtRandomKeepTheHierarchy) {
  const std::string shuffled_path = CorpusDir() + "/blobby_shuffled.ply", plain_path = CorpusDir() + "/blobby.ply";
  if (!std::ifstream(shuffled_path).good() || !std::ifstream(plain_path).good()) GTEST_SKIP() << "no blobby";
  auto shuffled = draco::ReadMeshFromFile(shuffled_path), plain = draco::ReadMeshFromFile(plain_path);
  ASSERT_TRUE(shuffled.ok() && plain.ok());
  EncoderOptions options;
  options.quantization_bits = 12;
  EncoderStats stats, plain_stats;
  auto bytes = Encode(*shuffled.value(), options, &stats);
  auto plain_bytes = Encode(*plain.value(), options, &plain_stats);
  ASSERT_TRUE(bytes.ok() && plain_bytes.ok());
  EXPECT_GT(stats.cleanup.reversed_faces, shuffled.value()->num_faces() / 3);
  EXPECT_EQ(stats.cleanup.split_vertices, 0u);
  EXPECT_EQ(stats.levels, plain_stats.levels);
  EXPECT_EQ(stats.base_faces, plain_stats.base_faces);
  EXPECT_GT(bytes.value().size(), plain_bytes.value().size());
  EXPECT_LE(bytes.value().size(), plain_bytes.value().size() + shuffled.value()->num_faces() / 8 + 16);
  ExpectLosslessAgainstDraco(*shuffled.value(), 12);
  options.format_minor = 8;
  EncoderStats old_stats;
  ASSERT_TRUE(Encode(*shuffled.value(), options, &old_stats).ok());
  EXPECT_EQ(old_stats.levels, 0u);
  EXPECT_GT(old_stats.cleanup.split_vertices, 4000u);
}

// Every mesh of the corpus manifest (boundaries, many components, non-manifold edges and vertices, flipped
// faces, repeated-vertex faces, unreferenced vertices, glTF) is coded losslessly against Draco's round trip.
TEST(CorpusCodecTest, EveryManifestMeshIsLosslessAgainstDraco) {
  std::ifstream manifest(CorpusDir() + "/manifest.tsv");
  if (!manifest.good()) GTEST_SKIP() << "no corpus manifest";
  std::string line;
  std::getline(manifest, line);
  int coded = 0;
  while (std::getline(manifest, line)) {
    const size_t a = line.find('\t'), b = line.find('\t', a + 1);
    const std::string file = line.substr(a + 1, b - a - 1);
    SCOPED_TRACE(file);
    auto mesh = draco::ReadMeshFromFile(CorpusDir() + "/" + file);
    ASSERT_TRUE(mesh.ok());
    for (const int qp : {11, 14}) ExpectLosslessAgainstDraco(*mesh.value(), qp);
    ++coded;
  }
  EXPECT_EQ(coded, 43);
}

class CorpusCodecTest : public ::testing::TestWithParam<const char *> {};

TEST_P(CorpusCodecTest, LosslessAgainstDracoAtQp11And14) {
  const std::string path = CorpusDir() + "/" + GetParam() + ".ply";
  if (!std::ifstream(path).good()) GTEST_SKIP() << path << " not found";
  auto mesh = draco::ReadMeshFromFile(path);
  ASSERT_TRUE(mesh.ok());
  for (const int qp : {11, 14}) ExpectLosslessAgainstDraco(*mesh.value(), qp);
}

INSTANTIATE_TEST_SUITE_P(ClosedSingleComponent, CorpusCodecTest, ::testing::ValuesIn(testdata::kClosedCorpusMeshes));

}  // namespace
}  // namespace draco_iwavelet
