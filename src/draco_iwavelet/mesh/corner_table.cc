#include "draco_iwavelet/mesh/corner_table.h"

#include <string>

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) {
  return draco::Status(draco::Status::DRACO_ERROR, message);
}

}  // namespace

draco::StatusOr<CornerTable> CornerTable::Create(uint32_t num_vertices, const std::vector<Face> &faces,
                                                 std::vector<VertexIndex> *split_origin) {
  if (split_origin != nullptr) split_origin->clear();
  if (faces.size() > (uint64_t{1} << 31) / 3) return Error("too many faces");
  CornerTable t;
  const uint32_t num_corners = static_cast<uint32_t>(3 * faces.size());
  t.corner_vertex_.resize(num_corners);
  t.opposite_.assign(num_corners, kInvalidCornerIndex);
  t.vertex_corner_.assign(num_vertices, kInvalidCornerIndex);

  for (uint32_t f = 0; f < faces.size(); ++f) {
    const Face &face = faces[f];
    for (int i = 0; i < 3; ++i) {
      if (face[i].value() >= num_vertices) {
        return Error("face " + std::to_string(f) + " refers to vertex " +
                     std::to_string(face[i].value()) + " of " + std::to_string(num_vertices));
      }
      t.corner_vertex_[CornerIndex(3 * f + i)] = face[i];
    }
    if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0]) {
      return Error("face " + std::to_string(f) + " repeats a vertex");
    }
  }

  // Outgoing half-edges per vertex in CSR form: the corner c at v stands for the edge v -> Vertex(Next(c)).
  std::vector<uint32_t> start(num_vertices + 1, 0);
  for (uint32_t c = 0; c < num_corners; ++c) ++start[t.corner_vertex_[CornerIndex(c)].value() + 1];
  for (uint32_t v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> out(num_corners);
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t c = 0; c < num_corners; ++c) out[fill[t.corner_vertex_[CornerIndex(c)].value()]++] = c;
  }
  // Per vertex a: stamp the targets of its outgoing edges (a repeated target is an edge used twice in
  // one direction, which also catches an edge in more than two faces); then every face (a, b, x) at a
  // holds the incoming edge x->a, whose twin a->x is the stamped outgoing edge to x.
  std::vector<uint32_t> stamp(num_vertices, UINT32_MAX);
  std::vector<uint32_t> slot(num_vertices);
  for (uint32_t a = 0; a < num_vertices; ++a) {
    for (uint32_t k = start[a]; k < start[a + 1]; ++k) {
      const CornerIndex ca(out[k]);
      const uint32_t b = t.corner_vertex_[Next(ca)].value();
      if (stamp[b] == a) {
        return Error("edge " + std::to_string(a) + "-" + std::to_string(b) +
                     " is used twice in the same direction (faces " + std::to_string(ca.value() / 3) + " and " +
                     std::to_string(slot[b] / 3) +
                     "): inconsistent orientation, or a non-manifold edge shared by more than two faces");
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

  for (uint32_t c = 0; c < num_corners && !t.has_boundary_; ++c) {
    t.has_boundary_ = t.opposite_[CornerIndex(c)] == kInvalidCornerIndex;
  }
  // Vertex corners: the first corner of each fan counter-clockwise (found by swinging clockwise to a
  // boundary). A vertex with corners outside its first fan is non-manifold.
  std::vector<uint8_t> visited(num_corners, 0);
  for (uint32_t v = 0; v < num_vertices; ++v) {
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
          return Error("vertex " + std::to_string(v) + " is non-manifold: its " +
                       std::to_string(start[v + 1] - start[v]) + " faces form more than one fan");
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
    CornerIndex &first = t.vertex_corner_[t.corner_vertex_[ci]];
    if (first == kInvalidCornerIndex) first = ci;
  }
  if (t.has_boundary_) {
    for (uint32_t v = 0; v < num_vertices; ++v) {
      if (t.vertex_corner_[VertexIndex(v)] != kInvalidCornerIndex) t.RewindToFirstCorner(VertexIndex(v));
    }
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
  for (const VertexIndex &v : {a, b, x, d}) RewindToFirstCorner(v);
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
  for (const VertexIndex &v : {a, b, x, d}) RewindToFirstCorner(v);
}

draco::Status CornerTable::Validate() const {
  const uint32_t nv = num_vertices();
  std::vector<uint32_t> corners_at(nv, 0);
  std::vector<uint32_t> neighbor_stamp(nv, UINT32_MAX);
  for (uint32_t ci = 0; ci < num_corners(); ++ci) {
    const CornerIndex c(ci);
    const VertexIndex v = corner_vertex_[c];
    if (v.value() >= nv) return Error("corner " + std::to_string(ci) + " has no valid vertex");
    ++corners_at[v.value()];
    if (v == corner_vertex_[Next(c)]) return Error("face " + std::to_string(ci / 3) + " repeats a vertex");
    const CornerIndex o = opposite_[c];
    if (o == kInvalidCornerIndex) continue;
    if (o.value() >= num_corners() || FaceOf(o) == FaceOf(c) || opposite_[o] != c) {
      return Error("corner " + std::to_string(ci) + " has an inconsistent opposite");
    }
    if (corner_vertex_[Next(c)] != corner_vertex_[Previous(o)] ||
        corner_vertex_[Previous(c)] != corner_vertex_[Next(o)]) {
      return Error("corner " + std::to_string(ci) + " and its opposite do not share a reversed edge");
    }
  }
  for (uint32_t vi = 0; vi < nv; ++vi) {
    const VertexIndex v(vi);
    const CornerIndex c = vertex_corner_[v];
    if (c == kInvalidCornerIndex) {
      if (corners_at[vi] != 0) return Error("vertex " + std::to_string(vi) + " has faces but no corner");
      continue;
    }
    if (c.value() >= num_corners() || corner_vertex_[c] != v) {
      return Error("vertex " + std::to_string(vi) + " has a wrong vertex corner");
    }
    if (IsBoundaryVertex(v) && SwingCw(c) != kInvalidCornerIndex) {
      return Error("boundary vertex " + std::to_string(vi) + " does not start at its fan's first corner");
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
    if (count != corners_at[vi]) {
      return Error("vertex " + std::to_string(vi) + " is non-manifold (more than one fan)");
    }
    if (repeated) return Error("vertex " + std::to_string(vi) + " has a repeated edge");
    if (!IsBoundaryVertex(v) && count < 3) {
      return Error("interior vertex " + std::to_string(vi) + " has valence " + std::to_string(count));
    }
  }
  return draco::OkStatus();
}

std::vector<Face> CornerTable::Faces() const {
  std::vector<Face> faces(num_faces());
  for (uint32_t f = 0; f < num_faces(); ++f) faces[f] = FaceVertices(FaceIndex(f));
  return faces;
}

}  // namespace draco_iwavelet
