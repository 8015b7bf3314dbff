// The slow, obviously right reference for the fast lifting path: the prediction step as a sparse matrix
// (libigl's "V_fine = S V_coarse" view), assembled from the subdivision's coarse faces rather than from
// corner-table walks, with integer weights in sixteenths. Tests compare AnalyzeLevel with it.
#ifndef DRACO_IWAVELET_WAVELET_LIFTING_REFERENCE_H_
#define DRACO_IWAVELET_WAVELET_LIFTING_REFERENCE_H_

#include <vector>

#include "Eigen/SparseCore"
#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/wavelet/lifting.h"

namespace draco_iwavelet {

// Rows: the new vertices of `sub`; columns: the vertices of `coarse`; entries: 16 x the weights.
Eigen::SparseMatrix<int64_t> PredictionMatrix16(Predictor predictor, const CornerTable &coarse,
                                                const SubdivisionResult &sub);

// details = new values - floor(P16 C / 16), per coordinate.
std::vector<IntPosition> ReferenceDetails(const Eigen::SparseMatrix<int64_t> &p16,
                                          const std::vector<IntPosition> &values, uint32_t first_new);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_WAVELET_LIFTING_REFERENCE_H_
