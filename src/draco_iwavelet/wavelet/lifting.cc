#include "draco_iwavelet/wavelet/lifting.h"

#include <algorithm>

#include "draco_iwavelet/hierarchy/subdivision_cases.h"

namespace draco_iwavelet {

IntPosition Predict(Predictor predictor, const CornerTable &coarse, const std::vector<IntPosition> &values,
                    VertexIndex a, VertexIndex b) {
  if (predictor == Predictor::kMidpoint) return PredictMidpoint(values[a.value()], values[b.value()]);
  return PredictAtCorner(predictor, coarse, values, a, b, coarse.FindHalfEdge(a, b));
}

ScaledPrediction ScaledPredictAtCorner(Predictor predictor, const CornerTable &coarse,
                                       const std::vector<IntPosition> &values, VertexIndex a, VertexIndex b,
                                       CornerIndex ca) {
  const IntPosition &va = values[a.value()], &vb = values[b.value()];
  ScaledPrediction p;
  auto midpoint = [&] {
    for (int i = 0; i < 3; ++i) p.sum[i] = int64_t{va[i]} + vb[i];
    p.shift = 1;
    return p;
  };
  if (predictor == Predictor::kMidpoint) return midpoint();
  // Face (a, b, c) holds a->b; face (d, b, a) holds b->a.
  if (ca == kInvalidCornerIndex) return midpoint();
  const CornerIndex od = coarse.Opposite(Previous(ca));
  if (od == kInvalidCornerIndex) return midpoint();
  const CornerIndex wings[4] = {coarse.Opposite(ca), coarse.Opposite(Next(ca)), coarse.Opposite(Next(od)),
                                coarse.Opposite(Previous(od))};
  for (const CornerIndex &w : wings) {
    if (w == kInvalidCornerIndex) return midpoint();
  }
  const IntPosition &vc = values[coarse.Vertex(Previous(ca)).value()], &vd = values[coarse.Vertex(od).value()];
  for (int i = 0; i < 3; ++i) {
    int64_t sum = 8 * (int64_t{va[i]} + vb[i]) + 2 * (int64_t{vc[i]} + vd[i]);
    for (const CornerIndex &w : wings) sum -= values[coarse.Vertex(w).value()][i];
    p.sum[i] = sum;
  }
  p.shift = 4;
  return p;
}

IntPosition RoundDown(const ScaledPrediction &p) {
  IntPosition r;
  for (int i = 0; i < 3; ++i) {
    const int64_t q = p.sum[i] >> p.shift;  // floor division (arithmetic shift)
    r[i] = static_cast<int32_t>(q < INT32_MIN ? INT32_MIN : q > INT32_MAX ? INT32_MAX : q);
  }
  return r;
}

IntPosition PredictAtCorner(Predictor predictor, const CornerTable &coarse, const std::vector<IntPosition> &values,
                            VertexIndex a, VertexIndex b, CornerIndex ca) {
  return RoundDown(ScaledPredictAtCorner(predictor, coarse, values, a, b, ca));
}

namespace {

// details[k] = value - prediction of new vertex k, the prediction from the corner corner_of(k).
template <class CornerOf>
void AnalyzeLevelAt(Predictor predictor, const CornerTable &coarse,
                    const std::vector<std::array<VertexIndex, 2>> &parents, CornerOf corner_of,
                    const std::vector<IntPosition> &values, std::vector<IntPosition> *details) {
  const uint32_t first_new = coarse.num_vertices();
  details->resize(parents.size());
  for (size_t k = 0; k < parents.size(); ++k) {
    const IntPosition p = PredictAtCorner(predictor, coarse, values, parents[k][0], parents[k][1], corner_of(k));
    const IntPosition &v = values[first_new + k];
    for (int i = 0; i < 3; ++i) (*details)[k][i] = static_cast<int32_t>(int64_t{v[i]} - p[i]);
  }
}

}  // namespace

void AnalyzeLevel(Predictor predictor, const CornerTable &coarse,
                  const std::vector<std::array<VertexIndex, 2>> &parents, const std::vector<IntPosition> &values,
                  std::vector<IntPosition> *details) {
  // The midpoint needs no corner; the butterfly finds it.
  AnalyzeLevelAt(
      predictor, coarse, parents,
      [&](size_t k) {
        return predictor == Predictor::kMidpoint ? kInvalidCornerIndex
                                                 : coarse.FindHalfEdge(parents[k][0], parents[k][1]);
      },
      values, details);
}

void AnalyzeLevel(Predictor predictor, const CornerTable &coarse,
                  const std::vector<std::array<VertexIndex, 2>> &parents,
                  const std::vector<CornerIndex> &parent_corners, const std::vector<IntPosition> &values,
                  std::vector<IntPosition> *details) {
  AnalyzeLevelAt(
      predictor, coarse, parents, [&](size_t k) { return parent_corners[k]; }, values, details);
}

bool SynthesizeLevel(Predictor predictor, const CornerTable &coarse,
                     const std::vector<std::array<VertexIndex, 2>> &parents, const std::vector<IntPosition> &details,
                     std::vector<IntPosition> *values) {
  const uint32_t first_new = coarse.num_vertices();
  if (details.size() != parents.size() || values->size() < first_new + parents.size()) return false;
  for (size_t k = 0; k < parents.size(); ++k) {
    if (parents[k][0].value() >= first_new || parents[k][1].value() >= first_new) return false;
    const IntPosition p = Predict(predictor, coarse, *values, parents[k][0], parents[k][1]);
    for (int i = 0; i < 3; ++i) {
      const int64_t v = int64_t{p[i]} + details[k][i];
      if (v < INT32_MIN || v > INT32_MAX) return false;
      (*values)[first_new + k][i] = static_cast<int32_t>(v);
    }
  }
  return true;
}

bool SynthesizeLevel(Predictor predictor, const CornerTable &coarse,
                     const std::vector<std::array<VertexIndex, 2>> &parents,
                     const std::vector<CornerIndex> &parent_corners, const std::vector<IntPosition> &details,
                     std::vector<IntPosition> *values) {
  const uint32_t first_new = coarse.num_vertices();
  if (details.size() != parents.size() || parent_corners.size() != parents.size() ||
      values->size() < first_new + parents.size()) {
    return false;
  }
  for (size_t k = 0; k < parents.size(); ++k) {
    if (parents[k][0].value() >= first_new || parents[k][1].value() >= first_new) return false;
    const CornerIndex c = parent_corners[k];
    if (c != kInvalidCornerIndex && (c.value() >= coarse.num_corners() || coarse.Vertex(c) != parents[k][0] ||
                                     coarse.Vertex(Next(c)) != parents[k][1])) {
      return false;
    }
    const IntPosition p = PredictAtCorner(predictor, coarse, *values, parents[k][0], parents[k][1], c);
    for (int i = 0; i < 3; ++i) {
      const int64_t v = int64_t{p[i]} + details[k][i];
      if (v < INT32_MIN || v > INT32_MAX) return false;
      (*values)[first_new + k][i] = static_cast<int32_t>(v);
    }
  }
  return true;
}

namespace {

// Both updates: update[v] = floor(sum over the children k of v of w_k d_k / (2 S_v)) per coordinate, with
// w_k = child_weight[k] (1 without weights) and S_v = support[v] (without supports: v's number of
// children), clamped to 32 bits (a no-op for the uniform update, whose quotient stays below the largest
// detail); nothing where S_v = 0 or v < first_updated. The sums stay below 2^62 (ComputeWeightedUpdate).
void SpreadUpdate(const std::vector<std::array<VertexIndex, 2>> &parents, const std::vector<IntPosition> &details,
                  size_t count, const uint32_t *child_weight, const std::vector<uint32_t> *support,
                  uint32_t first_updated, uint32_t num_coarse, std::vector<IntPosition> *update) {
  std::vector<std::array<int64_t, 3>> sum(num_coarse, {0, 0, 0});
  std::vector<uint32_t> children;
  if (support == nullptr) children.assign(num_coarse, 0);
  for (size_t k = 0; k < count; ++k) {
    const int64_t weight = child_weight != nullptr ? child_weight[k] : 1;
    for (const VertexIndex &p : parents[k]) {
      if (p.value() >= num_coarse) continue;
      if (support == nullptr) ++children[p.value()];
      for (int i = 0; i < 3; ++i) sum[p.value()][i] += weight * details[k][i];
    }
  }
  const std::vector<uint32_t> &s_v = support != nullptr ? *support : children;
  update->assign(num_coarse, IntPosition{0, 0, 0});
  for (uint32_t v = first_updated; v < num_coarse && v < s_v.size(); ++v) {
    if (s_v[v] == 0) continue;
    const int64_t d = 2 * int64_t{s_v[v]};
    for (int i = 0; i < 3; ++i) {
      const int64_t x = sum[v][i];
      const int64_t q = x >= 0 ? x / d : -((-x + d - 1) / d);  // floor
      (*update)[v][i] = static_cast<int32_t>(std::max<int64_t>(INT32_MIN, std::min<int64_t>(INT32_MAX, q)));
    }
  }
}

}  // namespace

void ComputeUpdate(const std::vector<std::array<VertexIndex, 2>> &parents, const std::vector<IntPosition> &details,
                   uint32_t first_updated, uint32_t num_coarse, std::vector<IntPosition> *update) {
  SpreadUpdate(parents, details, std::min(parents.size(), details.size()), nullptr, nullptr, first_updated, num_coarse,
               update);
}

bool ComputeUpdateSupports(const CornerTable &coarse, const std::vector<uint8_t> &codes, const CornerTable &fine,
                           UpdateSupports *supports) {
  if (codes.size() != coarse.num_faces() || fine.num_vertices() < coarse.num_vertices()) return false;
  supports->coarse_support.assign(coarse.num_vertices(), 0);
  for (uint32_t c = 0; c < coarse.num_corners(); ++c) {
    const uint8_t code = codes[c / 3];
    if (code >= kNumSubdivisionCases) return false;
    supports->coarse_support[coarse.Vertex(CornerIndex(c)).value()] += static_cast<uint32_t>(NumFineFaces(code));
  }
  const uint32_t first_new = coarse.num_vertices();
  supports->child_support.assign(fine.num_vertices() - first_new, 0);
  for (uint32_t c = 0; c < fine.num_corners(); ++c) {
    const uint32_t v = fine.Vertex(CornerIndex(c)).value();
    if (v >= first_new) ++supports->child_support[v - first_new];
  }
  return true;
}

void ComputeWeightedUpdate(const std::vector<std::array<VertexIndex, 2>> &parents,
                           const std::vector<IntPosition> &details, const UpdateSupports &supports,
                           uint32_t first_updated, uint32_t num_coarse, std::vector<IntPosition> *update) {
  // Each sum below 2^62: |d| <= 2^31 and the F_m of all new vertices together count at most the level's
  // corners, below 2^31 (kMaxStreamFaces).
  const size_t count = std::min({parents.size(), details.size(), supports.child_support.size()});
  SpreadUpdate(parents, details, count, supports.child_support.data(), &supports.coarse_support, first_updated,
               num_coarse, update);
}

bool ComputeLevelUpdate(bool weighted, const CornerTable &coarse, const std::vector<uint8_t> *codes,
                        const CornerTable &fine, const std::vector<std::array<VertexIndex, 2>> &parents,
                        const std::vector<IntPosition> &details, uint32_t first_updated, UpdateSupports *supports,
                        std::vector<IntPosition> *update) {
  if (!weighted) {
    ComputeUpdate(parents, details, first_updated, coarse.num_vertices(), update);
    return true;
  }
  if (codes == nullptr || !ComputeUpdateSupports(coarse, *codes, fine, supports)) return false;
  ComputeWeightedUpdate(parents, details, *supports, first_updated, coarse.num_vertices(), update);
  return true;
}

void PredictLevel(Predictor predictor, const CornerTable &coarse, const std::vector<IntPosition> &coarse_values,
                  const std::vector<std::array<VertexIndex, 2>> &parents,
                  const std::vector<CornerIndex> &parent_corners, std::vector<IntPosition> *out,
                  std::vector<uint8_t> *rounding) {
  out->resize(coarse_values.size() + parents.size());
  std::copy(coarse_values.begin(), coarse_values.end(), out->begin());
  IntPosition *p = out->data() + coarse_values.size();
  if (rounding != nullptr) rounding->resize(parents.size());
  for (size_t k = 0; k < parents.size(); ++k) {
    const ScaledPrediction s =
        ScaledPredictAtCorner(predictor, coarse, coarse_values, parents[k][0], parents[k][1], parent_corners[k]);
    p[k] = RoundDown(s);
    if (rounding != nullptr) (*rounding)[k] = RoundingBits(s);
  }
}

namespace {

template <int kSign>
bool ApplyUpdate(const std::vector<IntPosition> &update, std::vector<IntPosition> *values) {
  if (update.size() > values->size()) return false;
  for (size_t v = 0; v < update.size(); ++v) {
    for (int i = 0; i < 3; ++i) {
      const int64_t x = int64_t{(*values)[v][i]} + kSign * int64_t{update[v][i]};
      if (x < INT32_MIN || x > INT32_MAX) return false;
      (*values)[v][i] = static_cast<int32_t>(x);
    }
  }
  return true;
}

}  // namespace

bool AddUpdate(const std::vector<IntPosition> &update, std::vector<IntPosition> *values) {
  return ApplyUpdate<1>(update, values);
}

bool SubtractUpdate(const std::vector<IntPosition> &update, std::vector<IntPosition> *values) {
  return ApplyUpdate<-1>(update, values);
}

}  // namespace draco_iwavelet
