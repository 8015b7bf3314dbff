#include "draco_iwavelet/wavelet/lifting.h"

namespace draco_iwavelet {

void AnalyzeLevel(const std::vector<std::array<VertexIndex, 2>> &parents, uint32_t first_new,
                  const std::vector<IntPosition> &values, std::vector<IntPosition> *details) {
  details->resize(parents.size());
  for (size_t k = 0; k < parents.size(); ++k) {
    const IntPosition p = PredictMidpoint(values[parents[k][0].value()], values[parents[k][1].value()]);
    const IntPosition &v = values[first_new + k];
    for (int i = 0; i < 3; ++i) (*details)[k][i] = static_cast<int32_t>(int64_t{v[i]} - p[i]);
  }
}

bool SynthesizeLevel(const std::vector<std::array<VertexIndex, 2>> &parents, uint32_t first_new,
                     const std::vector<IntPosition> &details, std::vector<IntPosition> *values) {
  if (details.size() != parents.size() || values->size() < first_new + parents.size()) return false;
  for (size_t k = 0; k < parents.size(); ++k) {
    const uint32_t a = parents[k][0].value(), b = parents[k][1].value();
    if (a >= first_new || b >= first_new) return false;  // parents are coarse vertices
    const IntPosition p = PredictMidpoint((*values)[a], (*values)[b]);
    for (int i = 0; i < 3; ++i) {
      const int64_t v = int64_t{p[i]} + details[k][i];
      if (v < INT32_MIN || v > INT32_MAX) return false;
      (*values)[first_new + k][i] = static_cast<int32_t>(v);
    }
  }
  return true;
}

}  // namespace draco_iwavelet
