// libFuzzer target: a small triangle mesh built from the fuzz bytes (structured: the bytes are read as
// choices, never as a file), encoded by draco_iwavelet::Encoder and decoded by the facade, with abort()
// on any violated property. Build: IWAVELET_BUILD_FUZZERS (clang, libFuzzer); replay:
// fuzz_replay_round_trip.
//
// The bytes, read in order (missing bytes read as 0):
//   qp byte         qp = 1 + b % 20; the format written: the current one for b / 20 = 0 or 6 and up, else
//                   0.(9 - b / 20): 0.8 to 0.4 (0.4 and 0.5, which carry no attribute, only for positions)
//   options byte    bits 0-1 progression (auto, all levels, smallest; 3: auto), bit 2 no checksums,
//                   bit 3 a fixed compression level (then a byte, % 11), bits 4-6 the shape, bit 7 a
//                   byte of coordinate offset follows the scale
//   scale byte      coordinates times 2^((b % 33) - 16)
//   attribute byte  (after the offset byte, when there is one) 0: positions only; else bit 0 a float
//                   TEX_COORD, bit 1 a float NORMAL, bit 2 a COLOR (bit 3: uint8 RGBA normalized, else
//                   float RGB), bit 7 an int16 GENERIC (carried exactly), bit 6 per-vertex noise on every
//                   value (no affine map fits), bits 4-5 the float bits (0: the encoder's defaults, 1: 0
//                   bits, floats carried exactly, 2: few bits, 3: a byte follows: b % 31 bits for all,
//                   normals at least 2); then, when not 0, a seam density byte d and a seed byte h: face f
//                   is in chart 1..3 with probability d / 256 (a hash of f and h), else chart 0, and each
//                   chart has values of its own on its corners, so seams run along the charts' borders
//   shape 0-2       a soup: a byte of vertex count (1 + b: 1..256), two of face count (1 + (u16 % 512)),
//                   then 3 coordinates a vertex (shape 0: int8, 1: int16, 2: a control byte, < 64 repeats
//                   vertex ctl % i's position, else an int8 triple) and 3 index bytes a face (% count)
//   shape 3-7       a generated surface (grid, torus, icosphere, double cone, random irregular
//                   subdivision; a parameter byte or two), then up to 64 edits of 4 bytes: move a
//                   coordinate, give a vertex another's position, flip, delete, duplicate or degenerate
//                   a face, merge two vertices (non-manifold), add a face
// Checked: (a) encoding twice gives the same bytes (or the same refusal); a refusal only for a mesh
// Draco's own round trip keeps no triangle of; (b) the stream decodes; (c) lossless: the decoded
// triangles over positions, as a multiset of oriented triangles, equal Draco's edgebreaker round trip at
// the same qp (testdata::DracoRoundTrip), with the same vertex and face counts; with attributes, Draco's
// round trip at the same bits (testdata::DracoRoundTripMesh) and every corner's position and attribute
// values equal (testdata::CornerTuples), up to 16 bits (above, Draco's encoder is too slow: the triangles
// against Draco's round trip of the positions alone); the encoder's statistics agree with the stream, the
// decoded mesh has every attribute; (d) every level end Inspect finds decodes with DecodePrefix to that
// level (with every attribute), one byte less to the level before, and the last to the mesh of Decode.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "draco/core/encoder_buffer.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/iwavelet_tuning.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "fuzz/fuzz_common.h"
#include "testdata/draco_reference.h"
#include "testdata/generators.h"

namespace {

using draco_iwavelet::Face;
using draco_iwavelet::IndexedMesh;
using draco_iwavelet::Position;
using draco_iwavelet::VertexIndex;
using draco_iwavelet::fuzz::CheckedPlainMesh;
using draco_iwavelet::fuzz::PlainMesh;
namespace testdata = draco_iwavelet::testdata;

constexpr uint32_t kMaxVertices = 256;
constexpr uint32_t kMaxFaces = 512;

// The fuzz bytes as a sequence of choices; past the end every byte reads 0.
class Choices {
 public:
  Choices(const uint8_t *data, size_t size) : data_(data), size_(size) {}
  uint8_t U8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint16_t U16() { return static_cast<uint16_t>(U8() | (U8() << 8)); }
  int8_t I8() { return static_cast<int8_t>(U8()); }
  int16_t I16() { return static_cast<int16_t>(U16()); }
  size_t remaining() const { return size_ - pos_; }

 private:
  const uint8_t *data_;
  size_t size_;
  size_t pos_ = 0;
};

Face MakeFace(uint32_t a, uint32_t b, uint32_t c) { return {VertexIndex(a), VertexIndex(b), VertexIndex(c)}; }

IndexedMesh Soup(Choices *in, int kind) {
  IndexedMesh m;
  const uint32_t num_vertices = 1 + in->U8();
  const uint32_t num_faces = 1 + in->U16() % kMaxFaces;
  m.positions.resize(num_vertices);
  for (uint32_t v = 0; v < num_vertices; ++v) {
    Position &p = m.positions[v];
    if (kind == 1) {
      for (float &x : p) x = in->I16();
    } else if (kind == 2 && v > 0) {
      const uint8_t control = in->U8();
      if (control < 64) {
        p = m.positions[control % v];
      } else {
        for (float &x : p) x = in->I8();
      }
    } else {
      for (float &x : p) x = in->I8();
    }
  }
  m.faces.resize(num_faces);
  for (Face &f : m.faces) {
    for (int i = 0; i < 3; ++i) f[i] = VertexIndex(in->U8() % num_vertices);
  }
  return m;
}

IndexedMesh Generated(Choices *in, int shape) {
  const uint8_t a = in->U8(), b = in->U8();
  switch (shape) {
    case 3:  // a flat grid, 2..11 quads a side (boundary, valence 6 inside)
      return testdata::Grid(2 + a % 10);
    case 4: {  // a torus of nu x nv <= 256 vertices, 3..16 each way
      const int nu = 3 + a % 14, nv = 3 + b % 14;
      return nu * nv <= static_cast<int>(kMaxVertices) ? testdata::Torus(nu, nv, 1.0f, 0.25f + (b >> 4) / 32.0f)
                                                       : testdata::Torus(nu, 256 / nu, 1.0f, 0.4f);
    }
    case 5:  // the icosahedron subdivided 0..2 times, closed or with a hole
      return a & 4 ? testdata::IcosphereWithHole(a % 3)
                   : testdata::SubdivideUniformly(testdata::Icosahedron(), a % 3, true);
    case 6:  // two apexes about a ring of 3..254 vertices
      return testdata::DoubleCone(3 + a % 252);
    default: {  // random irregular subdivision (what the hierarchy inverts), with boundary splits
      IndexedMesh base = a % 4 == 0   ? testdata::Icosahedron()
                         : a % 4 == 1 ? testdata::IcosphereWithHole(0)
                         : a % 4 == 2 ? testdata::Grid(3)
                                      : testdata::Torus(4, 4, 1.0f, 0.4f);
      const int times = 1 + ((a >> 2) & 1);
      return testdata::SubdivideRandomly(base, times, (b & 15) / 15.0, (b >> 4) / 15.0, in->U8());
    }
  }
}

// Up to 64 edits of 4 bytes each on a generated surface.
void Edit(Choices *in, IndexedMesh *m) {
  const int edits = std::min<int>(64, static_cast<int>(in->remaining() / 4));
  for (int e = 0; e < edits; ++e) {
    const uint8_t op = in->U8(), x = in->U8(), y = in->U8(), z = in->U8();
    const uint32_t nv = static_cast<uint32_t>(m->positions.size());
    const uint32_t nf = static_cast<uint32_t>(m->faces.size());
    switch (op % 8) {
      case 0:  // move one coordinate by a multiple of 1/512
        m->positions[x % nv][y % 3] += static_cast<int8_t>(z) / 512.0f;
        break;
      case 1:  // a second vertex at the same position
        m->positions[x % nv] = m->positions[y % nv];
        break;
      case 2:  // a face turned over
        std::swap(m->faces[(x | y << 8) % nf][1], m->faces[(x | y << 8) % nf][2]);
        break;
      case 3:  // a face removed (a hole)
        if (nf > 1) m->faces.erase(m->faces.begin() + (x | y << 8) % nf);
        break;
      case 4:  // a face twice (a non-manifold edge)
        if (nf < kMaxFaces) m->faces.push_back(m->faces[(x | y << 8) % nf]);
        break;
      case 5:  // a face with a repeated vertex
        m->faces[(x | y << 8) % nf][1 + z % 2] = m->faces[(x | y << 8) % nf][z % 2];
        break;
      case 6:  // vertex y merged into vertex x (pinches, degenerate faces)
        for (Face &f : m->faces) {
          for (VertexIndex &v : f) {
            if (v.value() == y % nv) v = VertexIndex(x % nv);
          }
        }
        break;
      default:  // any new face
        if (nf < kMaxFaces) m->faces.push_back(MakeFace(x % nv, y % nv, z % nv));
        break;
    }
  }
}

// The attributes the attribute byte asks for (see the top).
struct AttributeChoice {
  uint8_t flags = 0;  // the attribute byte
  uint8_t density = 0, seed = 0;
  int tex_bits = 10, normal_bits = 8, color_bits = 8;  // as EncodeOptions' defaults
  bool any() const { return flags != 0; }
};

AttributeChoice ReadAttributeChoice(Choices *in) {
  AttributeChoice a;
  a.flags = in->U8();
  if (!a.any()) return a;
  if ((a.flags & 0x87) == 0) a.flags |= 1;  // noise or bits alone: a TEX_COORD to carry them
  a.density = in->U8();
  a.seed = in->U8();
  switch ((a.flags >> 4) & 3) {
    case 0:
      break;
    case 1:
      a.tex_bits = a.normal_bits = a.color_bits = 0;
      break;
    case 2:
      a.tex_bits = 4, a.normal_bits = 3, a.color_bits = 2;
      break;
    default: {
      const int b = in->U8() % 31;
      a.tex_bits = a.color_bits = b;
      a.normal_bits = b == 1 ? 2 : b;
      break;
    }
  }
  return a;
}

uint32_t Hash(uint32_t x, uint32_t seed) {
  x = x * 0x9e3779b1u ^ (seed + 1) * 0x85ebca77u;
  x ^= x >> 15;
  x *= 0x2c1b3c6du;
  x ^= x >> 12;
  x *= 0x297a2d39u;
  x ^= x >> 15;
  return x;
}

// One attribute given per corner (and per vertex for the points of vertices without a face): each value
// as its bytes.
struct CornerAttribute {
  draco::GeometryAttribute::Type type;
  draco::DataType data_type;
  int components;
  bool normalized;
  std::vector<std::vector<uint8_t>> corner_values, vertex_values;
};

template <typename T>
std::vector<uint8_t> Bytes(const T *v, int n) {
  std::vector<uint8_t> out(sizeof(T) * n);
  std::memcpy(out.data(), v, out.size());
  return out;
}

// A draco::Mesh as Draco's readers leave one: positions one value per vertex of `m`, every attribute's
// values distinct, and one point per distinct (vertex, values) of a corner (plus one for each vertex
// without a face), so that points split exactly at the seams and vertices keep their identity.
std::unique_ptr<draco::Mesh> BuildAttributeMesh(const IndexedMesh &m, const std::vector<CornerAttribute> &attributes) {
  const size_t nv = m.positions.size(), nc = 3 * m.faces.size();
  // Each attribute's distinct values, and per corner / vertex the index of its value.
  std::vector<std::vector<std::vector<uint8_t>>> values(attributes.size());
  std::vector<std::vector<uint32_t>> corner_id(attributes.size()), vertex_id(attributes.size());
  for (size_t i = 0; i < attributes.size(); ++i) {
    std::map<std::vector<uint8_t>, uint32_t> index;
    const auto id = [&](const std::vector<uint8_t> &v) {
      const auto it = index.emplace(v, static_cast<uint32_t>(values[i].size()));
      if (it.second) values[i].push_back(v);
      return it.first->second;
    };
    for (const auto &v : attributes[i].corner_values) corner_id[i].push_back(id(v));
    for (const auto &v : attributes[i].vertex_values) vertex_id[i].push_back(id(v));
  }
  std::vector<uint8_t> used(nv, 0);
  for (const Face &f : m.faces) {
    for (const VertexIndex &v : f) used[v.value()] = 1;
  }
  std::map<std::vector<uint32_t>, uint32_t> point_of;
  std::vector<std::vector<uint32_t>> point_keys;
  const auto point = [&](const std::vector<uint32_t> &key) {
    const auto it = point_of.emplace(key, static_cast<uint32_t>(point_keys.size()));
    if (it.second) point_keys.push_back(key);
    return it.first->second;
  };
  std::vector<uint32_t> corner_point(nc);
  for (size_t c = 0; c < nc; ++c) {
    std::vector<uint32_t> key = {m.faces[c / 3][c % 3].value()};
    for (size_t i = 0; i < attributes.size(); ++i) key.push_back(corner_id[i][c]);
    corner_point[c] = point(key);
  }
  for (uint32_t v = 0; v < nv; ++v) {
    if (used[v]) continue;
    std::vector<uint32_t> key = {v};
    for (size_t i = 0; i < attributes.size(); ++i) key.push_back(vertex_id[i][v]);
    point(key);
  }
  const uint32_t num_points = static_cast<uint32_t>(point_keys.size());
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(num_points);
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(Position), 0);
  draco::PointAttribute *pos = mesh->attribute(mesh->AddAttribute(ga, false, static_cast<uint32_t>(nv)));
  for (uint32_t v = 0; v < nv; ++v) pos->SetAttributeValue(draco::AttributeValueIndex(v), m.positions[v].data());
  pos->SetExplicitMapping(num_points);
  for (uint32_t p = 0; p < num_points; ++p) {
    pos->SetPointMapEntry(draco::PointIndex(p), draco::AttributeValueIndex(point_keys[p][0]));
  }
  for (size_t i = 0; i < attributes.size(); ++i) {
    const CornerAttribute &a = attributes[i];
    const int stride = draco::DataTypeLength(a.data_type) * a.components;
    ga.Init(a.type, nullptr, static_cast<uint8_t>(a.components), a.data_type, a.normalized, stride, 0);
    draco::PointAttribute *att =
        mesh->attribute(mesh->AddAttribute(ga, false, static_cast<uint32_t>(values[i].size())));
    for (uint32_t k = 0; k < values[i].size(); ++k) {
      att->SetAttributeValue(draco::AttributeValueIndex(k), values[i][k].data());
    }
    att->SetExplicitMapping(num_points);
    for (uint32_t p = 0; p < num_points; ++p) {
      att->SetPointMapEntry(draco::PointIndex(p), draco::AttributeValueIndex(point_keys[p][1 + i]));
    }
  }
  mesh->SetNumFaces(m.faces.size());
  for (uint32_t f = 0; f < m.faces.size(); ++f) {
    mesh->SetFace(draco::FaceIndex(f),
                  {draco::PointIndex(corner_point[3 * f]), draco::PointIndex(corner_point[3 * f + 1]),
                   draco::PointIndex(corner_point[3 * f + 2])});
  }
  return mesh;
}

// The attributes of `choice` on `m` (positions final): smooth functions of the position per chart, a
// chart per face (seams along the charts' borders), optionally noise per vertex.
std::vector<CornerAttribute> MakeAttributes(const IndexedMesh &m, const AttributeChoice &choice) {
  std::vector<CornerAttribute> out;
  const size_t nv = m.positions.size(), nf = m.faces.size();
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (size_t v = 0; v < nv; ++v) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = v == 0 ? m.positions[v][k] : std::min<double>(lo[k], m.positions[v][k]);
      hi[k] = v == 0 ? m.positions[v][k] : std::max<double>(hi[k], m.positions[v][k]);
    }
  }
  // The position in [0, 1] per axis.
  const auto unit = [&](uint32_t v, double *q) {
    for (int k = 0; k < 3; ++k) q[k] = hi[k] > lo[k] ? (m.positions[v][k] - lo[k]) / (hi[k] - lo[k]) : 0.0;
  };
  std::vector<int> chart(nf, 0);
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t h = Hash(f, choice.seed);
    if ((h & 255) < choice.density) chart[f] = 1 + static_cast<int>((h >> 8) % 3);
  }
  const bool noisy = (choice.flags & 64) != 0;
  const auto noise = [&](uint32_t v, int k) {
    return noisy ? ((Hash(v * 4 + k, choice.seed) & 15) - 7.5) / 128.0 : 0.0;
  };
  const auto normalize = [](double *n) {
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 1e-12) || !std::isfinite(len)) {
      n[0] = n[1] = 0;
      n[2] = 1;
      return;
    }
    for (int k = 0; k < 3; ++k) n[k] /= len;
  };
  // value(vertex, chart, face or -1, out): one attribute's value, as doubles.
  const auto add = [&](draco::GeometryAttribute::Type type, draco::DataType data_type, int components, bool normalized,
                       const std::function<void(uint32_t, int, int64_t, double *)> &value) {
    CornerAttribute a{type, data_type, components, normalized, {}, {}};
    const auto bytes = [&](const double *x) {
      switch (data_type) {
        case draco::DT_FLOAT32: {
          float f[4];
          for (int k = 0; k < components; ++k) f[k] = static_cast<float>(x[k]);
          return Bytes(f, components);
        }
        case draco::DT_UINT8: {
          uint8_t b[4];
          for (int k = 0; k < components; ++k)
            b[k] = static_cast<uint8_t>(std::lround(std::min(255.0, std::max(0.0, x[k]))));
          return Bytes(b, components);
        }
        default: {  // DT_INT16
          int16_t b[4];
          for (int k = 0; k < components; ++k) {
            b[k] = static_cast<int16_t>(std::lround(std::min(32767.0, std::max(-32768.0, x[k]))));
          }
          return Bytes(b, components);
        }
      }
    };
    double x[4];
    for (uint32_t f = 0; f < nf; ++f) {
      for (int i = 0; i < 3; ++i) {
        value(m.faces[f][i].value(), chart[f], f, x);
        a.corner_values.push_back(bytes(x));
      }
    }
    for (uint32_t v = 0; v < nv; ++v) {
      value(v, 0, -1, x);
      a.vertex_values.push_back(bytes(x));
    }
    out.push_back(std::move(a));
  };
  using GA = draco::GeometryAttribute;
  if (choice.flags & 1) {
    add(GA::TEX_COORD, draco::DT_FLOAT32, 2, false, [&](uint32_t v, int c, int64_t, double *x) {
      double q[3];
      unit(v, q);
      x[0] = (c == 0 ? q[0] : 0.5 * q[0] + 0.25 * c) + noise(v, 0);
      x[1] = (c == 0 ? q[1] : 0.5 * q[2] + 0.1 * c) + noise(v, 1);
    });
  }
  if (choice.flags & 2) {
    add(GA::NORMAL, draco::DT_FLOAT32, 3, false, [&](uint32_t v, int c, int64_t f, double *x) {
      double q[3];
      unit(v, q);
      for (int k = 0; k < 3; ++k) x[k] = q[k] - 0.5 + noise(v, k);
      if (c == 1 && f >= 0) {  // flat: the face's normal
        const Position &a = m.positions[m.faces[f][0].value()], &b = m.positions[m.faces[f][1].value()],
                       &d = m.positions[m.faces[f][2].value()];
        const double e[3] = {double{b[0]} - a[0], double{b[1]} - a[1], double{b[2]} - a[2]};
        const double g[3] = {double{d[0]} - a[0], double{d[1]} - a[1], double{d[2]} - a[2]};
        x[0] = e[1] * g[2] - e[2] * g[1];
        x[1] = e[2] * g[0] - e[0] * g[2];
        x[2] = e[0] * g[1] - e[1] * g[0];
      } else if (c == 2) {
        for (int k = 0; k < 3; ++k) x[k] = -x[k];
      } else if (c == 3) {
        x[0] = x[1] = 0;
        x[2] = 1;
      }
      normalize(x);
    });
  }
  if (choice.flags & 4) {
    const bool u8 = (choice.flags & 8) != 0;
    add(GA::COLOR, u8 ? draco::DT_UINT8 : draco::DT_FLOAT32, u8 ? 4 : 3, u8,
        [&](uint32_t v, int c, int64_t, double *x) {
          double q[3];
          unit(v, q);
          for (int k = 0; k < 3; ++k) x[k] = (c == 0 ? q[k] : 1.0 - q[(k + c) % 3]) + noise(v, k);
          if (u8) {
            for (int k = 0; k < 3; ++k) x[k] *= 255.0;
            x[3] = c == 0 ? 255.0 : 64.0 * c;
          }
        });
  }
  if (choice.flags & 128) {
    add(GA::GENERIC, draco::DT_INT16, 1, false, [&](uint32_t v, int c, int64_t, double *x) {
      x[0] = c * 1000.0 - 7.0 + (noisy ? static_cast<double>(Hash(v, choice.seed) % 5) : 0.0);
    });
  }
  return out;
}

IndexedMesh ToIndexed(const PlainMesh &p) {
  IndexedMesh m;
  m.positions.resize(p.num_points);
  for (uint32_t i = 0; i < p.num_points; ++i) std::memcpy(m.positions[i].data(), p.position_bits[i].data(), 12);
  m.faces.reserve(p.faces.size());
  for (const auto &f : p.faces) m.faces.push_back(MakeFace(f[0], f[1], f[2]));
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  Choices in(data, size);
  draco_iwavelet::EncodeOptions options;
  const uint8_t qp_byte = in.U8();
  options.position_quantization_bits = 1 + qp_byte % 20;
  const int older = qp_byte / 20;  // 1..5: formats 0.8 down to 0.4
  const uint8_t flags = in.U8();
  const int progression = flags & 3;
  options.progression = progression == 1   ? draco_iwavelet::Progression::kAllLevels
                        : progression == 2 ? draco_iwavelet::Progression::kSmallest
                                           : draco_iwavelet::Progression::kAuto;
  options.checksums = (flags & 4) == 0;
  if (flags & 8) options.compression_level = in.U8() % 11;
  options.threads = 1;
  const int shape = (flags >> 4) & 7;
  const float scale = std::ldexp(1.0f, static_cast<int>(in.U8() % 33) - 16);
  const float offset = (flags & 128) ? in.I8() * 4 * scale : 0.0f;
  const AttributeChoice attribute_choice = ReadAttributeChoice(&in);
  const bool with_attributes = attribute_choice.any();
  if (with_attributes) {
    options.attribute_quantization_bits[draco::GeometryAttribute::TEX_COORD] = attribute_choice.tex_bits;
    options.attribute_quantization_bits[draco::GeometryAttribute::NORMAL] = attribute_choice.normal_bits;
    options.attribute_quantization_bits[draco::GeometryAttribute::COLOR] = attribute_choice.color_bits;
  }

  IndexedMesh mesh;
  if (shape <= 2) {
    mesh = Soup(&in, shape);
  } else {
    mesh = Generated(&in, shape);
    Edit(&in, &mesh);
  }
  FUZZ_CHECK(mesh.positions.size() <= kMaxVertices + 2 && mesh.faces.size() <= kMaxFaces);
  for (Position &p : mesh.positions) {
    for (float &x : p) x = x * scale + offset;
  }
  const std::unique_ptr<draco::Mesh> input = with_attributes
                                                 ? BuildAttributeMesh(mesh, MakeAttributes(mesh, attribute_choice))
                                                 : draco_iwavelet::ToDracoMesh(mesh.positions, mesh.faces);
  const int qp = options.position_quantization_bits;
  const int input_attributes = input->num_attributes() - 1;
  draco_iwavelet::Encoder::Tuning tuning;
  if (older >= 1 && older <= 5 && (older <= 3 || !with_attributes))
    tuning.format_minor = draco_iwavelet::kFormatVersionMinor - older;

  // (a) Deterministic: two encoders, the same bytes or the same refusal.
  draco::EncoderBuffer stream, again;
  draco_iwavelet::Encoder encoder, second;
  encoder.SetOptions(options);
  second.SetOptions(options);
  encoder.SetTuning(tuning);
  second.SetTuning(tuning);
  const draco::Status status = encoder.EncodeMeshToBuffer(*input, &stream);
  const draco::Status status_again = second.EncodeMeshToBuffer(*input, &again);
  FUZZ_CHECK(status.ok() == status_again.ok());
  // Draco's round trip at the same settings: positions only, or the whole mesh with its attributes.
  std::unique_ptr<draco::Mesh> reference_mesh;
  // Above 16 bits Draco's own attribute encoder is too slow for a fuzzer (its symbol coder's tables grow
  // with the largest value: over a minute at 30 bits): then the reference is Draco's round trip of the
  // positions alone, and the attributes are checked for their consistency, not against Draco.
  const bool attribute_reference = with_attributes && std::max({attribute_choice.tex_bits, attribute_choice.normal_bits,
                                                                attribute_choice.color_bits}) <= 16;
  const auto round_trip = [&]() -> draco::StatusOr<IndexedMesh> {
    if (!with_attributes) return testdata::DracoRoundTrip(*input, qp);
    if (!attribute_reference)
      return testdata::DracoRoundTrip(*draco_iwavelet::ToDracoMesh(mesh.positions, mesh.faces), qp);
    testdata::AttributeBits bits;
    bits.position = qp;
    bits.tex_coord = attribute_choice.tex_bits;
    bits.normal = attribute_choice.normal_bits;
    bits.color = attribute_choice.color_bits;
    DRACO_ASSIGN_OR_RETURN(reference_mesh, testdata::DracoRoundTripMesh(*input, bits));
    if (reference_mesh->num_faces() == 0) return IndexedMesh();  // no triangle
    return draco_iwavelet::FromDracoMesh(*reference_mesh);
  };
  auto reference = round_trip();
  static const bool verbose = std::getenv("IWAVELET_FUZZ_VERBOSE") != nullptr;
  if (verbose) {
    std::fprintf(stderr, "round trip: shape %d, %zu vertices, %zu faces, qp %d, %d attributes (byte %u): %s", shape,
                 mesh.positions.size(), mesh.faces.size(), qp, input_attributes, attribute_choice.flags,
                 status.ok() ? "" : status.error_msg_string().c_str());
    if (status.ok()) {
      std::fprintf(stderr, "%zu bytes, %u levels, %u vertices, %u faces (base %u), %s", stream.size(),
                   encoder.last_stats().levels, encoder.last_stats().vertices, encoder.last_stats().faces,
                   encoder.last_stats().base_faces, encoder.last_stats().predictor);
    }
    std::fprintf(stderr, "\n");
  }
  if (!status.ok()) {
    const std::string message = status.error_msg_string();
    FUZZ_CHECK(!message.empty());
    FUZZ_CHECK(message == status_again.error_msg_string());
    // Refused only what Draco's own round trip keeps no triangle of.
    FUZZ_CHECK_MSG(!reference.ok() || reference.value().faces.empty(),
                   "the encoder refuses a mesh Draco round-trips (" +
                       std::to_string(reference.ok() ? reference.value().faces.size() : 0) + " faces): " + message);
    return 0;
  }
  FUZZ_CHECK(stream.size() == again.size());
  FUZZ_CHECK(std::memcmp(stream.data(), again.data(), stream.size()) == 0);
  FUZZ_CHECK_MSG(reference.ok(),
                 "the encoder codes a mesh Draco's round trip fails on: " + reference.status().error_msg_string());
  const uint8_t *bytes = reinterpret_cast<const uint8_t *>(stream.data());
  const size_t length = stream.size();
  const draco_iwavelet::EncodeStats &stats = encoder.last_stats();
  FUZZ_CHECK(stats.total_bytes == length);

  // (b) It decodes.
  draco_iwavelet::Decoder decoder;
  auto decoded = decoder.Decode(bytes, length);
  FUZZ_CHECK_MSG(decoded.ok(), "the encoder's stream does not decode: " + decoded.status().error_msg_string());
  const PlainMesh decoded_mesh = CheckedPlainMesh(*decoded.value());
  FUZZ_CHECK(decoder.last_info().bytes_used == length);
  FUZZ_CHECK(decoder.last_info().level == static_cast<int>(stats.levels));
  FUZZ_CHECK(decoded_mesh.num_positions == stats.vertices && decoded_mesh.faces.size() == stats.faces);
  if (!with_attributes) FUZZ_CHECK(decoded_mesh.num_points == stats.vertices);
  FUZZ_CHECK_MSG(
      static_cast<int>(decoded_mesh.attributes.size()) == input_attributes,
      std::to_string(decoded_mesh.attributes.size()) + " attributes decoded of " + std::to_string(input_attributes));
  FUZZ_CHECK(stats.attribute_types.size() == decoded_mesh.attributes.size() && stats.dropped_attributes.empty());

  // (c) Lossless against Draco's round trip at the same qp (and attribute bits).
  IndexedMesh ours;
  if (with_attributes) {
    auto faces_over_positions = draco_iwavelet::FromDracoMesh(*decoded.value());
    FUZZ_CHECK_MSG(faces_over_positions.ok(), faces_over_positions.status().error_msg_string());
    ours = std::move(faces_over_positions).value();
    if (attribute_reference) {
      FUZZ_CHECK(reference_mesh != nullptr);
      FUZZ_CHECK_MSG(testdata::CornerTuples(*decoded.value()) == testdata::CornerTuples(*reference_mesh),
                     "the decoded corners (positions and attribute values) differ from Draco's round trip at qp " +
                         std::to_string(qp) + ", attribute byte " + std::to_string(attribute_choice.flags));
    }
  } else {
    ours = ToIndexed(decoded_mesh);
  }
  const IndexedMesh &theirs = reference.value();
  FUZZ_CHECK_MSG(
      ours.faces.size() == theirs.faces.size(),
      std::to_string(ours.faces.size()) + " faces decoded, Draco's round trip " + std::to_string(theirs.faces.size()));
  // Fewer vertices where faces were turned round (Draco splits where orientations disagree).
  FUZZ_CHECK_MSG(ours.positions.size() == theirs.positions.size() || (with_attributes && !attribute_reference) ||
                     (stats.reversed_faces > 0 && ours.positions.size() < theirs.positions.size()),
                 std::to_string(ours.positions.size()) + " vertices decoded, Draco's round trip " +
                     std::to_string(theirs.positions.size()));
  FUZZ_CHECK_MSG(draco_iwavelet::CanonicalTriangles(ours) == draco_iwavelet::CanonicalTriangles(theirs),
                 "the decoded triangles differ from Draco's round trip at qp " + std::to_string(qp));

  // (d) Every level end decodes as a prefix.
  draco_iwavelet::StreamError error = draco_iwavelet::StreamError::kNone;
  const auto inspected = draco_iwavelet::Inspect(bytes, length, &error);
  FUZZ_CHECK(inspected.ok());
  const draco_iwavelet::StreamInfo &info = inspected.value();
  FUZZ_CHECK(info.base_complete && info.num_levels == stats.levels && info.levels.size() == info.num_levels);
  // (0.4 has no checksums.)
  FUZZ_CHECK(info.trailing_bytes == 0 && info.checksums == (options.checksums && tuning.format_minor >= 5));
  FUZZ_CHECK(info.version_minor == tuning.format_minor && info.quantization_bits == qp);
  FUZZ_CHECK(stats.level_end_bytes.size() == info.levels.size() + 1);
  for (size_t k = 0; k <= info.levels.size(); ++k) {
    const size_t end = k == 0 ? info.base_end : info.levels[k - 1].end;
    FUZZ_CHECK(stats.level_end_bytes[k] == end);
    draco_iwavelet::DecodeOptions whole;  // the last whole level (a level cut short: the decode fuzzer's)
    whole.partial_level = false;
    draco_iwavelet::Decoder prefix;
    prefix.SetOptions(whole);
    auto level = prefix.DecodePrefix(bytes, end);
    FUZZ_CHECK_MSG(level.ok(), "the prefix to level " + std::to_string(k) + " (" + std::to_string(end) +
                                   " bytes) does not decode: " + level.status().error_msg_string());
    FUZZ_CHECK(prefix.last_info().level == static_cast<int>(k));
    FUZZ_CHECK(prefix.last_info().bytes_used == end);
    const PlainMesh level_mesh = CheckedPlainMesh(*level.value());
    FUZZ_CHECK(level_mesh.attributes.size() == decoded_mesh.attributes.size());
    if (k == info.levels.size()) {
      FUZZ_CHECK(level_mesh == decoded_mesh);
      FUZZ_CHECK(prefix.last_info().next_level_end == 0);
    } else {
      FUZZ_CHECK(prefix.last_info().next_level_end == 0 || prefix.last_info().next_level_end == info.levels[k].end);
    }
    // One byte short of this level's end: the level before (or, for the base, truncated).
    draco_iwavelet::Decoder short_prefix;
    short_prefix.SetOptions(whole);
    auto shorter = short_prefix.DecodePrefix(bytes, end - 1);
    if (k == 0) {
      FUZZ_CHECK(!shorter.ok() && short_prefix.last_info().error == draco_iwavelet::StreamError::kTruncated);
    } else {
      FUZZ_CHECK_MSG(shorter.ok(), "the prefix one byte short of level " + std::to_string(k) +
                                       " does not decode: " + shorter.status().error_msg_string());
      FUZZ_CHECK(short_prefix.last_info().level == static_cast<int>(k) - 1);
      FUZZ_CHECK(short_prefix.last_info().next_level_end == 0 || short_prefix.last_info().next_level_end == end);
      CheckedPlainMesh(*shorter.value());
    }
  }
  return 0;
}
