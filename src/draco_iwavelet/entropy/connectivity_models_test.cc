#include "draco_iwavelet/entropy/connectivity_models.h"

#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {
using connectivity_internal::AngleClass;
using connectivity_internal::AngleMode;
using connectivity_internal::AngleModeOf;
using connectivity_internal::DiagonalClass;
using connectivity_internal::EdgeClasses;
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

// The angle class of the edge a = (0, 0, 0) to b = (1000, 0, 0) with x above it and y below it.
int AngleOf(const IntPosition &x, const IntPosition &y) { return AngleClass({0, 0, 0}, {1000, 0, 0}, x, &y); }
// The same edge on a boundary, with x alone.
int BoundaryAngleOf(const IntPosition &x) { return AngleClass({0, 0, 0}, {1000, 0, 0}, x, nullptr); }

TEST(ConnectivityModelsTest, AngleClassByTheAnglesOppositeTheEdge) {
  // About equilateral faces: at a height of 866 (a hair under sqrt(3) / 2 of the edge) the angle opposite
  // is just above 60 degrees, at 867 just below; both below 60 make class 0, one above class 1.
  const IntPosition up50{500, 1072, 0}, down50{500, -1072, 0};
  EXPECT_EQ(AngleOf({500, 867, 0}, IntPosition{500, -867, 0}), 0);
  EXPECT_EQ(AngleOf({500, 866, 0}, IntPosition{500, -867, 0}), 1);
  EXPECT_EQ(AngleOf(up50, down50), 0);
  // Right angles on both sides (x, y on the circle over the edge): 180 exactly, class 2; just inside the
  // circle on one side, above 180; just outside on both, below.
  EXPECT_EQ(AngleOf({500, 500, 0}, IntPosition{500, -500, 0}), 2);
  EXPECT_EQ(AngleOf({500, 499, 0}, IntPosition{500, -500, 0}), 2);
  EXPECT_EQ(AngleOf({500, 501, 0}, IntPosition{500, -501, 0}), 1);
  // An obtuse angle (120) against an acute one: 120 + 50 < 180, 120 + 70 > 180.
  EXPECT_EQ(AngleOf({500, 289, 0}, down50), 1);
  EXPECT_EQ(AngleOf({500, 289, 0}, IntPosition{500, -714, 0}), 2);
  // Out of the plane: the angles are the faces' own, not their projections. Both faces folded up by 90
  // degrees about the edge keep their angles.
  EXPECT_EQ(AngleOf({500, 0, 867}, IntPosition{500, 0, -867}), 0);
  EXPECT_EQ(AngleOf({500, 0, 500}, IntPosition{500, 0, -499}), 2);
  // A boundary edge: its one angle, against 0 degrees.
  EXPECT_EQ(BoundaryAngleOf(up50), 0);
  EXPECT_EQ(BoundaryAngleOf({500, 100, 0}), 1);
  // Degenerate faces (x on the edge, or on an end): class 2.
  EXPECT_EQ(AngleOf({300, 0, 0}, down50), 2);
  EXPECT_EQ(AngleOf({0, 0, 0}, down50), 2);
  // Symmetric in the two faces.
  EXPECT_EQ(AngleClass({1000, 0, 0}, {0, 0, 0}, down50, &up50), AngleOf(up50, down50));
}

TEST(ConnectivityModelsTest, AngleClassFromTheLengthsEqualsTheVectors) {
  // EdgeClasses takes the angle terms from the squared lengths where the level's values allow it: the
  // same classes as AngleClass, on random edges of every shape, and on values at the bound of that mode.
  std::mt19937 random(7);
  for (const int range : {8, 1000, 1 << 14}) {
    std::uniform_int_distribution<int32_t> value(-range, range - 1);
    std::vector<IntPosition> v(4);
    for (int trial = 0; trial < 20000; ++trial) {
      for (IntPosition &p : v) p = {value(random), value(random), value(random)};
      ASSERT_EQ(AngleModeOf(true, v, 4), AngleMode::kFromLengths);
      for (const bool interior : {true, false}) {
        const IntPosition *y = interior ? &v[3] : nullptr;
        int length_class, angle_class;
        EdgeClasses(v[0], v[1], v[2], y, AngleMode::kFromLengths, &length_class, &angle_class);
        ASSERT_EQ(angle_class, AngleClass(v[0], v[1], v[2], y)) << range << " " << trial;
        int length_only, none;
        EdgeClasses(v[0], v[1], v[2], y, AngleMode::kOff, &length_only, &none);
        EXPECT_EQ(length_only, length_class);
        EXPECT_EQ(none, 0);
      }
    }
  }
  EXPECT_EQ(AngleModeOf(true, {{0, 0, 1 << 14}}, 1), AngleMode::kFromVectors);
  EXPECT_EQ(AngleModeOf(true, {{-(1 << 14) - 1, 0, 0}}, 1), AngleMode::kFromVectors);
  EXPECT_EQ(AngleModeOf(false, {{0, 0, 0}}, 1), AngleMode::kOff);
}

TEST(ConnectivityModelsTest, AngleClassOfHostileValuesIsDefined) {
  // Values a stream may carry anywhere in 32 bits: the vectors are shifted down before any product, and
  // the classes stay those of the shape (the same edge scaled up by 2^18 and moved out keeps its class).
  const int s = 1 << 18, z = INT32_MAX - 2;
  const IntPosition a{-500 * s, 0, z}, b{500 * s, 0, z}, down50{0, -1072 * s, z}, down35{0, -714 * s, z};
  EXPECT_EQ(AngleClass(a, b, {0, 1072 * s, z}, &down50), 0);
  EXPECT_EQ(AngleClass(a, b, {0, 289 * s, z}, &down35), 2);  // 120 + 70 degrees
  const IntPosition corner{INT32_MIN, INT32_MIN, INT32_MAX};
  const int c = AngleClass({INT32_MIN, INT32_MAX, INT32_MIN}, {INT32_MAX, INT32_MIN, INT32_MAX}, {0, 0, 0}, &corner);
  EXPECT_GE(c, 0);
  EXPECT_LE(c, 2);
}

}  // namespace
}  // namespace draco_iwavelet
