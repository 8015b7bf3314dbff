// Sampled surface distance as in Metro (P. Cignoni, C. Rocchini and R. Scopigno, "Metro: measuring error on
// simplified surfaces", Computer Graphics Forum 17(2), 1998): the one-sided distance
// E(A, B) = max over p in A of e(p, B), with e(p, B) = min over q in B of |p - q|, estimated on samples of A;
// the mean error (1 / |A|) integral over A of e(p, B) estimated by area-weighted samples; the symmetric
// Hausdorff distance max(E(A, B), E(B, A)).
//
// e(p, B) is the distance to the nearest point of B's triangles, found by CGAL's AABB tree (this is the only
// translation unit that includes CGAL): a bounding-box hierarchy over B's non-degenerate triangles, searched
// depth first from a hint, a point of B whose distance bounds the answer, so the tighter the hint the fewer
// boxes are opened. A sample's hint is the nearest of the points already found near it: the nearest points
// of its face's vertices already measured, and of the previous sample of the face. Only a face none of whose
// vertices has been measured starts from the KD-tree of triangle corners (accelerate_distance_queries),
// the one search that allocates; measured on the bunny, this order also does fewer instructions than a
// KD-tree hint per face.
#include "draco_iwavelet/metrics/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace draco_iwavelet {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

using Barycentric = std::array<double, 3>;

Point ToPoint(const Position &p) { return Point(p[0], p[1], p[2]); }

std::array<Point, 3> Corners(const IndexedMesh &mesh, const Face &face) {
  return {ToPoint(mesh.positions[face[0].value()]), ToPoint(mesh.positions[face[1].value()]),
          ToPoint(mesh.positions[face[2].value()])};
}

// Twice the area of the triangle; exactly zero when its edge vectors' cross product is, which is what
// "degenerate" means here.
double DoubleArea(const std::array<Point, 3> &t) {
  const double ux = t[1].x() - t[0].x(), uy = t[1].y() - t[0].y(), uz = t[1].z() - t[0].z();
  const double vx = t[2].x() - t[0].x(), vy = t[2].y() - t[0].y(), vz = t[2].z() - t[0].z();
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  return std::sqrt(cx * cx + cy * cy + cz * cz);
}

draco::Status Error(const char *mesh_name, const std::string &problem) {
  return draco::Status(draco::Status::DRACO_ERROR, std::string("Surface distance: mesh ") + mesh_name + problem);
}

// Checks what the sampling and the tree rely on; returns the number of non-degenerate faces.
draco::StatusOr<size_t> Validate(const IndexedMesh &mesh, const char *name) {
  if (mesh.faces.empty()) return Error(name, " has no faces.");
  const size_t num_positions = mesh.positions.size();
  size_t num_surface_faces = 0;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    for (const VertexIndex &v : mesh.faces[f]) {
      if (v.value() >= num_positions) {
        return Error(name, ": face " + std::to_string(f) + " has vertex " + std::to_string(v.value()) +
                               ", out of range (" + std::to_string(num_positions) + " positions).");
      }
      for (const float c : mesh.positions[v.value()]) {
        if (!std::isfinite(c)) {
          return Error(name, ": vertex " + std::to_string(v.value()) + " has a coordinate that is not finite.");
        }
      }
    }
    if (DoubleArea(Corners(mesh, mesh.faces[f])) != 0) ++num_surface_faces;
  }
  if (num_surface_faces == 0) return Error(name, " has only zero-area faces.");
  return num_surface_faces;
}

// The n * n centroids of the triangles similar to a face in its n-fold split, in barycentric coordinates.
std::vector<Barycentric> SamplePattern(int n) {
  std::vector<Barycentric> pattern;
  pattern.reserve(static_cast<size_t>(n) * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; i + j < n; ++j) {
      pattern.push_back({(i + 1.0 / 3) / n, (j + 1.0 / 3) / n, (n - i - j - 2.0 / 3) / n});
      if (i + j <= n - 2) {
        pattern.push_back({(i + 2.0 / 3) / n, (j + 2.0 / 3) / n, (n - i - j - 4.0 / 3) / n});
      }
    }
  }
  return pattern;
}

// The distances from the samples of `from` to the surface of `to` (validated, with non-degenerate faces).
// Samples per face side for a face of `face_area`: at least `base`, more where the mesh must reach
// `min_samples` face samples over `total_area` (see SurfaceDistanceOptions::min_face_samples).
int FaceSubdivisions(double face_area, double total_area, const SurfaceDistanceOptions &options) {
  int n = options.face_subdivisions;
  if (options.min_face_samples > 0 && total_area > 0) {
    const double wanted = std::ceil(std::sqrt(static_cast<double>(options.min_face_samples) * face_area / total_area));
    n = std::max(n, static_cast<int>(std::min<double>(wanted, SurfaceDistanceOptions::kMaxFaceSubdivisions)));
  }
  return n;
}

double TotalArea(const IndexedMesh &mesh) {
  double area = 0;
  for (const Face &face : mesh.faces) area += 0.5 * DoubleArea(Corners(mesh, face));
  return area;
}

OneSidedDistance SampleDistances(const IndexedMesh &from, const IndexedMesh &to, size_t num_to_surface_faces,
                                 const SurfaceDistanceOptions &options,
                                 const std::vector<std::vector<Barycentric>> &patterns) {
  std::vector<Triangle> triangles;
  triangles.reserve(num_to_surface_faces);
  for (const Face &face : to.faces) {
    const std::array<Point, 3> t = Corners(to, face);
    if (DoubleArea(t) != 0) triangles.emplace_back(t[0], t[1], t[2]);
  }
  Tree tree(triangles.begin(), triangles.end());
  tree.build();
  tree.accelerate_distance_queries();

  OneSidedDistance result;
  double max_squared = 0, sum_distance = 0, sum_squared = 0, area = 0;
  std::vector<bool> vertex_done(from.positions.size(), false);
  std::vector<Point> vertex_nearest(from.positions.size());  // where vertex_done: the vertex's nearest point
  const double total_area = options.min_face_samples > 0 ? TotalArea(from) : 0;
  const size_t stride =
      options.max_sampled_faces > 0 && from.faces.size() > static_cast<size_t>(options.max_sampled_faces)
          ? (from.faces.size() + options.max_sampled_faces - 1) / options.max_sampled_faces
          : 1;
  for (size_t f = 0; f < from.faces.size(); f += stride) {
    const Face &face = from.faces[f];
    const std::array<Point, 3> t = Corners(from, face);
    const double face_area = 0.5 * DoubleArea(t);
    const std::vector<Barycentric> &pattern = patterns[FaceSubdivisions(face_area, total_area, options)];
    const double sample_weight = 1.0 / static_cast<double>(pattern.size());
    // The search hint for a point p of the face (see the top of the file).
    Point hint;
    bool have_hint = false;
    const auto squared_distance_to_surface = [&](const Point &p) {
      double hint_squared = have_hint ? CGAL::squared_distance(p, hint) : 0;
      for (const VertexIndex &v : face) {
        if (!vertex_done[v.value()]) continue;
        const double d = CGAL::squared_distance(p, vertex_nearest[v.value()]);
        if (!have_hint || d < hint_squared) {
          hint = vertex_nearest[v.value()];
          hint_squared = d;
          have_hint = true;
        }
      }
      hint = have_hint ? tree.closest_point(p, hint) : tree.closest_point(p);
      have_hint = true;
      return CGAL::squared_distance(p, hint);
    };
    for (int i = 0; i < 3; ++i) {
      const uint32_t v = face[i].value();
      if (vertex_done[v]) continue;
      max_squared = std::max(max_squared, squared_distance_to_surface(t[i]));
      vertex_done[v] = true;
      vertex_nearest[v] = hint;
      ++result.num_samples;
    }
    double face_distance = 0, face_squared = 0;
    for (const Barycentric &w : pattern) {
      const Point p(w[0] * t[0].x() + w[1] * t[1].x() + w[2] * t[2].x(),
                    w[0] * t[0].y() + w[1] * t[1].y() + w[2] * t[2].y(),
                    w[0] * t[0].z() + w[1] * t[1].z() + w[2] * t[2].z());
      const double squared = squared_distance_to_surface(p);
      max_squared = std::max(max_squared, squared);
      face_distance += std::sqrt(squared);
      face_squared += squared;
    }
    result.num_samples += static_cast<int64_t>(pattern.size());
    area += face_area;
    sum_distance += face_area * sample_weight * face_distance;
    sum_squared += face_area * sample_weight * face_squared;
  }
  result.max = std::sqrt(max_squared);
  result.area = area;
  result.mean = sum_distance / area;
  result.rms = std::sqrt(sum_squared / area);
  return result;
}

}  // namespace

draco::StatusOr<SurfaceDistance> ComputeSurfaceDistance(const IndexedMesh &a, const IndexedMesh &b,
                                                        const SurfaceDistanceOptions &options) {
  const int n = options.face_subdivisions;
  if (n < 1 || n > SurfaceDistanceOptions::kMaxFaceSubdivisions) {
    return draco::Status(draco::Status::DRACO_ERROR,
                         "Surface distance: face_subdivisions is " + std::to_string(n) + ", not in [1, " +
                             std::to_string(SurfaceDistanceOptions::kMaxFaceSubdivisions) + "].");
  }
  DRACO_ASSIGN_OR_RETURN(const size_t a_surface_faces, Validate(a, "A"));
  DRACO_ASSIGN_OR_RETURN(const size_t b_surface_faces, Validate(b, "B"));
  if (options.min_face_samples < 0 || options.max_sampled_faces < 0) {
    return draco::Status(draco::Status::DRACO_ERROR,
                         "Surface distance: min_face_samples or max_sampled_faces is negative.");
  }
  // patterns[k]: the k * k pattern, for every k a face may get.
  const int top = options.min_face_samples > 0 ? SurfaceDistanceOptions::kMaxFaceSubdivisions : n;
  std::vector<std::vector<Barycentric>> patterns(top + 1);
  for (int k = n; k <= top; ++k) patterns[k] = SamplePattern(k);
  SurfaceDistance result;
  result.a_to_b = SampleDistances(a, b, b_surface_faces, options, patterns);
  result.b_to_a = SampleDistances(b, a, a_surface_faces, options, patterns);
  result.hausdorff = std::max(result.a_to_b.max, result.b_to_a.max);
  return result;
}

}  // namespace draco_iwavelet
