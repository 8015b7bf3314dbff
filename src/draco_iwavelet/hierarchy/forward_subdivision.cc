#include "draco_iwavelet/hierarchy/forward_subdivision.h"

#include <array>
#include <string>

#include "draco_iwavelet/hierarchy/subdivision_cases.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// What subdividing one coarse face by a case code does, independent of the vertex numbers: the fine
// faces' corners as symbols (0..2 the coarse corners v_i, 3..5 the new vertices m_i), and for each fine
// corner either the half of the coarse edge its opposite edge lies on (2 i + h, h = 0 from v_i, 1 towards
// v_{i+1}) or the fine corner inside the face opposite it. Worked out once from FineFaces on symbols, by
// the matching the general code did per face.
struct CasePattern {
  int num_faces = 0;
  uint8_t symbol[12] = {};
  int8_t edge_half[12] = {};  // -1: inside the face
  int8_t inner[12] = {};      // the opposite fine corner inside the face, -1 when none (or on an edge)
};

std::array<CasePattern, kNumSubdivisionCases> MakeCasePatterns() {
  std::array<CasePattern, kNumSubdivisionCases> patterns;
  for (int code = 0; code < kNumSubdivisionCases; ++code) {
    CasePattern &p = patterns[code];
    const uint8_t mask = SplitMask(static_cast<uint8_t>(code));
    const Face v = {VertexIndex(0), VertexIndex(1), VertexIndex(2)};
    Face m;
    for (int i = 0; i < 3; ++i) m[i] = (mask >> i & 1u) ? VertexIndex(3 + i) : kInvalidVertexIndex;
    std::array<Face, 4> out;
    p.num_faces = FineFaces(static_cast<uint8_t>(code), v, m, &out);
    for (int q = 0; q < p.num_faces; ++q) {
      for (int k = 0; k < 3; ++k) {
        const int c = 3 * q + k;
        p.symbol[c] = static_cast<uint8_t>(out[q][k].value());
        const VertexIndex x = out[q][(k + 1) % 3], y = out[q][(k + 2) % 3];  // the edge x->y opposite c
        int on = -1;
        for (int i = 0; i < 3 && on < 0; ++i) {
          const VertexIndex a = v[i], b = v[(i + 1) % 3];
          if (m[i] == kInvalidVertexIndex) {
            if (x == a && y == b) on = 2 * i;
          } else if (x == a && y == m[i]) {
            on = 2 * i;
          } else if (x == m[i] && y == b) {
            on = 2 * i + 1;
          }
        }
        p.edge_half[c] = static_cast<int8_t>(on);
        p.inner[c] = -1;
        if (on >= 0) continue;
        for (int q2 = 0; q2 < p.num_faces; ++q2) {
          for (int k2 = 0; k2 < 3; ++k2) {
            if (out[q2][(k2 + 1) % 3] == y && out[q2][(k2 + 2) % 3] == x) p.inner[c] = static_cast<int8_t>(3 * q2 + k2);
          }
        }
      }
    }
  }
  return patterns;
}

const std::array<CasePattern, kNumSubdivisionCases> &CasePatterns() {
  static const std::array<CasePattern, kNumSubdivisionCases> patterns = MakeCasePatterns();
  return patterns;
}

}  // namespace

draco::StatusOr<SubdivisionResult> Subdivide(const CornerTable &coarse, const std::vector<uint8_t> &codes) {
  const uint32_t nf = coarse.num_faces();
  if (codes.size() != nf) {
    return Error("subdivision: " + std::to_string(codes.size()) + " case codes for " + std::to_string(nf) + " faces");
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
        result.parent_corners.push_back(c);
      }
    }
  }
  // The fine faces, and their opposites without any search: inside a coarse face from the case's own
  // faces, across a coarse edge from the coarse opposite. slot[2 (3 f + i) + h] is the fine corner
  // opposite half h of edge e_i of coarse face f (h = 0 from v_i, 1 towards v_{i+1}; an unsplit edge has
  // only half 0).
  // Built in the corner table's own arrays, which it then adopts without a copy.
  draco::IndexTypeVector<CornerIndex, VertexIndex> corner_vertex;
  corner_vertex.reserve(3 * num_fine);
  draco::IndexTypeVector<CornerIndex, CornerIndex> opposite(3 * num_fine, kInvalidCornerIndex);
  std::vector<uint32_t> slot(6 * static_cast<size_t>(nf), UINT32_MAX);
  const std::array<CasePattern, kNumSubdivisionCases> &patterns = CasePatterns();
  for (uint32_t f = 0; f < nf; ++f) {
    const Face v = coarse.FaceVertices(FaceIndex(f));
    const VertexIndex symbols[6] = {
        v[0], v[1], v[2], result.edge_vertex[3 * f], result.edge_vertex[3 * f + 1], result.edge_vertex[3 * f + 2]};
    const CasePattern &p = patterns[codes[f]];
    const uint32_t first = static_cast<uint32_t>(corner_vertex.size());
    for (int c = 0; c < 3 * p.num_faces; ++c) {
      corner_vertex.push_back(symbols[p.symbol[c]]);
      if (p.edge_half[c] >= 0) {
        slot[6 * static_cast<size_t>(f) + p.edge_half[c]] = first + c;
      } else if (p.inner[c] >= 0) {
        opposite[CornerIndex(first + c)] = CornerIndex(first + p.inner[c]);
      }
    }
  }
  for (uint32_t f = 0; f < nf; ++f) {
    for (int i = 0; i < 3; ++i) {
      const CornerIndex o = coarse.Opposite(CornerIndex(3 * f + (i + 2) % 3));
      if (o == kInvalidCornerIndex) continue;
      const uint32_t g = o.value() / 3;
      const int j = (o.value() % 3 + 1) % 3;
      const bool split = result.edge_vertex[3 * f + i] != kInvalidVertexIndex;
      // The neighbour runs the edge the other way: its half 1 is this face's half 0.
      for (int h = 0; h < (split ? 2 : 1); ++h) {
        const uint32_t mine = slot[2 * (3 * f + i) + h];
        const uint32_t theirs = slot[2 * (3 * g + j) + (split ? 1 - h : 0)];
        if (mine == UINT32_MAX || theirs == UINT32_MAX) return Error("subdivision: inconsistent coarse edge");
        opposite[CornerIndex(mine)] = CornerIndex(theirs);
      }
    }
  }
  result.mesh = CornerTable::AdoptCornersAndOpposites(next_vertex, &corner_vertex, &opposite);
  return result;
}

void FaceParents(const std::vector<uint8_t> &codes, std::vector<uint32_t> *parents) {
  parents->clear();
  for (uint32_t f = 0; f < codes.size(); ++f) parents->insert(parents->end(), NumFineFaces(codes[f]), f);
}

}  // namespace draco_iwavelet
