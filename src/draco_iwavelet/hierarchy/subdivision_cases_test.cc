#include "draco_iwavelet/hierarchy/subdivision_cases.h"

#include <algorithm>
#include <map>
#include <set>

#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

Face F(uint32_t a, uint32_t b, uint32_t c) { return {VertexIndex(a), VertexIndex(b), VertexIndex(c)}; }

// A planar coarse triangle 0, 1, 2 with midpoints 3, 4, 5 of its edges e0, e1, e2.
const double kX[6] = {0, 4, 1, 2, 2.5, 0.5};
const double kY[6] = {0, 0, 3, 0, 1.5, 1.5};
double Area(const Face &t) {
  const uint32_t a = t[0].value(), b = t[1].value(), c = t[2].value();
  return 0.5 * ((kX[b] - kX[a]) * (kY[c] - kY[a]) - (kX[c] - kX[a]) * (kY[b] - kY[a]));
}

TEST(SubdivisionCasesTest, CodesMasksAndDiagonalsAreInverse) {
  std::set<std::pair<int, int>> seen;
  for (uint8_t code = 0; code < kNumSubdivisionCases; ++code) {
    const uint8_t mask = SplitMask(code);
    EXPECT_EQ(CaseCode(mask, Diagonal(code)), code);
    seen.insert({mask, Diagonal(code)});
    const int splits = (mask & 1) + (mask >> 1 & 1) + (mask >> 2 & 1);
    EXPECT_EQ(NumFineFaces(code), 1 + splits);
  }
  EXPECT_EQ(seen.size(), 11u);  // the 11 cases of figure 3 are all distinct
}

TEST(SubdivisionCasesTest, EveryCaseTilesTheFaceWithItsOrientation) {
  const Face corner = F(0, 1, 2), mid = F(3, 4, 5);
  for (uint8_t code = 0; code < kNumSubdivisionCases; ++code) {
    std::array<Face, 4> fine;
    const int n = FineFaces(code, corner, mid, &fine);
    ASSERT_EQ(n, NumFineFaces(code));
    double area = 0;
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (int k = 0; k < n; ++k) {
      const double a = Area(fine[k]);
      EXPECT_GT(a, 0) << "case " << int(code) << " face " << k << " is flipped or degenerate";
      area += a;
      for (int i = 0; i < 3; ++i) ++directed[{fine[k][i].value(), fine[k][(i + 1) % 3].value()}];
    }
    EXPECT_DOUBLE_EQ(area, Area(corner)) << "case " << int(code);
    // Inside the face every fine edge appears in both directions, on the coarse boundary once.
    const uint8_t mask = SplitMask(code);
    for (const auto &[edge, count] : directed) {
      EXPECT_EQ(count, 1);
      const bool reversed = directed.count({edge.second, edge.first}) > 0;
      auto on_line = [&](uint32_t a, uint32_t b) {
        return Area(F(a, b, edge.first)) == 0 && Area(F(a, b, edge.second)) == 0;
      };
      const bool on_boundary = on_line(0, 1) || on_line(1, 2) || on_line(2, 0);
      EXPECT_NE(reversed, on_boundary) << "case " << int(code);
    }
    // Split edges use their midpoint, unsplit ones do not.
    for (int i = 0; i < 3; ++i) {
      const bool uses_mid = directed.count({corner[i].value(), mid[i].value()}) > 0;
      EXPECT_EQ(uses_mid, (mask >> i & 1) != 0) << "case " << int(code) << " edge " << i;
    }
  }
}

TEST(SubdivisionCasesTest, RotatingTheFrameGivesTheSameFineFaces) {
  const Face corner = F(0, 1, 2), mid = F(3, 4, 5);
  for (uint8_t code = 0; code < kNumSubdivisionCases; ++code) {
    std::array<Face, 4> fine;
    const int n = FineFaces(code, corner, mid, &fine);
    for (int r = 0; r < 3; ++r) {
      const Face rc = {corner[r], corner[(r + 1) % 3], corner[(r + 2) % 3]};
      const Face rm = {mid[r], mid[(r + 1) % 3], mid[(r + 2) % 3]};
      std::array<Face, 4> rotated;
      ASSERT_EQ(FineFaces(RotateCase(code, r), rc, rm, &rotated), n);
      EXPECT_TRUE(SameOrientedTriangles({fine.begin(), fine.begin() + n}, {rotated.begin(), rotated.begin() + n}))
          << "case " << int(code) << " rotation " << r;
    }
  }
}

TEST(ForwardSubdivisionTest, UniformSubdivisionOfTheIcosahedron) {
  const IndexedMesh ico = testdata::Icosahedron();
  auto coarse = CornerTable::Create(12, ico.faces);
  auto sub = Subdivide(coarse.value(), std::vector<uint8_t>(20, 10));
  ASSERT_TRUE(sub.ok()) << sub.status().error_msg_string();
  EXPECT_EQ(sub.value().mesh.num_faces(), 80u);
  EXPECT_EQ(sub.value().mesh.num_vertices(), 42u);
  EXPECT_EQ(sub.value().parents.size(), 30u);
  EXPECT_TRUE(sub.value().mesh.Validate().ok());
  // Each new vertex is adjacent to both its parents, and shared by the two faces of its edge.
  for (size_t k = 0; k < 30; ++k) {
    const VertexIndex v(static_cast<uint32_t>(12 + k));
    EXPECT_TRUE(sub.value().mesh.HasEdge(v, sub.value().parents[k][0]));
    EXPECT_TRUE(sub.value().mesh.HasEdge(v, sub.value().parents[k][1]));
    EXPECT_EQ(sub.value().mesh.Valence(v), 6);
  }
}

TEST(ForwardSubdivisionTest, MixedCasesGiveAValidMesh) {
  // Split one edge of the icosahedron: the two faces on it become 2:1.
  const IndexedMesh ico = testdata::Icosahedron();
  auto coarse = CornerTable::Create(12, ico.faces).value();
  std::vector<uint8_t> codes(20, 0);
  codes[0] = 1;  // e0 of face 0
  const CornerIndex o = coarse.Opposite(CornerIndex(2));
  codes[o.value() / 3] = static_cast<uint8_t>(1 + (o.value() % 3 + 1) % 3);
  auto sub = Subdivide(coarse, codes);
  ASSERT_TRUE(sub.ok()) << sub.status().error_msg_string();
  EXPECT_EQ(sub.value().mesh.num_faces(), 22u);
  EXPECT_EQ(sub.value().mesh.Valence(VertexIndex(12)), 4);
  EXPECT_TRUE(sub.value().mesh.Validate().ok());
}

TEST(ForwardSubdivisionTest, TableEqualsTheOneBuiltFromItsFaces) {
  // Subdivide derives the fine opposites from the coarse table; CornerTable::Create searches for them.
  // With a hole, boundary edges are split too.
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  for (const size_t cut : {size_t{0}, size_t{4}}) {
    const std::vector<Face> faces(m.faces.begin() + cut, m.faces.end());
    const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), faces).value();
    for (uint32_t seed = 1; seed <= 10; ++seed) {
      const std::vector<uint8_t> codes = testdata::RandomSubdivisionCodes(coarse, 0.5, cut ? 0.5 : 0.0, seed);
      const SubdivisionResult sub = Subdivide(coarse, codes).value();
      ASSERT_TRUE(sub.mesh.Validate().ok()) << sub.mesh.Validate().error_msg_string();
      // Every new vertex splits its parents' edge; on a boundary it is a boundary vertex of 2 to 3 faces.
      for (size_t k = 0; k < sub.parents.size(); ++k) {
        const VertexIndex v(coarse.num_vertices() + static_cast<uint32_t>(k));
        const CornerIndex c = coarse.FindHalfEdge(sub.parents[k][0], sub.parents[k][1]);
        ASSERT_NE(c, kInvalidCornerIndex);
        const bool boundary = coarse.Opposite(Previous(c)) == kInvalidCornerIndex;
        EXPECT_EQ(sub.mesh.IsBoundaryVertex(v), boundary);
      }
      const CornerTable searched = CornerTable::Create(sub.mesh.num_vertices(), sub.mesh.Faces()).value();
      for (uint32_t c = 0; c < searched.num_corners(); ++c) {
        ASSERT_EQ(sub.mesh.Opposite(CornerIndex(c)), searched.Opposite(CornerIndex(c))) << "corner " << c;
      }
      for (uint32_t v = 0; v < searched.num_vertices(); ++v) {
        EXPECT_EQ(sub.mesh.IsBoundaryVertex(VertexIndex(v)), searched.IsBoundaryVertex(VertexIndex(v)));
        EXPECT_EQ(sub.mesh.Valence(VertexIndex(v)), searched.Valence(VertexIndex(v)));
      }
    }
  }
}

TEST(ForwardSubdivisionTest, RejectsInconsistentCodes) {
  const IndexedMesh ico = testdata::Icosahedron();
  auto coarse = CornerTable::Create(12, ico.faces).value();
  EXPECT_FALSE(Subdivide(coarse, std::vector<uint8_t>(19, 0)).ok());
  std::vector<uint8_t> codes(20, 0);
  codes[3] = 11;
  EXPECT_FALSE(Subdivide(coarse, codes).ok());
  codes[3] = 1;  // split on one side only
  auto one_sided = Subdivide(coarse, codes);
  ASSERT_FALSE(one_sided.ok());
  EXPECT_NE(one_sided.status().error_msg_string().find("one side"), std::string::npos);
}

// Every face splits exactly the edges whose other face comes later, which split none of them: each edge
// counts once where a consistent code counts it twice, so twice as many new vertices as the arrays are
// sized for would be made (a hostile stream's case codes). The subdivision fails and writes nowhere else
// (under the sanitizers of tools/fuzz.sh, and in ctest by its result).
TEST(ForwardSubdivisionTest, RejectsEveryEdgeSplitOnOneSide) {
  const IndexedMesh sphere = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(sphere.positions.size()), sphere.faces).value();
  std::vector<uint8_t> codes(coarse.num_faces());
  for (uint32_t f = 0; f < coarse.num_faces(); ++f) {
    uint8_t mask = 0;
    for (int i = 0; i < 3; ++i) {
      const CornerIndex o = coarse.Opposite(CornerIndex(3 * f + (i + 2) % 3));
      if (o.value() / 3 > f) mask = static_cast<uint8_t>(mask | 1u << i);
    }
    codes[f] = CaseCode(mask, 0);
  }
  SubdivisionResult result;
  const draco::Status status = Subdivide(coarse, codes, &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error_msg_string().find("one side only"), std::string::npos) << status.error_msg_string();
}

}  // namespace
}  // namespace draco_iwavelet
