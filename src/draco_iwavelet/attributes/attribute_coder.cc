#include "draco_iwavelet/attributes/attribute_coder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "draco/attributes/geometry_attribute.h"
#include "draco/compression/attributes/normal_compression_utils.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

constexpr uint32_t kUnset = UINT32_MAX;

__extension__ typedef __int128 Int128;  // the tangent's fixed-point products (GCC and Clang)

// Seam flag contexts: the fine edge lies on a coarse edge that was no seam / was a seam; lies inside a
// coarse face; lies on a coarse edge its face's parent does not hold (a swap moved it); the base.
constexpr int kOnPlainEdge = 0, kOnSeamEdge = 1, kInside = 2, kUnmatched = 3, kBaseSeam = 4;
// Value classes: a coarse vertex's changed value; a new vertex's, by the bit length of its parents'
// difference (1 + 0..15); a base vertex's.
constexpr int kChangedClass = 0, kBaseClass = 17;

// floor(a / b) for b > 0.
inline int64_t FloorDiv(int64_t a, int64_t b) {
  const int64_t q = a / b, r = a % b;
  return q - (r < 0 ? 1 : 0);
}

// floor(sqrt(x)) for 0 <= x < 2^62, exactly (Newton's iteration on integers).
inline int64_t IntSqrt(int64_t x) {
  if (x <= 0) return 0;
  int64_t r = static_cast<int64_t>(uint64_t{1} << ((BitLength(static_cast<uint64_t>(x)) + 1) / 2));
  while (true) {
    const int64_t next = (r + x / r) / 2;
    if (next >= r) break;
    r = next;
  }
  while (r * r > x) --r;
  while ((r + 1) * (r + 1) <= x) ++r;
  return r;
}

// The third corner of face `face`, whose other two are a and b (distinct).
inline CornerIndex ThirdCorner(uint32_t face, CornerIndex a, CornerIndex b) {
  return CornerIndex(3 * face + 3 - (a.value() - 3 * face) - (b.value() - 3 * face));
}

// The corner of coarse face `face` at vertex v, or kInvalidCornerIndex.
inline CornerIndex CornerAt(const CornerTable &t, uint32_t face, VertexIndex v) {
  const CornerIndex c = FirstCorner(FaceIndex(face));
  if (t.Vertex(c) == v) return c;
  if (t.Vertex(c + 1) == v) return c + 1;
  if (t.Vertex(c + 2) == v) return c + 2;
  return kInvalidCornerIndex;
}

// The affine prediction of a new vertex at position m from the coarse triangle (a, b, x): m - a written
// as s (b - a) + t (x - a) in the least-squares sense, the same s and t applied to the values. All in
// integers. False when the triangle is degenerate or m lies far outside it (the caller falls back).
struct AffineWeights {
  int64_t s = 0, t = 0, det = 1;  // s / det and t / det, det in [2^23, 2^24) or smaller when exact
};
inline bool Affine(const IntPosition &pa, const IntPosition &pb, const IntPosition &px, const IntPosition &pm,
                   AffineWeights *w) {
  int64_t e1[3], e2[3], d[3];
  uint64_t big = 0;
  for (int i = 0; i < 3; ++i) {
    e1[i] = int64_t{pb[i]} - pa[i];
    e2[i] = int64_t{px[i]} - pa[i];
    d[i] = int64_t{pm[i]} - pa[i];
    big |= Abs64(e1[i]) | Abs64(e2[i]) | Abs64(d[i]);
  }
  const int bits = BitLength(big);
  if (bits > 14) {
    for (int i = 0; i < 3; ++i) {
      e1[i] = ShiftTowardZero(e1[i], bits - 14);
      e2[i] = ShiftTowardZero(e2[i], bits - 14);
      d[i] = ShiftTowardZero(d[i], bits - 14);
    }
  }
  int64_t a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;  // each below 3 * 2^28
  for (int i = 0; i < 3; ++i) {
    a11 += e1[i] * e1[i];
    a12 += e1[i] * e2[i];
    a22 += e2[i] * e2[i];
    b1 += e1[i] * d[i];
    b2 += e2[i] * d[i];
  }
  int64_t det = a11 * a22 - a12 * a12;  // below 2^60
  if (det <= 0) return false;
  int64_t s = a22 * b1 - a12 * b2, t = a11 * b2 - a12 * b1;
  if (Abs64(s) > 4 * static_cast<uint64_t>(det) || Abs64(t) > 4 * static_cast<uint64_t>(det)) return false;
  const int r = BitLength(static_cast<uint64_t>(det)) - 24;
  if (r > 0) {
    det >>= r;
    s = ShiftTowardZero(s, r);
    t = ShiftTowardZero(t, r);
  }
  *w = {s, t, det};
  return true;
}

// (q - p) x (r - p) with both differences shifted toward zero until each fits in `bits` bits (products
// below 2^(2 bits + 1)).
inline void ReducedCross(const IntPosition &p, const IntPosition &q, const IntPosition &r, int bits, int64_t *n) {
  int64_t a[3], b[3];
  uint64_t big = 0;
  for (int k = 0; k < 3; ++k) {
    a[k] = int64_t{q[k]} - p[k];
    b[k] = int64_t{r[k]} - p[k];
    big |= Abs64(a[k]) | Abs64(b[k]);
  }
  const int excess = BitLength(big) - bits;
  if (excess > 0) {
    for (int k = 0; k < 3; ++k) {
      a[k] = ShiftTowardZero(a[k], excess);
      b[k] = ShiftTowardZero(b[k], excess);
    }
  }
  n[0] = a[1] * b[2] - a[2] * b[1];
  n[1] = a[2] * b[0] - a[0] * b[2];
  n[2] = a[0] * b[1] - a[1] * b[0];
}

// The normal of a wedge from the level's positions as an integer vector of L1 norm center_value: the sum
// of its faces' area-weighted normals (the corners' cross products), normalized with Draco's integer
// canonicalization, all in integers.
void GeometricNormal(const CornerTable &fine, const std::vector<IntPosition> &positions,
                     const std::vector<uint32_t> &corners, const draco::OctahedronToolBox &octahedron,
                     int32_t *vector) {
  // Each cross product below 2^(2 bits + 1), their sum below 2^62.
  const int bits = std::max(1, (60 - BitLength(corners.size())) / 2);
  int64_t n[3] = {0, 0, 0};
  for (const uint32_t i : corners) {
    const CornerIndex c(i);
    int64_t face[3];
    ReducedCross(positions[fine.Vertex(c).value()], positions[fine.Vertex(Next(c)).value()],
                 positions[fine.Vertex(Previous(c)).value()], bits, face);
    for (int k = 0; k < 3; ++k) n[k] += face[k];
  }
  // Below 2^31 before the canonicalization multiplies by its center value (below 2^30).
  const int length = BitLength(Abs64(n[0]) | Abs64(n[1]) | Abs64(n[2]));
  const int excess = length - 31;
  int64_t v[3];
  for (int k = 0; k < 3; ++k) v[k] = excess > 0 ? ShiftTowardZero(n[k], excess) : n[k];
  octahedron.CanonicalizeIntegerVector(v);
  for (int k = 0; k < 3; ++k) vector[k] = static_cast<int32_t>(v[k]);
}

// Draco's octahedral coordinates are one-to-one on the vectors of L1 norm center_value (OctahedralToVector
// inverts them), but jump where a normal crosses the square's outer edges (there
// lie five of the six axis directions). So a normal's residual is taken in a frame of its prediction p:
// the axis of p's largest |component| first and made non-negative, so that p sits near the square's
// centre and a nearby normal around it.
struct NormalFrame {
  int axis = 0, sign = 1;
  explicit NormalFrame(const int32_t *p) {
    const int32_t a0 = std::abs(p[0]), a1 = std::abs(p[1]), a2 = std::abs(p[2]);
    axis = a1 > a0 ? 1 : 0;
    if (a2 > std::max(a0, a1)) axis = 2;
    sign = p[axis] < 0 ? -1 : 1;
  }
  void To(const int32_t *v, int32_t *u) const {
    u[0] = sign * v[axis];
    u[1] = v[(axis + 1) % 3];
    u[2] = v[(axis + 2) % 3];
  }
  void From(const int32_t *u, int32_t *v) const {
    v[axis] = sign * u[0];
    v[(axis + 1) % 3] = u[1];
    v[(axis + 2) % 3] = u[2];
  }
};

// A face's normal (its corners' cross product) with every component below 2^13 in magnitude.
void SmallFaceNormal(const CornerTable &t, const std::vector<IntPosition> &positions, FaceIndex f, int64_t *n) {
  const Face v = t.FaceVertices(f);
  ReducedCross(positions[v[0].value()], positions[v[1].value()], positions[v[2].value()], 28, n);
  const int over = BitLength(Abs64(n[0]) | Abs64(n[1]) | Abs64(n[2])) - 13;
  if (over > 0) {
    for (int k = 0; k < 3; ++k) n[k] = ShiftTowardZero(n[k], over);
  }
}

// How two faces with these normals (SmallFaceNormal) meet: 0 nearly flat (within about 7 degrees: cos^2 at
// least 63/64), 1 at a sharper angle, 2 folded back (90 degrees or more, or a degenerate face). Seams
// of normals lie on creases; integers only (products below 2^61).
int DihedralClass(const std::array<int32_t, 3> &n1, const std::array<int32_t, 3> &n2) {
  const int64_t dot = int64_t{n1[0]} * n2[0] + int64_t{n1[1]} * n2[1] + int64_t{n1[2]} * n2[2];
  const int64_t l1 = int64_t{n1[0]} * n1[0] + int64_t{n1[1]} * n1[1] + int64_t{n1[2]} * n1[2];
  const int64_t l2 = int64_t{n2[0]} * n2[0] + int64_t{n2[1]} * n2[1] + int64_t{n2[2]} * n2[2];
  if (dot <= 0 || l1 == 0 || l2 == 0) return 2;
  // 64 dot^2 >= 63 l1 l2, with dot^2 and l1 l2 below 2^55 (each |n_k| < 2^13).
  return 64 * dot * dot >= 63 * l1 * l2 ? 0 : 1;
}

// floor(a / b) for b > 0, in 128 bits.
inline Int128 FloorDiv128(Int128 a, Int128 b) {
  const Int128 q = a / b, r = a % b;
  return q - (r < 0 ? 1 : 0);
}

// A finite float as m 2^e with m an integer of at most 24 bits (exact: frexp and ldexp do not round).
inline void FloatParts(float x, int64_t *m, int *e) {
  int exponent = 0;
  const float mantissa = std::frexp(x, &exponent);
  *m = static_cast<int64_t>(std::ldexp(mantissa, 24));
  *e = exponent - 24;
}

// round(num 2^shift / den) for den > 0, or false when it is 2^62 or more in magnitude.
inline bool RoundScaled(Int128 num, int shift, Int128 den, int64_t *out) {
  if (num == 0) {
    *out = 0;
    return true;
  }
  if (shift > 64 || shift < -64) {
    if (shift < 0) {
      *out = 0;
      return true;
    }
    return false;
  }
  if (shift >= 0) {
    num *= static_cast<Int128>(1) << shift;  // |num| below 2^56 before: below 2^120
  } else {
    den *= static_cast<Int128>(1) << -shift;
  }
  const Int128 q = FloorDiv128(2 * num + den, 2 * den);
  if (q >= (static_cast<Int128>(1) << 62) || q <= -(static_cast<Int128>(1) << 62)) return false;
  *out = static_cast<int64_t>(q);
  return true;
}

// The direction in which a wedge's texture coordinate u grows over the surface (the tangent of glTF and
// MikkTSpace): per face of the wedge, with e1, e2 its edges from the vertex and (du, dv) the texture
// coordinates' differences along them, (e1 dv2 - e2 dv1) det / |det| (the exact tangent times the face's
// area in the texture, det = du1 dv2 - du2 dv1), summed; then made orthogonal to `normal` when given
// (an integer vector). Differences reduced to 15 bits over the whole wedge (products below 2^32, sums
// below 2^62 for any wedge of a stream). *area_bits gets the bit length of the wedge's area in the texture
// (the sum of |det|, in the coded units): small triangles in the texture make a noisier direction, so it
// is the residuals' context. False when the sum is the null vector.
bool TextureTangent(const CornerTable &fine, const std::vector<IntPosition> &positions,
                    const std::vector<uint32_t> &corners, const AttributeSource &uv, const int32_t *normal, int64_t *g,
                    int *area_bits) {
  uint64_t area = 0;
  uint64_t big_p = 0, big_u = 0;
  for (const uint32_t i : corners) {
    const CornerIndex c(i);
    const IntPosition &p = positions[fine.Vertex(c).value()];
    const int32_t *u = uv.values + size_t{uv.corner_value[i]} * 2;
    for (const CornerIndex &d : {Next(c), Previous(c)}) {
      const IntPosition &q = positions[fine.Vertex(d).value()];
      const int32_t *w = uv.values + size_t{uv.corner_value[d.value()]} * 2;
      for (int k = 0; k < 3; ++k) big_p |= Abs64(int64_t{q[k]} - p[k]);
      big_u |= Abs64(int64_t{w[0]} - u[0]) | Abs64(int64_t{w[1]} - u[1]);
    }
  }
  const int shift_p = std::max(0, BitLength(big_p) - 15), shift_u = std::max(0, BitLength(big_u) - 15);
  g[0] = g[1] = g[2] = 0;
  for (const uint32_t i : corners) {
    const CornerIndex c(i), n = Next(c), r = Previous(c);
    const IntPosition &p = positions[fine.Vertex(c).value()], &pn = positions[fine.Vertex(n).value()],
                      &pr = positions[fine.Vertex(r).value()];
    const int32_t *u = uv.values + size_t{uv.corner_value[i]} * 2;
    const int32_t *un = uv.values + size_t{uv.corner_value[n.value()]} * 2;
    const int32_t *ur = uv.values + size_t{uv.corner_value[r.value()]} * 2;
    const int64_t du1 = ShiftTowardZero(int64_t{un[0]} - u[0], shift_u),
                  dv1 = ShiftTowardZero(int64_t{un[1]} - u[1], shift_u);
    const int64_t du2 = ShiftTowardZero(int64_t{ur[0]} - u[0], shift_u),
                  dv2 = ShiftTowardZero(int64_t{ur[1]} - u[1], shift_u);
    const int64_t det = du1 * dv2 - du2 * dv1;
    if (det == 0) continue;
    area += Abs64(det);
    for (int k = 0; k < 3; ++k) {
      const int64_t e1 = ShiftTowardZero(int64_t{pn[k]} - p[k], shift_p),
                    e2 = ShiftTowardZero(int64_t{pr[k]} - p[k], shift_p);
      const int64_t t = e1 * dv2 - e2 * dv1;
      g[k] += det > 0 ? t : -t;
    }
  }
  if (normal != nullptr) {
    // g (n.n) - n (g.n), with g below 2^24 and n below 2^15 in magnitude (products below 2^57).
    int64_t n[3] = {normal[0], normal[1], normal[2]};
    const int over_n = BitLength(Abs64(n[0]) | Abs64(n[1]) | Abs64(n[2])) - 15;
    if (over_n > 0) {
      for (int k = 0; k < 3; ++k) n[k] = ShiftTowardZero(n[k], over_n);
    }
    const int over_g = BitLength(Abs64(g[0]) | Abs64(g[1]) | Abs64(g[2])) - 24;
    if (over_g > 0) {
      for (int k = 0; k < 3; ++k) g[k] = ShiftTowardZero(g[k], over_g);
    }
    const int64_t nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2], gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    if (nn != 0) {
      for (int k = 0; k < 3; ++k) g[k] = g[k] * nn - n[k] * gn;
    }
  }
  *area_bits = BitLength(area) + 2 * shift_u;
  return g[0] != 0 || g[1] != 0 || g[2] != 0;
}

struct EncodeSide {
  static constexpr bool kDecoding = false;
  EncodeSide(std::vector<uint8_t> *out, const uint32_t *coarse, const uint32_t *fine, const std::vector<int32_t> &v)
      : rc(out), coarse_value(coarse), fine_value(fine), values(v) {}
  RangeEncoder rc;
  const uint32_t *coarse_value;
  const uint32_t *fine_value;
  const std::vector<int32_t> &values;
};

struct DecodeSide {
  static constexpr bool kDecoding = true;
  DecodeSide(const uint8_t *data, size_t size, const uint32_t *coarse, std::vector<uint32_t> *fine,
             std::vector<int32_t> *v)
      : rc(data, size), coarse_value(coarse), fine_value(fine), values(v) {}
  RangeDecoder rc;
  const uint32_t *coarse_value;
  std::vector<uint32_t> *fine_value;
  std::vector<int32_t> *values;
};

}  // namespace

// The vector of L1 norm center_value whose octahedral coordinates (Draco's
// IntegerVectorToQuantizedOctahedralCoords) are (s, t); false when no vector has them.
bool OctahedralToVector(const draco::OctahedronToolBox &octahedron, int32_t s, int32_t t, int32_t *v) {
  const int32_t c = octahedron.center_value(), m = octahedron.max_value();
  if (s < 0 || s > m || t < 0 || t > m) return false;
  // The coordinates before Draco's canonicalization of the square's edges, then both hemispheres.
  int32_t raw[6][2] = {{s, t}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}};  // (m, m) has all six
  int candidates = 1;
  if (s == m && t == m) {
    raw[candidates][0] = 0, raw[candidates++][1] = 0;
    raw[candidates][0] = 0, raw[candidates++][1] = m;
    raw[candidates][0] = m, raw[candidates++][1] = 0;
  }
  if (s == 0 || s == m) raw[candidates][0] = s, raw[candidates++][1] = 2 * c - t;
  if (t == 0 || t == m) raw[candidates][0] = 2 * c - s, raw[candidates++][1] = t;
  for (int i = 0; i < candidates; ++i) {
    const int32_t rs = raw[i][0], rt = raw[i][1];
    for (int hemisphere = 0; hemisphere < 2; ++hemisphere) {
      int32_t x, y, z;
      if (hemisphere == 0) {
        y = rs - c;
        z = rt - c;
        x = c - std::abs(y) - std::abs(z);
        if (x < 0) continue;
      } else {
        if (rs == c || rt == c) continue;
        const int32_t abs_z = rs < c ? rs : m - rs, abs_y = rt < c ? rt : m - rt;
        y = rs < c ? -abs_y : abs_y;
        z = rt < c ? -abs_z : abs_z;
        x = -(c - abs_y - abs_z);
        if (x >= 0) continue;
      }
      const int32_t w[3] = {x, y, z};
      int32_t ws, wt;
      octahedron.IntegerVectorToQuantizedOctahedralCoords(w, &ws, &wt);
      if (ws == s && wt == t) {
        v[0] = x, v[1] = y, v[2] = z;
        return true;
      }
    }
  }
  return false;
}

AttributeCoder::AttributeCoder(const AttributeDescriptor &descriptor, const FormatFeatures &features)
    : descriptor_(descriptor), components_(descriptor.coded_components()), features_(features) {
  if (descriptor.transform == AttributeTransform::kOctahedron) octahedron_.SetQuantizationBits(descriptor.bits);
  // A tangent's direction d maps to q_k = (d_k - min_k) (2^bits - 1) / range: in fixed point,
  // scale = (2^bits - 1) 2^20 / range and offset_k = -min_k (2^bits - 1) 2^20 / range, exactly from the
  // header's floats (all in integers, so that every decoder agrees).
  if (descriptor.type == draco::GeometryAttribute::TANGENT && descriptor.uv_reference != 0 &&
      descriptor.transform == AttributeTransform::kQuantization && descriptor.components >= 3 && descriptor.range > 0) {
    const int64_t top = (int64_t{1} << descriptor.bits) - 1;
    int64_t range_m = 0, min_m = 0;
    int range_e = 0, min_e = 0;
    FloatParts(descriptor.range, &range_m, &range_e);
    bool usable = RoundScaled(top, kTangentFixedBits - range_e, range_m, &tangent_scale_) && tangent_scale_ > 0 &&
                  tangent_scale_ < (int64_t{1} << 52);
    for (int k = 0; usable && k < 3; ++k) {
      FloatParts(descriptor.min[k], &min_m, &min_e);
      usable = RoundScaled(-static_cast<Int128>(min_m) * top, kTangentFixedBits + min_e - range_e, range_m,
                           &tangent_offset_[k]) &&
               Abs64(tangent_offset_[k]) < (uint64_t{1} << 60);
    }
    if (!usable) tangent_scale_ = 0;
  }
}

template <class Side>
bool AttributeCoder::Code(const AttributeLevel &level, Side *side) {
  const CornerTable &fine = *level.fine;
  const CornerTable *coarse = level.coarse;
  const int n = components_;
  const uint32_t num_corners = fine.num_corners();
  const uint32_t first_new = coarse == nullptr ? 0 : coarse->num_vertices();
  const std::vector<IntPosition> &positions = *level.positions;
  // The range of a value, where the transform bounds it.
  const bool bounded = descriptor_.transform != AttributeTransform::kNone;
  // Normals are predicted from the geometry alone (below), the other attributes from their values.
  const bool geometric = descriptor_.transform == AttributeTransform::kOctahedron;
  const int64_t top = !bounded ? INT32_MAX
                      : descriptor_.transform == AttributeTransform::kOctahedron
                          ? octahedron_.max_value()  // 2^bits - 2: Draco's coordinates never reach 2^bits - 1
                          : (int64_t{1} << descriptor_.bits) - 1;
  const int64_t bottom = bounded ? 0 : INT32_MIN;
  // The values a stream may hold: Draco's float quantizer gives 2^bits for the largest value from 24 bits
  // on (its float rounding), one above the range predictions are clamped to.
  const int64_t highest = descriptor_.transform == AttributeTransform::kQuantization ? top + 1 : top;

  // The chunk's first two bits (direct): how new values are predicted, whichever the encoder found
  // smallest: 0 by the parallelogram and the midpoint, 1 through affine maps of the positions, 2 (texture
  // coordinates: two bounded components) as 1, but a value from the values around it by the shape of its
  // triangle over a coded edge (the shape prediction in PredictFromNeighbours); 3 (tangents with texture
  // coordinates, 0.7 on) as 1, but the direction from the texture coordinates and the positions of the
  // wedge's faces (TextureTangent), orthogonal to the wedge's normal when the tangent names normals.
  const bool tangent_open = tangent_scale_ != 0 && level.uv.corner_value != nullptr;
  if constexpr (Side::kDecoding) {
    mode_ = static_cast<int>(side->rc.DecodeDirectBits(2));
    if (mode_ == 3 && !tangent_open) return false;
  } else {
    side->rc.EncodeDirectBits(static_cast<uint32_t>(mode_), 2);
  }
  if (mode_ == 3 && level.normal.corner_value != nullptr &&
      normal_octahedron_.quantization_bits() != level.normal.bits &&
      !normal_octahedron_.SetQuantizationBits(level.normal.bits)) {
    return false;
  }
  const bool affine_mode = mode_ != 0;
  const bool shape = mode_ == 2 && n == 2 && descriptor_.transform == AttributeTransform::kQuantization;
  const auto components = [&](uint32_t value) -> const int32_t * {
    if constexpr (Side::kDecoding) {
      return side->values->data() + size_t{value} * n;
    } else {
      return side->values.data() + size_t{value} * n;
    }
  };
  const auto fine_value = [&](CornerIndex c) -> uint32_t {
    if constexpr (Side::kDecoding) {
      return (*side->fine_value)[c.value()];
    } else {
      return side->fine_value[c.value()];
    }
  };
  const auto same = [&](uint32_t x, uint32_t y) {
    if (x == y) return true;
    const int32_t *p = components(x), *q = components(y);
    for (int i = 0; i < n; ++i) {
      if (p[i] != q[i]) return false;
    }
    return true;
  };

  // The coarse level's seams, per coarse corner (the edge opposite it).
  if (coarse != nullptr) {
    coarse_seam_.assign(coarse->num_corners(), 0);
    const uint32_t *cv = side->coarse_value;
    for (uint32_t i = 0; i < coarse->num_corners(); ++i) {
      const CornerIndex c(i), o = coarse->Opposite(c);
      if (o == kInvalidCornerIndex || o < c) continue;
      const uint8_t seam =
          !same(cv[Next(c).value()], cv[Previous(o).value()]) || !same(cv[Previous(c).value()], cv[Next(o).value()]);
      coarse_seam_[i] = coarse_seam_[o.value()] = seam;
    }
  }

  // 1. The seam flags of the level's interior edges, in the context of the angle at the edge.
  face_normals_.resize(fine.num_faces());
  for (uint32_t f = 0; f < fine.num_faces(); ++f) {
    int64_t normal[3];
    SmallFaceNormal(fine, positions, FaceIndex(f), normal);
    for (int k = 0; k < 3; ++k) face_normals_[f][k] = static_cast<int32_t>(normal[k]);
  }
  seam_.assign(num_corners, 0);
  // Each coarse vertex's lowest-numbered corner: where a coarse vertex's wedge lies in no face of the
  // coarse face it came from (after swaps), its kept value is that corner's (a choice that depends on the
  // table's corners only, not on how it was built).
  if (coarse != nullptr) {
    lowest_corner_.assign(coarse->num_vertices(), kInvalidCornerIndex);
    for (uint32_t i = coarse->num_corners(); i-- > 0;)
      lowest_corner_[coarse->Vertex(CornerIndex(i)).value()] = CornerIndex(i);
  }
  // Which of the level's vertices lie on a seam of the coarse level: a coarse vertex with a seam edge, a
  // new vertex on a seam edge (a seam that crosses a coarse face joins two such vertices).
  on_seam_.assign(fine.num_vertices(), 0);
  if (coarse != nullptr) {
    for (uint32_t i = 0; i < coarse->num_corners(); ++i) {
      const CornerIndex c(i);
      if (coarse_seam_[Next(c).value()] || coarse_seam_[Previous(c).value()]) on_seam_[coarse->Vertex(c).value()] = 1;
    }
    for (uint32_t i = 0; i < num_corners; ++i) {
      const VertexIndex m = fine.Vertex(CornerIndex(i));
      if (m.value() < first_new) continue;
      const auto &e = (*level.parents)[m.value() - first_new];
      const uint32_t face = (*level.face_parent)[i / 3];
      const CornerIndex ca = CornerAt(*coarse, face, e[0]), cb = CornerAt(*coarse, face, e[1]);
      if (ca == kInvalidCornerIndex || cb == kInvalidCornerIndex) continue;
      const uint32_t third = ThirdCorner(face, ca, cb).value();
      if (coarse_seam_[third]) on_seam_[m.value()] = 1;
    }
  }
  for (uint32_t i = 0; i < num_corners; ++i) {
    const CornerIndex c(i), o = fine.Opposite(c);
    if (o == kInvalidCornerIndex || o < c) continue;
    int context = kBaseSeam;
    if (coarse != nullptr) {
      const VertexIndex u = fine.Vertex(Next(c)), w = fine.Vertex(Previous(c));
      VertexIndex p = kInvalidVertexIndex, q = kInvalidVertexIndex;
      if (u.value() < first_new && w.value() < first_new) {
        p = u;
        q = w;
      } else if (u.value() >= first_new && w.value() < first_new) {
        const auto &e = (*level.parents)[u.value() - first_new];
        if (e[0] == w || e[1] == w) p = e[0], q = e[1];
      } else if (w.value() >= first_new && u.value() < first_new) {
        const auto &e = (*level.parents)[w.value() - first_new];
        if (e[0] == u || e[1] == u) p = e[0], q = e[1];
      }
      if (p == kInvalidVertexIndex) {
        context = kInside;
      } else {
        const uint32_t face = (*level.face_parent)[FaceOf(c).value()];
        const CornerIndex cp = CornerAt(*coarse, face, p), cq = CornerAt(*coarse, face, q);
        if (cp == kInvalidCornerIndex || cq == kInvalidCornerIndex) {
          context = kUnmatched;
        } else {
          // The third corner of the coarse face is opposite the edge p-q.
          const uint32_t third = ThirdCorner(face, cp, cq).value();
          context = coarse_seam_[third] ? kOnSeamEdge : kOnPlainEdge;
        }
      }
    }
    const int ends = on_seam_[fine.Vertex(Next(c)).value()] + on_seam_[fine.Vertex(Previous(c)).value()];
    BitModel *model =
        &seam_models_[context][DihedralClass(face_normals_[FaceOf(c).value()], face_normals_[FaceOf(o).value()])][ends];
    int bit;
    if constexpr (Side::kDecoding) {
      bit = side->rc.DecodeBit(model);
    } else {
      bit = !same(fine_value(Next(c)), fine_value(Previous(o))) || !same(fine_value(Previous(c)), fine_value(Next(o)));
      side->rc.EncodeBit(model, bit);
    }
    seam_[i] = seam_[o.value()] = static_cast<uint8_t>(bit);
  }
  if constexpr (Side::kDecoding) {
    if (side->rc.overrun()) return false;
    side->fine_value->assign(num_corners, kUnset);
  }

  // 2. The wedges in the order of their first corners, each with its value.
  std::vector<uint8_t> &done = corner_state_;
  done.assign(num_corners, 0);
  // The prediction of a wedge from the coded values around it: the affine map of a coded face beyond
  // one of its faces (across an edge that is no seam; its positions to its values) applied to the vertex's
  // position, or the parallelogram where that face is degenerate; else the mean of two coded corners of
  // one of its faces, else one coded corner, else the last value coded.
  int64_t prediction[kMaxComponents];
  const auto coded = [&](CornerIndex c) { return done[c.value()] == 1; };
  const auto PredictFromNeighbours = [&]() {
    const VertexIndex v = fine.Vertex(CornerIndex(wedge_corners_[0]));
    if (shape) {
      // Texture coordinates (Draco's idea): the corner placed so that its triangle over a coded edge of
      // one of its faces has the shape of the 3D triangle, on the side away from the coded face beyond
      // that edge (else counter-clockwise, as the 3D face); all in integers, the positions' differences
      // reduced to 14 bits, the distance from the edge by an exact integer square root.
      for (const uint32_t i : wedge_corners_) {
        const CornerIndex cn = Next(CornerIndex(i)), cp = Previous(CornerIndex(i));
        if (!coded(cn) || !coded(cp)) continue;
        const IntPosition &pa = positions[fine.Vertex(cn).value()], &pb = positions[fine.Vertex(cp).value()],
                          &pv = positions[v.value()];
        int64_t e[3], d[3];
        uint64_t big = 0;
        for (int k = 0; k < 3; ++k) {
          e[k] = int64_t{pb[k]} - pa[k];
          d[k] = int64_t{pv[k]} - pa[k];
          big |= Abs64(e[k]) | Abs64(d[k]);
        }
        const int excess = BitLength(big) - 14;
        if (excess > 0) {
          for (int k = 0; k < 3; ++k) {
            e[k] = ShiftTowardZero(e[k], excess);
            d[k] = ShiftTowardZero(d[k], excess);
          }
        }
        const int64_t ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2], de = d[0] * e[0] + d[1] * e[1] + d[2] * e[2];
        const int64_t dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (ee == 0) continue;
        const int64_t h = IntSqrt(dd * ee - de * de);  // |e| times the distance of v from the edge, times |e|
        const int32_t *ua = components(fine_value(cn)), *ub = components(fine_value(cp));
        const int64_t fu = int64_t{ub[0]} - ua[0], fv = int64_t{ub[1]} - ua[1];
        // The side: opposite the coded face beyond the edge, else counter-clockwise (as the 3D face).
        int64_t orientation = 1;
        const CornerIndex o = fine.Opposite(CornerIndex(i));
        const int guessed = o != kInvalidCornerIndex && !seam_[i] && coded(o);
        if (guessed) {
          const int32_t *uo = components(fine_value(o));
          const int64_t cross = fu * (int64_t{uo[1]} - ua[1]) - fv * (int64_t{uo[0]} - ua[0]);
          orientation = cross > 0 ? -1 : 1;
        }
        // One bit (Draco codes one too): whether the other side is nearer than the guess.
        int64_t candidate[2][2];
        for (int k = 0; k < 2; ++k) {
          const int64_t o_k = k == 0 ? orientation : -orientation;
          candidate[k][0] = ua[0] + FloorDiv(2 * (de * fu - o_k * h * fv) + ee, 2 * ee);
          candidate[k][1] = ua[1] + FloorDiv(2 * (de * fv + o_k * h * fu) + ee, 2 * ee);
        }
        int flip;
        if constexpr (Side::kDecoding) {
          flip = side->rc.DecodeBit(&orientation_models_[guessed]);
        } else {
          const int32_t *actual = components(fine_value(CornerIndex(wedge_corners_[0])));
          const auto distance = [&](const int64_t *q) { return Abs64(q[0] - actual[0]) + Abs64(q[1] - actual[1]); };
          flip = distance(candidate[1]) < distance(candidate[0]) ? 1 : 0;
          side->rc.EncodeBit(&orientation_models_[guessed], flip);
        }
        prediction[0] = candidate[flip][0];
        prediction[1] = candidate[flip][1];
        return;
      }
    }
    for (const uint32_t i : wedge_corners_) {
      const CornerIndex o = fine.Opposite(CornerIndex(i));
      if (o == kInvalidCornerIndex || seam_[i] || !coded(o) || !coded(Next(o)) || !coded(Previous(o))) continue;
      const int32_t *a = components(fine_value(Next(o))), *b = components(fine_value(Previous(o))),
                    *x = components(fine_value(o));
      AffineWeights w;
      if (affine_mode && Affine(positions[fine.Vertex(Next(o)).value()], positions[fine.Vertex(Previous(o)).value()],
                                positions[fine.Vertex(o).value()], positions[v.value()], &w)) {
        for (int k = 0; k < n; ++k) {
          const int64_t ak = a[k];
          prediction[k] = ak + FloorDiv(2 * (w.s * (b[k] - ak) + w.t * (x[k] - ak)) + w.det, 2 * w.det);
        }
      } else {
        for (int k = 0; k < n; ++k) prediction[k] = int64_t{a[k]} + b[k] - x[k];
      }
      return;
    }
    const int32_t *single = nullptr;
    for (const uint32_t i : wedge_corners_) {
      const CornerIndex cn = Next(CornerIndex(i)), cp = Previous(CornerIndex(i));
      if (coded(cn) && coded(cp)) {
        const int32_t *a = components(fine_value(cn)), *b = components(fine_value(cp));
        for (int k = 0; k < n; ++k) prediction[k] = FloorDiv(int64_t{a[k]} + b[k], 2);
        return;
      }
      if (single == nullptr && (coded(cn) || coded(cp))) single = components(fine_value(coded(cn) ? cn : cp));
    }
    for (int k = 0; k < n; ++k) prediction[k] = single != nullptr ? single[k] : last_[k];
  };
  // At a level the coarse vertices' wedges come first, so that a new vertex is predicted from its
  // parents' values in its own faces (of its own side of any seam).
  // A coarse vertex's wedge that does not keep its value (a seam new at this level) is coded after the
  // new vertices, from the values around it (a third pass).
  deferred_.clear();
  deferred_ends_.clear();
  for (uint32_t pass = 0, passes = coarse == nullptr ? 1 : 3; pass < passes; ++pass) {
    const size_t items = pass == 2 ? deferred_ends_.size() : num_corners;
    for (size_t item = 0; item < items; ++item) {
      if (pass == 2) {
        const size_t begin = item == 0 ? 0 : deferred_ends_[item - 1];
        wedge_corners_.assign(deferred_.begin() + begin, deferred_.begin() + deferred_ends_[item]);
      } else {
        const uint32_t i = static_cast<uint32_t>(item);
        if (done[i]) continue;
        if (passes == 3 && (fine.Vertex(CornerIndex(i)).value() >= first_new) != (pass == 1)) continue;
        // The wedge: from corner i counter-clockwise, then clockwise, up to a seam or the boundary.
        const CornerIndex first(i);
        wedge_corners_.clear();
        wedge_corners_.push_back(i);
        done[i] = 2;  // in the wedge being coded; 1 once coded, 3 while deferred
        for (CornerIndex c = first;;) {
          if (seam_[Next(c).value()]) break;
          const CornerIndex d = fine.SwingCcw(c);
          if (d == kInvalidCornerIndex || d == first) break;
          wedge_corners_.push_back(d.value());
          done[d.value()] = 2;
          c = d;
        }
        for (CornerIndex c = first;;) {
          if (seam_[Previous(c).value()]) break;
          const CornerIndex d = fine.SwingCw(c);
          if (d == kInvalidCornerIndex || done[d.value()]) break;
          wedge_corners_.push_back(d.value());
          done[d.value()] = 2;
          c = d;
        }
      }
      const CornerIndex c0(wedge_corners_[0]);
      const VertexIndex v = fine.Vertex(c0);
      const uint32_t face = coarse == nullptr ? 0 : (*level.face_parent)[FaceOf(c0).value()];
      uint32_t value = kUnset;                                 // the wedge's, once known
      const int32_t *parent_a = nullptr, *parent_b = nullptr;  // a new vertex's parents' own values
      int value_class[kMaxComponents] = {kBaseClass, kBaseClass, kBaseClass, kBaseClass};
      int rounding[kMaxComponents] = {0, 0, 0, 0};  // the prediction lies about halfway between integers
      if (pass == 2) {
        if (!geometric) PredictFromNeighbours();
        for (int k = 0; k < n; ++k) value_class[k] = kChangedClass;
      } else if (coarse != nullptr && v.value() < first_new) {
        // A coarse vertex: the value it had in the coarse face this one came from.
        CornerIndex cc = CornerAt(*coarse, face, v);
        const int found = cc != kInvalidCornerIndex;
        if (!found) cc = lowest_corner_[v.value()];
        if (cc == kInvalidCornerIndex) return false;  // no value to keep (a valid level never gets here)
        const uint32_t kept = side->coarse_value[cc.value()];
        int keep;
        if constexpr (Side::kDecoding) {
          keep = side->rc.DecodeBit(&keep_models_[found]);
        } else {
          keep = same(fine_value(c0), kept);
          side->rc.EncodeBit(&keep_models_[found], keep);
        }
        if (!keep) {
          for (const uint32_t c : wedge_corners_) done[c] = 3;
          deferred_.insert(deferred_.end(), wedge_corners_.begin(), wedge_corners_.end());
          deferred_ends_.push_back(deferred_.size());
          continue;
        }
        value = kept;
      } else if (coarse != nullptr) {
        // A new vertex: the affine prediction from its parents' coarse face.
        const auto &e = (*level.parents)[v.value() - first_new];
        const CornerIndex ca = CornerAt(*coarse, face, e[0]), cb = CornerAt(*coarse, face, e[1]);
        uint32_t va = kUnset, vb = kUnset;
        // The parents' values in the new vertex's own faces (coded in the first pass), where it has them.
        bool own_a = false, own_b = false;
        for (const uint32_t c : wedge_corners_) {
          for (const CornerIndex &d : {Next(CornerIndex(c)), Previous(CornerIndex(c))}) {
            if (!coded(d)) continue;  // a deferred wedge's corner
            const VertexIndex u = fine.Vertex(d);
            if (u == e[0] && !own_a) own_a = true, va = fine_value(d);
            if (u == e[1] && !own_b) own_b = true, vb = fine_value(d);
          }
        }
        const bool own = own_a && own_b;
        const int32_t *pa = own ? components(va) : nullptr, *pb = own ? components(vb) : nullptr;
        parent_a = pa;
        parent_b = pb;
        AffineWeights w;
        bool affine = false;
        const int32_t *px = nullptr;
        if (!own) {
          // A seam or a swap keeps a parent out of the vertex's own faces (its coarse value may be another
          // chart's): the values around it predict instead.
          if (!geometric) PredictFromNeighbours();
          for (int k = 0; k < n; ++k) value_class[k] = kBaseClass;
        } else if (affine_mode && ca != kInvalidCornerIndex && cb != kInvalidCornerIndex) {
          const CornerIndex cx = ThirdCorner(face, ca, cb);
          px = components(side->coarse_value[cx.value()]);
          affine = Affine(positions[e[0].value()], positions[e[1].value()], positions[coarse->Vertex(cx).value()],
                          positions[v.value()], &w);
          // The coarse face's third value only where its parents' values are the ones used (one chart).
          if (affine && (!same(va, side->coarse_value[ca.value()]) || !same(vb, side->coarse_value[cb.value()]))) {
            w.t = 0;
          }
        }
        for (int k = 0; own && k < n; ++k) {
          // In half units first, h = round(2 x) of the exact prediction x; then round(h / 2), and h's
          // parity tells a prediction about halfway between two integers.
          const int64_t a = pa[k], b = pb[k];
          const int64_t h =
              affine ? 2 * a + FloorDiv(4 * (w.s * (b - a) + w.t * (px[k] - a)) + w.det, 2 * w.det) : a + b;
          prediction[k] = FloorDiv(h, 2);
          rounding[k] = static_cast<int>(h & 1);
          // The class: by the parents' difference; 0.7 on, for an affine prediction, by how far it lies
          // from the parents' midpoint (in half units: where the map bends the values, they vary more).
          const uint64_t spread = features_.affine_deviation_contexts && affine ? Abs64(h - (a + b)) : Abs64(b - a);
          value_class[k] = 1 + std::min((BitLength(spread) + 1) / 2, 15);
        }
      } else {
        // A base vertex.
        if (!geometric) PredictFromNeighbours();
      }
      if (value == kUnset && wedge_corners_.size() == 1 &&
          (done[Next(c0).value()] == 1 || done[Previous(c0).value()] == 1)) {
        // A wedge of one corner (seams on both its edges, as on a flat-shaded face): often the value of
        // another corner of its face.
        const CornerIndex other = done[Next(c0).value()] == 1 ? Next(c0) : Previous(c0);
        const uint32_t candidate = fine_value(other);
        int equal;
        if constexpr (Side::kDecoding) {
          equal = side->rc.DecodeBit(&face_value_models_[coarse == nullptr]);
        } else {
          equal = same(fine_value(c0), candidate);
          side->rc.EncodeBit(&face_value_models_[coarse == nullptr], equal);
        }
        if (equal) value = candidate;
      }
      if (value == kUnset && mode_ == 3) {
        int32_t wedge_normal[3];
        const int32_t *normal_vector = nullptr;
        if (level.normal.corner_value != nullptr) {
          const int32_t *st = level.normal.values + size_t{level.normal.corner_value[c0.value()]} * 2;
          if (!OctahedralToVector(normal_octahedron_, st[0], st[1], wedge_normal)) return false;
          normal_vector = wedge_normal;
        }
        int64_t g[3];
        int area_bits = 0;
        if (TextureTangent(fine, positions, wedge_corners_, level.uv, normal_vector, g, &area_bits)) {
          // The unit direction in 2^-36 units (g below 2^24, its length below 2^25: 64-bit division), then
          // q = round((d scale + offset 2^36) / 2^56) in 128 bits, by a shift (no 128-bit division).
          const int over = BitLength(Abs64(g[0]) | Abs64(g[1]) | Abs64(g[2])) - 24;
          if (over > 0) {
            for (int k = 0; k < 3; ++k) g[k] = ShiftTowardZero(g[k], over);
          }
          const int64_t length = IntSqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
          if (length > 0) {
            for (int k = 0; k < 3; ++k) {
              const int64_t d = FloorDiv(g[k] * (int64_t{1} << 36), length);
              const Int128 x = static_cast<Int128>(d) * tangent_scale_ +
                               static_cast<Int128>(tangent_offset_[k]) * (int64_t{1} << 36) +
                               (static_cast<Int128>(1) << 55);
              prediction[k] =
                  static_cast<int64_t>(x >= 0 ? x >> 56 : -((-x + ((static_cast<Int128>(1) << 56) - 1)) >> 56));
              rounding[k] = 0;
              value_class[k] = 1 + std::min(area_bits / 2, 15);
            }
          }
        }
      }
      const bool normal = value == kUnset && descriptor_.transform == AttributeTransform::kOctahedron;
      int32_t predicted_normal[3] = {0, 0, 0};
      if (normal) {
        // Normals: the normal of the wedge's faces at this level (Draco predicts from the geometry too),
        // in the frame of that prediction (NormalFrame).
        GeometricNormal(fine, positions, wedge_corners_, octahedron_, predicted_normal);
        rounding[0] = rounding[1] = 0;
        int32_t u[3], st[2];
        NormalFrame(predicted_normal).To(predicted_normal, u);
        octahedron_.IntegerVectorToQuantizedOctahedralCoords(u, &st[0], &st[1]);
        prediction[0] = st[0];
        prediction[1] = st[1];
        if (features_.normal_parent_contexts && parent_a != nullptr && parent_b != nullptr) {
          // 0.7 on: the residuals' class by how far the parents' normals lie from this prediction, in its
          // frame (where the geometry and the normals disagree nearby, they disagree here too).
          int64_t distance = 0;
          for (const int32_t *p : {parent_a, parent_b}) {
            int32_t vec[3], w[3], q[2];
            if (!OctahedralToVector(octahedron_, p[0], p[1], vec)) return false;
            NormalFrame(predicted_normal).To(vec, w);
            octahedron_.IntegerVectorToQuantizedOctahedralCoords(w, &q[0], &q[1]);
            distance += Abs64(int64_t{q[0]} - st[0]) + Abs64(int64_t{q[1]} - st[1]);
          }
          value_class[0] = value_class[1] = 1 + std::min((BitLength(static_cast<uint64_t>(distance)) + 1) / 2, 15);
        }
      }
      if (value == kUnset) {
        // The value as its difference from the prediction.
        int32_t target[kMaxComponents];  // encoder: the value, in the normal's frame for normals
        if constexpr (!Side::kDecoding) {
          const int32_t *actual = components(fine_value(c0));
          for (int k = 0; k < n; ++k) target[k] = actual[k];
          if (normal) {
            int32_t vec[3], u[3];
            if (!OctahedralToVector(octahedron_, actual[0], actual[1], vec)) return false;
            NormalFrame(predicted_normal).To(vec, u);
            octahedron_.IntegerVectorToQuantizedOctahedralCoords(u, &target[0], &target[1]);
          }
        }
        int32_t decoded[kMaxComponents];
        int previous = 0;  // the previous component's residual: 0, +-1, or larger
        for (int k = 0; k < n; ++k) {
          const int64_t pk = std::min(std::max(prediction[k], bottom), top);
          Models &m = models_[k][value_class[k]][rounding[k]][previous];
          const ValueModels models = {m.tree, &m.zero_one, m.extra, m.mantissa, &m.sign_one, &m.sign_more};
          if constexpr (Side::kDecoding) {
            int64_t r;
            if (!DecodeValue(&side->rc, models, &r)) return false;
            const int64_t x = pk + r;
            if (x < bottom || x > highest) return false;
            decoded[k] = static_cast<int32_t>(x);
            previous = std::min(BitLength(Abs64(r)), 2);
          } else {
            if (target[k] < bottom || target[k] > highest) return false;  // no decoder would take it
            const int64_t r = int64_t{target[k]} - pk;
            EncodeValue(&side->rc, models, r);
            previous = std::min(BitLength(Abs64(r)), 2);
          }
        }
        if constexpr (Side::kDecoding) {
          if (normal) {
            int32_t u[3], vec[3];
            if (!OctahedralToVector(octahedron_, decoded[0], decoded[1], u)) return false;
            NormalFrame(predicted_normal).From(u, vec);
            octahedron_.IntegerVectorToQuantizedOctahedralCoords(vec, &decoded[0], &decoded[1]);
          }
          if (side->rc.overrun()) return false;
          value = static_cast<uint32_t>(side->values->size() / n);
          side->values->insert(side->values->end(), decoded, decoded + n);
        } else {
          value = fine_value(c0);
        }
      }
      const int32_t *p = components(value);
      for (int k = 0; k < n; ++k) last_[k] = p[k];
      for (const uint32_t c : wedge_corners_) done[c] = 1;
      if constexpr (Side::kDecoding) {
        for (const uint32_t c : wedge_corners_) (*side->fine_value)[c] = value;
      } else {
        for (const uint32_t c : wedge_corners_) {
          if (!same(side->fine_value[c], value)) return false;  // not one value per wedge: a bad level
        }
      }
    }
  }
  return true;
}

draco::Status AttributeCoder::Encode(const AttributeLevel &level, const uint32_t *coarse_value,
                                     const uint32_t *fine_value, const std::vector<int32_t> &values,
                                     std::vector<uint8_t> *out) {
  if (level.fine == nullptr || level.positions == nullptr || level.positions->size() < level.fine->num_vertices() ||
      (level.coarse != nullptr && (coarse_value == nullptr || level.face_parent == nullptr ||
                                   level.parents == nullptr || level.face_parent->size() != level.fine->num_faces()))) {
    return Error("attribute: the level's tables do not match");
  }
  // Every prediction mode (the third only for texture coordinates), each from the same models; the
  // smallest chunk is kept, with its models.
  int order[3] = {1, 0, 0};  // on a tie the first is kept
  int modes = 2;
  if (components_ == 2 && descriptor_.transform == AttributeTransform::kQuantization) order[modes++] = 2;
  if (tangent_scale_ != 0 && level.uv.corner_value != nullptr) order[modes++] = 3;
  const AttributeCoder start = *this;
  AttributeCoder best = *this;
  std::vector<uint8_t> bytes;
  out->clear();
  for (int m = 0; m < modes; ++m) {
    AttributeCoder coder = start;
    coder.mode_ = order[m];
    bytes.clear();
    EncodeSide side(&bytes, coarse_value, fine_value, values);
    if (!coder.Code(level, &side)) {
      return Error("attribute: a wedge with more than one value, or a normal off Draco's octahedral grid");
    }
    side.rc.Finish();
    if (out->empty() || bytes.size() < out->size()) {
      out->swap(bytes);
      best = std::move(coder);
    }
  }
  *this = std::move(best);
  return draco::OkStatus();
}

draco::Status AttributeCoder::Decode(const AttributeLevel &level, const uint8_t *data, size_t size,
                                     std::vector<uint32_t> *corner_value, std::vector<int32_t> *values) {
  if (level.fine == nullptr || level.positions == nullptr || level.positions->size() < level.fine->num_vertices() ||
      (level.coarse != nullptr &&
       (level.face_parent == nullptr || level.parents == nullptr ||
        level.face_parent->size() != level.fine->num_faces() || corner_value->size() != level.coarse->num_corners() ||
        level.parents->size() + level.coarse->num_vertices() != level.fine->num_vertices()))) {
    return Error("attribute: the level's tables do not match");
  }
  coarse_copy_.swap(*corner_value);
  DecodeSide side(data, size, coarse_copy_.data(), corner_value, values);
  if (!Code(level, &side)) return Error("attribute: corrupt values");
  if (!side.rc.Finish()) return Error("attribute: the chunk does not end where its values do");
  return draco::OkStatus();
}

template bool AttributeCoder::Code<EncodeSide>(const AttributeLevel &, EncodeSide *);
template bool AttributeCoder::Code<DecodeSide>(const AttributeLevel &, DecodeSide *);

}  // namespace draco_iwavelet
