// Integer lazy wavelet (Valette, Kim and Prost, eq. 10-12 and 18): the coarse vertices keep their values
// (A_lazy), each new vertex on a coarse edge (a, b) is coded as its detail D = C - floor((C_a + C_b) / 2)
// (B_lazy with the rounding of eq. 18), and the synthesis adds the prediction back (eq. 12). All integer,
// so the decoder agrees with the encoder bit for bit on every platform.
#ifndef DRACO_IWAVELET_WAVELET_LIFTING_H_
#define DRACO_IWAVELET_WAVELET_LIFTING_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/wavelet/quantization.h"

namespace draco_iwavelet {

// floor((a + b) / 2) per coordinate, in 64-bit arithmetic.
inline IntPosition PredictMidpoint(const IntPosition &a, const IntPosition &b) {
  IntPosition p;
  for (int i = 0; i < 3; ++i) {
    const int64_t sum = int64_t{a[i]} + b[i];
    p[i] = static_cast<int32_t>(sum >= 0 ? sum / 2 : -((-sum + 1) / 2));
  }
  return p;
}

enum class Predictor : uint8_t {
  kMidpoint = 0,   // floor((a + b) / 2)
  kButterfly = 1,  // floor((8 (a + b) + 2 (c + d) - (w1 + w2 + w3 + w4)) / 16) on the coarse faces of the
                   // split edge a-b (c, d their third vertices, w the vertices across their other edges);
                   // the midpoint where that neighbourhood is not there
};

// The prediction of the new vertex on the coarse edge (a, b) of `coarse` from the coarse values.
IntPosition Predict(Predictor predictor, const CornerTable &coarse, const std::vector<IntPosition> &values,
                    VertexIndex a, VertexIndex b);

// A prediction before its rounding: the exact value is sum / 2^shift per coordinate (shift 1 for the
// midpoint, 4 for the butterfly); the predictions below are its floor.
struct ScaledPrediction {
  std::array<int64_t, 3> sum;
  int shift;
};
ScaledPrediction ScaledPredictAtCorner(Predictor predictor, const CornerTable &coarse,
                                       const std::vector<IntPosition> &values, VertexIndex a, VertexIndex b,
                                       CornerIndex ca);
// floor(sum / 2^shift), clamped to 32 bits.
IntPosition RoundDown(const ScaledPrediction &p);
// Bit i set where the floor took half a unit or more off coordinate i (the fraction below it is >= 1/2):
// there the detail leans to the positive side (format 0.4's rounding contexts).
inline uint8_t RoundingBits(const ScaledPrediction &p) {
  uint8_t bits = 0;
  for (int i = 0; i < 3; ++i)
    bits |= static_cast<uint8_t>((static_cast<uint64_t>(p.sum[i]) >> (p.shift - 1) & 1u) << i);
  return bits;
}

// The prediction from the corner at a of the face holding the directed coarse edge a->b (what
// coarse.FindHalfEdge(a, b) returns), or the midpoint of a and b when ca is kInvalidCornerIndex: the
// same as Predict without the search.
IntPosition PredictAtCorner(Predictor predictor, const CornerTable &coarse, const std::vector<IntPosition> &values,
                            VertexIndex a, VertexIndex b, CornerIndex ca);

// The new level as far as a decoder knows it before the level's details: the coarse values, followed by
// PredictAtCorner of each new vertex (parents[k] the edge it splits, parent_corners[k] the corner at
// parents[k][0] of the face holding parents[k][0] -> parents[k][1], as SubdivisionResult::parent_corners).
// What the swap contexts and the geometry coder of format 0.2 read.
// With `rounding`, also RoundingBits of each new vertex's prediction (rounding[k] for new vertex k).
void PredictLevel(Predictor predictor, const CornerTable &coarse, const std::vector<IntPosition> &coarse_values,
                  const std::vector<std::array<VertexIndex, 2>> &parents,
                  const std::vector<CornerIndex> &parent_corners, std::vector<IntPosition> *out,
                  std::vector<uint8_t> *rounding = nullptr);

// Analysis of one level: details[k] = value - prediction for the new vertex first_new + k with
// parents[k] (first_new = coarse.num_vertices()).
void AnalyzeLevel(Predictor predictor, const CornerTable &coarse,
                  const std::vector<std::array<VertexIndex, 2>> &parents, const std::vector<IntPosition> &values,
                  std::vector<IntPosition> *details);
// As above, with parent_corners[k] = coarse.FindHalfEdge(parents[k][0], parents[k][1]) given (no search).
void AnalyzeLevel(Predictor predictor, const CornerTable &coarse,
                  const std::vector<std::array<VertexIndex, 2>> &parents,
                  const std::vector<CornerIndex> &parent_corners, const std::vector<IntPosition> &values,
                  std::vector<IntPosition> *details);
// Synthesis: values[first_new + k] from the details and the coarse values (values must hold the coarse
// vertices and room for the new ones). Fails on bad parents or a value that would leave 32 bits.
bool SynthesizeLevel(Predictor predictor, const CornerTable &coarse,
                     const std::vector<std::array<VertexIndex, 2>> &parents, const std::vector<IntPosition> &details,
                     std::vector<IntPosition> *values);

// As above, with parent_corners[k] = coarse.FindHalfEdge(parents[k][0], parents[k][1]) given
// (SubdivisionResult::parent_corners), so there is no search per vertex. Checks each corner.
bool SynthesizeLevel(Predictor predictor, const CornerTable &coarse,
                     const std::vector<std::array<VertexIndex, 2>> &parents,
                     const std::vector<CornerIndex> &parent_corners, const std::vector<IntPosition> &details,
                     std::vector<IntPosition> *values);

// The lifted update (eq. 19-20): C^j = A_lazy C^{j+1} + floor(alpha D^j), with alpha spreading every
// detail over its two parents: each coarse vertex v gets floor(sum of its children's details / (2 m_v)),
// m_v its number of children (the weight of the linear B-spline lifting, 1/4 for two children). The
// analysis adds it to the coarse values, the synthesis subtracts it before predicting; it depends only on
// the details, so the pair is exactly invertible. update[v] for v < num_coarse; vertices below
// first_updated (the base mesh's, whose values travel in the Draco stream) get none.
void ComputeUpdate(const std::vector<std::array<VertexIndex, 2>> &parents, const std::vector<IntPosition> &details,
                   uint32_t first_updated, uint32_t num_coarse, std::vector<IntPosition> *update);

// The supports of the face-weighted update (0.7 on, the header's lifting mode 2): eq. 9's inner product
// weighs each coarse face tau by K(tau), the fine faces it splits into (about its area in fine faces), so
// that the integral of a coarse hat function is a third of S_v, the sum of K over the coarse faces about
// v, and a fine one's a third of F_m, the fine faces about new vertex m. The wavelet of m with one
// vanishing moment spreads F_m / 2 over each parent: the update of coarse vertex v is
// floor(sum over its children m of F_m d_m / (2 S_v)) (1/8 of each detail on a regular 4:1 level,
// where the uniform update gives 1/12; more where fewer faces were merged into v's coarse faces).
// coarse_support[v] = S_v for every coarse vertex, child_support[k] = F_m of new vertex k (after the
// level's swaps: the fine table's faces about it). Fails on tables and codes that do not match.
struct UpdateSupports {
  std::vector<uint32_t> coarse_support, child_support;
};
bool ComputeUpdateSupports(const CornerTable &coarse, const std::vector<uint8_t> &codes, const CornerTable &fine,
                           UpdateSupports *supports);
// ComputeUpdate with those weights.
void ComputeWeightedUpdate(const std::vector<std::array<VertexIndex, 2>> &parents,
                           const std::vector<IntPosition> &details, const UpdateSupports &supports,
                           uint32_t first_updated, uint32_t num_coarse, std::vector<IntPosition> *update);

// The update of one level, as the analysis (encoder) and the synthesis (decoder) both compute it:
// weighted (the supports of coarse, its faces' codes and the fine level into *supports, then
// ComputeWeightedUpdate) or uniform (ComputeUpdate), of the vertices from first_updated on. False when
// the supports do not match the level (codes missing or of the wrong size).
bool ComputeLevelUpdate(bool weighted, const CornerTable &coarse, const std::vector<uint8_t> *codes,
                        const CornerTable &fine, const std::vector<std::array<VertexIndex, 2>> &parents,
                        const std::vector<IntPosition> &details, uint32_t first_updated, UpdateSupports *supports,
                        std::vector<IntPosition> *update);

// The update step itself, the one place both sides apply it: the analysis (encoder) adds ComputeUpdate's
// update[v] to values[v], the synthesis (decoder) subtracts it, for every v < update.size() (at most
// values->size()). False, with values partly changed, when a result leaves the 32-bit range.
bool AddUpdate(const std::vector<IntPosition> &update, std::vector<IntPosition> *values);
bool SubtractUpdate(const std::vector<IntPosition> &update, std::vector<IntPosition> *values);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_WAVELET_LIFTING_H_
