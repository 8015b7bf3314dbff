// Flat triangle connectivity for the irregular wavelet hierarchy: a corner table with typed indices.
//
// Corner c = 3 f + i is the i-th corner of face f. Edge i of a face joins corner i to corner i + 1 and is
// opposite corner i + 2. Opposite(c) is the corner of the neighbouring face across the edge opposite c
// (kInvalidCornerIndex on a boundary). Faces are oriented: a face (a, b, c) holds the directed edges
// a->b, b->c and c->a, and a neighbour holds the reversed edge.
//
// The table holds manifold meshes: every directed edge at most once, every undirected edge in at most two
// faces, every vertex a single fan. Vertices without faces are allowed (the hierarchy keeps the input's
// vertex numbering at every level). Create() refuses anything else with a message that names the place.
#ifndef DRACO_IWAVELET_MESH_CORNER_TABLE_H_
#define DRACO_IWAVELET_MESH_CORNER_TABLE_H_

#include <array>
#include <cstdint>
#include <vector>

#include "draco/attributes/geometry_indices.h"
#include "draco/core/draco_index_type_vector.h"
#include "draco/core/status.h"
#include "draco/core/status_or.h"
#include "draco_iwavelet/mesh/for_ranges.h"

namespace draco_iwavelet {

using draco::CornerIndex;
using draco::FaceIndex;
using draco::kInvalidCornerIndex;
using draco::kInvalidFaceIndex;
using draco::kInvalidVertexIndex;
using draco::VertexIndex;

// Three vertex indices of an oriented triangle.
using Face = std::array<VertexIndex, 3>;

// Renumbers the vertices of *faces 0, 1, ... in order of first use (faces in order, corners in order) and
// returns, for each new vertex, its old index (each below num_vertices): the faces of a sub-mesh over
// vertices of their own.
inline std::vector<uint32_t> RenumberByFirstUse(uint32_t num_vertices, std::vector<Face> *faces) {
  std::vector<uint32_t> new_index(num_vertices, UINT32_MAX), old_index;
  for (Face &t : *faces) {
    for (VertexIndex &v : t) {
      uint32_t &n = new_index[v.value()];
      if (n == UINT32_MAX) {
        n = static_cast<uint32_t>(old_index.size());
        old_index.push_back(v.value());
      }
      v = VertexIndex(n);
    }
  }
  return old_index;
}

inline CornerIndex Next(CornerIndex c) {
  const uint32_t v = c.value();
  return CornerIndex(v % 3 == 2 ? v - 2 : v + 1);
}
inline CornerIndex Previous(CornerIndex c) {
  const uint32_t v = c.value();
  return CornerIndex(v % 3 == 0 ? v + 2 : v - 1);
}
inline FaceIndex FaceOf(CornerIndex c) { return FaceIndex(c.value() / 3); }
inline CornerIndex FirstCorner(FaceIndex f) { return CornerIndex(3 * f.value()); }

class CornerTable {
 public:
  CornerTable() = default;

  // Builds the table of `faces` over vertices [0, num_vertices). Fails, naming the face or edge, on an
  // index out of range, a face with a repeated vertex, an edge used twice in one direction or by more than
  // two faces, or a vertex whose faces form more than one fan. Time and memory linear in the input.
  static draco::StatusOr<CornerTable> Create(uint32_t num_vertices, const std::vector<Face> &faces) {
    return Create(num_vertices, faces, nullptr);
  }
  // As above, but a vertex whose faces form several fans is split as Draco's corner table splits it:
  // the fan of its first corner keeps the vertex, every other fan gets a new vertex numbered from
  // num_vertices on; (*split_origin)[k] is the input vertex of new vertex num_vertices + k.
  static draco::StatusOr<CornerTable> Create(uint32_t num_vertices, const std::vector<Face> &faces,
                                             std::vector<VertexIndex> *split_origin);
  // As Create(num_vertices, faces), on up to `threads` threads (at most 8) where there are kParallelFaces
  // faces or more: the same table, and on bad input the same message (the first problem in the order
  // above).
  static constexpr uint32_t kParallelFaces = kParallelRangeItems;
  static draco::StatusOr<CornerTable> Create(uint32_t num_vertices, const std::vector<Face> &faces, int threads);

  // A table from corners whose opposites the caller already knows (forward subdivision derives them from
  // the coarse table): no searching, and the two arrays are taken over (left empty), not copied. The
  // caller guarantees a valid manifold table; Validate() checks it.
  static CornerTable AdoptCornersAndOpposites(uint32_t num_vertices,
                                              draco::IndexTypeVector<CornerIndex, VertexIndex> *corner_vertex,
                                              draco::IndexTypeVector<CornerIndex, CornerIndex> *opposite);

  uint32_t num_vertices() const { return static_cast<uint32_t>(vertex_corner_.size()); }
  uint32_t num_faces() const { return static_cast<uint32_t>(corner_vertex_.size() / 3); }
  uint32_t num_corners() const { return static_cast<uint32_t>(corner_vertex_.size()); }

  VertexIndex Vertex(CornerIndex c) const { return corner_vertex_[c]; }
  CornerIndex Opposite(CornerIndex c) const { return opposite_[c]; }
  Face FaceVertices(FaceIndex f) const {
    const CornerIndex c = FirstCorner(f);
    return {corner_vertex_[c], corner_vertex_[c + 1], corner_vertex_[c + 2]};
  }
  // A corner at v; for a boundary vertex the first corner of its fan in counter-clockwise order.
  // kInvalidCornerIndex for a vertex without faces.
  CornerIndex VertexCorner(VertexIndex v) const { return vertex_corner_[v]; }
  bool IsIsolated(VertexIndex v) const { return vertex_corner_[v] == kInvalidCornerIndex; }

  // Rotations about the vertex of corner c. For c in face (v, p, q): SwingCcw gives the corner at v in the
  // face that holds v->q (the next face counter-clockwise), SwingCw the corner at v in the face that holds
  // p->v. kInvalidCornerIndex when the rotation would cross a boundary.
  CornerIndex SwingCcw(CornerIndex c) const {
    const CornerIndex o = opposite_[Next(c)];
    return o == kInvalidCornerIndex ? o : Next(o);
  }
  CornerIndex SwingCw(CornerIndex c) const {
    const CornerIndex o = opposite_[Previous(c)];
    return o == kInvalidCornerIndex ? o : Previous(o);
  }

  bool IsBoundaryVertex(VertexIndex v) const;
  // Number of edges at v (faces of its fan, plus one on a boundary); 0 for an isolated vertex.
  int Valence(VertexIndex v) const;
  // The corner at `from` whose face holds the directed edge from->to, or kInvalidCornerIndex.
  CornerIndex FindHalfEdge(VertexIndex from, VertexIndex to) const;
  bool HasEdge(VertexIndex a, VertexIndex b) const;

  // Calls fn(corner) for every corner at v, counter-clockwise, starting at VertexCorner(v).
  template <class Fn>
  void ForEachCorner(VertexIndex v, Fn fn) const {
    const CornerIndex start = vertex_corner_[v];
    if (start == kInvalidCornerIndex) return;
    CornerIndex c = start;
    do {
      fn(c);
      c = SwingCcw(c);
    } while (c != kInvalidCornerIndex && c != start);
  }

  // Calls fn(vertex) for every neighbour of v, once each.
  template <class Fn>
  void ForEachNeighbor(VertexIndex v, Fn fn) const {
    CornerIndex last = kInvalidCornerIndex;
    ForEachCorner(v, [&](CornerIndex c) {
      fn(corner_vertex_[Next(c)]);
      last = c;
    });
    if (last != kInvalidCornerIndex && opposite_[Next(last)] == kInvalidCornerIndex) {
      fn(corner_vertex_[Previous(last)]);
    }
  }

  // Edge swap (the paper's figure 7): the edge opposite corner c, shared by faces (a, b, x) and
  // (d, x, b) with a at c, becomes the edge a-d, the faces (a, b, d) and (d, x, a), in place: face
  // indices stay, so does the corner of c. CanSwap tells whether the result stays a valid table
  // (interior edge, a != d, no edge a-d yet); SwapKeepsValence whether b and x keep at least three faces
  // (one on a boundary).
  bool CanSwap(CornerIndex c) const;
  bool SwapKeepsValence(CornerIndex c) const;
  void Swap(CornerIndex c);
  // The exact inverse of Swap(c) right after it: the same faces get back the same corners. (Swapping the
  // new edge back restores the triangles but may trade them between the two faces.)
  void Unswap(CornerIndex c);

  // Full consistency check (opposites symmetric and matching, vertex corners, single fans, no repeated
  // edge, interior valence at least 3). Tests run it after every level.
  draco::Status Validate() const;
  // The same on up to `threads` threads (at most 8) for kParallelFaces faces or more (the same message).
  draco::Status Validate(int threads) const;

  std::vector<Face> Faces() const;

 private:
  static draco::StatusOr<CornerTable> Build(uint32_t num_vertices, const std::vector<Face> &faces,
                                            std::vector<VertexIndex> *split_origin, int parts);
  draco::Status ValidateIn(int parts) const;
  void RewindToFirstCorner(VertexIndex v);
  // Around a swap: which of its four vertices are on a boundary (before it; a swap, of an interior edge,
  // keeps every vertex's boundary status), and the rewinding of those after it. An interior vertex's
  // corner may be any of its fan's, so only boundary fans are walked.
  std::array<bool, 4> BoundaryVertices(const std::array<VertexIndex, 4> &v) const;
  void RewindBoundaryVertices(const std::array<VertexIndex, 4> &v, const std::array<bool, 4> &boundary);

  draco::IndexTypeVector<CornerIndex, VertexIndex> corner_vertex_;
  draco::IndexTypeVector<CornerIndex, CornerIndex> opposite_;
  draco::IndexTypeVector<VertexIndex, CornerIndex> vertex_corner_;
  bool has_boundary_ = false;  // swaps keep it: they only touch interior edges
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_MESH_CORNER_TABLE_H_
