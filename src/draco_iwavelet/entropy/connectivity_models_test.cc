#include "draco_iwavelet/entropy/connectivity_models.h"

#include <vector>

#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {
using connectivity_internal::DiagonalClass;
using connectivity_internal::SplitContext;

int DiagonalOf(const IntPosition &v0, const IntPosition &v1, const IntPosition &v2, int k) {
  const std::vector<IntPosition> v = {v0, v1, v2};
  const CornerTable m = CornerTable::Create(3, {{VertexIndex(0), VertexIndex(1), VertexIndex(2)}}).value();
  return DiagonalClass(m, v, 0, k);
}

TEST(ConnectivityModelsTest, DiagonalClassNamesTheShorterDiagonal) {
  // e_0 = v0-v1 unsplit; w = the midpoint of v1-v2, u that of v2-v0. An equilateral face: both diagonals
  // alike.
  EXPECT_EQ(DiagonalOf({0, 0, 0}, {1000, 0, 0}, {500, 866, 0}, 0), 1);
  // v2 far out to the right: v0-w is the longer diagonal (2 v0 - v1 - v2 = (-4000, -2000) against
  // 2 v1 - v2 - v0 = (-1000, -2000)); far out to the left, the shorter.
  EXPECT_EQ(DiagonalOf({0, 0, 0}, {1000, 0, 0}, {3000, 2000, 0}, 0), 2);
  EXPECT_EQ(DiagonalOf({0, 0, 0}, {1000, 0, 0}, {-2000, 2000, 0}, 0), 0);
  // Squared lengths 1.3 and 1.6 to 1 about the 3/2 bound: v2 = (x, 1000) gives
  // |2 v0 - v1 - v2|^2 = (1000 + x)^2 + 10^6 against |2 v1 - v2 - v0|^2 = (2000 - x)^2 + 10^6.
  EXPECT_EQ(DiagonalOf({0, 0, 0}, {1000, 0, 0}, {300, 1000, 0}, 0), 1);  // 2.69e6 / 3.89e6: 1.45
  EXPECT_EQ(DiagonalOf({0, 0, 0}, {1000, 0, 0}, {250, 1000, 0}, 0), 0);  // 2.56e6 / 4.06e6: 1.59
  // The same face with its corners rotated: the class follows the unsplit edge.
  EXPECT_EQ(DiagonalOf({1000, 0, 0}, {3000, 2000, 0}, {0, 0, 0}, 2), 2);
  // Hostile values: defined, no overflow.
  const int c = DiagonalOf({INT32_MIN, INT32_MAX, INT32_MIN}, {INT32_MAX, INT32_MIN, INT32_MAX}, {0, 0, 0}, 1);
  EXPECT_GE(c, 0);
  EXPECT_LE(c, 2);
}

TEST(ConnectivityModelsTest, SplitContextCountsKnownSplitAndUnsplitNeighbours) {
  // Two faces on the edge 0-1: face 0 (0, 1, 2), face 1 (1, 0, 3). Edge i of a face is opposite its
  // corner i + 2; the shared edge is edge 0 of face 0 (opposite corner 2).
  const CornerTable m = CornerTable::Create(4, {{VertexIndex(0), VertexIndex(1), VertexIndex(2)},
                                                {VertexIndex(1), VertexIndex(0), VertexIndex(3)}})
                            .value();
  SplitContext context(m);
  const CornerIndex shared(2);
  EXPECT_EQ(context.SplitNeighbours(0, 0, shared), 0);
  EXPECT_EQ(context.UnsplitNeighbours(0, 0, shared), 0);
  context.Record(0, 1, CornerIndex(0), true);   // edge 1-2 of face 0, split
  context.Record(0, 2, CornerIndex(1), false);  // edge 2-0 of face 0, not split
  context.Record(1, 1, CornerIndex(3), false);  // edge 0-3 of face 1, not split
  EXPECT_EQ(context.SplitNeighbours(0, 0, shared), 1);
  EXPECT_EQ(context.UnsplitNeighbours(0, 0, shared), 2);
  // Seen from the other face the same edge has the same neighbours.
  EXPECT_EQ(context.SplitNeighbours(1, 0, m.Opposite(shared)), 1);
  EXPECT_EQ(context.UnsplitNeighbours(1, 0, m.Opposite(shared)), 2);
}

TEST(ConnectivityModelsTest, EdgeListsFollowTheCanonicalOrder) {
  // The flag loops run over CanonicalEdgeCorners' lists; streams are defined by ForEachEdge's and
  // ForEachInteriorEdge's order. An open irregular mesh (boundary edges, neighbours before and after).
  const IndexedMesh mesh = testdata::SubdivideRandomly(testdata::IcosphereWithHole(1), 2, 0.6, 0.5, 5);
  const CornerTable m = CornerTable::Create(static_cast<uint32_t>(mesh.positions.size()), mesh.faces).value();
  std::vector<CornerIndex> every, interior, listed;
  ForEachEdge(m, [&](uint32_t f, int i, CornerIndex c) {
    EXPECT_EQ(c.value() / 3, f);
    EXPECT_EQ(EdgeOppositeCorner(c), i);
    every.push_back(c);
  });
  ForEachInteriorEdge(m, [&](uint32_t, int, CornerIndex c) { interior.push_back(c); });
  ASSERT_LT(interior.size(), every.size()) << "the mesh has a boundary";
  CanonicalEdgeCorners(m, true, &listed);
  EXPECT_EQ(listed, every);
  CanonicalEdgeCorners(m, false, &listed);
  EXPECT_EQ(listed, interior);
  FormatFeatures features;
  for (const bool boundary : {true, false}) {
    features.split_boundary_edges = boundary;
    std::vector<CornerIndex> visited;
    connectivity_internal::ForEachSplitFlagEdge(features, m, [&](uint32_t f, int i, CornerIndex c) {
      EXPECT_EQ(c, CornerIndex(3 * f + (i + 2) % 3));
      visited.push_back(c);
    });
    EXPECT_EQ(visited, boundary ? every : interior);
  }
}

}  // namespace
}  // namespace draco_iwavelet
