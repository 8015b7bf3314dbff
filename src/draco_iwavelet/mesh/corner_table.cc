#include "draco_iwavelet/mesh/corner_table.h"

#include <algorithm>
#include <string>

#include "draco_iwavelet/mesh/for_ranges.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// The first of the ranges' errors, in range order (each range keeps the first of its own): the error a
// single pass in order meets first.
draco::Status FirstError(const std::vector<std::string> &errors) {
  for (const std::string &e : errors) {
    if (!e.empty()) return Error(e);
  }
  return draco::OkStatus();
}

}  // namespace

draco::StatusOr<CornerTable> CornerTable::Create(uint32_t num_vertices, const std::vector<Face> &faces,
                                                 std::vector<VertexIndex> *split_origin) {
  return Build(num_vertices, faces, split_origin, 1);
}

draco::StatusOr<CornerTable> CornerTable::Create(uint32_t num_vertices, const std::vector<Face> &faces, int threads) {
  const uint32_t num_faces = static_cast<uint32_t>(std::min<size_t>(faces.size(), UINT32_MAX));
  return Build(num_vertices, faces, nullptr, RangeParts(num_faces, threads));
}

draco::StatusOr<CornerTable> CornerTable::Build(uint32_t num_vertices, const std::vector<Face> &faces,
                                                std::vector<VertexIndex> *split_origin, int parts) {
  if (split_origin != nullptr) split_origin->clear();
  if (faces.size() > (uint64_t{1} << 31) / 3) return Error("too many faces");
  CornerTable t;
  const uint32_t num_faces = static_cast<uint32_t>(faces.size());
  const uint32_t num_corners = 3 * num_faces;
  t.corner_vertex_.resize(num_corners);
  t.opposite_.assign(num_corners, kInvalidCornerIndex);
  t.vertex_corner_.assign(num_vertices, kInvalidCornerIndex);
  std::vector<std::string> errors(parts);

  ForRanges(num_faces, parts, [&](uint32_t begin, uint32_t end, int part) {
    for (uint32_t f = begin; f < end; ++f) {
      const Face &face = faces[f];
      for (int i = 0; i < 3; ++i) {
        if (face[i].value() >= num_vertices) {
          errors[part] = "face " + std::to_string(f) + " refers to vertex " + std::to_string(face[i].value()) + " of " +
                         std::to_string(num_vertices);
          return;
        }
        t.corner_vertex_[CornerIndex(3 * f + i)] = face[i];
      }
      if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0]) {
        errors[part] = "face " + std::to_string(f) + " repeats a vertex";
        return;
      }
    }
  });
  DRACO_RETURN_IF_ERROR(FirstError(errors));

  // Outgoing half-edges per vertex in CSR form: the corner c at v stands for the edge v -> Vertex(Next(c)),
  // each vertex's corners in increasing order. In parts: each counts its own corners, and fills from
  // where the parts before it end.
  std::vector<uint32_t> start(num_vertices + 1, 0);
  std::vector<uint32_t> out(num_corners);
  {
    std::vector<std::vector<uint32_t>> fill(parts, std::vector<uint32_t>(num_vertices, 0));
    ForRanges(num_corners, parts, [&](uint32_t begin, uint32_t end, int part) {
      for (uint32_t c = begin; c < end; ++c) ++fill[part][t.corner_vertex_[CornerIndex(c)].value()];
    });
    uint32_t total = 0;
    for (uint32_t v = 0; v < num_vertices; ++v) {
      start[v] = total;
      for (int part = 0; part < parts; ++part) {
        const uint32_t count = fill[part][v];
        fill[part][v] = total;
        total += count;
      }
    }
    start[num_vertices] = total;
    ForRanges(num_corners, parts, [&](uint32_t begin, uint32_t end, int part) {
      std::vector<uint32_t> &next = fill[part];
      for (uint32_t c = begin; c < end; ++c) out[next[t.corner_vertex_[CornerIndex(c)].value()]++] = c;
    });
  }
  // Per vertex a: stamp the targets of its outgoing edges (a repeated target is an edge used twice in
  // one direction, which also catches an edge in more than two faces); then every face (a, b, x) at a
  // holds the incoming edge x->a, whose twin a->x is the stamped outgoing edge to x. Each vertex writes
  // the opposites of its own faces' incoming edges only.
  ForRanges(num_vertices, parts, [&](uint32_t begin, uint32_t end, int part) {
    std::vector<uint32_t> stamp(num_vertices, UINT32_MAX);
    std::vector<uint32_t> slot(num_vertices);
    for (uint32_t a = begin; a < end; ++a) {
      for (uint32_t k = start[a]; k < start[a + 1]; ++k) {
        const CornerIndex ca(out[k]);
        const uint32_t b = t.corner_vertex_[Next(ca)].value();
        if (stamp[b] == a) {
          errors[part] = "edge " + std::to_string(a) + "-" + std::to_string(b) +
                         " is used twice in the same direction (faces " + std::to_string(ca.value() / 3) + " and " +
                         std::to_string(slot[b] / 3) +
                         "): inconsistent orientation, or a non-manifold edge shared by more than two faces";
          return;
        }
        stamp[b] = a;
        slot[b] = ca.value();
      }
      for (uint32_t k = start[a]; k < start[a + 1]; ++k) {
        const CornerIndex ca(out[k]);
        const uint32_t x = t.corner_vertex_[Previous(ca)].value();
        if (stamp[x] != a) continue;  // x->a has no twin: a boundary edge
        // x->a is opposite Next(ca); a->x is opposite Previous(slot[x]).
        t.opposite_[Next(ca)] = Previous(CornerIndex(slot[x]));
      }
    }
  });
  DRACO_RETURN_IF_ERROR(FirstError(errors));

  for (uint32_t c = 0; c < num_corners && !t.has_boundary_; ++c) {
    t.has_boundary_ = t.opposite_[CornerIndex(c)] == kInvalidCornerIndex;
  }
  // Vertex corners: the first corner of each fan counter-clockwise (found by swinging clockwise to a
  // boundary). A vertex with corners outside its first fan is non-manifold. Each vertex walks its own
  // corners only (a split, which numbers new vertices in order, runs in one part).
  std::vector<uint8_t> visited(num_corners, 0);
  ForRanges(num_vertices, split_origin != nullptr ? 1 : parts, [&](uint32_t begin, uint32_t end, int part) {
    for (uint32_t v = begin; v < end; ++v) {
      for (uint32_t k = start[v]; k < start[v + 1]; ++k) {
        if (visited[out[k]]) continue;
        CornerIndex c(out[k]);
        const CornerIndex first = c;
        while (true) {
          const CornerIndex cw = t.SwingCw(c);
          if (cw == kInvalidCornerIndex || cw == first) break;
          c = cw;
        }
        VertexIndex fan_vertex(v);
        if (t.vertex_corner_[fan_vertex] != kInvalidCornerIndex) {
          if (split_origin == nullptr) {
            errors[part] = "vertex " + std::to_string(v) + " is non-manifold: its " +
                           std::to_string(start[v + 1] - start[v]) + " faces form more than one fan";
            return;
          }
          fan_vertex = VertexIndex(static_cast<uint32_t>(t.vertex_corner_.size()));
          t.vertex_corner_.push_back(kInvalidCornerIndex);
          split_origin->push_back(VertexIndex(v));
        }
        t.vertex_corner_[fan_vertex] = c;
        const CornerIndex fan_start = c;
        do {
          visited[c.value()] = 1;
          t.corner_vertex_[c] = fan_vertex;
          c = t.SwingCcw(c);
        } while (c != kInvalidCornerIndex && c != fan_start);
      }
    }
  });
  DRACO_RETURN_IF_ERROR(FirstError(errors));
  return t;
}

CornerTable CornerTable::AdoptCornersAndOpposites(uint32_t num_vertices,
                                                  draco::IndexTypeVector<CornerIndex, VertexIndex> *corner_vertex,
                                                  draco::IndexTypeVector<CornerIndex, CornerIndex> *opposite) {
  CornerTable t;
  t.corner_vertex_.swap(*corner_vertex);
  t.opposite_.swap(*opposite);
  t.vertex_corner_.assign(num_vertices, kInvalidCornerIndex);
  const uint32_t n = static_cast<uint32_t>(t.corner_vertex_.size());
  for (uint32_t c = 0; c < n; ++c) {
    const CornerIndex ci(c);
    t.has_boundary_ |= t.opposite_[ci] == kInvalidCornerIndex;
    // A boundary fan's corner is its first counter-clockwise, the one with no face clockwise of it (one
    // per fan: the caller's vertices have one fan each); an interior vertex keeps its lowest corner.
    CornerIndex &first = t.vertex_corner_[t.corner_vertex_[ci]];
    if (first == kInvalidCornerIndex || t.opposite_[Previous(ci)] == kInvalidCornerIndex) first = ci;
  }
  return t;
}

bool CornerTable::IsBoundaryVertex(VertexIndex v) const {
  const CornerIndex c = vertex_corner_[v];
  return c != kInvalidCornerIndex && SwingCw(c) == kInvalidCornerIndex;
}

int CornerTable::Valence(VertexIndex v) const {
  int faces = 0;
  ForEachCorner(v, [&](CornerIndex) { ++faces; });
  return faces + (IsBoundaryVertex(v) ? 1 : 0);
}

CornerIndex CornerTable::FindHalfEdge(VertexIndex from, VertexIndex to) const {
  // A manifold fan holds the edge from->to at most once: the walk stops there (the hierarchy builder
  // looks up every fine face of a patch this way, so the walk is hot).
  const CornerIndex start = vertex_corner_[from];
  if (start == kInvalidCornerIndex) return kInvalidCornerIndex;
  CornerIndex c = start;
  do {
    if (corner_vertex_[Next(c)] == to) return c;
    c = SwingCcw(c);
  } while (c != kInvalidCornerIndex && c != start);
  return kInvalidCornerIndex;
}

bool CornerTable::HasEdge(VertexIndex a, VertexIndex b) const {
  // The neighbours as ForEachNeighbor lists them, stopping at b.
  const CornerIndex start = vertex_corner_[a];
  if (start == kInvalidCornerIndex) return false;
  CornerIndex c = start;
  while (true) {
    if (corner_vertex_[Next(c)] == b) return true;
    const CornerIndex ccw = SwingCcw(c);
    if (ccw == start) return false;
    // On a boundary the last face's edge back to a adds its previous vertex.
    if (ccw == kInvalidCornerIndex) return corner_vertex_[Previous(c)] == b;
    c = ccw;
  }
}

bool CornerTable::CanSwap(CornerIndex c) const {
  const CornerIndex o = opposite_[c];
  if (o == kInvalidCornerIndex) return false;
  const VertexIndex a = corner_vertex_[c];
  const VertexIndex d = corner_vertex_[o];
  return a != d && !HasEdge(a, d);
}

bool CornerTable::SwapKeepsValence(CornerIndex c) const {
  // b and x each lose one face; an interior vertex must keep three, a boundary vertex one.
  for (const VertexIndex &v : {corner_vertex_[Next(c)], corner_vertex_[Previous(c)]}) {
    int faces = 0;
    ForEachCorner(v, [&](CornerIndex) { ++faces; });
    if (faces - 1 < (IsBoundaryVertex(v) ? 1 : 3)) return false;
  }
  return true;
}

void CornerTable::Swap(CornerIndex c) {
  const CornerIndex o = opposite_[c];
  const CornerIndex cn = Next(c), cp = Previous(c), on = Next(o), op = Previous(o);
  const VertexIndex a = corner_vertex_[c];
  const VertexIndex b = corner_vertex_[cn];
  const VertexIndex x = corner_vertex_[cp];
  const VertexIndex d = corner_vertex_[o];
  const std::array<bool, 4> rewind = BoundaryVertices({a, b, x, d});
  const CornerIndex across_xa = opposite_[cn];  // neighbour across x->a
  const CornerIndex across_bd = opposite_[on];  // neighbour across b->d
  // Face f = (a, b, x) becomes (a, b, d); face g = (d, x, b) becomes (d, x, a).
  corner_vertex_[cp] = d;
  corner_vertex_[op] = a;
  opposite_[c] = across_bd;
  if (across_bd != kInvalidCornerIndex) opposite_[across_bd] = c;
  opposite_[o] = across_xa;
  if (across_xa != kInvalidCornerIndex) opposite_[across_xa] = o;
  opposite_[cn] = on;
  opposite_[on] = cn;
  if (vertex_corner_[b] == op) vertex_corner_[b] = cn;
  if (vertex_corner_[x] == cp) vertex_corner_[x] = on;
  RewindBoundaryVertices({a, b, x, d}, rewind);
}

std::array<bool, 4> CornerTable::BoundaryVertices(const std::array<VertexIndex, 4> &v) const {
  if (!has_boundary_) return {false, false, false, false};
  return {IsBoundaryVertex(v[0]), IsBoundaryVertex(v[1]), IsBoundaryVertex(v[2]), IsBoundaryVertex(v[3])};
}

void CornerTable::RewindBoundaryVertices(const std::array<VertexIndex, 4> &v, const std::array<bool, 4> &boundary) {
  for (int i = 0; i < 4; ++i) {
    if (boundary[i]) RewindToFirstCorner(v[i]);
  }
}

void CornerTable::RewindToFirstCorner(VertexIndex v) {
  // A boundary vertex's corner must be the first of its fan counter-clockwise.
  if (!has_boundary_) return;
  const CornerIndex start = vertex_corner_[v];
  CornerIndex c = start;
  for (CornerIndex cw = SwingCw(c); cw != kInvalidCornerIndex && cw != start; cw = SwingCw(c)) c = cw;
  if (SwingCw(c) == kInvalidCornerIndex) vertex_corner_[v] = c;
}

void CornerTable::Unswap(CornerIndex c) {
  // After Swap(c): f = (a, b, d) with c at a, g = (d, x, a) with o at d, and the diagonal a-d opposite
  // Next(c) in f and Next(o) in g.
  const CornerIndex cn = Next(c), cp = Previous(c);
  const CornerIndex o = Previous(opposite_[cn]);
  const CornerIndex on = Next(o), op = Previous(o);
  const VertexIndex a = corner_vertex_[c], b = corner_vertex_[cn], d = corner_vertex_[o], x = corner_vertex_[on];
  const std::array<bool, 4> rewind = BoundaryVertices({a, b, x, d});
  const CornerIndex across_bd = opposite_[c], across_xa = opposite_[o];
  corner_vertex_[cp] = x;
  corner_vertex_[op] = b;
  opposite_[c] = o;
  opposite_[o] = c;
  opposite_[cn] = across_xa;
  if (across_xa != kInvalidCornerIndex) opposite_[across_xa] = cn;
  opposite_[on] = across_bd;
  if (across_bd != kInvalidCornerIndex) opposite_[across_bd] = on;
  if (vertex_corner_[a] == op) vertex_corner_[a] = c;
  if (vertex_corner_[d] == cp) vertex_corner_[d] = o;
  RewindBoundaryVertices({a, b, x, d}, rewind);
}

draco::Status CornerTable::Validate() const { return ValidateIn(1); }

draco::Status CornerTable::Validate(int threads) const { return ValidateIn(RangeParts(num_faces(), threads)); }

draco::Status CornerTable::ValidateIn(int parts) const {
  const uint32_t nv = num_vertices();
  std::vector<std::string> errors(parts);
  std::vector<std::vector<uint32_t>> corners_in(parts);  // per part, the corners at each vertex
  ForRanges(num_corners(), parts, [&](uint32_t begin, uint32_t end, int part) {
    std::vector<uint32_t> &corners_at = corners_in[part];
    corners_at.assign(nv, 0);
    for (uint32_t ci = begin; ci < end; ++ci) {
      const CornerIndex c(ci);
      const VertexIndex v = corner_vertex_[c];
      if (v.value() >= nv) {
        errors[part] = "corner " + std::to_string(ci) + " has no valid vertex";
        return;
      }
      ++corners_at[v.value()];
      if (v == corner_vertex_[Next(c)]) {
        errors[part] = "face " + std::to_string(ci / 3) + " repeats a vertex";
        return;
      }
      const CornerIndex o = opposite_[c];
      if (o == kInvalidCornerIndex) continue;
      if (o.value() >= num_corners() || FaceOf(o) == FaceOf(c) || opposite_[o] != c) {
        errors[part] = "corner " + std::to_string(ci) + " has an inconsistent opposite";
        return;
      }
      if (corner_vertex_[Next(c)] != corner_vertex_[Previous(o)] ||
          corner_vertex_[Previous(c)] != corner_vertex_[Next(o)]) {
        errors[part] = "corner " + std::to_string(ci) + " and its opposite do not share a reversed edge";
        return;
      }
    }
  });
  DRACO_RETURN_IF_ERROR(FirstError(errors));
  std::vector<uint32_t> &corners_at = corners_in[0];
  for (int part = 1; part < parts; ++part) {
    for (uint32_t v = 0; v < nv; ++v) corners_at[v] += corners_in[part][v];
  }
  ForRanges(nv, parts, [&](uint32_t begin, uint32_t end, int part) {
    std::vector<uint32_t> neighbor_stamp(nv, UINT32_MAX);
    for (uint32_t vi = begin; vi < end; ++vi) {
      const VertexIndex v(vi);
      const CornerIndex c = vertex_corner_[v];
      std::string &error = errors[part];
      if (c == kInvalidCornerIndex) {
        if (corners_at[vi] != 0) {
          error = "vertex " + std::to_string(vi) + " has faces but no corner";
          return;
        }
        continue;
      }
      if (c.value() >= num_corners() || corner_vertex_[c] != v) {
        error = "vertex " + std::to_string(vi) + " has a wrong vertex corner";
        return;
      }
      uint32_t count = 0;
      bool repeated = false;
      ForEachCorner(v, [&](CornerIndex cc) {
        ++count;
        // Distinct neighbours: the next vertex of every corner of the fan appears once (stamped with v,
        // linear in the fan where comparing every pair was quadratic).
        const uint32_t n = corner_vertex_[Next(cc)].value();
        repeated |= neighbor_stamp[n] == vi;
        neighbor_stamp[n] = vi;
      });
      // The walk counter-clockwise from the vertex's corner stops at a boundary: fewer corners than the
      // vertex has when they form more than one fan, or when a boundary fan's corner is not its first.
      if (count != corners_at[vi]) {
        error = "vertex " + std::to_string(vi) +
                " is non-manifold (more than one fan) or its corner is not its fan's first";
        return;
      }
      if (repeated) {
        error = "vertex " + std::to_string(vi) + " has a repeated edge";
        return;
      }
      if (!IsBoundaryVertex(v) && count < 3) {
        error = "interior vertex " + std::to_string(vi) + " has valence " + std::to_string(count);
        return;
      }
    }
  });
  return FirstError(errors);
}

std::vector<Face> CornerTable::Faces() const {
  std::vector<Face> faces(num_faces());
  for (uint32_t f = 0; f < num_faces(); ++f) faces[f] = FaceVertices(FaceIndex(f));
  return faces;
}

}  // namespace draco_iwavelet
