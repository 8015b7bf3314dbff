// Inverse irregular subdivision, one level (Valette, Kim and Prost, section 3.B, "the inverse problem",
// eq. 8): given M^{j+1}, find a coarser M^j and a subdivision S^j, one of the 11 cases per coarse face
// (subdivision_cases.h) plus recorded edge swaps (figure 7), such that subdividing M^j by S^j and undoing
// the swaps gives back M^{j+1} exactly, orientation included.
//
// The fine faces are grouped into coarse faces greedily, in time linear in the mesh:
//  1. 4:1 seeds, first around irregular vertices (they are the natural coarse vertices; with positions,
//     the seeds whose new vertices lie nearest the midpoints of the edges they split first), then
//     anywhere, each grown across its split edges as in figure 6: 4:1 where the other side allows it,
//     else the best 3:1 or 2:1 patch while the neighbourhood is still free.
//  2. Closing: every new (odd) vertex splits a coarse edge and must be matched on the other side of that
//     edge by a 4:1, 3:1 or 2:1 patch; where the other side has too many faces, edges there are swapped;
//     a vertex that cannot be matched undoes the patch that made it odd (each fine face can be undone only
//     a bounded number of times, which bounds the work).
//  3. Leftover vertices, highest valence first, get a 3:1/4:1 or 2:1 patch on one side (a valence-3 vertex
//     first gains an edge by a swap), closed as in 2; with options.remove_by_swaps, a vertex no patch fits
//     has its edges swapped away down to valence 4.
//  4. What remains stays 1:1.
// A large irregular level is cut into parts coarsened side by side (InverseSubdivisionOptions::part_faces,
// level_parts.h), whose cut vertices stay coarse corners.
// Boundary edges take part as any edge does, except that a split boundary edge has only one coarse face: a
// boundary vertex v with boundary neighbours a and b (fan (v, b, ..), .., (.., a, v)) is removed only as the
// midpoint of the coarse boundary edge a->b, by one patch that holds its whole fan (2 or 3 faces, 4 after a
// swap; an ear, with one face, stays). It is then closed at once. A coarse boundary loop keeps at least 3
// vertices (the coarse edge a-b must not exist yet), and swaps never touch boundary edges.
#ifndef DRACO_IWAVELET_HIERARCHY_INVERSE_SUBDIVISION_H_
#define DRACO_IWAVELET_HIERARCHY_INVERSE_SUBDIVISION_H_

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "draco/core/status_or.h"
#include "draco_iwavelet/hierarchy/subdivision_cases.h"
#include "draco_iwavelet/mesh/corner_table.h"
#include "draco_iwavelet/mesh/int_position.h"

namespace draco_iwavelet {

// One face of M^j, in the vertex indices of M^{j+1} (coarse vertices keep their fine indices).
struct CoarseFace {
  Face corner;    // counter-clockwise
  Face midpoint;  // midpoint[i]: the fine vertex on edge (corner[i], corner[i+1]); invalid when unsplit
  uint8_t code;   // subdivision case in this corner frame
};

// An edge swap made while coarsening M^{j+1}, recorded as the edge it created (fine vertex pairs).
struct EdgeSwap {
  std::array<VertexIndex, 2> edge;
  // Swaps of one round share no face. A swap that shares a face with an earlier one is in a later
  // round, so undoing the rounds last first (in any order within a round) undoes the swaps exactly.
  uint32_t round;
};

// S^j and M^j for one level.
struct LevelCode {
  std::vector<CoarseFace> faces;
  // In the order made; undoing them last first on S^j(M^j) gives back M^{j+1}.
  std::vector<EdgeSwap> swaps;
};

struct InverseSubdivisionOptions {
  bool allow_swaps = true;
  // How often a fine face may be released from a coarse face that had to be undone.
  int max_releases_per_face = 8;
  // 0 visits vertices and faces in index order; other values in another fixed order (a level that
  // stalls is tried again in a few other orders).
  uint32_t order_salt = 0;
  // The last resort for a vertex no patch removes: swap its edges away down to valence 4. It costs many
  // swaps, so the hierarchy uses it only on small levels that stall without it.
  bool remove_by_swaps = false;
  // Boundary vertices may be removed (split boundary edges, format 0.2); false keeps every boundary vertex
  // as a coarse corner, as format 0.1's encoder did.
  bool remove_boundary_vertices = true;
  // With positions: a vertex may become the new vertex of the coarse edge a-b only where
  // |2 v - a - b|^2 <= split_offset_limit / 1024 x |a - b|^2, that is where it lies within
  // sqrt(split_offset_limit / 1024) / 2 of the edge's length from its midpoint; 0: anywhere. A vertex far
  // from the midpoint of the edge it would split costs more as a wavelet detail than Draco's prediction
  // costs for it in the base mesh (CAD meshes: see codec/encoder.h, EncoderOptions::near_midpoints).
  uint32_t split_offset_limit = 0;
  // An irregular level (IrregularVertexPercent >= kMinIrregularPercentForParts) of more than part_faces
  // faces is coarsened in parts of at most about that many (level_parts.h), each on its own, on up to
  // `threads` threads. The vertices on the cuts stay coarse corners of this level; part_phase's parity
  // chooses among two ways of cutting, so that a hierarchy cuts consecutive levels differently. 0: never.
  uint32_t part_faces = 0;
  uint32_t part_phase = 0;
  // Threads for the parts (the result does not depend on it).
  int threads = 1;
};

// |p - q|^2 and |2 v - p - q|^2 of guide positions (v's offset from the midpoint of p and q, doubled):
// below 3 x 2^60 and 3 x 2^62 for positions of up to 30 bits, so exact in unsigned 64 bits.
inline uint64_t GuideSquaredDistance(const std::array<int32_t, 3> &p, const std::array<int32_t, 3> &q) {
  uint64_t sum = 0;
  for (int i = 0; i < 3; ++i) {
    const int64_t e = int64_t{p[i]} - q[i];
    sum += static_cast<uint64_t>(e * e);
  }
  return sum;
}
inline uint64_t GuideMidpointOffset(const std::array<int32_t, 3> &v, const std::array<int32_t, 3> &p,
                                    const std::array<int32_t, 3> &q) {
  uint64_t sum = 0;
  for (int i = 0; i < 3; ++i) {
    const int64_t e = 2 * int64_t{v[i]} - p[i] - q[i];
    sum += static_cast<uint64_t>(e * e);
  }
  return sum;
}

// Coarsens `fine` by one level. The swaps are applied to *fine in place, which afterwards is exactly the
// subdivision of the returned coarse faces (up to the numbering of faces). Fails only on an internal
// inconsistency (the coarse mesh not being valid), which callers treat as "stop here". With positions
// (one per vertex of *fine), a vertex removed on its own is given the parents it lies nearest the
// midpoint of, and of the edges a swap may take, the one whose new edge is shortest is taken.
draco::StatusOr<LevelCode> InverseSubdivide(CornerTable *fine, const InverseSubdivisionOptions &options,
                                            const std::vector<IntPosition> *positions = nullptr);

// Scratch memory of InverseSubdivide (its per-vertex and per-face arrays and edge tables). A hierarchy
// coarsens level after level, each ~1.7x smaller than the one before: passing one workspace to all of them
// allocates (and page-faults) that memory once, at the finest level's size, instead of once per level.
// The result does not depend on what the workspace held before.
class InverseSubdivisionWorkspace {
 public:
  InverseSubdivisionWorkspace();
  ~InverseSubdivisionWorkspace();
  struct Arrays;  // defined in inverse_subdivision.cc
  Arrays &arrays() { return *arrays_; }

 private:
  std::unique_ptr<Arrays> arrays_;
};

draco::StatusOr<LevelCode> InverseSubdivide(CornerTable *fine, const InverseSubdivisionOptions &options,
                                            const std::vector<IntPosition> *positions,
                                            InverseSubdivisionWorkspace *workspace);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_HIERARCHY_INVERSE_SUBDIVISION_H_
