#include "testdata/attribute_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <type_traits>

#include "draco/core/draco_types.h"
#include "draco/mesh/triangle_soup_mesh_builder.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace testdata {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec = std::array<double, 3>;

Vec ToVec(const Position &p) { return {p[0], p[1], p[2]}; }
Vec Sub(const Vec &a, const Vec &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double Dot(const Vec &a, const Vec &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec Cross(const Vec &a, const Vec &b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec Normalized(const Vec &a) {
  const double len = std::sqrt(Dot(a, a));
  return {a[0] / len, a[1] / len, a[2] / len};
}

// One attribute given per corner: `components` values for each corner of each face, corners in face order.
struct SoupAttribute {
  draco::GeometryAttribute::Type type;
  draco::DataType data_type;
  int components;
  bool normalized;
  std::vector<double> values;
};

// Fills an attribute from fill(face, corner, out) writing `components` values to out.
SoupAttribute PerCorner(draco::GeometryAttribute::Type type, draco::DataType data_type, int components, bool normalized,
                        size_t num_faces, const std::function<void(size_t, int, double *)> &fill) {
  SoupAttribute a{type, data_type, components, normalized, std::vector<double>(num_faces * 3 * components)};
  for (size_t f = 0; f < num_faces; ++f) {
    for (int c = 0; c < 3; ++c) fill(f, c, &a.values[(f * 3 + c) * components]);
  }
  return a;
}

template <typename T>
void Store(const double *in, int n, uint8_t *out) {
  for (int i = 0; i < n; ++i) {
    const T v = std::is_floating_point<T>::value ? static_cast<T>(in[i]) : static_cast<T>(std::lround(in[i]));
    std::memcpy(out + i * sizeof(T), &v, sizeof(T));
  }
}

void StoreAs(draco::DataType type, const double *in, int n, uint8_t *out) {
  switch (type) {
    case draco::DT_FLOAT32:
      return Store<float>(in, n, out);
    case draco::DT_UINT8:
      return Store<uint8_t>(in, n, out);
    case draco::DT_UINT16:
      return Store<uint16_t>(in, n, out);
    case draco::DT_UINT32:
      return Store<uint32_t>(in, n, out);
    case draco::DT_INT8:
      return Store<int8_t>(in, n, out);
    case draco::DT_INT16:
      return Store<int16_t>(in, n, out);
    case draco::DT_INT32:
      return Store<int32_t>(in, n, out);
    default:
      std::abort();  // not used by these generators
  }
}

// The mesh of `geometry` with float positions and the given per-corner attributes, deduplicated as Draco's
// readers leave it (TriangleSoupMeshBuilder::Finalize deduplicates values and then points; the calls are
// repeated here to say so: they change nothing the second time).
std::unique_ptr<draco::Mesh> BuildSoup(const IndexedMesh &geometry, const std::vector<SoupAttribute> &attributes) {
  const size_t num_faces = geometry.faces.size();
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(static_cast<int>(num_faces));
  const int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  std::vector<int> ids;
  for (const SoupAttribute &a : attributes) {
    ids.push_back(builder.AddAttribute(a.type, static_cast<int8_t>(a.components), a.data_type, a.normalized));
  }
  for (size_t f = 0; f < num_faces; ++f) {
    const Face &face = geometry.faces[f];
    builder.SetAttributeValuesForFace(
        position, draco::FaceIndex(static_cast<uint32_t>(f)), geometry.positions[face[0].value()].data(),
        geometry.positions[face[1].value()].data(), geometry.positions[face[2].value()].data());
    for (size_t k = 0; k < attributes.size(); ++k) {
      const SoupAttribute &a = attributes[k];
      const size_t bytes = a.components * draco::DataTypeLength(a.data_type);
      std::vector<uint8_t> corner[3];
      for (int c = 0; c < 3; ++c) {
        corner[c].resize(bytes);
        StoreAs(a.data_type, &a.values[(f * 3 + c) * a.components], a.components, corner[c].data());
      }
      builder.SetAttributeValuesForFace(ids[k], draco::FaceIndex(static_cast<uint32_t>(f)), corner[0].data(),
                                        corner[1].data(), corner[2].data());
    }
  }
  std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  if (mesh == nullptr) std::abort();
  mesh->DeduplicateAttributeValues();
  mesh->DeduplicatePointIds();
  return mesh;
}

IndexedMesh Sphere() { return SubdivideUniformly(Icosahedron(), 3, true); }

// The sphere's frame: e3 through icosahedron vertex 0 (a pole), e1 and e2 across.
struct Frame {
  Vec e1, e2, e3;
};
Frame SphereFrame() {
  Frame f;
  f.e3 = Normalized(ToVec(Icosahedron().positions[0]));
  f.e1 = Normalized(Cross(f.e3, {0, 0, 1}));
  f.e2 = Cross(f.e3, f.e1);
  return f;
}

// Spherical (u, v) per corner with the meridian and pole seams of SphereWithUvSeam.
std::vector<double> SphericalUvs(const IndexedMesh &m) {
  const Frame frame = SphereFrame();
  std::vector<double> uv(m.faces.size() * 6);
  for (size_t f = 0; f < m.faces.size(); ++f) {
    double u[3], v[3];
    bool pole[3];
    for (int c = 0; c < 3; ++c) {
      const Vec p = ToVec(m.positions[m.faces[f][c].value()]);
      const double x = Dot(p, frame.e1), y = Dot(p, frame.e2), z = Dot(p, frame.e3);
      pole[c] = std::hypot(x, y) < 1e-5;
      u[c] = std::atan2(y, x) / (2 * kPi) + 0.5;
      v[c] = std::acos(std::max(-1.0, std::min(1.0, z))) / kPi;
    }
    double lo = 2, hi = -1;
    for (int c = 0; c < 3; ++c) {
      if (!pole[c]) lo = std::min(lo, u[c]), hi = std::max(hi, u[c]);
    }
    if (hi - lo > 0.5) {  // the face straddles the meridian where atan2 wraps
      for (int c = 0; c < 3; ++c) {
        if (!pole[c] && u[c] < 0.5) u[c] += 1;
      }
    }
    for (int c = 0; c < 3; ++c) {
      if (!pole[c]) continue;
      double sum = 0;
      int n = 0;
      for (int d = 0; d < 3; ++d) {
        if (!pole[d]) sum += u[d], ++n;
      }
      u[c] = sum / n;
    }
    for (int c = 0; c < 3; ++c) uv[f * 6 + c * 2] = u[c], uv[f * 6 + c * 2 + 1] = v[c];
  }
  return uv;
}

SoupAttribute FromValues(draco::GeometryAttribute::Type type, int components, std::vector<double> values) {
  return {type, draco::DT_FLOAT32, components, false, std::move(values)};
}

// The torus of the torus meshes and its grid: vertex i * kTorusNv + j at angles 2 pi i / nu, 2 pi j / nv.
constexpr int kTorusNu = 48, kTorusNv = 16;
constexpr double kTorusMajor = 1.0, kTorusMinor = 0.35;
IndexedMesh TorusGeometry() { return Torus(kTorusNu, kTorusNv, kTorusMajor, kTorusMinor); }
std::array<int, 2> GridOf(VertexIndex v) {
  return {static_cast<int>(v.value()) / kTorusNv, static_cast<int>(v.value()) % kTorusNv};
}
// The face's corners on the grid, unwrapped: where the face crosses a loop where the grid wraps, its
// corners at index 0 get nu (nv) instead.
std::array<std::array<int, 2>, 3> UnwrappedGrid(const Face &face) {
  std::array<std::array<int, 2>, 3> g;
  for (int c = 0; c < 3; ++c) g[c] = GridOf(face[c]);
  const int n[2] = {kTorusNu, kTorusNv};
  for (int axis = 0; axis < 2; ++axis) {
    bool has_last = false, has_first = false;
    for (int c = 0; c < 3; ++c) has_last |= g[c][axis] == n[axis] - 1, has_first |= g[c][axis] == 0;
    if (has_last && has_first) {
      for (int c = 0; c < 3; ++c) {
        if (g[c][axis] == 0) g[c][axis] = n[axis];
      }
    }
  }
  return g;
}

// Joint-like indices (4 of 12 bones round the ring, nearest first) and weights (summing to 1) of grid
// vertex (i, j).
void Skin(int i, int j, double *joints, double *weights) {
  const int bones = 12;
  const double t = static_cast<double>(i) * bones / kTorusNu;
  const int k0 = static_cast<int>(std::floor(t));
  const int ks[4] = {k0, k0 + 1, k0 - 1, k0 + 2};
  double sum = 0;
  for (int k = 0; k < 4; ++k) {
    const double d = t - ks[k];
    weights[k] = std::exp(-d * d / 0.8) * (k == 0 ? 1 + 0.1 * std::cos(2 * kPi * j / kTorusNv) : 1);
    sum += weights[k];
    joints[k] = (ks[k] + bones) % bones;
  }
  for (int k = 0; k < 4; ++k) weights[k] /= sum;
}

}  // namespace

std::unique_ptr<draco::Mesh> SphereWithUvSeam() {
  const IndexedMesh m = Sphere();
  return BuildSoup(m, {FromValues(draco::GeometryAttribute::TEX_COORD, 2, SphericalUvs(m))});
}

std::unique_ptr<draco::Mesh> SphereWithFlatNormals() {
  const IndexedMesh m = Sphere();
  return BuildSoup(m, {PerCorner(draco::GeometryAttribute::NORMAL, draco::DT_FLOAT32, 3, false, m.faces.size(),
                                 [&](size_t f, int, double *out) {
                                   const Vec a = ToVec(m.positions[m.faces[f][0].value()]);
                                   const Vec b = ToVec(m.positions[m.faces[f][1].value()]);
                                   const Vec c = ToVec(m.positions[m.faces[f][2].value()]);
                                   const Vec n = Normalized(Cross(Sub(b, a), Sub(c, a)));
                                   std::copy(n.begin(), n.end(), out);
                                 })});
}

std::unique_ptr<draco::Mesh> SphereWithSmoothNormals() {
  const IndexedMesh m = Sphere();
  return BuildSoup(m, {PerCorner(draco::GeometryAttribute::NORMAL, draco::DT_FLOAT32, 3, false, m.faces.size(),
                                 [&](size_t f, int c, double *out) {
                                   const Vec n = Normalized(ToVec(m.positions[m.faces[f][c].value()]));
                                   std::copy(n.begin(), n.end(), out);
                                 })});
}

std::unique_ptr<draco::Mesh> SphereWithTwoUvSets() {
  const IndexedMesh m = Sphere();
  const Frame frame = SphereFrame();
  return BuildSoup(m, {FromValues(draco::GeometryAttribute::TEX_COORD, 2, SphericalUvs(m)),
                       PerCorner(draco::GeometryAttribute::TEX_COORD, draco::DT_FLOAT32, 2, false, m.faces.size(),
                                 [&](size_t f, int c, double *out) {
                                   const Vec p = ToVec(m.positions[m.faces[f][c].value()]);
                                   const double x = Dot(p, frame.e1), y = Dot(p, frame.e2), z = Dot(p, frame.e3);
                                   out[0] = 0.5 + 0.45 * x + 0.05 * z;
                                   out[1] = 0.5 + 0.45 * y - 0.03 * z;
                                 })});
}

std::unique_ptr<draco::Mesh> BlobWithColorBorder() {
  const IndexedMesh m = Blob(24);
  auto unit = [](double x) { return std::max(0.0, std::min(1.0, x)); };
  return BuildSoup(m, {PerCorner(draco::GeometryAttribute::COLOR, draco::DT_FLOAT32, 3, false, m.faces.size(),
                                 [&](size_t f, int c, double *out) {
                                   double cx = 0;
                                   for (int d = 0; d < 3; ++d) cx += m.positions[m.faces[f][d].value()][0];
                                   const Vec p = ToVec(m.positions[m.faces[f][c].value()]);
                                   if (cx < 0) {
                                     out[0] = unit(0.5 + 0.4 * p[0]), out[1] = unit(0.5 + 0.4 * p[1]);
                                     out[2] = unit(0.5 + 0.4 * p[2]);
                                   } else {
                                     out[0] = unit(0.9 - 0.3 * p[1]), out[1] = 0.2;
                                     out[2] = unit(0.3 + 0.5 * p[2] * p[2]);
                                   }
                                 })});
}

std::unique_ptr<draco::Mesh> TorusWithRgba8Colors() {
  const IndexedMesh m = TorusGeometry();
  return BuildSoup(m, {PerCorner(draco::GeometryAttribute::COLOR, draco::DT_UINT8, 4, true, m.faces.size(),
                                 [&](size_t f, int c, double *out) {
                                   const auto g = GridOf(m.faces[f][c]);
                                   const double a = 2 * kPi * g[0] / kTorusNu, b = 2 * kPi * g[1] / kTorusNv;
                                   const bool band = GridOf(m.faces[f][0])[0] < kTorusNu / 4;
                                   const double r = std::round(128 + 127 * std::cos(a));
                                   const double gr = std::round(128 + 127 * std::sin(b));
                                   out[0] = band ? 255 - r : r;
                                   out[1] = band ? std::floor(gr / 2) : gr;
                                   out[2] = band ? 200 : 64 + 8 * g[1];
                                   out[3] = 255 - 4 * g[0];
                                 })});
}

std::unique_ptr<draco::Mesh> SkinnedTorus() {
  const IndexedMesh m = TorusGeometry();
  const size_t n = m.faces.size();
  using GA = draco::GeometryAttribute;
  return BuildSoup(m, {PerCorner(GA::TEX_COORD, draco::DT_FLOAT32, 2, false, n,
                                 [&](size_t f, int c, double *out) {
                                   const auto g = UnwrappedGrid(m.faces[f]);
                                   out[0] = static_cast<double>(g[c][0]) / kTorusNu;
                                   out[1] = static_cast<double>(g[c][1]) / kTorusNv;
                                 }),
                       PerCorner(GA::NORMAL, draco::DT_FLOAT32, 3, false, n,
                                 [&](size_t f, int c, double *out) {
                                   const auto g = GridOf(m.faces[f][c]);
                                   const double a = 2 * kPi * g[0] / kTorusNu, b = 2 * kPi * g[1] / kTorusNv;
                                   out[0] = std::cos(b) * std::cos(a), out[1] = std::cos(b) * std::sin(a);
                                   out[2] = std::sin(b);
                                 }),
                       PerCorner(GA::TANGENT, draco::DT_FLOAT32, 4, false, n,
                                 [&](size_t f, int c, double *out) {
                                   const auto g = GridOf(m.faces[f][c]);
                                   const double a = 2 * kPi * g[0] / kTorusNu;
                                   out[0] = -std::sin(a), out[1] = std::cos(a), out[2] = 0;
                                   out[3] = g[0] < kTorusNu / 2 ? 1 : -1;
                                 }),
                       PerCorner(GA::JOINTS, draco::DT_UINT16, 4, false, n,
                                 [&](size_t f, int c, double *out) {
                                   const auto g = GridOf(m.faces[f][c]);
                                   double w[4];
                                   Skin(g[0], g[1], out, w);
                                 }),
                       PerCorner(GA::WEIGHTS, draco::DT_FLOAT32, 4, false, n, [&](size_t f, int c, double *out) {
                         const auto g = GridOf(m.faces[f][c]);
                         double j[4];
                         Skin(g[0], g[1], j, out);
                       })});
}

std::unique_ptr<draco::Mesh> TorusWithGenericAttributes() {
  const IndexedMesh m = TorusGeometry();
  const size_t n = m.faces.size();
  using GA = draco::GeometryAttribute;
  return BuildSoup(m, {PerCorner(GA::GENERIC, draco::DT_UINT16, 4, false, n,
                                 [&](size_t f, int c, double *out) {
                                   const auto g = GridOf(m.faces[f][c]);
                                   double w[4];
                                   Skin(g[0], g[1], out, w);
                                   for (int k = 0; k < 4; ++k) out[k] = out[k] * 300 + g[1];  // beyond 8 bits
                                 }),
                       PerCorner(GA::GENERIC, draco::DT_FLOAT32, 4, false, n,
                                 [&](size_t f, int c, double *out) {
                                   const auto g = GridOf(m.faces[f][c]);
                                   double j[4];
                                   Skin(g[0], g[1], j, out);
                                 }),
                       PerCorner(GA::GENERIC, draco::DT_UINT8, 1, false, n, [&](size_t f, int, double *out) {
                         out[0] = GridOf(m.faces[f][0])[0] / (kTorusNu / 8);
                       })});
}

std::unique_ptr<draco::Mesh> CubeWithUvIslands() {
  IndexedMesh cube;
  for (int k = 0; k < 8; ++k) {
    cube.positions.push_back({k & 1 ? 1.0f : -1.0f, k & 2 ? 1.0f : -1.0f, k & 4 ? 1.0f : -1.0f});
  }
  auto index = [](const std::array<int, 3> &s) { return (s[0] > 0 ? 1 : 0) + (s[1] > 0 ? 2 : 0) + (s[2] > 0 ? 4 : 0); };
  for (int axis = 0; axis < 3; ++axis) {
    for (const int sign : {-1, 1}) {
      // The quad's corners counter-clockwise about e_axis (e_{a+1} x e_{a+2} = e_a), reversed for -e_axis.
      const int uv[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      uint32_t q[4];
      for (int k = 0; k < 4; ++k) {
        std::array<int, 3> s;
        s[axis] = sign, s[(axis + 1) % 3] = uv[k][0], s[(axis + 2) % 3] = uv[k][1];
        q[sign > 0 ? k : 3 - k] = static_cast<uint32_t>(index(s));
      }
      cube.faces.push_back({VertexIndex(q[0]), VertexIndex(q[1]), VertexIndex(q[2])});
      cube.faces.push_back({VertexIndex(q[0]), VertexIndex(q[2]), VertexIndex(q[3])});
    }
  }
  const IndexedMesh m = SubdivideUniformly(cube, 3, false);
  // A face's island: the cube face it lies in (the axis and sign of its normal).
  auto island = [&](size_t f, int *axis, int *sign) {
    const Vec a = ToVec(m.positions[m.faces[f][0].value()]);
    const Vec b = ToVec(m.positions[m.faces[f][1].value()]);
    const Vec c = ToVec(m.positions[m.faces[f][2].value()]);
    const Vec n = Cross(Sub(b, a), Sub(c, a));
    *axis = 0;
    for (int k = 1; k < 3; ++k) {
      if (std::abs(n[k]) > std::abs(n[*axis])) *axis = k;
    }
    *sign = n[*axis] > 0 ? 1 : -1;
  };
  using GA = draco::GeometryAttribute;
  return BuildSoup(m,
                   {PerCorner(GA::TEX_COORD, draco::DT_FLOAT32, 2, false, m.faces.size(),
                              [&](size_t f, int c, double *out) {
                                int axis, sign;
                                island(f, &axis, &sign);
                                const int k = 2 * axis + (sign > 0 ? 1 : 0), col = k % 3, row = k / 3;
                                const Position &p = m.positions[m.faces[f][c].value()];
                                const double lu = (p[(axis + 1) % 3] + 1) / 2, lv = (p[(axis + 2) % 3] + 1) / 2;
                                out[0] = (col + 0.05 + 0.9 * lu) / 3;
                                out[1] = (row + 0.05 + 0.9 * lv) / 2;
                              }),
                    PerCorner(GA::NORMAL, draco::DT_FLOAT32, 3, false, m.faces.size(), [&](size_t f, int, double *out) {
                      int axis, sign;
                      island(f, &axis, &sign);
                      out[0] = out[1] = out[2] = 0;
                      out[axis] = sign;
                    })});
}

std::unique_ptr<draco::Mesh> BumpyGridWithTangents() {
  IndexedMesh m = Grid(32);
  std::vector<std::array<double, 2>> uv(m.positions.size());
  for (size_t v = 0; v < m.positions.size(); ++v) {
    Position &p = m.positions[v];
    uv[v] = {p[0], p[1]};
    p[2] = static_cast<float>(0.08 * std::sin(9.0 * p[0]) * std::cos(7.0 * p[1]) +
                              0.03 * std::sin(23.0 * p[0] + 17.0 * p[1]));
  }
  // MikkTSpace's way, per vertex: the sum of its faces' normals, and of their tangents (the direction of
  // growing u), made orthogonal to the normal.
  std::vector<Vec> normal(m.positions.size(), Vec{0, 0, 0}), tangent(m.positions.size(), Vec{0, 0, 0});
  for (const Face &f : m.faces) {
    const Vec a = ToVec(m.positions[f[0].value()]), b = ToVec(m.positions[f[1].value()]);
    const Vec c = ToVec(m.positions[f[2].value()]);
    const Vec e1 = Sub(b, a), e2 = Sub(c, a);
    const auto &ua = uv[f[0].value()], &ub = uv[f[1].value()], &uc = uv[f[2].value()];
    const double du1 = ub[0] - ua[0], dv1 = ub[1] - ua[1], du2 = uc[0] - ua[0], dv2 = uc[1] - ua[1];
    const double det = du1 * dv2 - du2 * dv1;
    const Vec n = Cross(e1, e2);
    for (const VertexIndex &v : f) {
      for (int k = 0; k < 3; ++k) {
        normal[v.value()][k] += n[k];
        tangent[v.value()][k] += (e1[k] * dv2 - e2[k] * dv1) / det;
      }
    }
  }
  for (size_t v = 0; v < m.positions.size(); ++v) {
    normal[v] = Normalized(normal[v]);
    const double d = Dot(tangent[v], normal[v]);
    for (int k = 0; k < 3; ++k) tangent[v][k] -= d * normal[v][k];
    tangent[v] = Normalized(tangent[v]);
  }
  const size_t n = m.faces.size();
  using GA = draco::GeometryAttribute;
  const auto vertex = [&](size_t f, int c) { return m.faces[f][c].value(); };
  return BuildSoup(m, {PerCorner(GA::TEX_COORD, draco::DT_FLOAT32, 2, false, n,
                                 [&](size_t f, int c, double *out) {
                                   out[0] = uv[vertex(f, c)][0];
                                   out[1] = uv[vertex(f, c)][1];
                                 }),
                       PerCorner(GA::NORMAL, draco::DT_FLOAT32, 3, false, n,
                                 [&](size_t f, int c, double *out) {
                                   for (int k = 0; k < 3; ++k) out[k] = normal[vertex(f, c)][k];
                                 }),
                       PerCorner(GA::TANGENT, draco::DT_FLOAT32, 4, false, n, [&](size_t f, int c, double *out) {
                         for (int k = 0; k < 3; ++k) out[k] = tangent[vertex(f, c)][k];
                         out[3] = 1;
                       })});
}

const std::vector<AttributeMeshGenerator> &AttributeMeshGenerators() {
  static const std::vector<AttributeMeshGenerator> generators = {
      {"sphere_uv_seam", SphereWithUvSeam},
      {"sphere_flat_normals", SphereWithFlatNormals},
      {"sphere_smooth_normals", SphereWithSmoothNormals},
      {"sphere_two_uv_sets", SphereWithTwoUvSets},
      {"blob_rgb_border", BlobWithColorBorder},
      {"torus_rgba8", TorusWithRgba8Colors},
      {"torus_skinned", SkinnedTorus},
      {"torus_generic", TorusWithGenericAttributes},
      {"cube_uv_islands", CubeWithUvIslands},
      {"bumpy_grid_tangents", BumpyGridWithTangents},
  };
  return generators;
}

}  // namespace testdata
}  // namespace draco_iwavelet
