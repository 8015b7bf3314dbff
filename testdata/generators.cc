#include "testdata/generators.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/hierarchy/subdivision_cases.h"

namespace draco_iwavelet {
namespace testdata {
namespace {

Face F(uint32_t a, uint32_t b, uint32_t c) { return {VertexIndex(a), VertexIndex(b), VertexIndex(c)}; }

}  // namespace

IndexedMesh Icosahedron() {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  const float s = 1.0f / std::sqrt(1.0f + t * t);
  IndexedMesh m;
  m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Position &p : m.positions) {
    for (float &x : p) x *= s;
  }
  const int faces[20][3] = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (const auto &f : faces) m.faces.push_back(F(f[0], f[1], f[2]));
  return m;
}

IndexedMesh SubdivideUniformly(const IndexedMesh &mesh, int times, bool to_sphere) {
  IndexedMesh m = mesh;
  for (int k = 0; k < times; ++k) {
    auto table = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces);
    auto sub = Subdivide(table.value(), std::vector<uint8_t>(m.faces.size(), 10));
    const SubdivisionResult &r = sub.value();
    for (const auto &parents : r.parents) {
      const Position &a = m.positions[parents[0].value()], &b = m.positions[parents[1].value()];
      Position p = {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
      if (to_sphere) {
        const float len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        for (float &x : p) x /= len;
      }
      m.positions.push_back(p);
    }
    m.faces = r.mesh.Faces();
  }
  return m;
}

IndexedMesh Torus(int nu, int nv, float major_radius, float minor_radius) {
  IndexedMesh m;
  const float pi = 3.14159265358979f;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const float u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      m.positions.push_back({(major_radius + minor_radius * std::cos(v)) * std::cos(u),
                             (major_radius + minor_radius * std::cos(v)) * std::sin(u), minor_radius * std::sin(v)});
    }
  }
  auto id = [&](int i, int j) { return static_cast<uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      m.faces.push_back(F(id(i, j), id(i + 1, j), id(i + 1, j + 1)));
      m.faces.push_back(F(id(i, j), id(i + 1, j + 1), id(i, j + 1)));
    }
  }
  return m;
}

IndexedMesh MarchingTetrahedra(const std::function<float(float, float, float)> &field, float extent, int cells) {
  const int n = cells + 1;
  const float step = 2 * extent / cells;
  std::vector<float> value(static_cast<size_t>(n) * n * n);
  auto grid = [&](int x, int y, int z) { return (static_cast<size_t>(z) * n + y) * n + x; };
  auto point = [&](size_t g) {
    const int x = static_cast<int>(g % n), y = static_cast<int>(g / n % n), z = static_cast<int>(g / n / n);
    return Position{-extent + x * step, -extent + y * step, -extent + z * step};
  };
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const Position p = point(grid(x, y, z));
        float f = field(p[0], p[1], p[2]);
        if (f == 0) f = 1e-7f;  // no vertex exactly on the surface
        value[grid(x, y, z)] = f;
      }
    }
  }
  IndexedMesh m;
  std::unordered_map<uint64_t, uint32_t> edge_vertex;
  auto vertex_on = [&](size_t a, size_t b) {
    if (a > b) std::swap(a, b);
    const uint64_t key = static_cast<uint64_t>(a) * value.size() + b;
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    const float t = value[a] / (value[a] - value[b]);
    const Position pa = point(a), pb = point(b);
    m.positions.push_back({pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]), pa[2] + t * (pb[2] - pa[2])});
    const uint32_t id = static_cast<uint32_t>(m.positions.size() - 1);
    edge_vertex.emplace(key, id);
    return id;
  };
  // Twice the grid coordinates of the midpoint of grid edge (a, b), exact in integers.
  auto doubled_midpoint = [&](size_t a, size_t b) {
    std::array<int64_t, 3> m2{};
    for (const size_t g : {a, b}) {
      m2[0] += static_cast<int64_t>(g % n);
      m2[1] += static_cast<int64_t>(g / n % n);
      m2[2] += static_cast<int64_t>(g / n / n);
    }
    return m2;
  };
  // The face over grid edges e0, e1, e2 (its vertices a, b, c), oriented so that its normal points towards
  // the outside grid point. The orientation is decided on the edges' midpoints, in integers: the
  // interpolated vertices give the same answer wherever they are not nearly collinear, and near a grid
  // value close to zero they are, where a floating-point test flipped faces.
  // (The callers make the vertices as they always did: in the one-vertex case as emit's arguments, whose
  // order of evaluation C++ leaves to the compiler (GCC: last first). The generated meshes, and the golden
  // streams made from them, depend on it.)
  using Edge = std::array<size_t, 2>;
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c, Edge e0, Edge e1, Edge e2, size_t outside) {
    const std::array<int64_t, 3> pa = doubled_midpoint(e0[0], e0[1]), pb = doubled_midpoint(e1[0], e1[1]),
                                 pc = doubled_midpoint(e2[0], e2[1]), po = doubled_midpoint(outside, outside);
    const int64_t u[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    const int64_t v[3] = {pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]};
    const int64_t nrm[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const int64_t d = nrm[0] * (po[0] - pa[0]) + nrm[1] * (po[1] - pa[1]) + nrm[2] * (po[2] - pa[2]);
    m.faces.push_back(d >= 0 ? F(a, b, c) : F(a, c, b));
  };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int z = 0; z < cells; ++z) {
    for (int y = 0; y < cells; ++y) {
      for (int x = 0; x < cells; ++x) {
        for (const auto &perm : perms) {
          int c[3] = {x, y, z};
          size_t tet[4];
          tet[0] = grid(c[0], c[1], c[2]);
          for (int k = 0; k < 3; ++k) {
            ++c[perm[k]];
            tet[k + 1] = grid(c[0], c[1], c[2]);
          }
          size_t in[4], out[4];
          int ni = 0, no = 0;
          for (size_t g : tet) (value[g] < 0 ? in[ni++] : out[no++]) = g;
          if (ni == 0 || no == 0) continue;
          if (ni == 1 || no == 1) {
            const bool lone_inside = ni == 1;
            const size_t lone = lone_inside ? in[0] : out[0];
            const size_t *rest = lone_inside ? out : in;
            const size_t outside = lone_inside ? rest[0] : lone;
            emit(vertex_on(lone, rest[0]), vertex_on(lone, rest[1]), vertex_on(lone, rest[2]), {lone, rest[0]},
                 {lone, rest[1]}, {lone, rest[2]}, outside);
          } else {
            const uint32_t a = vertex_on(in[0], out[0]), b = vertex_on(in[0], out[1]);
            const uint32_t c2 = vertex_on(in[1], out[1]), d = vertex_on(in[1], out[0]);
            const Edge ea{in[0], out[0]}, eb{in[0], out[1]}, ec{in[1], out[1]}, ed{in[1], out[0]};
            emit(a, b, c2, ea, eb, ec, out[0]);
            emit(a, c2, d, ea, ec, ed, out[0]);
          }
        }
      }
    }
  }
  return m;
}

std::vector<uint8_t> RandomSubdivisionCodes(const CornerTable &coarse, double split_probability, uint32_t seed) {
  return RandomSubdivisionCodes(coarse, split_probability, 0.0, seed);
}

std::vector<uint8_t> RandomSubdivisionCodes(const CornerTable &coarse, double split_probability,
                                            double boundary_split_probability, uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution split_edge(split_probability);
  // One flag per edge, stored at both of its opposite corners (at the only one on a boundary).
  std::vector<uint8_t> split(coarse.num_corners(), 0);
  for (uint32_t c = 0; c < coarse.num_corners(); ++c) {
    const CornerIndex o = coarse.Opposite(CornerIndex(c));
    if (o != kInvalidCornerIndex && o.value() > c) split[c] = split[o.value()] = split_edge(rng);
  }
  if (boundary_split_probability > 0) {
    std::bernoulli_distribution split_boundary_edge(boundary_split_probability);
    for (uint32_t c = 0; c < coarse.num_corners(); ++c) {
      if (coarse.Opposite(CornerIndex(c)) == kInvalidCornerIndex) split[c] = split_boundary_edge(rng);
    }
  }
  std::vector<uint8_t> codes(coarse.num_faces());
  for (uint32_t f = 0; f < coarse.num_faces(); ++f) {
    uint8_t mask = 0;
    for (int i = 0; i < 3; ++i)
      mask |= static_cast<uint8_t>(split[3 * f + (i + 2) % 3] << i);  // e_i is opposite corner i + 2
    codes[f] = CaseCode(mask, static_cast<uint8_t>(rng() & 1u));
  }
  return codes;
}

IndexedMesh SubdivideRandomly(const IndexedMesh &mesh, int times, double split_probability,
                              double boundary_split_probability, uint32_t seed) {
  IndexedMesh m = mesh;
  for (int k = 0; k < times; ++k) {
    const CornerTable table = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
    const std::vector<uint8_t> codes =
        RandomSubdivisionCodes(table, split_probability, boundary_split_probability, seed + static_cast<uint32_t>(k));
    const SubdivisionResult r = Subdivide(table, codes).value();
    for (const auto &parents : r.parents) {
      const Position &a = m.positions[parents[0].value()], &b = m.positions[parents[1].value()];
      m.positions.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2});
    }
    m.faces = r.mesh.Faces();
  }
  return m;
}

IndexedMesh IcosphereWithHole(int times) {
  IndexedMesh m = Icosahedron();
  m.faces.erase(m.faces.begin());
  return SubdivideUniformly(m, times, true);
}

IndexedMesh Grid(int n) {
  IndexedMesh m;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) m.positions.push_back({static_cast<float>(i) / n, static_cast<float>(j) / n, 0.0f});
  }
  auto id = [&](int i, int j) { return static_cast<uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      m.faces.push_back(F(id(i, j), id(i + 1, j), id(i + 1, j + 1)));
      m.faces.push_back(F(id(i, j), id(i + 1, j + 1), id(i, j + 1)));
    }
  }
  return m;
}

IndexedMesh DoubleCone(int n) {
  IndexedMesh m;
  for (int i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * i / n;  // 2 pi i / n
    m.positions.push_back({static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f});
  }
  m.positions.push_back({0.0f, 0.0f, 1.0f});
  m.positions.push_back({0.0f, 0.0f, -1.0f});
  const uint32_t top = static_cast<uint32_t>(n), bottom = top + 1;
  for (int i = 0; i < n; ++i) {
    const uint32_t a = static_cast<uint32_t>(i), b = static_cast<uint32_t>((i + 1) % n);
    m.faces.push_back(F(a, b, top));
    m.faces.push_back(F(b, a, bottom));
  }
  return m;
}

IndexedMesh Blob(int cells) {
  auto field = [](float x, float y, float z) {
    auto ball = [&](float cx, float cy, float cz, float r) {
      const float d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz);
      return r * r / (d2 + 1e-6f);
    };
    return 1.0f - (ball(-0.35f, 0, 0, 0.45f) + ball(0.4f, 0.1f, 0, 0.4f) + ball(0, 0.45f, 0.2f, 0.35f));
  };
  return MarchingTetrahedra(field, 1.2f, cells);
}

IndexedMesh GyroidBall(int cells, float periods) {
  const float k = periods * 3.14159265f;
  auto field = [k](float x, float y, float z) {
    const float gyroid =
        std::sin(k * x) * std::cos(k * y) + std::sin(k * y) * std::cos(k * z) + std::sin(k * z) * std::cos(k * x);
    return std::max(gyroid, std::sqrt(x * x + y * y + z * z) - 0.9f);
  };
  return MarchingTetrahedra(field, 1.0f, cells);
}

IndexedMesh GenusSurface(int genus, int cells) {
  // Tori of radii 0.55 and 0.3 whose centres are 1.3 apart: neighbours overlap, holes stay open.
  const float spacing = 1.3f, major = 0.55f, minor = 0.3f;
  const float extent = (genus - 1) / 2.0f * spacing + major + minor + 0.1f;
  auto field = [=](float x, float y, float z) {
    float best = 1e9f;
    for (int k = 0; k < genus; ++k) {
      const float cx = (k - (genus - 1) / 2.0f) * spacing;
      const float q = std::sqrt((x - cx) * (x - cx) + y * y) - major;
      best = std::min(best, std::sqrt(q * q + z * z) - minor);
    }
    return best;
  };
  return MarchingTetrahedra(field, extent, cells);
}

}  // namespace testdata
}  // namespace draco_iwavelet
