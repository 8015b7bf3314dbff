// Attribute coding through the public facade (iwavelet.h) only: normals, texture coordinates with seams,
// colours (float and uint8), tangents, joints, weights and generic attributes (integer and float) decode to
// exactly what Draco's own edgebreaker round trip gives at the same quantization (the multiset of
// per-corner tuples, testdata::CornerTuples), on generated meshes with known seams
// (testdata/attribute_meshes.h) and on the corpus meshes that have attributes; every prefix level keeps
// every attribute, with values from the finest level's; negative bits drop an attribute, 0 bits code its
// floats exactly. The DracoReference tests check the reference side alone.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/bitstream/layout.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/iwavelet_tuning.h"
#include "gtest/gtest.h"
#include "testdata/attribute_meshes.h"
#include "testdata/corpus.h"
#include "testdata/draco_reference.h"

namespace draco_iwavelet {
namespace {

using GA = draco::GeometryAttribute;
using testdata::AttributeBits;
using Tuples = std::vector<std::vector<double>>;

// ---------------------------------------------------------------------------------------------------------
// Settings, names, comparisons.

AttributeBits Bits(int tex_coord, int normal, int color, int generic, int tangent, int weights) {
  AttributeBits bits;
  bits.tex_coord = tex_coord, bits.normal = normal, bits.color = color, bits.generic = generic;
  bits.tangent = tangent, bits.weights = weights;
  return bits;
}

struct Setting {
  const char *name;
  AttributeBits bits;
};
// Positions at 12 in all three; the defaults are draco_encoder's and draco_transcoder's (qt 10, the
// others 8).
const Setting kSettings[] = {
    {"defaults", AttributeBits()},
    {"qt12_qn10", Bits(12, 10, 10, 12, 10, 10)},  // colour, tangent, weights 10, generic 12
    {"qt8_qn6", Bits(8, 6, 6, 6, 6, 6)},
};
AttributeBits LosslessBits() { return Bits(0, 0, 0, 0, 0, 0); }

std::string TypeName(GA::Type type) {
  switch (type) {
    case GA::POSITION:
      return "POSITION";
    case GA::NORMAL:
      return "NORMAL";
    case GA::COLOR:
      return "COLOR";
    case GA::TEX_COORD:
      return "TEX_COORD";
    case GA::GENERIC:
      return "GENERIC";
    case GA::TANGENT:
      return "TANGENT";
    case GA::MATERIAL:
      return "MATERIAL";
    case GA::JOINTS:
      return "JOINTS";
    case GA::WEIGHTS:
      return "WEIGHTS";
    default:
      return "type " + std::to_string(static_cast<int>(type));
  }
}

std::string DataTypeName(draco::DataType type) {
  const char *names[] = {"invalid", "int8",  "uint8",  "int16",   "uint16",  "int32",
                         "uint32",  "int64", "uint64", "float32", "float64", "bool"};
  return type >= 0 && type < static_cast<int>(sizeof(names) / sizeof(names[0])) ? names[type] : "?";
}

// The attributes in canonical order as "TYPE data_type xN", e.g. "TEX_COORD float32 x2".
std::vector<std::string> Signature(const draco::Mesh &mesh) {
  std::vector<std::string> s;
  for (const draco::PointAttribute *a : testdata::CanonicalAttributes(mesh)) {
    s.push_back(TypeName(a->attribute_type()) + " " + DataTypeName(a->data_type()) + " x" +
                std::to_string(a->num_components()));
  }
  return s;
}
// The input's signature without the attributes `bits` drops.
std::vector<std::string> KeptSignature(const draco::Mesh &mesh, const AttributeBits &bits) {
  std::vector<std::string> s;
  for (const draco::PointAttribute *a : testdata::CanonicalAttributes(mesh)) {
    if (a->attribute_type() != GA::POSITION && testdata::BitsForType(bits, a->attribute_type()) < 0) continue;
    s.push_back(TypeName(a->attribute_type()) + " " + DataTypeName(a->data_type()) + " x" +
                std::to_string(a->num_components()));
  }
  return s;
}

std::string Join(const std::vector<std::string> &v) {
  std::string s;
  for (const std::string &x : v) s += (s.empty() ? "" : ", ") + x;
  return "[" + s + "]";
}
std::string TupleString(const std::vector<double> &t) {
  std::ostringstream s;
  s.precision(9);
  s << "(";
  for (size_t i = 0; i < t.size(); ++i) s << (i ? " " : "") << t[i];
  s << ")";
  return s.str();
}

// Equal corner tuples, with a short account of the difference when not (the vectors are too long to print).
::testing::AssertionResult SameTuples(const Tuples &got, const Tuples &want, const char *got_name = "decoded",
                                      const char *want_name = "Draco's") {
  if (got == want) return ::testing::AssertionSuccess();
  Tuples only_got, only_want;
  std::set_difference(got.begin(), got.end(), want.begin(), want.end(), std::back_inserter(only_got));
  std::set_difference(want.begin(), want.end(), got.begin(), got.end(), std::back_inserter(only_want));
  auto result = ::testing::AssertionFailure();
  result << got.size() << " corners " << got_name << ", " << want.size() << " " << want_name << "; " << only_got.size()
         << " " << got_name << " tuples not in " << want_name << ", " << only_want.size() << " " << want_name
         << " not in " << got_name;
  if (!got.empty() && !want.empty() && got[0].size() != want[0].size()) {
    result << "; tuple lengths " << got[0].size() << " and " << want[0].size();
  }
  if (!only_got.empty()) result << "; e.g. " << got_name << " " << TupleString(only_got[0]);
  if (!only_want.empty()) result << "; e.g. " << want_name << " " << TupleString(only_want[0]);
  return result;
}

bool Contains(const std::vector<GA::Type> &types, GA::Type type) {
  return std::find(types.begin(), types.end(), type) != types.end();
}
std::string TypeList(const std::vector<GA::Type> &types) {
  std::vector<std::string> names;
  for (const GA::Type t : types) names.push_back(TypeName(t));
  return Join(names);
}

// ---------------------------------------------------------------------------------------------------------
// The codec through the facade.

struct Encoded {
  std::vector<uint8_t> bytes;
  EncodeStats stats;
};

::testing::AssertionResult EncodeWith(const draco::Mesh &mesh, const AttributeBits &bits, Progression progression,
                                      Encoded *out, int format_minor = kFormatVersionMinor) {
  Encoder encoder;
  testdata::ApplyAttributeBits(&encoder, bits);
  encoder.SetProgression(progression);
  if (format_minor != kFormatVersionMinor) {
    Encoder::Tuning tuning;
    tuning.format_minor = format_minor;
    encoder.SetTuning(tuning);
  }
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  if (!status.ok()) return ::testing::AssertionFailure() << "encoding: " << status.error_msg_string();
  out->bytes.assign(buffer.data(), buffer.data() + buffer.size());
  out->stats = encoder.last_stats();
  return ::testing::AssertionSuccess();
}

std::unique_ptr<draco::Mesh> DecodeOrNull(const std::vector<uint8_t> &bytes) {
  Decoder decoder;
  auto decoded = decoder.Decode(bytes.data(), bytes.size());
  EXPECT_TRUE(decoded.ok()) << "decoding: " << decoded.status().error_msg_string();
  return decoded.ok() ? std::move(decoded).value() : nullptr;
}

std::unique_ptr<draco::Mesh> DracoReference(const draco::Mesh &mesh, const AttributeBits &bits) {
  auto decoded = testdata::DracoRoundTripMesh(mesh, bits);
  EXPECT_TRUE(decoded.ok()) << "Draco's round trip: " << decoded.status().error_msg_string();
  return decoded.ok() ? std::move(decoded).value() : nullptr;
}

// The whole check: the mesh encoded at `bits` decodes to Draco's round trip at `bits`, with the input's
// attributes (those `bits` keeps), and the encoder drops exactly those `bits` drops.
void ExpectMatchesDraco(const draco::Mesh &mesh, const AttributeBits &bits,
                        Progression progression = Progression::kAuto) {
  const std::unique_ptr<draco::Mesh> reference = DracoReference(mesh, bits);
  ASSERT_NE(reference, nullptr);
  Encoded encoded;
  ASSERT_TRUE(EncodeWith(mesh, bits, progression, &encoded));
  std::vector<GA::Type> dropped;
  for (const draco::PointAttribute *a : testdata::CanonicalAttributes(mesh)) {
    const GA::Type t = a->attribute_type();
    if (t != GA::POSITION && testdata::BitsForType(bits, t) < 0 && !Contains(dropped, t)) dropped.push_back(t);
  }
  for (const GA::Type t : encoded.stats.dropped_attributes) {
    EXPECT_TRUE(Contains(dropped, t)) << TypeName(t) << " dropped by the encoder, kept by its settings";
  }
  for (const GA::Type t : dropped) {
    EXPECT_TRUE(Contains(encoded.stats.dropped_attributes, t)) << TypeName(t) << " not listed as dropped";
  }
  const std::unique_ptr<draco::Mesh> decoded = DecodeOrNull(encoded.bytes);
  ASSERT_NE(decoded, nullptr);
  EXPECT_EQ(Signature(*decoded), Signature(*reference))
      << "decoded " << Join(Signature(*decoded)) << ", Draco's " << Join(Signature(*reference))
      << "; dropped_attributes " << TypeList(encoded.stats.dropped_attributes);
  EXPECT_EQ(Signature(*decoded), KeptSignature(mesh, bits));
  EXPECT_TRUE(SameTuples(testdata::CornerTuples(*decoded), testdata::CornerTuples(*reference)));
}

// ---------------------------------------------------------------------------------------------------------
// Generated meshes: parameters, names.

const testdata::AttributeMeshGenerator &Generator(const std::string &name) {
  for (const auto &g : testdata::AttributeMeshGenerators()) {
    if (name == g.name) return g;
  }
  ADD_FAILURE() << "no generated mesh " << name;
  return testdata::AttributeMeshGenerators()[0];
}
std::unique_ptr<draco::Mesh> Make(const std::string &name) { return Generator(name).make(); }

std::vector<std::string> MeshNames() {
  std::vector<std::string> names;
  for (const auto &g : testdata::AttributeMeshGenerators()) names.push_back(g.name);
  return names;
}

struct MeshSetting {
  std::string mesh;
  int setting;
};
std::vector<MeshSetting> MeshSettings() {
  std::vector<MeshSetting> cases;
  for (const std::string &name : MeshNames()) {
    for (int s = 0; s < static_cast<int>(std::size(kSettings)); ++s) cases.push_back({name, s});
  }
  return cases;
}
void PrintTo(const MeshSetting &c, std::ostream *os) { *os << c.mesh << " at " << kSettings[c.setting].name; }
std::string CaseName(const ::testing::TestParamInfo<MeshSetting> &info) {
  return info.param.mesh + "_" + kSettings[info.param.setting].name;
}
std::string MeshName(const ::testing::TestParamInfo<std::string> &info) { return info.param; }

// ---------------------------------------------------------------------------------------------------------
// The reference side alone: Draco's round trip and CornerTuples (these pass whatever the codec does).

class DracoReferenceTest : public ::testing::TestWithParam<MeshSetting> {};

// Every corner is counted once with every attribute; integer attributes come back exactly; float
// attributes quantized at b bits (not normals) take at most 2^b values per component.
TEST_P(DracoReferenceTest, CornerTuplesHoldEveryCornerAndAttribute) {
  const auto mesh = Make(GetParam().mesh);
  const AttributeBits &bits = kSettings[GetParam().setting].bits;
  const auto reference = DracoReference(*mesh, bits);
  ASSERT_NE(reference, nullptr);
  EXPECT_EQ(reference->num_faces(), mesh->num_faces());
  EXPECT_EQ(Signature(*reference), Signature(*mesh));
  EXPECT_EQ(reference->num_attributes(), mesh->num_attributes());
  size_t components = 0;
  for (const draco::PointAttribute *a : testdata::CanonicalAttributes(*mesh)) components += a->num_components();
  const Tuples tuples = testdata::CornerTuples(*reference);
  EXPECT_EQ(tuples.size(), 3 * static_cast<size_t>(reference->num_faces()));
  EXPECT_EQ(testdata::CornerTuples(*mesh).size(), 3 * static_cast<size_t>(mesh->num_faces()));
  for (const auto &t : tuples) ASSERT_EQ(t.size(), components);
  const auto in = testdata::CanonicalAttributes(*mesh), out = testdata::CanonicalAttributes(*reference);
  ASSERT_EQ(in.size(), out.size());
  for (size_t k = 0; k < in.size(); ++k) {
    SCOPED_TRACE(TypeName(in[k]->attribute_type()) + " " + std::to_string(k));
    const Tuples before = testdata::AttributeCornerValues(*mesh, *in[k]);
    const Tuples after = testdata::AttributeCornerValues(*reference, *out[k]);
    if (in[k]->data_type() != draco::DT_FLOAT32) {
      EXPECT_EQ(after, before);  // integers: exact
      continue;
    }
    // Octahedral normals are not a grid per component (and axis-aligned ones come back exactly).
    if (in[k]->attribute_type() == GA::NORMAL) continue;
    EXPECT_NE(after, before);  // quantized
    const int b = testdata::BitsForType(bits, in[k]->attribute_type());
    for (int c = 0; c < in[k]->num_components(); ++c) {
      std::set<double> values;
      for (const auto &v : after) values.insert(v[c]);
      EXPECT_LE(values.size(), size_t{1} << b) << "component " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Generated, DracoReferenceTest, ::testing::ValuesIn(MeshSettings()), CaseName);

class DracoReferenceMeshTest : public ::testing::TestWithParam<std::string> {};

// With no quantization set (bits 0), Draco codes the attributes' floats exactly.
TEST_P(DracoReferenceMeshTest, ZeroBitsKeepTheInputFloats) {
  const auto mesh = Make(GetParam());
  const auto reference = DracoReference(*mesh, LosslessBits());
  ASSERT_NE(reference, nullptr);
  EXPECT_EQ(Signature(*reference), Signature(*mesh));
  EXPECT_TRUE(SameTuples(testdata::CornerAttributeTuples(*reference), testdata::CornerAttributeTuples(*mesh), "Draco's",
                         "input"));
}

// Negative bits remove the type's attributes before Draco sees the mesh, and only those.
TEST_P(DracoReferenceMeshTest, NegativeBitsRemoveTheType) {
  const auto mesh = Make(GetParam());
  for (const GA::Type type : testdata::AttributeBitsTypes()) {
    if (type == GA::POSITION || mesh->NumNamedAttributes(type) == 0) continue;
    SCOPED_TRACE(TypeName(type));
    AttributeBits bits;
    if (type == GA::NORMAL) bits.normal = -1;
    if (type == GA::COLOR) bits.color = -1;
    if (type == GA::TEX_COORD) bits.tex_coord = -1;
    if (type == GA::GENERIC) bits.generic = -1;
    if (type == GA::TANGENT) bits.tangent = -1;
    if (type == GA::WEIGHTS) bits.weights = -1;
    const auto reference = DracoReference(*mesh, bits);
    ASSERT_NE(reference, nullptr);
    EXPECT_EQ(reference->NumNamedAttributes(type), 0);
    EXPECT_EQ(Signature(*reference), KeptSignature(*mesh, bits));
    EXPECT_EQ(testdata::CornerTuples(*reference).size(), 3 * static_cast<size_t>(mesh->num_faces()));
  }
}

INSTANTIATE_TEST_SUITE_P(Generated, DracoReferenceMeshTest, ::testing::ValuesIn(MeshNames()), MeshName);

// ---------------------------------------------------------------------------------------------------------
// The codec against the reference.

class AttributeCodecTest : public ::testing::TestWithParam<MeshSetting> {};

TEST_P(AttributeCodecTest, DecodesToDracoRoundTrip) {
  const auto mesh = Make(GetParam().mesh);
  ExpectMatchesDraco(*mesh, kSettings[GetParam().setting].bits);
}

INSTANTIATE_TEST_SUITE_P(Generated, AttributeCodecTest, ::testing::ValuesIn(MeshSettings()), CaseName);

class AttributeCodecMeshTest : public ::testing::TestWithParam<std::string> {};

// Bits 0: the floats are coded exactly, as Draco codes them with no quantization set.
TEST_P(AttributeCodecMeshTest, ZeroBitsAreLossless) {
  const auto mesh = Make(GetParam());
  ExpectMatchesDraco(*mesh, LosslessBits());
  Encoded encoded;
  ASSERT_TRUE(EncodeWith(*mesh, LosslessBits(), Progression::kAuto, &encoded));
  const auto decoded = DecodeOrNull(encoded.bytes);
  ASSERT_NE(decoded, nullptr);
  EXPECT_TRUE(SameTuples(testdata::CornerAttributeTuples(*decoded), testdata::CornerAttributeTuples(*mesh), "decoded",
                         "input"));
}

// Every level of a stream with all levels (DecodePrefix at each level's end, and SetMaxLevel) is a mesh
// with every attribute of the finest, a value on every corner, each value one of the finest level's
// values of that attribute; the finest equals Draco's round trip.
TEST_P(AttributeCodecMeshTest, EveryPrefixLevelKeepsEveryAttribute) {
  const auto mesh = Make(GetParam());
  const AttributeBits bits;
  ExpectMatchesDraco(*mesh, bits, Progression::kAllLevels);
  Encoded encoded;
  ASSERT_TRUE(EncodeWith(*mesh, bits, Progression::kAllLevels, &encoded));
  const std::vector<size_t> &ends = encoded.stats.level_end_bytes;
  ASSERT_GE(ends.size(), 3u) << "too few levels to test prefixes";
  const auto finest = DecodeOrNull(encoded.bytes);
  ASSERT_NE(finest, nullptr);
  EXPECT_EQ(Signature(*finest), Signature(*mesh));
  // The values of each attribute but the positions (which the contract leaves to the wavelets) at the
  // finest level's corners.
  const auto finest_attributes = testdata::CanonicalAttributes(*finest);
  std::vector<std::set<std::vector<double>>> finest_values;
  for (const draco::PointAttribute *a : finest_attributes) {
    const Tuples v = testdata::AttributeCornerValues(*finest, *a);
    finest_values.emplace_back(v.begin(), v.end());
  }
  for (size_t k = 0; k < ends.size(); ++k) {
    SCOPED_TRACE("level " + std::to_string(k) + " of " + std::to_string(ends.size()));
    Decoder decoder;
    auto prefix = decoder.DecodePrefix(encoded.bytes.data(), ends[k]);
    ASSERT_TRUE(prefix.ok()) << prefix.status().error_msg_string();
    EXPECT_EQ(decoder.last_info().level, static_cast<int>(k));
    const draco::Mesh &coarse = *prefix.value();
    if (k + 1 < ends.size()) {
      EXPECT_LT(coarse.num_faces(), finest->num_faces());
    }
    EXPECT_EQ(Signature(coarse), Signature(*finest));
    const auto attributes = testdata::CanonicalAttributes(coarse);
    for (size_t a = 0; a < attributes.size() && Signature(coarse) == Signature(*finest); ++a) {
      if (attributes[a]->attribute_type() == GA::POSITION) continue;
      SCOPED_TRACE(TypeName(attributes[a]->attribute_type()) + " " + std::to_string(a));
      size_t missing = 0, foreign = 0;
      for (draco::FaceIndex f(0); f < coarse.num_faces(); ++f) {
        for (int c = 0; c < 3; ++c) {
          const draco::PointIndex p = coarse.face(f)[c];
          const bool mapped = attributes[a]->is_mapping_identity() || p.value() < attributes[a]->indices_map_size();
          const auto value =
              mapped ? testdata::AttributeValue(*attributes[a], attributes[a]->mapped_index(p)) : std::vector<double>();
          if (value.empty()) {
            ++missing;
          } else if (finest_values[a].count(value) == 0) {
            ++foreign;
          }
        }
      }
      EXPECT_EQ(missing, 0u) << "corners without a value";
      EXPECT_EQ(foreign, 0u) << "corner values not among the finest level's";
    }
    // SetMaxLevel gives the same mesh as the prefix.
    if (k == 0 || k + 2 == ends.size()) {
      Decoder limited;
      limited.SetMaxLevel(static_cast<int>(k));
      auto level = limited.Decode(encoded.bytes.data(), encoded.bytes.size());
      ASSERT_TRUE(level.ok()) << level.status().error_msg_string();
      EXPECT_EQ(Signature(*level.value()), Signature(coarse));
      EXPECT_TRUE(SameTuples(testdata::CornerTuples(*level.value()), testdata::CornerTuples(coarse), "SetMaxLevel",
                             "DecodePrefix"));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Generated, AttributeCodecMeshTest, ::testing::ValuesIn(MeshNames()), MeshName);

// Negative bits drop every attribute of the type (EncodeStats::dropped_attributes names it) and keep the
// rest, which still equal Draco's round trip without the dropped ones.
TEST(AttributeCodecDropTest, NegativeBitsDropTheType) {
  struct Case {
    const char *mesh;
    AttributeBits bits;
  };
  std::vector<Case> cases;
  AttributeBits b;
  b.normal = -1;
  cases.push_back({"torus_skinned", b});
  b = AttributeBits(), b.tangent = -1, b.weights = -1;
  cases.push_back({"torus_skinned", b});
  b = AttributeBits(), b.tex_coord = -1;
  cases.push_back({"torus_skinned", b});
  cases.push_back({"sphere_two_uv_sets", b});  // both TEX_COORD attributes: positions only
  b = AttributeBits(), b.generic = -1;
  cases.push_back({"torus_generic", b});
  b = AttributeBits(), b.color = -1;
  cases.push_back({"blob_rgb_border", b});
  cases.push_back({"torus_rgba8", b});  // an integer attribute dropped
  b = AttributeBits(), b.normal = -1;
  cases.push_back({"cube_uv_islands", b});
  for (const Case &c : cases) {
    SCOPED_TRACE(c.mesh);
    const auto mesh = Make(c.mesh);
    ExpectMatchesDraco(*mesh, c.bits);
  }
}

// The three decoding calls give the same mesh; the encoder is deterministic with attributes.
TEST(AttributeCodecCallsTest, DecodeCallsAgreeAndEncodingIsDeterministic) {
  const auto mesh = testdata::SkinnedTorus();
  Encoded a, b;
  ASSERT_TRUE(EncodeWith(*mesh, AttributeBits(), Progression::kAuto, &a));
  ASSERT_TRUE(EncodeWith(*mesh, AttributeBits(), Progression::kAuto, &b));
  EXPECT_EQ(a.bytes, b.bytes);
  EXPECT_TRUE(a.stats.dropped_attributes.empty()) << TypeList(a.stats.dropped_attributes);
  Decoder decoder;
  auto whole = decoder.Decode(a.bytes.data(), a.bytes.size());
  ASSERT_TRUE(whole.ok()) << whole.status().error_msg_string();
  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char *>(a.bytes.data()), a.bytes.size());
  auto from_buffer = decoder.DecodeMeshFromBuffer(&in);
  ASSERT_TRUE(from_buffer.ok()) << from_buffer.status().error_msg_string();
  auto prefix = decoder.DecodePrefix(a.bytes.data(), a.bytes.size());
  ASSERT_TRUE(prefix.ok()) << prefix.status().error_msg_string();
  EXPECT_EQ(Signature(*whole.value()), Signature(*mesh));
  const Tuples tuples = testdata::CornerTuples(*whole.value());
  EXPECT_EQ(Signature(*from_buffer.value()), Signature(*whole.value()));
  EXPECT_EQ(Signature(*prefix.value()), Signature(*whole.value()));
  EXPECT_TRUE(SameTuples(testdata::CornerTuples(*from_buffer.value()), tuples, "DecodeMeshFromBuffer", "Decode"));
  EXPECT_TRUE(SameTuples(testdata::CornerTuples(*prefix.value()), tuples, "DecodePrefix", "Decode"));
}

// ---------------------------------------------------------------------------------------------------------
// Corpus meshes with attributes, at the defaults (positions 12), when ../shared/corpus is there.

// The corpus files (relative to the corpus) with attributes, and every glTF file of ../shared/corpus/gltf
// that draco::ReadMeshFromFile reads as one mesh (Triangle.gltf has positions only; DuplicateMeshes and
// SpheresScaledInstances are several meshes or instances, which Draco's reader joins into one mesh with a
// MATERIAL attribute). Left out: AnimatedMorphCube ("Morph targets are unsupported.") and
// SimpleSparseAccessor ("Sparse accessors are unsupported."), which Draco 1.5.5's glTF reader refuses.
constexpr const char *kAttributeCorpusMeshes[] = {
    "cube_att.obj",
    "spot.obj",
    "spider.obj",
    "featuretype.stl",
    "test_nm.obj",
    "fox.glb",
    "CesiumMilkTruck/CesiumMilkTruck.gltf",
    "beast.obj",
    "gltf/Box.glb",
    "gltf/Triangle/Triangle.gltf",
    "gltf/CesiumMan.glb",
    "gltf/SheenCloth.glb",
    "gltf/MultiUVTest/MultiUVTest.gltf",
    "gltf/VertexColorTest/VertexColorTest.gltf",
    "gltf/TwoSidedPlane/TwoSidedPlane.gltf",
    "gltf/DuplicateMeshes/duplicate_meshes.gltf",
    "gltf/SpheresScaledInstances/spheres_scaled_instances.gltf",
};

std::string CorpusTestName(const ::testing::TestParamInfo<const char *> &info) {
  std::string name = info.param;
  for (char &c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

std::unique_ptr<draco::Mesh> ReadCorpusMesh(const std::string &file) {
  auto mesh = ReadMeshFile(testdata::CorpusDir() + "/" + file);
  EXPECT_TRUE(mesh.ok()) << mesh.status().error_msg_string();
  return mesh.ok() ? std::move(mesh).value() : nullptr;
}

class AttributeCorpusTest : public ::testing::TestWithParam<const char *> {
 protected:
  void SetUp() override {
    if (!std::ifstream(testdata::CorpusDir() + "/" + GetParam()).good()) {
      GTEST_SKIP() << GetParam() << " not in the corpus";
    }
  }
};

// The reference side: Draco's round trip keeps every attribute and every corner of the faces it keeps.
TEST_P(AttributeCorpusTest, DracoRoundTripKeepsEveryAttribute) {
  const auto mesh = ReadCorpusMesh(GetParam());
  ASSERT_NE(mesh, nullptr);
  const auto reference = DracoReference(*mesh, AttributeBits());
  ASSERT_NE(reference, nullptr);
  EXPECT_EQ(Signature(*reference), Signature(*mesh));
  const Tuples tuples = testdata::CornerTuples(*reference);
  EXPECT_EQ(tuples.size(), 3 * static_cast<size_t>(reference->num_faces()));
  size_t components = 0;
  for (const draco::PointAttribute *a : testdata::CanonicalAttributes(*mesh)) components += a->num_components();
  for (const auto &t : tuples) ASSERT_EQ(t.size(), components);
}

TEST_P(AttributeCorpusTest, DecodesToDracoRoundTripAtDefaults) {
  const auto mesh = ReadCorpusMesh(GetParam());
  ASSERT_NE(mesh, nullptr);
  ExpectMatchesDraco(*mesh, AttributeBits());
}

INSTANTIATE_TEST_SUITE_P(Corpus, AttributeCorpusTest, ::testing::ValuesIn(kAttributeCorpusMeshes), CorpusTestName);

}  // namespace
}  // namespace draco_iwavelet

namespace draco_iwavelet {
namespace {

// testdata/golden/cube_uv_islands_qp12_v0.6.iwv: format 0.6's stream of the cube with six UV islands and
// flat normals (testdata::CubeWithUvIslands) at qp 12, the default attribute bits and every level (so
// that its levels carry attribute chunks), written when 0.6
// was frozen. It must keep decoding to Draco's round trip, every corner; and while the encoder's choices
// stay as they were, the encoder writes it byte for byte (rewrite it with IWAVELET_WRITE_GOLDEN set, and
// say why in the commit; a format change needs a new version and leaves this file as it is).
// A golden stream with attributes: the encoder of `format_minor` writes it byte for byte (rewritten with
// IWAVELET_WRITE_GOLDEN set only for a deliberate change of the encoder's choices), and it decodes to
// Draco's round trip, every attribute per corner.
void ExpectGoldenWithAttributes(const std::string &name, const draco::Mesh &mesh, int format_minor, size_t attributes) {
  const std::string path = std::string(IWAVELET_SOURCE_DIR) + "/testdata/golden/" + name;
  AttributeBits bits;
  bits.position = 12;
  Encoded encoded;
  ASSERT_TRUE(EncodeWith(mesh, bits, Progression::kAllLevels, &encoded, format_minor));
  if (std::getenv("IWAVELET_WRITE_GOLDEN") != nullptr) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char *>(encoded.bytes.data()),
               static_cast<std::streamsize>(encoded.bytes.size()));
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in.good()) << path;
  const std::vector<uint8_t> golden((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(golden.size(), 6u);
  EXPECT_EQ(golden[5], format_minor) << "format 0." << format_minor;
  auto info = Inspect(golden.data(), golden.size());
  ASSERT_TRUE(info.ok());
  EXPECT_GE(info.value().levels.size(), 3u);
  EXPECT_EQ(info.value().attributes.size(), attributes);
  const std::unique_ptr<draco::Mesh> decoded = DecodeOrNull(golden);
  ASSERT_NE(decoded, nullptr);
  const std::unique_ptr<draco::Mesh> reference = DracoReference(mesh, bits);
  ASSERT_NE(reference, nullptr);
  EXPECT_TRUE(SameTuples(testdata::CornerTuples(*decoded), testdata::CornerTuples(*reference)));
  EXPECT_EQ(encoded.bytes, golden);
}

TEST(AttributeGoldenTest, FrozenStreamWithAttributesKeepsDecoding) {
  // Format 0.6 (UV islands and flat normals), as its last encoder wrote it.
  ExpectGoldenWithAttributes("cube_uv_islands_qp12_v0.6.iwv", *testdata::CubeWithUvIslands(), 6, 2);
}

TEST(AttributeGoldenTest, TangentsFromTextureCoordinatesStream) {
  // Format 0.7: the skinned torus's tangents name its texture coordinates and normals (mode 3).
  ExpectGoldenWithAttributes("skinned_torus_qp12_v0.7.iwv", *testdata::SkinnedTorus(), 7, 5);
}

TEST(AttributeGoldenTest, GeometryModesStreamWithAttributes) {
  // Format 0.8: the same torus with a geometry mode per level.
  ExpectGoldenWithAttributes("skinned_torus_qp12_v0.8.iwv", *testdata::SkinnedTorus(), 8, 5);
}

TEST(AttributeGoldenTest, AngleContextsStreamWithAttributes) {
  // Format 0.9: the same torus with the split flags' angle classes.
  ExpectGoldenWithAttributes("skinned_torus_qp12_v0.9.iwv", *testdata::SkinnedTorus(), 9, 5);
}

}  // namespace
}  // namespace draco_iwavelet

namespace draco_iwavelet {
namespace {

// Faces turned round in the input (every third, and every other): the encoder orients them and the
// decoder turns them back with their corners' values, so every corner (positions and every attribute) is
// Draco's decode of the input's; seams, creases and islands included.
TEST(AttributeOrientationTest, FacesTurnedRoundKeepEveryCornersValues) {
  for (const std::string name : {"sphere_uv_seam", "sphere_flat_normals", "torus_skinned", "cube_uv_islands"}) {
    for (const uint32_t every : {3u, 2u}) {
      SCOPED_TRACE(name + ", every " + std::to_string(every) + " faces");
      std::unique_ptr<draco::Mesh> mesh = Make(name);
      for (uint32_t f = 0; f < mesh->num_faces(); f += every) {
        const draco::Mesh::Face t = mesh->face(draco::FaceIndex(f));
        mesh->SetFace(draco::FaceIndex(f), {t[0], t[2], t[1]});
      }
      ExpectMatchesDraco(*mesh, AttributeBits());
      Encoded encoded;
      ASSERT_TRUE(EncodeWith(*mesh, AttributeBits(), Progression::kAuto, &encoded));
      EXPECT_GT(encoded.stats.reversed_faces, 0u);
    }
  }
}

// From 24 bits on Draco's float quantizer gives 2^bits for the largest value; such streams decode, equal
// to Draco's round trip.
TEST(AttributeHighBitsTest, QuantizationUpTo30BitsMatchesDraco) {
  const std::unique_ptr<draco::Mesh> mesh = testdata::SphereWithUvSeam();
  for (const int bits : {24, 30}) {  // (Draco's own coder is slow on 30-bit values: about 1 s each)
    SCOPED_TRACE(bits);
    AttributeBits b;
    b.tex_coord = bits;
    ExpectMatchesDraco(*mesh, b);
  }
}

// The decoded mesh's attributes have distinct unique ids, the stream's own, even where the input gives an
// attribute besides the positions the id 0 (as Draco's glTF reader does).
TEST(AttributeUniqueIdTest, PositionsTakeAnIdNoAttributeHas) {
  const std::unique_ptr<draco::Mesh> mesh = testdata::SphereWithUvSeam();
  for (int32_t i = 0; i < mesh->num_attributes(); ++i) {
    // The positions last, the texture coordinates first in id order.
    mesh->attribute(i)->set_unique_id(mesh->attribute(i)->attribute_type() == GA::POSITION ? 7 : 0);
  }
  Encoded encoded;
  ASSERT_TRUE(EncodeWith(*mesh, AttributeBits(), Progression::kAuto, &encoded));
  const std::unique_ptr<draco::Mesh> decoded = DecodeOrNull(encoded.bytes);
  ASSERT_NE(decoded, nullptr);
  std::vector<uint32_t> ids;
  for (int32_t i = 0; i < decoded->num_attributes(); ++i) ids.push_back(decoded->attribute(i)->unique_id());
  std::sort(ids.begin(), ids.end());
  EXPECT_TRUE(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
  const draco::PointAttribute *uv = decoded->GetNamedAttribute(GA::TEX_COORD);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->unique_id(), 0u);
}

}  // namespace
}  // namespace draco_iwavelet

namespace draco_iwavelet {
namespace {

// With the update step (the tuning's lifting) the attributes are predicted from the lifted positions the
// decoder holds at each level; the decode still equals Draco's round trip, and so does every prefix's
// attribute count.
TEST(AttributeLiftingTest, TheUpdateStepKeepsTheAttributesExact) {
  for (const char *name : {"sphere_uv_seam", "cube_uv_islands", "torus_skinned"}) {
    SCOPED_TRACE(name);
    const std::unique_ptr<draco::Mesh> mesh = Make(name);
    AttributeBits bits;
    Encoder encoder;
    testdata::ApplyAttributeBits(&encoder, bits);
    encoder.SetProgression(Progression::kAllLevels);
    Encoder::Tuning tuning;
    tuning.lifting = true;
    encoder.SetTuning(tuning);
    draco::EncoderBuffer buffer;
    ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
    EXPECT_GE(encoder.last_stats().levels, 3u);
    const std::vector<uint8_t> bytes(buffer.data(), buffer.data() + buffer.size());
    const std::unique_ptr<draco::Mesh> decoded = DecodeOrNull(bytes);
    ASSERT_NE(decoded, nullptr);
    const std::unique_ptr<draco::Mesh> reference = DracoReference(*mesh, bits);
    ASSERT_NE(reference, nullptr);
    EXPECT_TRUE(SameTuples(testdata::CornerTuples(*decoded), testdata::CornerTuples(*reference)));
  }
}

}  // namespace
}  // namespace draco_iwavelet

namespace draco_iwavelet {
namespace {

size_t BytesOfType(const EncodeStats &stats, GA::Type type) {
  size_t bytes = 0;
  for (size_t i = 0; i < stats.attribute_types.size(); ++i) {
    if (stats.attribute_types[i] == type) bytes += stats.attribute_bytes[i];
  }
  return bytes;
}

// 0.7's tangents from the texture coordinates and normals (mode 3) against 0.6's from their parents'
// values alone: on a bumpy surface whose tangents are made from its faces (as MikkTSpace makes them, as
// glTF assets carry them) the direction of the texture over the wedge's faces is the better prediction;
// both streams decode to Draco's round trip.
TEST(AttributeTangentTest, TangentsFromTextureCoordinatesAreSmallerAndExact) {
  const std::unique_ptr<draco::Mesh> mesh = testdata::BumpyGridWithTangents();
  for (const int tangent_bits : {8, 12}) {
    SCOPED_TRACE(tangent_bits);
    AttributeBits bits;
    bits.position = 12;
    bits.tangent = tangent_bits;
    Encoded v06, v07;
    ASSERT_TRUE(EncodeWith(*mesh, bits, Progression::kAllLevels, &v06, 6));
    ASSERT_TRUE(EncodeWith(*mesh, bits, Progression::kAllLevels, &v07, 7));
    const size_t old_bytes = BytesOfType(v06.stats, GA::TANGENT), new_bytes = BytesOfType(v07.stats, GA::TANGENT);
    EXPECT_LT(new_bytes, old_bytes);
    const std::unique_ptr<draco::Mesh> reference = DracoReference(*mesh, bits);
    ASSERT_NE(reference, nullptr);
    for (const Encoded *e : {&v06, &v07}) {
      const std::unique_ptr<draco::Mesh> decoded = DecodeOrNull(e->bytes);
      ASSERT_NE(decoded, nullptr);
      EXPECT_TRUE(SameTuples(testdata::CornerTuples(*decoded), testdata::CornerTuples(*reference)));
    }
    std::printf("tangent bits %d: 0.6 %zu bytes, 0.7 %zu bytes\n", tangent_bits, old_bytes, new_bytes);
  }
}

// A tangent's references are checked by the header's reader (a reference to itself or to a later
// attribute, to an attribute of the wrong kind: corrupt), and a chunk in mode 3 without them is refused.
TEST(AttributeTangentTest, BadReferencesAndModeThreeWithoutThemFail) {
  const std::unique_ptr<draco::Mesh> mesh = testdata::SkinnedTorus();
  Encoder encoder;
  encoder.SetChecksums(false);  // so that the chunk itself, not a checksum, refuses the changed header
  draco::EncoderBuffer buffer;
  ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
  const std::vector<uint8_t> bytes(buffer.data(), buffer.data() + buffer.size());
  StreamLayout layout;
  StreamError error;
  ASSERT_TRUE(ReadLayout(bytes.data(), bytes.size(), &layout, &error).ok());
  const std::vector<AttributeDescriptor> &list = layout.header.attributes;
  size_t tangent = list.size(), normal = list.size();
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i].type == GA::TANGENT) tangent = i;
    if (list[i].type == GA::NORMAL) normal = i;
  }
  ASSERT_LT(tangent, list.size());
  ASSERT_LT(normal, list.size());
  ASSERT_NE(list[tangent].uv_reference, 0);
  EXPECT_LT(list[tangent].uv_reference - 1u, tangent) << "the texture coordinates come first";
  EXPECT_EQ(list[tangent].normal_reference, normal + 1);
  const auto with = [&](uint8_t uv, uint8_t n) {
    StreamHeader header = layout.header;
    header.attributes[tangent].uv_reference = uv;
    header.attributes[tangent].normal_reference = n;
    ByteWriter w;
    WriteHeader(header, &w);
    w.PutBytes(bytes.data() + layout.header_bytes, bytes.size() - layout.header_bytes);
    return w.data();
  };
  const auto header_error = [&](const std::vector<uint8_t> &b) {
    ByteReader in(b.data(), b.size());
    StreamHeader h;
    StreamError kind = StreamError::kNone;
    const draco::Status status = ReadHeader(&in, &h, &kind);
    return status.ok() ? std::string() : status.error_msg_string();
  };
  const uint8_t self = static_cast<uint8_t>(tangent + 1), to_normal = static_cast<uint8_t>(normal + 1);
  EXPECT_NE(header_error(with(self, to_normal)).find("later attribute"), std::string::npos);
  EXPECT_NE(header_error(with(200, to_normal)).find("later attribute"), std::string::npos);
  EXPECT_NE(header_error(with(to_normal, to_normal)).find("texture coordinates"), std::string::npos);
  EXPECT_NE(header_error(with(list[tangent].uv_reference, list[tangent].uv_reference)).find("normals"),
            std::string::npos);
  // The stream as written decodes; without its references its mode-3 chunks are refused as corrupt.
  Decoder decoder;
  EXPECT_TRUE(decoder.Decode(bytes.data(), bytes.size()).ok());
  const std::vector<uint8_t> without = with(0, 0);
  EXPECT_TRUE(header_error(without).empty());
  auto decoded = decoder.Decode(without.data(), without.size());
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoder.last_info().error, StreamError::kCorrupt) << decoded.status().error_msg_string();
}

}  // namespace
}  // namespace draco_iwavelet
