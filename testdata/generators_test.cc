#include "testdata/generators.h"

#include <map>
#include <set>
#include <utility>

#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/hierarchy/subdivision_cases.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "gtest/gtest.h"

namespace draco_iwavelet {
namespace testdata {
namespace {

// Euler characteristic V - E + F of a closed mesh (E = 3F / 2), counting only vertices with faces.
int EulerCharacteristic(const IndexedMesh &m) {
  std::set<uint32_t> used;
  for (const Face &t : m.faces) {
    for (const VertexIndex &v : t) used.insert(v.value());
  }
  return static_cast<int>(used.size()) - static_cast<int>(3 * m.faces.size() / 2) + static_cast<int>(m.faces.size());
}

void ExpectClosedValid(const IndexedMesh &m) {
  auto t = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces);
  ASSERT_TRUE(t.ok()) << t.status().error_msg_string();
  ASSERT_TRUE(t.value().Validate().ok()) << t.value().Validate().error_msg_string();
  for (uint32_t v = 0; v < t.value().num_vertices(); ++v) {
    EXPECT_FALSE(t.value().IsBoundaryVertex(VertexIndex(v))) << "vertex " << v;
  }
}

TEST(GeneratorsTest, IcosahedronHasTwelveVerticesOfValenceFive) {
  const IndexedMesh m = Icosahedron();
  EXPECT_EQ(m.positions.size(), 12u);
  EXPECT_EQ(m.faces.size(), 20u);
  ExpectClosedValid(m);
  auto t = CornerTable::Create(12, m.faces);
  for (uint32_t v = 0; v < 12; ++v) EXPECT_EQ(t.value().Valence(VertexIndex(v)), 5);
}

TEST(GeneratorsTest, UniformSubdivisionCounts) {
  for (int k = 1; k <= 3; ++k) {
    const IndexedMesh m = SubdivideUniformly(Icosahedron(), k, true);
    EXPECT_EQ(m.faces.size(), 20u << (2 * k));
    EXPECT_EQ(m.positions.size(), 10u * (1u << (2 * k)) + 2);
    EXPECT_EQ(EulerCharacteristic(m), 2);
    ExpectClosedValid(m);
  }
}

TEST(GeneratorsTest, TorusIsRegularGenusOne) {
  const IndexedMesh m = Torus(12, 8, 1.0f, 0.3f);
  EXPECT_EQ(m.positions.size(), 96u);
  EXPECT_EQ(m.faces.size(), 192u);
  EXPECT_EQ(EulerCharacteristic(m), 0);
  ExpectClosedValid(m);
  auto t = CornerTable::Create(96, m.faces);
  for (uint32_t v = 0; v < 96; ++v) EXPECT_EQ(t.value().Valence(VertexIndex(v)), 6);
}

TEST(GeneratorsTest, DoubleConeHasTwoApexesOfValenceN) {
  const IndexedMesh m = DoubleCone(100);
  ASSERT_EQ(m.positions.size(), 102u);
  EXPECT_EQ(m.faces.size(), 200u);
  EXPECT_EQ(EulerCharacteristic(m), 2);
  ExpectClosedValid(m);
  const auto table = CornerTable::Create(102, m.faces);
  ASSERT_TRUE(table.ok());
  std::map<int, int> vertices_of_valence;
  for (uint32_t v = 0; v < 102; ++v) ++vertices_of_valence[table.value().Valence(VertexIndex(v))];
  EXPECT_EQ(vertices_of_valence, (std::map<int, int>{{4, 100}, {100, 2}}));
}

TEST(GeneratorsTest, MarchingTetrahedraSurfacesAreClosedWithTheirGenus) {
  const IndexedMesh blob = Blob(24);
  EXPECT_GT(blob.faces.size(), 1000u);
  EXPECT_EQ(EulerCharacteristic(blob), 2);
  ExpectClosedValid(blob);
  const IndexedMesh genus3 = GenusSurface(3, 48);
  EXPECT_EQ(EulerCharacteristic(genus3), 2 - 2 * 3);
  ExpectClosedValid(genus3);
}

// Also at resolutions where grid values lie next to zero (an even grid puts the gyroid's zero at a grid
// point): faces are oriented by the grid, not by the nearly collinear interpolated vertices, which
// flipped faces of these four.
TEST(GeneratorsTest, MarchingTetrahedraSurfacesAreClosedAtAnyResolution) {
  for (const int cells : {24, 40, 60}) {
    SCOPED_TRACE(cells);
    ExpectClosedValid(GyroidBall(cells, 2.0f));
  }
  const IndexedMesh genus2 = GenusSurface(2, 40);
  EXPECT_EQ(EulerCharacteristic(genus2), 2 - 2 * 2);
  ExpectClosedValid(genus2);
}

TEST(GeneratorsTest, RandomSubdivisionCodesAreConsistentAndDeterministic) {
  const IndexedMesh m = SubdivideUniformly(Icosahedron(), 2, true);
  const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  const std::vector<uint8_t> codes = RandomSubdivisionCodes(coarse, 0.5, 7);
  EXPECT_EQ(codes, RandomSubdivisionCodes(coarse, 0.5, 7));
  EXPECT_NE(codes, RandomSubdivisionCodes(coarse, 0.5, 8));
  auto sub = Subdivide(coarse, codes);
  ASSERT_TRUE(sub.ok()) << sub.status().error_msg_string();
  size_t fine_faces = 0, splits = 0;
  for (const uint8_t code : codes) {
    fine_faces += NumFineFaces(code);
    splits += NumFineFaces(code) - 1;
  }
  EXPECT_EQ(sub.value().mesh.num_faces(), fine_faces);
  EXPECT_EQ(sub.value().parents.size(), splits / 2);  // each split edge counted from both faces
  EXPECT_GT(splits, 0u);
  EXPECT_LT(splits, 3 * codes.size());
  // No boundary split probability: the same codes as without; with one, boundary edges split too.
  EXPECT_EQ(codes, RandomSubdivisionCodes(coarse, 0.5, 0.0, 7));
  const std::vector<Face> open(m.faces.begin() + 4, m.faces.end());  // one coarse face out
  const CornerTable cut = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), open).value();
  const std::vector<uint8_t> open_codes = RandomSubdivisionCodes(cut, 0.5, 1.0, 7);
  size_t boundary_edges = 0, split_boundary_edges = 0;
  for (uint32_t c = 0; c < cut.num_corners(); ++c) {
    if (cut.Opposite(CornerIndex(c)) != kInvalidCornerIndex) continue;
    ++boundary_edges;
    split_boundary_edges += SplitMask(open_codes[c / 3]) >> ((c % 3 + 1) % 3) & 1u;
  }
  EXPECT_GT(boundary_edges, 0u);
  EXPECT_EQ(split_boundary_edges, boundary_edges);
  EXPECT_TRUE(Subdivide(cut, open_codes).ok());
}

TEST(GeneratorsTest, OpenSurfacesHaveOneBoundaryLoop) {
  for (const IndexedMesh &m : {IcosphereWithHole(2), Grid(4), SubdivideRandomly(Grid(3), 2, 0.6, 0.6, 5)}) {
    auto t = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces);
    ASSERT_TRUE(t.ok()) << t.status().error_msg_string();
    EXPECT_TRUE(t.value().Validate().ok());
    // A disc: V - E + F = 1 with E = (3 F + B) / 2, B the boundary edges.
    int boundary = 0;
    for (uint32_t c = 0; c < t.value().num_corners(); ++c)
      boundary += t.value().Opposite(CornerIndex(c)) == kInvalidCornerIndex;
    const int f = static_cast<int>(m.faces.size());
    EXPECT_EQ(static_cast<int>(m.positions.size()) - (3 * f + boundary) / 2 + f, 1);
  }
  EXPECT_EQ(IcosphereWithHole(2).faces.size(), 19u * 16);
  EXPECT_EQ(Grid(4).faces.size(), 32u);
}

}  // namespace
}  // namespace testdata
}  // namespace draco_iwavelet
