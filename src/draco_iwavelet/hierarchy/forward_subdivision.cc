#include "draco_iwavelet/hierarchy/forward_subdivision.h"

#include <array>
#include <string>

#include "draco_iwavelet/hierarchy/subdivision_cases.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// What subdividing one coarse face by a case code does, independent of the vertex numbers: the fine
// faces' corners as symbols (0..2 the coarse corners v_i, 3..5 the new vertices m_i), for each half of a
// coarse edge (2 i + h, h = 0 from v_i, 1 towards v_{i+1}) the fine corner whose opposite edge lies on it,
// and for each other fine corner the fine corner inside the face opposite it. Worked out once from FineFaces on
// symbols, by the matching the general code did per face.
struct CasePattern {
  int num_faces = 0;
  uint8_t symbol[12] = {};
  int8_t inner[12] = {};  // the opposite fine corner inside the face, -1 when none (or on an edge)
  int8_t half[6] = {};    // half[2 i + h]: the fine corner opposite half h of edge e_i, -1 when none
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
    for (int8_t &h : p.half) h = -1;
    for (int8_t &x : p.inner) x = -1;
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
        if (on >= 0) p.half[on] = static_cast<int8_t>(c);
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

// The first edge of `coarse` split on one side only (Subdivide found one), for the message.
draco::Status OneSidedSplit(const CornerTable &coarse, const std::vector<uint8_t> &codes) {
  for (uint32_t f = 0; f < coarse.num_faces(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const CornerIndex o = coarse.Opposite(CornerIndex(3 * f + (i + 2) % 3));
      if (o == kInvalidCornerIndex) continue;
      const int j = (o.value() % 3 + 1) % 3;
      if ((SplitMask(codes[o.value() / 3]) >> j & 1u) != (SplitMask(codes[f]) >> i & 1u)) {
        return Error("subdivision: edge " + std::to_string(i) + " of face " + std::to_string(f) +
                     " is split on one side only");
      }
    }
  }
  return Error("subdivision: an edge split on one side only");
}

}  // namespace

// Per face and edge, the decisions below are data (selects and writes to a spare entry), not branches:
// they follow the case codes, which a branch predictor cannot.
draco::Status Subdivide(const CornerTable &coarse, const std::vector<uint8_t> &codes, SubdivisionResult *result) {
  const uint32_t nf = coarse.num_faces();
  if (codes.size() != nf) {
    return Error("subdivision: " + std::to_string(codes.size()) + " case codes for " + std::to_string(nf) + " faces");
  }
  // The fine faces, and the new vertices: a split edge counts once from each of its faces, a boundary
  // one twice from its only face.
  uint64_t num_fine = 0, split_sides = 0;
  for (uint32_t f = 0; f < nf; ++f) {
    if (codes[f] >= kNumSubdivisionCases) {
      return Error("subdivision: face " + std::to_string(f) + " has case code " + std::to_string(codes[f]));
    }
    num_fine += NumFineFaces(codes[f]);
    const unsigned mask = SplitMask(codes[f]);
    for (int i = 0; i < 3; ++i) {
      const bool boundary = coarse.Opposite(CornerIndex(3 * f + (i + 2) % 3)) == kInvalidCornerIndex;
      split_sides += (mask >> i & 1u) << (boundary ? 1 : 0);
    }
  }
  // The new vertices, one per split edge at its first face: parents and parent_corners take an entry for
  // every edge and keep it only for a new vertex (one spare entry at the end). An edge split on one side
  // only (a hostile stream's; an error below) may count beyond split_sides / 2: such entries go to the
  // spare one.
  std::vector<VertexIndex> &edge_vertex = result->edge_vertex;
  std::vector<std::array<VertexIndex, 2>> &parents = result->parents;
  std::vector<CornerIndex> &parent_corners = result->parent_corners;
  edge_vertex.resize(3 * static_cast<size_t>(nf));
  parents.resize(split_sides / 2 + 1);
  parent_corners.resize(split_sides / 2 + 1);
  const uint32_t first_new = coarse.num_vertices();
  const uint64_t spare = split_sides / 2;
  uint32_t count = 0;
  bool one_sided = false, inconsistent = false;
  // The fine faces, and their opposites without any search: inside a coarse face from the case's own
  // faces, across a coarse edge from the coarse opposite, linked from the edge's later face (the earlier
  // one's fine corners are known by then: first[g] and its case's half[]). Half h of edge e_i runs from v_i
  // (h = 0) or towards v_{i+1} (h = 1); an unsplit edge has only half 0. Each face writes all 12 corners
  // of a case (the next face overwrites those beyond its own), and a link that is not made goes to the
  // spare entry `sink`. Built in the corner table's own arrays, which it then adopts without a copy.
  if (3 * num_fine + 13 > kInvalidCornerIndex.value()) return Error("subdivision: too many fine faces");
  const uint32_t corners = static_cast<uint32_t>(3 * num_fine), sink = corners + 12;
  draco::IndexTypeVector<CornerIndex, VertexIndex> corner_vertex(corners + 12);
  draco::IndexTypeVector<CornerIndex, CornerIndex> opposite(sink + 1);
  std::vector<uint32_t> first(nf);  // per coarse face, its first fine corner
  const std::array<CasePattern, kNumSubdivisionCases> &patterns = CasePatterns();
  uint32_t base = 0;
  for (uint32_t f = 0; f < nf; ++f) {
    const unsigned mask = SplitMask(codes[f]);
    const CasePattern &p = patterns[codes[f]];
    // The face's edges: e_i is opposite corner i + 2; other, other_edge: the face across it and the edge's
    // index there (f and i on a boundary); earlier: that face comes before f, so the edge's new vertex and
    // that face's fine corners exist already.
    bool earlier[3];
    uint32_t other[3];
    int other_edge[3];
    VertexIndex edge_vertices[3];
    for (int i = 0; i < 3; ++i) {
      const CornerIndex o = coarse.Opposite(CornerIndex(3 * f + (i + 2) % 3));
      const bool interior = o != kInvalidCornerIndex;
      earlier[i] = interior && o.value() / 3 < f;
      other[i] = interior ? o.value() / 3 : f;
      other_edge[i] = interior ? static_cast<int>((o.value() % 3 + 1) % 3) : i;
      const unsigned split = mask >> i & 1u;
      one_sided |= (SplitMask(codes[other[i]]) >> other_edge[i] & 1u) != split;
      const bool is_new = split != 0 && !earlier[i];
      const uint32_t g = earlier[i] ? other[i] : f;
      const VertexIndex shared = edge_vertex[3 * g + (earlier[i] ? other_edge[i] : i)];  // valid when split, earlier
      edge_vertices[i] = is_new ? VertexIndex(first_new + count) : split != 0 ? shared : kInvalidVertexIndex;
      edge_vertex[3 * f + i] = edge_vertices[i];
      const CornerIndex c(3 * f + i);
      const size_t entry = count < spare ? count : spare;
      parents[entry] = {coarse.Vertex(c), coarse.Vertex(Next(c))};
      parent_corners[entry] = c;
      count += is_new ? 1 : 0;
    }
    const Face v = coarse.FaceVertices(FaceIndex(f));
    const VertexIndex symbols[6] = {v[0], v[1], v[2], edge_vertices[0], edge_vertices[1], edge_vertices[2]};
    first[f] = base;
    for (int c = 0; c < 12; ++c) {
      corner_vertex[CornerIndex(base + c)] = symbols[p.symbol[c]];
      // Inner corners now (inner = -1: invalid, as every corner on an edge until it is linked).
      const uint32_t none = static_cast<uint32_t>(int32_t{p.inner[c]} >> 31);
      opposite[CornerIndex(base + c)] = CornerIndex((base + static_cast<uint32_t>(int32_t{p.inner[c]})) | none);
    }
    for (int i = 0; i < 3; ++i) {
      const CasePattern &q = patterns[codes[other[i]]];
      const bool split = edge_vertices[i] != kInvalidVertexIndex;
      // The neighbour runs the edge the other way: its half 1 is this face's half 0. (With codes split on
      // one side only, a half may be missing: not linked, and the level fails below.)
      for (int h = 0; h < 2; ++h) {
        const bool wanted = earlier[i] && (h == 0 || split);
        const int mine = p.half[2 * i + h], theirs = q.half[2 * other_edge[i] + (split ? 1 - h : 0)];
        const bool link = wanted && mine >= 0 && theirs >= 0;
        inconsistent |= wanted && !link;
        const uint32_t x = link ? base + static_cast<uint32_t>(mine) : sink;
        const uint32_t y = link ? first[other[i]] + static_cast<uint32_t>(theirs) : sink;
        opposite[CornerIndex(x)] = CornerIndex(y);
        opposite[CornerIndex(y)] = CornerIndex(x);
      }
    }
    base += 3 * static_cast<uint32_t>(p.num_faces);
  }
  if (one_sided) return OneSidedSplit(coarse, codes);
  parents.resize(count);
  parent_corners.resize(count);
  if (inconsistent) return Error("subdivision: inconsistent coarse edge");
  corner_vertex.resize(corners);
  opposite.resize(corners);
  result->mesh = CornerTable::AdoptCornersAndOpposites(first_new + count, &corner_vertex, &opposite);
  return draco::OkStatus();
}

draco::StatusOr<SubdivisionResult> Subdivide(const CornerTable &coarse, const std::vector<uint8_t> &codes) {
  SubdivisionResult result;
  DRACO_RETURN_IF_ERROR(Subdivide(coarse, codes, &result));
  return result;
}

void FaceParents(const std::vector<uint8_t> &codes, std::vector<uint32_t> *parents) {
  parents->clear();
  for (uint32_t f = 0; f < codes.size(); ++f) parents->insert(parents->end(), NumFineFaces(codes[f]), f);
}

}  // namespace draco_iwavelet
