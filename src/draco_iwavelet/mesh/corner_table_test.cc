#include "draco_iwavelet/mesh/corner_table.h"

#include <utility>

#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

Face F(uint32_t a, uint32_t b, uint32_t c) { return {VertexIndex(a), VertexIndex(b), VertexIndex(c)}; }

TEST(CornerTableTest, OppositesAndFansOfAnIcosahedron) {
  const IndexedMesh m = testdata::Icosahedron();
  auto t_or = CornerTable::Create(12, m.faces);
  ASSERT_TRUE(t_or.ok());
  const CornerTable &t = t_or.value();
  EXPECT_EQ(t.num_faces(), 20u);
  EXPECT_EQ(t.num_corners(), 60u);
  ASSERT_TRUE(t.Validate().ok());
  for (uint32_t c = 0; c < 60; ++c) {
    const CornerIndex ci(c);
    const CornerIndex o = t.Opposite(ci);
    ASSERT_NE(o, kInvalidCornerIndex);
    EXPECT_EQ(t.Opposite(o), ci);
    // The shared edge is reversed in the neighbour.
    EXPECT_EQ(t.Vertex(Next(ci)), t.Vertex(Previous(o)));
    EXPECT_EQ(t.Vertex(Previous(ci)), t.Vertex(Next(o)));
  }
  for (uint32_t v = 0; v < 12; ++v) {
    EXPECT_EQ(t.Valence(VertexIndex(v)), 5);
    EXPECT_FALSE(t.IsBoundaryVertex(VertexIndex(v)));
    int neighbours = 0;
    t.ForEachNeighbor(VertexIndex(v), [&](VertexIndex n) {
      ++neighbours;
      EXPECT_TRUE(t.HasEdge(VertexIndex(v), n));
    });
    EXPECT_EQ(neighbours, 5);
  }
  // Swinging counter-clockwise: the next face holds v -> Previous vertex.
  const CornerIndex c(0);
  const CornerIndex ccw = t.SwingCcw(c);
  EXPECT_EQ(t.Vertex(ccw), t.Vertex(c));
  EXPECT_EQ(t.Vertex(Next(ccw)), t.Vertex(Previous(c)));
  EXPECT_EQ(t.SwingCw(ccw), c);
}

TEST(CornerTableTest, BoundaryFan) {
  // A fan of three triangles around vertex 0, open between 1 and 4.
  auto t_or = CornerTable::Create(5, {F(0, 1, 2), F(0, 2, 3), F(0, 3, 4)});
  ASSERT_TRUE(t_or.ok());
  const CornerTable &t = t_or.value();
  ASSERT_TRUE(t.Validate().ok()) << t.Validate().error_msg_string();
  EXPECT_TRUE(t.IsBoundaryVertex(VertexIndex(0)));
  EXPECT_EQ(t.Valence(VertexIndex(0)), 4);
  EXPECT_EQ(t.Valence(VertexIndex(1)), 2);
  EXPECT_EQ(t.Valence(VertexIndex(2)), 3);
  int n = 0;
  t.ForEachNeighbor(VertexIndex(0), [&](VertexIndex) { ++n; });
  EXPECT_EQ(n, 4);
  EXPECT_EQ(t.Vertex(t.VertexCorner(VertexIndex(0))), VertexIndex(0));
  EXPECT_EQ(t.SwingCw(t.VertexCorner(VertexIndex(0))), kInvalidCornerIndex);
}

TEST(CornerTableTest, IsolatedVerticesAreAllowed) {
  auto t = CornerTable::Create(6, {F(0, 1, 2)});
  ASSERT_TRUE(t.ok());
  EXPECT_TRUE(t.value().IsIsolated(VertexIndex(5)));
  EXPECT_EQ(t.value().Valence(VertexIndex(5)), 0);
  EXPECT_TRUE(t.value().Validate().ok());
}

TEST(CornerTableTest, RefusesBadInputWithAReason) {
  auto out_of_range = CornerTable::Create(3, {F(0, 1, 3)});
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_NE(out_of_range.status().error_msg_string().find("face 0"), std::string::npos);
  EXPECT_FALSE(CornerTable::Create(3, {F(0, 1, 1)}).ok());
  // The same directed edge twice: inconsistent orientation.
  auto flipped = CornerTable::Create(4, {F(0, 1, 2), F(0, 1, 3)});
  ASSERT_FALSE(flipped.ok());
  EXPECT_NE(flipped.status().error_msg_string().find("same direction"), std::string::npos);
  // Three faces on one edge.
  auto three = CornerTable::Create(5, {F(0, 1, 2), F(1, 0, 3), F(1, 0, 4)});
  EXPECT_FALSE(three.ok());
}

TEST(CornerTableTest, SplitsNonManifoldVerticesAsDraco) {
  // Two triangles touching only at vertex 0: a bow tie.
  const std::vector<Face> faces = {F(0, 1, 2), F(0, 3, 4)};
  EXPECT_FALSE(CornerTable::Create(5, faces).ok());
  std::vector<VertexIndex> origin;
  auto t = CornerTable::Create(5, faces, &origin);
  ASSERT_TRUE(t.ok()) << t.status().error_msg_string();
  ASSERT_EQ(origin.size(), 1u);
  EXPECT_EQ(origin[0], VertexIndex(0));
  EXPECT_EQ(t.value().num_vertices(), 6u);
  EXPECT_TRUE(t.value().Validate().ok());
  EXPECT_EQ(t.value().FaceVertices(FaceIndex(1))[0], VertexIndex(5));
}

TEST(CornerTableTest, SwapChangesValencesAndSwapsBack) {
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);
  auto t_or = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces);
  CornerTable t = t_or.value();
  const CornerIndex c(7);
  const VertexIndex a = t.Vertex(c), b = t.Vertex(Next(c)), x = t.Vertex(Previous(c));
  const VertexIndex d = t.Vertex(t.Opposite(c));
  const int va = t.Valence(a), vb = t.Valence(b), vx = t.Valence(x), vd = t.Valence(d);
  ASSERT_TRUE(t.CanSwap(c));
  ASSERT_TRUE(t.SwapKeepsValence(c));
  t.Swap(c);
  ASSERT_TRUE(t.Validate().ok()) << t.Validate().error_msg_string();
  EXPECT_TRUE(t.HasEdge(a, d));
  EXPECT_FALSE(t.HasEdge(b, x));
  EXPECT_EQ(t.Valence(a), va + 1);
  EXPECT_EQ(t.Valence(d), vd + 1);
  EXPECT_EQ(t.Valence(b), vb - 1);
  EXPECT_EQ(t.Valence(x), vx - 1);
  // The new edge a-d cannot be swapped onto an existing edge, and swapping it again restores the mesh.
  const CornerIndex back = Previous(t.FindHalfEdge(a, d));
  ASSERT_TRUE(t.CanSwap(back));
  t.Swap(back);
  ASSERT_TRUE(t.Validate().ok());
  EXPECT_TRUE(SameOrientedTriangles(t.Faces(), m.faces));
}

TEST(CornerTableTest, UnswapRestoresEveryFaceExactly) {
  // On a closed mesh and next to a boundary (an icosphere with a hole).
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);
  for (const size_t cut : {size_t{0}, size_t{4}}) {  // 4: the faces of one coarse face, a clean hole
    const std::vector<Face> faces(m.faces.begin() + cut, m.faces.end());
    auto created = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), faces);
    ASSERT_TRUE(created.ok()) << created.status().error_msg_string();
    const CornerTable original = created.value();
    int swapped = 0;
    for (uint32_t c = 0; c < original.num_corners(); ++c) {
      CornerTable t = original;
      if (!t.CanSwap(CornerIndex(c))) continue;
      t.Swap(CornerIndex(c));
      ASSERT_TRUE(t.Validate().ok()) << t.Validate().error_msg_string();
      t.Unswap(CornerIndex(c));
      ASSERT_TRUE(t.Validate().ok()) << t.Validate().error_msg_string();
      for (uint32_t f = 0; f < t.num_faces(); ++f) {
        ASSERT_EQ(t.FaceVertices(FaceIndex(f)), original.FaceVertices(FaceIndex(f))) << "corner " << c;
      }
      for (uint32_t k = 0; k < t.num_corners(); ++k) {
        ASSERT_EQ(t.Opposite(CornerIndex(k)), original.Opposite(CornerIndex(k)));
      }
      ++swapped;
    }
    EXPECT_GT(swapped, 100);
  }
}

TEST(CornerTableTest, CannotSwapIntoAnExistingEdgeOrOnABoundary) {
  // In a tetrahedron the swapped edge always exists already.
  auto tet = CornerTable::Create(4, {F(0, 1, 2), F(0, 2, 3), F(0, 3, 1), F(1, 3, 2)});
  ASSERT_TRUE(tet.ok());
  for (uint32_t c = 0; c < 12; ++c) EXPECT_FALSE(tet.value().CanSwap(CornerIndex(c)));
  auto open = CornerTable::Create(3, {F(0, 1, 2)});
  EXPECT_FALSE(open.value().CanSwap(CornerIndex(0)));
}

// Every array of two tables, through the public accessors.
void ExpectSameTable(const CornerTable &a, const CornerTable &b) {
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  ASSERT_EQ(a.num_corners(), b.num_corners());
  for (uint32_t c = 0; c < a.num_corners(); ++c) {
    ASSERT_EQ(a.Vertex(CornerIndex(c)), b.Vertex(CornerIndex(c))) << "corner " << c;
    ASSERT_EQ(a.Opposite(CornerIndex(c)), b.Opposite(CornerIndex(c))) << "corner " << c;
  }
  for (uint32_t v = 0; v < a.num_vertices(); ++v) {
    ASSERT_EQ(a.VertexCorner(VertexIndex(v)), b.VertexCorner(VertexIndex(v))) << "vertex " << v;
  }
}

TEST(CornerTableTest, ParallelCreateAndValidateEqualTheOneThreadOnes) {
  // A large mesh of many components (the gyroid ball) and a grid beside it (a boundary), above
  // kParallelFaces: the same table on 1, 2 and 3 threads; corrupted copies fail with the same message.
  const IndexedMesh gyroid = testdata::GyroidBall(70, 2.0f), grid = testdata::Grid(40);
  std::vector<Face> faces = gyroid.faces;
  const uint32_t offset = static_cast<uint32_t>(gyroid.positions.size());
  for (Face f : grid.faces) {
    for (VertexIndex &v : f) v = VertexIndex(v.value() + offset);
    faces.push_back(f);
  }
  // And a tetrahedron first and another last: no edge of theirs can be swapped (the other diagonal is an
  // edge already), which the broken tables below use.
  const uint32_t tetrahedra = offset + static_cast<uint32_t>(grid.positions.size());
  const auto tetrahedron = [](uint32_t v) {
    const auto f = [v](uint32_t a, uint32_t b, uint32_t c) {
      return Face{VertexIndex(v + a), VertexIndex(v + b), VertexIndex(v + c)};
    };
    return std::vector<Face>{f(0, 1, 2), f(0, 3, 1), f(0, 2, 3), f(1, 3, 2)};
  };
  const std::vector<Face> first_tetrahedron = tetrahedron(tetrahedra), last_tetrahedron = tetrahedron(tetrahedra + 4);
  faces.insert(faces.begin(), first_tetrahedron.begin(), first_tetrahedron.end());
  faces.insert(faces.end(), last_tetrahedron.begin(), last_tetrahedron.end());
  ASSERT_GE(faces.size(), CornerTable::kParallelFaces);
  const uint32_t nv = tetrahedra + 8;
  auto one_or = CornerTable::Create(nv, faces);
  ASSERT_TRUE(one_or.ok()) << one_or.status().error_msg_string();
  const CornerTable &one = one_or.value();
  ASSERT_TRUE(one.Validate().ok());
  ASSERT_TRUE(one.IsBoundaryVertex(VertexIndex(offset)));
  for (const int threads : {2, 3}) {
    auto many = CornerTable::Create(nv, faces, threads);
    ASSERT_TRUE(many.ok()) << many.status().error_msg_string();
    ExpectSameTable(one, many.value());
    EXPECT_TRUE(many.value().Validate(threads).ok());
  }
  // Late and early faces out of range or repeating a vertex, a directed edge used twice (a face
  // flipped), a non-manifold vertex (a face that shares only a vertex with the rest); split instead,
  // that vertex gives a valid table.
  const uint32_t last = static_cast<uint32_t>(faces.size() - 1);
  std::vector<std::vector<Face>> bad(5, faces);
  bad[0][last][1] = VertexIndex(nv);
  bad[1][last / 2][2] = bad[1][last / 2][0];
  bad[2][last][0] = VertexIndex(nv + 7);
  bad[2][3][1] = bad[2][3][2];  // the first problem, whatever comes later
  std::swap(bad[3][last / 3][0], bad[3][last / 3][1]);
  bad[4].push_back({faces[last][0], VertexIndex(nv), VertexIndex(nv + 1)});
  for (size_t k = 0; k < bad.size(); ++k) {
    const uint32_t n = nv + (k == 4 ? 2 : 0);
    const auto expected = CornerTable::Create(n, bad[k]);
    ASSERT_FALSE(expected.ok()) << "case " << k;
    for (const int threads : {2, 3}) {
      const auto got = CornerTable::Create(n, bad[k], threads);
      ASSERT_FALSE(got.ok()) << "case " << k;
      EXPECT_EQ(got.status().error_msg_string(), expected.status().error_msg_string()) << "case " << k;
    }
  }
  // Tables broken after Create by a swap no table may take (in a tetrahedron, one that makes an edge
  // twice), early and late in the table: Validate on several threads names the same problem.
  for (const CornerIndex &c : {CornerIndex(0), CornerIndex(one.num_corners() - 1)}) {
    ASSERT_FALSE(one.CanSwap(c));
    CornerTable broken = one;
    broken.Swap(c);
    const draco::Status expected = broken.Validate();
    ASSERT_FALSE(expected.ok()) << "swap at corner " << c.value();
    for (const int threads : {2, 3}) {
      const draco::Status got = broken.Validate(threads);
      ASSERT_FALSE(got.ok()) << "swap at corner " << c.value();
      EXPECT_EQ(got.error_msg_string(), expected.error_msg_string()) << "swap at corner " << c.value();
    }
  }
  std::vector<Face> pinched = faces;
  pinched.push_back({faces[last][0], VertexIndex(nv), VertexIndex(nv + 1)});
  std::vector<VertexIndex> split;
  auto with_split = CornerTable::Create(nv + 2, pinched, &split);
  ASSERT_TRUE(with_split.ok());
  ASSERT_EQ(split.size(), 1u);  // the pinched vertex, split
  EXPECT_TRUE(with_split.value().Validate(3).ok());
}

}  // namespace
}  // namespace draco_iwavelet
