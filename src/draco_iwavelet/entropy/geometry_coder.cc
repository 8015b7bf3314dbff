#include "draco_iwavelet/entropy/geometry_coder.h"

#include <algorithm>
#include <array>
#include <string>

#include "draco_iwavelet/entropy/value_coding.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// Per new vertex: the axis order and the tangent-plane prediction of the last coded component.
struct Frame {
  int axis[3];       // axis[0], axis[1]: coded as they are; axis[2]: the axis of the largest |n|
  int64_t n[3];      // the normal, reduced to at most 20 bits
  int length_class;  // bit length of the split edge's L1 length, at most kLengthClasses - 1
  int convex;        // 1 when (c - a) + (d - a) points along n: the far vertices lie above the edge
  int flip;          // 1 when n_z < 0: the normal-axis residual then has the sign opposite to the normal offset
};

inline void MakeFrame(const IntPosition &va, const IntPosition &vb, const IntPosition &vc, const IntPosition &vd,
                      Frame *f) {
  int64_t e[3], t[3];
  uint64_t big = 0, length = 0;
  for (int i = 0; i < 3; ++i) {
    e[i] = int64_t{vb[i]} - va[i];
    t[i] = int64_t{vc[i]} - vd[i];
    length += Abs64(e[i]);
    big |= Abs64(e[i]) | Abs64(t[i]);
  }
  const int lb = BitLength(length);
  f->length_class = lb < GeometryCoder::kLengthClasses ? lb : GeometryCoder::kLengthClasses - 1;
  // (b - a) x (c - d) on inputs of at most 28 bits (products below 2^57).
  if (big >> 28 != 0) {
    const int s = BitLength(big) - 28;
    for (int i = 0; i < 3; ++i) {
      e[i] = ShiftTowardZero(e[i], s);
      t[i] = ShiftTowardZero(t[i], s);
    }
  }
  int64_t n[3] = {e[1] * t[2] - e[2] * t[1], e[2] * t[0] - e[0] * t[2], e[0] * t[1] - e[1] * t[0]};
  const uint64_t top = Abs64(n[0]) | Abs64(n[1]) | Abs64(n[2]);
  if (top >> 20 != 0) {
    const int r = BitLength(top) - 20;
    for (int i = 0; i < 3; ++i) n[i] = ShiftTowardZero(n[i], r);
  }
  // The largest |n_i|, the lowest axis on a tie (selects, not branches: the axis is unpredictable).
  const uint64_t a0 = Abs64(n[0]), a1 = Abs64(n[1]), a2 = Abs64(n[2]);
  int z = a1 > a0 ? 1 : 0;
  const uint64_t az = a1 > a0 ? a1 : a0;
  z = a2 > az ? 2 : z;
  f->axis[0] = z == 2 ? 0 : z + 1;
  f->axis[1] = z == 0 ? 2 : z - 1;
  f->axis[2] = z;
  for (int i = 0; i < 3; ++i) f->n[i] = n[i];
  int64_t height = 0;
  for (int i = 0; i < 3; ++i) height += (int64_t{vc[i]} - va[i] + (int64_t{vd[i]} - va[i])) * n[i];
  f->convex = height > 0 ? 1 : 0;
  f->flip = n[z] < 0 ? 1 : 0;
}

// round(-(n_u x + n_v y) / n_z) = floor((2 N + Q) / (2 Q)) for the first two coded components x, y, with
// N = -(n_u x + n_v y), Q = n_z, both negated when n_z < 0; 0 when n is 0.
inline int64_t TangentPrediction(const Frame &f, int64_t x, int64_t y) {
  const int64_t num = -(f.n[f.axis[0]] * x + f.n[f.axis[1]] * y);
  const int64_t den = f.n[f.axis[2]];
  if (den == 0) return 0;
  const int64_t a = 2 * (den < 0 ? -num : num) + (den < 0 ? -den : den), b = 2 * (den < 0 ? -den : den);
  if (a >= INT32_MIN && a <= INT32_MAX) {  // the common case, and a faster division (b < 2^22)
    const int32_t a32 = static_cast<int32_t>(a), b32 = static_cast<int32_t>(b);
    const int32_t q = a32 / b32, r = a32 % b32;  // truncated; floor is one less for a negative remainder
    return q - (r < 0 ? 1 : 0);
  }
  const int64_t q = a / b, r = a % b;
  return q - (r < 0 ? 1 : 0);
}

// The neighbour prediction's weight for m neighbours, in 1/4096: (3 + 2 m) / 16 of their mean (more
// neighbours, a less noisy mean, a larger share), that is 4096 (3 + 2 m) / (16 m).
constexpr int64_t kNeighbourWeight[5] = {0, 1280, 896, 768, 704};

// floor(x / 4096) for |x| < 2^62, in unsigned arithmetic (no shift of a negative number).
inline int64_t FloorShift12(int64_t x) {
  return static_cast<int64_t>((static_cast<uint64_t>(x) + (uint64_t{1} << 62)) >> 12) - (int64_t{1} << 50);
}

// The ring prediction's weight for a share of e eighths and a ring of m vertices, e / 8 divided by m in
// 1/65536: (16384 e + m) / (2 m) in integers (8192 e / m rounded half up; 7/8: (114688 + m) / (2 m), the
// weight of every level before 0.8). Looked up per level for rings below kRingTable vertices.
inline int64_t RingWeight(int eighths, uint32_t m) { return (16384 * int64_t{eighths} + m) / (2 * int64_t{m}); }
constexpr uint32_t kRingTable = 32;

// floor(x / 65536) for |x| < 2^62.
inline int64_t FloorShift16(int64_t x) {
  return static_cast<int64_t>((static_cast<uint64_t>(x) + (uint64_t{1} << 62)) >> 16) - (int64_t{1} << 46);
}

struct EncodeSide {
  static constexpr bool kDecoding = false;
  explicit EncodeSide(std::vector<uint8_t> *out) : rc(out) {}
  RangeEncoder rc;
};

struct DecodeSide {
  static constexpr bool kDecoding = true;
  DecodeSide(const uint8_t *data, size_t size) : rc(data, size) {}
  RangeDecoder rc;
  size_t exact = 0;  // the details decoded before the decoder first read past its bytes
};

}  // namespace

draco::Status GeometryCoder::Prepare(const LevelGeometry &level, size_t num_details) {
  const CornerTable &coarse = *level.coarse;
  if (level.parents->size() != num_details || level.parent_corners->size() != num_details ||
      level.edge_vertex->size() != coarse.num_corners() ||
      uint64_t{level.fine->num_vertices()} != uint64_t{coarse.num_vertices()} + num_details ||
      level.values->size() < coarse.num_vertices()) {
    return Error("geometry: the level's tables do not match");
  }
  for (size_t k = 0; k < num_details; ++k) {
    const CornerIndex c = (*level.parent_corners)[k];
    if (c == kInvalidCornerIndex || c.value() >= coarse.num_corners() || coarse.Vertex(c) != (*level.parents)[k][0] ||
        coarse.Vertex(Next(c)) != (*level.parents)[k][1]) {
      return Error("geometry: a new vertex not on an interior coarse edge");
    }
  }
  // The values of the coarse vertices, then the predictions of the new ones: the fine mesh's vertices
  // as far as they are known before the level's details.
  const bool given = level.predicted != nullptr && (!rounding_contexts_ || level.rounding != nullptr);
  if (given) {
    if (level.predicted->size() != uint64_t{coarse.num_vertices()} + num_details ||
        (rounding_contexts_ && level.rounding->size() != num_details)) {
      return Error("geometry: the level's tables do not match");
    }
    predicted_ = level.predicted->data();
    rounding_ = rounding_contexts_ ? level.rounding->data() : nullptr;
  } else {
    PredictLevel(level.predictor, coarse, *level.values, *level.parents, *level.parent_corners, &own_predicted_,
                 rounding_contexts_ ? &own_rounding_ : nullptr);
    predicted_ = own_predicted_.data();
    rounding_ = rounding_contexts_ ? own_rounding_.data() : nullptr;
  }
  return draco::OkStatus();
}

template <class Side>
bool GeometryCoder::CodeLevel(const LevelGeometry &level, const GeometryMode &mode, Side *side,
                              std::vector<IntPosition> *details) {
  int64_t ring_weight[kRingTable] = {0};
  for (uint32_t m = 1; m < kRingTable; ++m) ring_weight[m] = RingWeight(mode.ring_eighths, m);
  const CornerTable &coarse = *level.coarse;
  const std::vector<IntPosition> &values = *level.values;
  const std::vector<VertexIndex> &edge_vertex = *level.edge_vertex;
  const uint32_t first_new = coarse.num_vertices();
  // Per new vertex, the sum of its fine neighbours' predicted_ values and their number (the ring
  // prediction's), summed over the fine corners in order rather than walked about each vertex (a walk is a
  // chain of dependent loads): each corner x at a new vertex adds V(Next(x)), so every corner of the
  // vertex's fan counts once, as a walk would count it. A corner at an old vertex adds to the spare entry
  // at the end (a branch there would be unpredictable).
  const CornerTable &fine = *level.fine;
  const uint32_t spare = static_cast<uint32_t>(details->size());
  std::vector<std::array<int64_t, 3>> ring_sum(spare + 1, {0, 0, 0});
  std::vector<uint32_t> ring_count_of(spare + 1, 0);
  for (uint32_t x = 0; x < fine.num_corners(); ++x) {
    const uint32_t new_index = fine.Vertex(CornerIndex(x)).value() - first_new;  // old vertices: huge
    const uint32_t k = new_index < spare ? new_index : spare;
    const IntPosition &p = predicted_[fine.Vertex(Next(CornerIndex(x))).value()];
    for (int i = 0; i < 3; ++i) ring_sum[k][i] += p[i];
    ++ring_count_of[k];
  }
  for (uint32_t k = 0; k < details->size(); ++k) {
    if constexpr (Side::kDecoding) {
      // Past the bytes nothing more is exact (DecodePrefix) and the chunk is bad (Decode: Finish fails).
      if (side->rc.overrun()) return true;
    }
    const CornerIndex c = (*level.parent_corners)[k];
    const IntPosition &va = values[coarse.Vertex(c).value()], &vb = values[coarse.Vertex(Next(c)).value()];
    const IntPosition &vc = values[coarse.Vertex(Previous(c)).value()];
    const CornerIndex od = coarse.Opposite(Previous(c));
    const IntPosition &vd = od != kInvalidCornerIndex ? values[coarse.Vertex(od).value()] : va;
    Frame f;
    MakeFrame(va, vb, vc, vd, &f);
    // The neighbour prediction (unless the mode turns it off): (3 + 2 m) / 16 of the mean detail of the new
    // vertices already coded on the other edges of the split edge's two faces (without branches: which of
    // them come earlier is unpredictable).
    int64_t sum[3] = {0, 0, 0};
    uint32_t count = 0;
    const CornerIndex wings[4] = {Next(c), Previous(c), od, od != kInvalidCornerIndex ? Previous(od) : od};
    const int num_wings = !mode.neighbours ? 0 : od != kInvalidCornerIndex ? 4 : 2;
    for (int w = 0; w < num_wings; ++w) {
      const uint32_t q = edge_vertex[wings[w].value()].value() - first_new;  // invalid or old: huge
      const uint32_t before = q < k ? 1u : 0u;
      const IntPosition &dq = (*details)[q & (0u - before)];
      const uint64_t mask = 0 - uint64_t{before};
      for (int i = 0; i < 3; ++i) sum[i] += static_cast<int64_t>(static_cast<uint64_t>(int64_t{dq[i]}) & mask);
      count += before;
    }
    int64_t s[3];
    for (int i = 0; i < 3; ++i) s[i] = FloorShift12(sum[i] * kNeighbourWeight[count] + 2048);
    // The ring prediction: the mode's eighths (7 before 0.8) of the way from the wavelet's prediction to the centroid
    // of the vertex's neighbours in the fine mesh (V(Next(x)) for its corners x: a new vertex is interior, so each
    // once; their values or predictions, predicted_), in the tangent plane (the normal-axis part follows from the two
    // others, as for the details).
    const std::array<int64_t, 3> &ring = ring_sum[k];
    const uint32_t ring_count = ring_count_of[k];
    if (ring_count != 0 && mode.ring_eighths != 0) {
      const int64_t weight =
          ring_count < kRingTable ? ring_weight[ring_count] : RingWeight(mode.ring_eighths, ring_count);
      const IntPosition &pk = predicted_[first_new + k];
      int64_t t[3];
      for (int role = 0; role < 2; ++role) {
        const int i = f.axis[role];
        t[i] = FloorShift16((ring[i] - int64_t{ring_count} * pk[i]) * weight + 32768);
      }
      t[f.axis[2]] = TangentPrediction(f, t[f.axis[0]], t[f.axis[1]]);
      for (int i = 0; i < 3; ++i) s[i] += t[i];
    }
    // The models of each role; with rounding contexts (0.4 on) by the rounding bit h of the prediction on
    // the role's axis: the bit-length node of 0 against 1, and the sign of magnitude 1 (else roles 0 and 1
    // code signs as direct bits).
    ValueModels models[3];
    for (int role = 0; role < 3; ++role) {
      BitModel *tree = tree_[role][f.length_class];
      models[role] = {tree, &tree[4], extra_[role], mantissa_[role], nullptr, nullptr};
    }
    models[2].sign_one = models[2].sign_more = &sign_[f.convex];
    if (rounding_contexts_) {
      const uint8_t bits = rounding_[k];
      for (int role = 0; role < 3; ++role) {
        const int h = bits >> f.axis[role] & 1;
        models[role].zero_one = &rounded_zero_one_[role][h][f.length_class];
        if (role < 2) {
          models[role].sign_one = &plane_sign_one_[role][h];
          models[role].sign_more = &plane_sign_more_[role];
        } else {
          models[role].sign_one = &convex_sign_one_[f.convex][h];
        }
      }
    }
    IntPosition &d = (*details)[k];
    if constexpr (Side::kDecoding) {
      int64_t x, y, r;
      if (!DecodeValue(&side->rc, models[0], &x) || !DecodeValue(&side->rc, models[1], &y) ||
          !DecodeValue(&side->rc, models[2], &r, f.flip)) {
        return false;
      }
      const int64_t u = x + s[f.axis[0]], v = y + s[f.axis[1]], z = TangentPrediction(f, x, y) + r + s[f.axis[2]];
      // A detail minus the neighbour prediction stays below 2^32 in magnitude; this bounds the products below.
      if (Abs64(x) >> 33 != 0 || Abs64(y) >> 33 != 0) return false;
      if (u < INT32_MIN || u > INT32_MAX || v < INT32_MIN || v > INT32_MAX || z < INT32_MIN || z > INT32_MAX)
        return false;
      d[f.axis[0]] = static_cast<int32_t>(u);
      d[f.axis[1]] = static_cast<int32_t>(v);
      d[f.axis[2]] = static_cast<int32_t>(z);
      if (!side->rc.overrun()) side->exact = k + 1;
    } else {
      const int64_t x = d[f.axis[0]] - s[f.axis[0]], y = d[f.axis[1]] - s[f.axis[1]];
      EncodeValue(&side->rc, models[0], x);
      EncodeValue(&side->rc, models[1], y);
      EncodeValue(&side->rc, models[2], d[f.axis[2]] - s[f.axis[2]] - TangentPrediction(f, x, y), f.flip);
    }
  }
  return true;
}

draco::Status GeometryCoder::ReadMode(const uint8_t **data, size_t *size, GeometryMode *mode) const {
  *mode = GeometryMode();
  if (!level_modes_) return draco::OkStatus();
  if (*size == 0) return Error("details: truncated (no mode byte)");
  if (!GeometryMode::FromByte(**data, mode)) return Error("details: bad mode byte " + std::to_string(**data));
  ++*data;
  --*size;
  return draco::OkStatus();
}

draco::Status GeometryCoder::Encode(const LevelGeometry &level, const std::vector<IntPosition> &details,
                                    std::vector<uint8_t> *out, GeometryMode mode) {
  GeometryMode check;
  if (mode.ring_eighths < 0 || !GeometryMode::FromByte(mode.Byte(), &check) || !(check == mode) ||
      (!level_modes_ && !(mode == GeometryMode()))) {
    return Error("geometry: a mode this format cannot carry");
  }
  DRACO_RETURN_IF_ERROR(Prepare(level, details.size()));
  if (level_modes_) out->push_back(mode.Byte());
  EncodeSide side(out);
  std::vector<IntPosition> copy = details;
  if (!CodeLevel(level, mode, &side, &copy)) return Error("geometry: a detail the coder cannot take");
  side.rc.Finish();
  return draco::OkStatus();
}

draco::Status GeometryCoder::Decode(const LevelGeometry &level, const uint8_t *data, size_t size,
                                    std::vector<IntPosition> *details) {
  if (level_modes_ && size == 0) return Error("details: truncated (no mode byte)");
  size_t exact = 0;
  DRACO_RETURN_IF_ERROR(DecodePrefix(level, data, size, details, &exact));
  // The whole chunk, or the bytes ran out before the last detail.
  if (exact != details->size()) return Error("details: truncated or corrupt");
  return draco::OkStatus();
}

draco::Status GeometryCoder::DecodePrefix(const LevelGeometry &level, const uint8_t *data, size_t size,
                                          std::vector<IntPosition> *details, size_t *exact) {
  details->assign(level.parents->size(), IntPosition{0, 0, 0});
  DRACO_RETURN_IF_ERROR(Prepare(level, details->size()));
  *exact = 0;
  if (level_modes_ && size == 0) return draco::OkStatus();  // not even the mode: no detail known
  GeometryMode mode;
  DRACO_RETURN_IF_ERROR(ReadMode(&data, &size, &mode));
  DecodeSide side(data, size);
  const bool ok = CodeLevel(level, mode, &side, details);
  if (!side.rc.overrun()) {
    // The bytes held every detail: the chunk is whole (and must end where they do).
    if (!ok) return Error("details: corrupt (a value out of range)");
    if (!side.rc.Finish()) return Error("details: truncated or corrupt");
    *exact = details->size();
    return draco::OkStatus();
  }
  // Every decision before the first byte read past the end used the stream's own bytes: those details are
  // exact; from there on (the detail being read then included) nothing is known.
  *exact = side.exact;
  std::fill(details->begin() + static_cast<std::ptrdiff_t>(side.exact), details->end(), IntPosition{0, 0, 0});
  return draco::OkStatus();
}

}  // namespace draco_iwavelet
