#include "draco_iwavelet/metrics/surface_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

constexpr double kTolerance = 1e-9;  // relative to the meshes' size, which is about 1 in these tests

Face MakeFace(uint32_t a, uint32_t b, uint32_t c) { return {VertexIndex(a), VertexIndex(b), VertexIndex(c)}; }

// The square [0, size]^2 at height z as a grid of cells x cells squares, each cut along one diagonal.
IndexedMesh Grid(int cells, float size, float z) {
  IndexedMesh m;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) m.positions.push_back({size * i / cells, size * j / cells, z});
  }
  const auto at = [cells](int i, int j) { return static_cast<uint32_t>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      m.faces.push_back(MakeFace(at(i, j), at(i + 1, j), at(i + 1, j + 1)));
      m.faces.push_back(MakeFace(at(i, j), at(i + 1, j + 1), at(i, j + 1)));
    }
  }
  return m;
}

IndexedMesh Translated(IndexedMesh m, float dx) {
  for (Position &p : m.positions) p[0] += dx;
  return m;
}

// Adds the triangle (p, q, r) over new vertices.
void AddTriangle(IndexedMesh *m, const Position &p, const Position &q, const Position &r) {
  const uint32_t first = static_cast<uint32_t>(m->positions.size());
  m->positions.insert(m->positions.end(), {p, q, r});
  m->faces.push_back(MakeFace(first, first + 1, first + 2));
}

using Vec = std::array<double, 3>;
Vec ToVec(const Position &p) { return {p[0], p[1], p[2]}; }
Vec Sub(const Vec &a, const Vec &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double Dot(const Vec &a, const Vec &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec Cross(const Vec &a, const Vec &b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec Combine(double s, const Vec &a, double t, const Vec &b, double u, const Vec &c) {
  return {s * a[0] + t * b[0] + u * c[0], s * a[1] + t * b[1] + u * c[1], s * a[2] + t * b[2] + u * c[2]};
}
double TriangleArea(const Vec &a, const Vec &b, const Vec &c) {
  const Vec n = Cross(Sub(b, a), Sub(c, a));
  return 0.5 * std::sqrt(Dot(n, n));
}

// The squared distance from p to triangle (a, b, c) by its Voronoi regions (C. Ericson, Real-Time Collision
// Detection, 2005, section 5.1.5), written independently of CGAL.
double SquaredDistanceToTriangle(const Vec &p, const Vec &a, const Vec &b, const Vec &c) {
  const Vec ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  const auto squared_to = [&p](const Vec &q) { return Dot(Sub(p, q), Sub(p, q)); };
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return squared_to(a);
  const Vec bp = Sub(p, b);
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return squared_to(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return squared_to(Combine(1 - v, a, v, b, 0, c));
  }
  const Vec cp = Sub(p, c);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return squared_to(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return squared_to(Combine(1 - w, a, 0, b, w, c));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return squared_to(Combine(0, a, 1 - w, b, w, c));
  }
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return squared_to(Combine(1 - v - w, a, v, b, w, c));
}

// The slow reference: the samples of the header's contract, re-derived, each against every triangle of `to`.
OneSidedDistance BruteForce(const IndexedMesh &from, const IndexedMesh &to, int n) {
  const auto distance_to = [&to](const Vec &p) {
    double best = std::numeric_limits<double>::infinity();
    for (const Face &f : to.faces) {
      best = std::min(best,
                      SquaredDistanceToTriangle(p, ToVec(to.positions[f[0].value()]), ToVec(to.positions[f[1].value()]),
                                                ToVec(to.positions[f[2].value()])));
    }
    return std::sqrt(best);
  };
  OneSidedDistance r;
  std::vector<bool> used(from.positions.size(), false);
  for (const Face &f : from.faces) {
    for (const VertexIndex &v : f) used[v.value()] = true;
  }
  for (size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    r.max = std::max(r.max, distance_to(ToVec(from.positions[v])));
    ++r.num_samples;
  }
  double sum = 0, sum_squared = 0;
  for (const Face &f : from.faces) {
    const Vec a = ToVec(from.positions[f[0].value()]), b = ToVec(from.positions[f[1].value()]),
              c = ToVec(from.positions[f[2].value()]);
    const double weight = TriangleArea(a, b, c) / (n * n);
    r.area += TriangleArea(a, b, c);
    // Centroid of the small triangle with corners (i, j), (i + 1, j), (i, j + 1) in steps of 1 / n, and of
    // the flipped one with corners (i + 1, j), (i, j + 1), (i + 1, j + 1).
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        for (const double offset : {1.0 / 3, 2.0 / 3}) {
          if (offset > 0.5 && i + j > n - 2) continue;
          const double s = (i + offset) / n, t = (j + offset) / n;
          const double d = distance_to(Combine(s, a, t, b, 1 - s - t, c));
          r.max = std::max(r.max, d);
          sum += weight * d;
          sum_squared += weight * d * d;
          ++r.num_samples;
        }
      }
    }
  }
  r.mean = sum / r.area;
  r.rms = std::sqrt(sum_squared / r.area);
  return r;
}

SurfaceDistance Compute(const IndexedMesh &a, const IndexedMesh &b,
                        int n = SurfaceDistanceOptions().face_subdivisions) {
  SurfaceDistanceOptions options;
  options.face_subdivisions = n;
  auto d = ComputeSurfaceDistance(a, b, options);
  EXPECT_TRUE(d.ok()) << d.status().error_msg_string();
  return d.ok() ? d.value() : SurfaceDistance();
}

void ExpectAllEqual(const OneSidedDistance &d, double value) {
  EXPECT_NEAR(d.max, value, kTolerance);
  EXPECT_NEAR(d.mean, value, kTolerance);
  EXPECT_NEAR(d.rms, value, kTolerance);
}

TEST(SurfaceDistanceTest, MeshAgainstItselfIsZero) {
  const IndexedMesh sphere = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  for (const IndexedMesh &m : {sphere, Grid(5, 1.0f, 0.25f), testdata::Blob(12)}) {
    for (const int n : {1, 2, 5}) {
      const SurfaceDistance d = Compute(m, m, n);
      ExpectAllEqual(d.a_to_b, 0);
      ExpectAllEqual(d.b_to_a, 0);
      EXPECT_NEAR(d.hausdorff, 0, kTolerance);
    }
  }
}

TEST(SurfaceDistanceTest, PlaneAgainstPlaneTranslatedAlongItsNormalIsTheTranslation) {
  const float h = 0.375f;
  // Different resolutions, so that samples do not fall on vertices of the other mesh.
  const SurfaceDistance d = Compute(Grid(4, 1.0f, 0.0f), Grid(7, 1.0f, h));
  ExpectAllEqual(d.a_to_b, h);
  ExpectAllEqual(d.b_to_a, h);
  EXPECT_NEAR(d.hausdorff, h, kTolerance);
  EXPECT_NEAR(d.a_to_b.area, 1.0, kTolerance);
  EXPECT_NEAR(d.b_to_a.area, 1.0, kTolerance);
}

TEST(SurfaceDistanceTest, BumpIsReachedFromTheBumpedSideOnly) {
  const float h = 0.25f;
  const IndexedMesh flat = Grid(6, 1.0f, 0.0f);
  IndexedMesh bumped = flat;
  const uint32_t raised = 3 * 7 + 3;  // grid point (3, 3), interior
  bumped.positions[raised][2] = h;
  const SurfaceDistance d = Compute(flat, bumped);
  // The raised vertex is a sample of the bumped mesh, at distance h from the plane, the farthest point.
  EXPECT_NEAR(d.b_to_a.max, h, kTolerance);
  EXPECT_NEAR(d.hausdorff, h, kTolerance);
  // The flat vertex below it is nearer to the bump's sloping faces than h.
  EXPECT_GT(d.a_to_b.max, 0.0);
  EXPECT_LT(d.a_to_b.max, h - 0.01);
  // The height is linear on each face and the centroid rule integrates it exactly: over a raised face the
  // mean height is h / 3, so the mean is (h / 3) (area of the raised faces) / (area of the bumped mesh).
  double raised_area = 0, area = 0;
  for (const Face &f : bumped.faces) {
    const double face_area = TriangleArea(ToVec(bumped.positions[f[0].value()]), ToVec(bumped.positions[f[1].value()]),
                                          ToVec(bumped.positions[f[2].value()]));
    area += face_area;
    if (std::find(f.begin(), f.end(), VertexIndex(raised)) != f.end()) raised_area += face_area;
  }
  EXPECT_NEAR(d.b_to_a.area, area, kTolerance);
  EXPECT_NEAR(d.b_to_a.mean, h / 3 * raised_area / area, kTolerance);
  EXPECT_GT(d.b_to_a.rms, d.b_to_a.mean);
}

TEST(SurfaceDistanceTest, PointsOutsideTheOtherSurfaceMeasureToItsBoundary) {
  // The unit square lies inside the square [0, 2]^2; the far corner (2, 2) of the big one is sqrt(2) from
  // the corner (1, 1) of the small one, nearest at a vertex, and (2, 0) is 1 from the edge x = 1.
  const SurfaceDistance d = Compute(Grid(3, 1.0f, 0.0f), Grid(4, 2.0f, 0.0f));
  ExpectAllEqual(d.a_to_b, 0);
  EXPECT_NEAR(d.b_to_a.max, std::sqrt(2.0), kTolerance);
  EXPECT_NEAR(d.hausdorff, std::sqrt(2.0), kTolerance);
}

TEST(SurfaceDistanceTest, MatchesBruteForceOnIrregularMeshes) {
  const IndexedMesh sphere = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  const IndexedMesh blob = testdata::Blob(10);
  const IndexedMesh torus = Translated(testdata::Torus(12, 8, 0.8f, 0.3f), 0.2f);
  for (const auto &[a, b] : {std::pair{&sphere, &blob}, std::pair{&blob, &torus}, std::pair{&torus, &sphere}}) {
    for (const int n : {1, 3}) {
      const SurfaceDistance d = Compute(*a, *b, n);
      const OneSidedDistance reference[2] = {BruteForce(*a, *b, n), BruteForce(*b, *a, n)};
      const OneSidedDistance *fast[2] = {&d.a_to_b, &d.b_to_a};
      for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(fast[k]->max, reference[k].max, kTolerance);
        EXPECT_NEAR(fast[k]->mean, reference[k].mean, kTolerance);
        EXPECT_NEAR(fast[k]->rms, reference[k].rms, kTolerance);
        EXPECT_NEAR(fast[k]->area, reference[k].area, kTolerance);
        EXPECT_EQ(fast[k]->num_samples, reference[k].num_samples);
      }
      EXPECT_EQ(d.hausdorff, std::max(d.a_to_b.max, d.b_to_a.max));
      EXPECT_GT(d.hausdorff, 0.05);
    }
  }
}

TEST(SurfaceDistanceTest, SamplesUsedVerticesAndNSquaredPointsPerFace) {
  IndexedMesh a = Grid(3, 1.0f, 0.0f);           // 16 vertices, 18 faces
  a.positions.push_back({50.0f, 50.0f, 50.0f});  // no face: not on the surface, not sampled
  const SurfaceDistance d = Compute(a, Grid(2, 1.0f, 0.0f), 4);
  EXPECT_EQ(d.a_to_b.num_samples, 16 + 16 * 18);
  EXPECT_EQ(d.b_to_a.num_samples, 9 + 16 * 8);
  EXPECT_NEAR(d.hausdorff, 0, kTolerance);
}

TEST(SurfaceDistanceTest, MinFaceSamplesSpreadsSamplesByArea) {
  // Grid(1): the unit square as 2 triangles of area 1/2. With 1000 samples wanted, each face gets
  // n = ceil(sqrt(1000 / 2)) = 23, i.e. 529 samples; the finer grid (2 x 2 x 2 faces of 1/8) keeps n = 1
  // until the wanted density exceeds one per face: ceil(sqrt(1000 / 8)) = 12.
  SurfaceDistanceOptions options;
  options.face_subdivisions = 1;
  options.min_face_samples = 1000;
  const auto d = ComputeSurfaceDistance(Grid(1, 1.0f, 0.0f), Grid(2, 1.0f, 0.5f), options);
  ASSERT_TRUE(d.ok()) << d.status().error_msg_string();
  EXPECT_EQ(d.value().a_to_b.num_samples, 4 + 2 * 23 * 23);
  EXPECT_EQ(d.value().b_to_a.num_samples, 9 + 8 * 12 * 12);
  // Parallel planes 0.5 apart: every sample measures exactly the gap.
  EXPECT_NEAR(d.value().a_to_b.rms, 0.5, kTolerance);
  EXPECT_NEAR(d.value().b_to_a.mean, 0.5, kTolerance);
  // At most 4 of the finer grid's 8 faces: every second one, with its vertices.
  options.min_face_samples = 0;
  options.max_sampled_faces = 4;
  const auto half = ComputeSurfaceDistance(Grid(2, 1.0f, 0.5f), Grid(1, 1.0f, 0.0f), options);
  ASSERT_TRUE(half.ok());
  EXPECT_EQ(half.value().a_to_b.num_samples, 8 + 4);  // faces 0, 2, 4, 6 touch 8 of the 9 vertices, not (0, 2)
  EXPECT_NEAR(half.value().a_to_b.area, 0.5, kTolerance);
  EXPECT_NEAR(half.value().a_to_b.rms, 0.5, kTolerance);
  options.min_face_samples = -1;
  EXPECT_FALSE(ComputeSurfaceDistance(Grid(1, 1.0f, 0.0f), Grid(2, 1.0f, 0.5f), options).ok());
}

TEST(SurfaceDistanceTest, ZeroAreaFacesAreLeftOutOfTheSurfaceButTheirVerticesAreSampled) {
  // A vertical stick, a triangle over three collinear points from height 2 to 4, on both meshes.
  IndexedMesh a = Grid(2, 1.0f, 0.0f), b = Grid(3, 1.0f, 0.0f);
  for (IndexedMesh *m : {&a, &b}) AddTriangle(m, {0.5f, 0.5f, 2.0f}, {0.5f, 0.5f, 3.0f}, {0.5f, 0.5f, 4.0f});
  // A zero-area face with a repeated vertex index.
  a.faces.push_back(MakeFace(0, 0, 1));
  const SurfaceDistance d = Compute(a, b);
  // Were the sticks part of the surfaces, they would be at distance 0 from each other; they are not, so
  // the top of each stick is 4 from the other's square. They weigh nothing in the mean.
  EXPECT_NEAR(d.a_to_b.max, 4.0, kTolerance);
  EXPECT_NEAR(d.b_to_a.max, 4.0, kTolerance);
  EXPECT_NEAR(d.a_to_b.mean, 0.0, kTolerance);
  EXPECT_NEAR(d.a_to_b.rms, 0.0, kTolerance);
  EXPECT_NEAR(d.a_to_b.area, 1.0, kTolerance);
  EXPECT_EQ(d.a_to_b.num_samples, 9 + 3 + 4 * 10);
}

void ExpectError(const IndexedMesh &a, const IndexedMesh &b, const std::string &message, int n = 2) {
  SurfaceDistanceOptions options;
  options.face_subdivisions = n;
  const auto d = ComputeSurfaceDistance(a, b, options);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.status().error_msg_string().find(message), std::string::npos) << d.status().error_msg_string();
}

TEST(SurfaceDistanceTest, ErrorsNameTheMeshAndTheProblem) {
  const IndexedMesh good = Grid(2, 1.0f, 0.0f);
  ExpectError(IndexedMesh(), good, "mesh A has no faces");
  IndexedMesh cloud = good;
  cloud.faces.clear();
  ExpectError(good, cloud, "mesh B has no faces");
  IndexedMesh flat_out;
  AddTriangle(&flat_out, {0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  flat_out.faces.push_back(MakeFace(0, 0, 2));
  ExpectError(good, flat_out, "mesh B has only zero-area faces");
  ExpectError(flat_out, good, "mesh A has only zero-area faces");
  IndexedMesh out_of_range = good;
  out_of_range.faces[3][1] = VertexIndex(9);
  ExpectError(good, out_of_range, "mesh B: face 3 has vertex 9, out of range (9 positions)");
  IndexedMesh not_finite = good;
  not_finite.positions[4][2] = std::numeric_limits<float>::quiet_NaN();
  ExpectError(not_finite, good, "mesh A: vertex 4 has a coordinate that is not finite");
  ExpectError(good, good, "face_subdivisions is 0", 0);
  ExpectError(good, good, "face_subdivisions is 65", SurfaceDistanceOptions::kMaxFaceSubdivisions + 1);
}

}  // namespace
}  // namespace draco_iwavelet
