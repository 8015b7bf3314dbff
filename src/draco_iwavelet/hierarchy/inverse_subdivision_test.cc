#include "draco_iwavelet/hierarchy/inverse_subdivision.h"


#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

// The icosahedron with face 0 subdivided by `code`; each neighbour across a split edge becomes 2:1.
CornerTable IcosahedronWithCase(uint8_t code) {
  const IndexedMesh ico = testdata::Icosahedron();
  const CornerTable coarse = CornerTable::Create(12, ico.faces).value();
  std::vector<uint8_t> codes(20, 0);
  codes[0] = code;
  for (int i = 0; i < 3; ++i) {
    if (!(SplitMask(code) >> i & 1)) continue;
    const CornerIndex o = coarse.Opposite(CornerIndex((i + 2) % 3));
    codes[o.value() / 3] = static_cast<uint8_t>(1 + (o.value() % 3 + 1) % 3);
  }
  return Subdivide(coarse, codes).value().mesh;
}

// Builds one level, checks it rebuilds `fine` exactly, and returns it.
Hierarchy OneLevel(const CornerTable &fine, bool allow_swaps) {
  HierarchyOptions options;
  options.max_levels = 1;
  options.level.allow_swaps = allow_swaps;
  Hierarchy h = BuildHierarchy(fine, options);
  bool exact = false;
  const draco::Status s = RebuildLevels(h, [&](const RebuiltLevel &level) {
    EXPECT_TRUE(level.mesh.Validate().ok()) << level.mesh.Validate().error_msg_string();
    if (level.level != static_cast<int>(h.levels.size())) return;
    exact = SameOrientedTriangles(InputFaces(level), fine.Faces());
  });
  EXPECT_TRUE(s.ok()) << s.error_msg_string();
  EXPECT_TRUE(exact);
  return h;
}

TEST(InverseSubdivisionTest, EveryCaseOnTheIcosahedronIsInverted) {
  for (uint8_t code = 1; code < kNumSubdivisionCases; ++code) {
    SCOPED_TRACE("case " + std::to_string(code));
    const CornerTable fine = IcosahedronWithCase(code);
    const Hierarchy h = OneLevel(fine, /*allow_swaps=*/false);
    ASSERT_EQ(h.levels.size(), 1u);
    // At least as coarse as the icosahedron it came from, and every fine face in exactly one patch.
    EXPECT_LE(h.levels[0].faces.size(), 20u);
    uint32_t fine_faces = 0;
    for (const CoarseFace &cf : h.levels[0].faces) fine_faces += NumFineFaces(cf.code);
    EXPECT_EQ(fine_faces, fine.num_faces());
  }
}

TEST(InverseSubdivisionTest, RandomIrregularSubdivisionsAreInvertedWithEveryMerge) {
  // Random consistent subdivisions of a subdivided icosahedron: random split edges, random diagonals.
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);
  const CornerTable coarse = CornerTable::Create(42, m.faces).value();
  std::array<int, 5> merges{};
  for (uint32_t trial = 0; trial < 40; ++trial) {
    const std::vector<uint8_t> codes = testdata::RandomSubdivisionCodes(coarse, 2.0 / 3.0, 12345 + trial);
    auto sub = Subdivide(coarse, codes);
    ASSERT_TRUE(sub.ok()) << sub.status().error_msg_string();
    const Hierarchy h = OneLevel(sub.value().mesh, true);
    ASSERT_EQ(h.levels.size(), 1u);
    // The known answer has 80 faces (r near 3); the greedy must reach r >= 1.6.
    const uint32_t fine_faces = sub.value().mesh.num_faces();
    EXPECT_LE(h.levels[0].faces.size() * 8, fine_faces * 5) << "trial " << trial << ", " << fine_faces << " fine faces";
    for (const CoarseFace &cf : h.levels[0].faces) ++merges[NumFineFaces(cf.code)];
  }
  for (int size = 1; size <= 4; ++size) EXPECT_GT(merges[size], 0) << size << ":1 merges never used";
}

TEST(InverseSubdivisionTest, UniformSubdivisionComesBackAsFourToOne) {
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  const CornerTable fine = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  const Hierarchy h = OneLevel(fine, true);
  ASSERT_EQ(h.levels[0].faces.size(), 80u);
  for (const CoarseFace &cf : h.levels[0].faces) EXPECT_EQ(cf.code, 10);
  EXPECT_TRUE(h.levels[0].swaps.empty());
}

TEST(InverseSubdivisionTest, SwapsAreRecordedAndNeededForTheRebuild) {
  const IndexedMesh m = testdata::GenusSurface(3, 40);
  const CornerTable fine = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  Hierarchy h = OneLevel(fine, true);
  ASSERT_FALSE(h.levels[0].swaps.empty());
  // Dropping the swaps must break the rebuild: they carry information.
  h.levels[0].swaps.pop_back();
  bool exact = true;
  draco::Status s = RebuildLevels(h, [&](const RebuiltLevel &level) {
    if (level.level != 1) return;
    exact = SameOrientedTriangles(InputFaces(level), fine.Faces());
  });
  EXPECT_TRUE(s.ok());
  EXPECT_FALSE(exact);
}

TEST(InverseSubdivisionTest, SwapsMergeMoreThanNoSwaps) {
  const IndexedMesh m = testdata::Blob(32);
  const CornerTable fine = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  const Hierarchy with = OneLevel(fine, true);
  const Hierarchy without = OneLevel(fine, false);
  EXPECT_TRUE(without.levels.empty() || without.levels[0].swaps.empty());
  const size_t without_faces = without.levels.empty() ? fine.num_faces() : without.levels[0].faces.size();
  EXPECT_LT(with.levels[0].faces.size(), without_faces);
}

TEST(InverseSubdivisionTest, BoundaryVerticesStayAndTheRestMerges) {
  // A 4:1-subdivided open strip: boundary edges are never split, interior vertices may go.
  const IndexedMesh ico = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  std::vector<Face> open(ico.faces.begin() + 10, ico.faces.end());  // cut a hole
  std::vector<VertexIndex> origin;
  auto t = CornerTable::Create(static_cast<uint32_t>(ico.positions.size()), open, &origin);
  ASSERT_TRUE(t.ok()) << t.status().error_msg_string();
  const Hierarchy h = OneLevel(t.value(), true);
  ASSERT_EQ(h.levels.size(), 1u);
  EXPECT_LT(h.levels[0].faces.size(), open.size());
  // Every boundary edge of the input is an edge of the coarse mesh, unsplit, in the same direction.
  const CornerTable coarse = CornerTable::Create(t.value().num_vertices(), h.base_faces).value();
  int boundary_edges = 0;
  for (uint32_t c = 0; c < t.value().num_corners(); ++c) {
    const CornerIndex ci(c);
    if (t.value().Opposite(ci) != kInvalidCornerIndex) continue;
    ++boundary_edges;
    const VertexIndex a = t.value().Vertex(Next(ci)), b = t.value().Vertex(Previous(ci));
    EXPECT_NE(coarse.FindHalfEdge(a, b), kInvalidCornerIndex) << "boundary edge " << a << "-" << b;
    EXPECT_TRUE(coarse.IsBoundaryVertex(a));
  }
  EXPECT_GT(boundary_edges, 0);
}

}  // namespace
}  // namespace draco_iwavelet
