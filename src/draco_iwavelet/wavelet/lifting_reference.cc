#include "draco_iwavelet/wavelet/lifting_reference.h"

namespace draco_iwavelet {

Eigen::SparseMatrix<int64_t> PredictionMatrix16(Predictor predictor, const CornerTable &coarse,
                                                const SubdivisionResult &sub) {
  const uint32_t first_new = coarse.num_vertices();
  std::vector<Eigen::Triplet<int64_t>> entries;
  std::vector<uint8_t> done(sub.parents.size(), 0);
  // Each split edge seen from each of its two coarse faces: (a, b, c) with the new vertex on a->b.
  std::vector<std::vector<VertexIndex>> opposite(sub.parents.size());
  std::vector<std::vector<VertexIndex>> wings(sub.parents.size());
  for (uint32_t f = 0; f < coarse.num_faces(); ++f) {
    const Face t = coarse.FaceVertices(FaceIndex(f));
    for (int i = 0; i < 3; ++i) {
      const VertexIndex nv = sub.edge_vertex[3 * f + i];
      if (nv == kInvalidVertexIndex) continue;
      const uint32_t k = nv.value() - first_new;
      opposite[k].push_back(t[(i + 2) % 3]);
      // The vertices across the face's two other edges.
      for (const int e : {(i + 1) % 3, (i + 2) % 3}) {
        const CornerIndex o = coarse.Opposite(CornerIndex(3 * f + (e + 2) % 3));
        if (o != kInvalidCornerIndex) wings[k].push_back(coarse.Vertex(o));
      }
    }
  }
  for (uint32_t k = 0; k < sub.parents.size(); ++k) {
    const int a = static_cast<int>(sub.parents[k][0].value()), b = static_cast<int>(sub.parents[k][1].value());
    const bool butterfly = predictor == Predictor::kButterfly && opposite[k].size() == 2 && wings[k].size() == 4;
    if (!butterfly) {
      entries.emplace_back(k, a, 8);
      entries.emplace_back(k, b, 8);
      continue;
    }
    entries.emplace_back(k, a, 8);
    entries.emplace_back(k, b, 8);
    for (const VertexIndex &c : opposite[k]) entries.emplace_back(k, static_cast<int>(c.value()), 2);
    for (const VertexIndex &w : wings[k]) entries.emplace_back(k, static_cast<int>(w.value()), -1);
  }
  Eigen::SparseMatrix<int64_t> p(static_cast<Eigen::Index>(sub.parents.size()), static_cast<Eigen::Index>(first_new));
  p.setFromTriplets(entries.begin(), entries.end());  // repeated entries add up
  return p;
}

std::vector<IntPosition> ReferenceDetails(const Eigen::SparseMatrix<int64_t> &p16,
                                          const std::vector<IntPosition> &values, uint32_t first_new) {
  std::vector<IntPosition> details(static_cast<size_t>(p16.rows()));
  for (int i = 0; i < 3; ++i) {
    Eigen::Matrix<int64_t, Eigen::Dynamic, 1> c(first_new);
    for (uint32_t v = 0; v < first_new; ++v) c(v) = values[v][i];
    const Eigen::Matrix<int64_t, Eigen::Dynamic, 1> p = p16 * c;
    for (Eigen::Index k = 0; k < p.size(); ++k) {
      int64_t q = p(k) >= 0 ? p(k) / 16 : -((-p(k) + 15) / 16);  // floor
      q = std::max<int64_t>(INT32_MIN, std::min<int64_t>(INT32_MAX, q));
      details[k][i] = static_cast<int32_t>(int64_t{values[first_new + k][i]} - q);
    }
  }
  return details;
}

}  // namespace draco_iwavelet
