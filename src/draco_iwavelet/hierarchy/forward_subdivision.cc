#include "draco_iwavelet/hierarchy/forward_subdivision.h"

#include <string>

#include "draco_iwavelet/hierarchy/subdivision_cases.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) {
  return draco::Status(draco::Status::DRACO_ERROR, message);
}

}  // namespace

draco::StatusOr<SubdivisionResult> Subdivide(const CornerTable &coarse, const std::vector<uint8_t> &codes) {
  const uint32_t nf = coarse.num_faces();
  if (codes.size() != nf) {
    return Error("subdivision: " + std::to_string(codes.size()) + " case codes for " + std::to_string(nf) +
                 " faces");
  }
  SubdivisionResult result;
  result.edge_vertex.assign(3 * static_cast<size_t>(nf), kInvalidVertexIndex);
  uint32_t next_vertex = coarse.num_vertices();
  uint64_t num_fine = 0;
  for (uint32_t f = 0; f < nf; ++f) {
    if (codes[f] >= kNumSubdivisionCases) {
      return Error("subdivision: face " + std::to_string(f) + " has case code " + std::to_string(codes[f]));
    }
    num_fine += NumFineFaces(codes[f]);
  }
  for (uint32_t f = 0; f < nf; ++f) {
    const uint8_t mask = SplitMask(codes[f]);
    for (int i = 0; i < 3; ++i) {
      const bool split = mask >> i & 1u;
      // Edge e_i is opposite corner i + 2.
      const CornerIndex o = coarse.Opposite(CornerIndex(3 * f + (i + 2) % 3));
      const uint32_t g = o == kInvalidCornerIndex ? nf : o.value() / 3;
      const int j = o == kInvalidCornerIndex ? 0 : (o.value() % 3 + 1) % 3;
      if (o != kInvalidCornerIndex && (SplitMask(codes[g]) >> j & 1u) != split) {
        return Error("subdivision: edge " + std::to_string(i) + " of face " + std::to_string(f) +
                     " is split on one side only");
      }
      if (!split) continue;
      if (g < f) {
        result.edge_vertex[3 * f + i] = result.edge_vertex[3 * g + j];
      } else {
        const CornerIndex c(3 * f + i);
        result.edge_vertex[3 * f + i] = VertexIndex(next_vertex++);
        result.parents.push_back({coarse.Vertex(c), coarse.Vertex(Next(c))});
      }
    }
  }
  std::vector<Face> fine;
  fine.reserve(num_fine);
  std::array<Face, 4> out;
  for (uint32_t f = 0; f < nf; ++f) {
    const Face mids = {result.edge_vertex[3 * f], result.edge_vertex[3 * f + 1], result.edge_vertex[3 * f + 2]};
    const int n = FineFaces(codes[f], coarse.FaceVertices(FaceIndex(f)), mids, &out);
    fine.insert(fine.end(), out.begin(), out.begin() + n);
  }
  auto mesh = CornerTable::Create(next_vertex, fine);
  if (!mesh.ok()) return Error("subdivision: " + mesh.status().error_msg_string());
  result.mesh = std::move(mesh).value();
  return result;
}

}  // namespace draco_iwavelet
