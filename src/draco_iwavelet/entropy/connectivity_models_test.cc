#include "draco_iwavelet/entropy/connectivity_models.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace draco_iwavelet {
namespace {
using connectivity_internal::Angle;
using connectivity_internal::AngleAt;
using connectivity_internal::AngleClass;
using connectivity_internal::DiagonalClass;
using connectivity_internal::FloorSqrt;
using connectivity_internal::SplitContext;

// Two triangles on the edge a-b (vertices 0 and 1), apexes x (2) and y (3); the edge is opposite corner
// 2 of face 0.
int ClassOfEdge(const IntPosition &x, const IntPosition &y, bool boundary = false) {
  const std::vector<IntPosition> v = {{0, 0, 0}, {1000, 0, 0}, x, y};
  std::vector<Face> faces = {{VertexIndex(0), VertexIndex(1), VertexIndex(2)}};
  if (!boundary) faces.push_back({VertexIndex(1), VertexIndex(0), VertexIndex(3)});
  const CornerTable m = CornerTable::Create(4, faces).value();
  return AngleClass(m, v, CornerIndex(2));
}

TEST(ConnectivityModelsTest, AngleClassesOfTheAnglesOppositeAnEdge) {
  // The apex over the edge's midpoint at height h sees it under 2 atan(500 / h).
  // 45 + 45 degrees: h = 500 / tan(22.5 degrees) = 1207.
  EXPECT_EQ(ClassOfEdge({500, 1207, 0}, {500, -1207, 0}), 0);
  // 120 + 120 degrees add up past 180: h = 500 / tan(60 degrees) = 289.
  EXPECT_EQ(ClassOfEdge({500, 289, 0}, {500, -289, 0}), 2);
  // Apexes on the circle over the edge: 90 + 90, exactly 180 degrees (not locally Delaunay), in the
  // plane and folded.
  EXPECT_EQ(ClassOfEdge({500, 500, 0}, {500, -500, 0}), 2);
  EXPECT_EQ(ClassOfEdge({500, 500, 0}, {500, 0, 500}), 2);
  // 70 + 70 degrees: between 120 and 180. Apex height 500 / tan(35 degrees) = 714.
  EXPECT_EQ(ClassOfEdge({500, 714, 0}, {500, -714, 0}), 1);
  // 50 + 50 degrees: apex height 500 / tan(25 degrees) = 1072.
  EXPECT_EQ(ClassOfEdge({500, 1072, 0}, {500, -1072, 0}), 0);
  // Out of the plane (a folded pair) the angles are the same.
  EXPECT_EQ(ClassOfEdge({500, 714, 0}, {500, 0, 714}), 1);
  // A boundary edge: its one angle. 130 degrees: apex height 500 / tan(65 degrees) = 233.
  EXPECT_EQ(ClassOfEdge({500, 233, 0}, {0, 0, 0}, true), 1);
  EXPECT_EQ(ClassOfEdge({500, 500, 0}, {0, 0, 0}, true), 0);
  // A degenerate face (its apex on the edge) counts as 180 degrees or more.
  EXPECT_EQ(ClassOfEdge({500, 0, 0}, {500, -500, 0}), 2);
}

TEST(ConnectivityModelsTest, AngleClassIsDefinedOnExtremeAndHostileValues) {
  // Values anywhere in 32 bits (a hostile stream's): reduced to 14 bits first, no overflow (UBSan).
  const IntPosition lo = {INT32_MIN, INT32_MIN, INT32_MIN}, hi = {INT32_MAX, INT32_MAX, INT32_MAX};
  const Angle angle = AngleAt(lo, hi, {INT32_MAX, INT32_MIN, INT32_MAX});
  EXPECT_GT(angle.norm, 0);
  EXPECT_GE(angle.sine, 0);
  const int c = ClassOfEdge(hi, lo);
  EXPECT_GE(c, 0);
  EXPECT_LE(c, 2);
}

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

TEST(ConnectivityModelsTest, FloorSqrtIsExact) {
  for (const uint64_t r :
       {uint64_t{0}, uint64_t{1}, uint64_t{2}, uint64_t{3037000499}, (uint64_t{1} << 31) - 1, uint64_t{1} << 31}) {
    const uint64_t square = r * r;
    EXPECT_EQ(FloorSqrt(square), r);
    if (square > 0) {
      EXPECT_EQ(FloorSqrt(square - 1), r - 1);
    }
    EXPECT_EQ(FloorSqrt(square + 1), r + (r == 0 ? 1 : 0));
  }
  EXPECT_EQ(FloorSqrt(uint64_t{1} << 62), uint64_t{1} << 31);
  EXPECT_EQ(FloorSqrt((uint64_t{1} << 62) - 1), (uint64_t{1} << 31) - 1);
}

}  // namespace
}  // namespace draco_iwavelet
