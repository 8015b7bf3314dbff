#include "draco_iwavelet/hierarchy/inverse_subdivision.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "draco_iwavelet/hierarchy/edge_set.h"
#include "draco_iwavelet/hierarchy/level_parts.h"
#include "draco_iwavelet/mesh/for_ranges.h"

namespace draco_iwavelet {

// What LevelBuilder needs per vertex, per face and per patch, kept between levels (see the header).
struct InverseSubdivisionWorkspace::Arrays {
  template <class T>
  using PerVertex = draco::IndexTypeVector<VertexIndex, T>;
  template <class T>
  using PerFace = draco::IndexTypeVector<FaceIndex, T>;
  struct Group {
    CoarseFace face;
    std::array<FaceIndex, 4> fine;
    uint8_t num_fine;
    bool alive;
  };
  struct SwapUndo {
    CornerIndex corner;  // what Swap was called with
    FaceIndex f, g;
    uint32_t f_rounds, g_rounds;
  };
  PerVertex<uint8_t> label, removable, on_boundary;
  PerVertex<std::array<VertexIndex, 2>> boundary_ends, parents;
  PerVertex<uint8_t> mid_refs;
  PerVertex<uint32_t> corner_refs;
  PerVertex<uint32_t> valence;
  PerFace<uint32_t> face_group;
  PerFace<uint8_t> face_releases;
  PerFace<uint32_t> face_rounds;
  std::vector<Group> groups;
  std::vector<VertexIndex> queue;
  std::vector<SwapUndo> swap_undo;
  EdgeSet split_pairs, removed_edges;
  // One workspace per thread coarsening a level in parts (InverseSubdivideInParts).
  std::vector<std::unique_ptr<InverseSubdivisionWorkspace>> part_workspaces;
};

InverseSubdivisionWorkspace::InverseSubdivisionWorkspace() : arrays_(new Arrays) {}
InverseSubdivisionWorkspace::~InverseSubdivisionWorkspace() = default;

namespace {

enum Label : uint8_t { kFree = 0, kEven = 1, kOdd = 2 };
constexpr uint32_t kNoGroup = UINT32_MAX;
// An odd vertex whose open side holds more fine faces than this is not worth swapping down (the swaps
// chain into later rounds, which cost ~10 bits a swap against ~3 in round 0). Measured at qp 12 over 13
// corpus meshes (format 0.2's coder, positions-guided hierarchy): 380,107 bytes at 4, 373,306 at 3
// (cheese 39,296 -> 37,320), 385,531 at 5; in format 0.1 terms 3 and 4 were even.
constexpr int kMaxOpenFaces = 3;

// The order in which vertices or faces are visited: identity for salt 0, otherwise i -> (i * step + salt)
// mod n with step coprime to n, a cheap deterministic permutation.
class VisitOrder {
 public:
  VisitOrder(uint32_t n, uint32_t salt) : n_(n), salt_(n ? salt % n : 0) {
    if (salt == 0 || n < 3) return;
    for (const uint64_t prime : {7919u, 104729u, 1299709u, 15485863u}) {
      if (n % prime != 0) {
        step_ = prime % n;
        break;
      }
    }
  }
  uint32_t operator()(uint32_t i) const {
    return step_ == 1 && salt_ == 0 ? i : static_cast<uint32_t>((uint64_t{i} * step_ + salt_) % n_);
  }

 private:
  uint32_t n_;
  uint32_t salt_;
  uint64_t step_ = 1;
};

// The fan of an odd vertex v on the side of its coarse edge (p, q) that no coarse face covers yet:
// fine faces (v, p, x_1), (v, x_1, x_2), ..., (v, x_{k-1}, q), counter-clockwise about v. The coarse face
// that will cover it is (q, p, c) with the edge q->p split at v. A boundary vertex has one side only, its
// whole fan, from its boundary neighbour p (v->p in its first face) to q (q->v in its last).
struct OpenSide {
  VertexIndex p, q;
  std::array<CornerIndex, kMaxOpenFaces> corner;  // corner at v of each face
  int num_faces = 0;
};

class LevelBuilder {
 public:
  // The arrays live in *workspace and are reset here (assign keeps their memory where it is large enough).
  LevelBuilder(CornerTable *mesh, const InverseSubdivisionOptions &options, InverseSubdivisionWorkspace *workspace)
      : m_(*mesh),
        options_(options),
        w_(workspace->arrays()),
        label_(w_.label),
        removable_(w_.removable),
        on_boundary_(w_.on_boundary),
        boundary_ends_(w_.boundary_ends),
        parents_(w_.parents),
        mid_refs_(w_.mid_refs),
        corner_refs_(w_.corner_refs),
        valence_(w_.valence),
        face_group_(w_.face_group),
        face_releases_(w_.face_releases),
        groups_(w_.groups),
        queue_(w_.queue),
        swap_undo_(w_.swap_undo),
        face_rounds_(w_.face_rounds),
        split_pairs_(w_.split_pairs),
        removed_edges_(w_.removed_edges) {
    const uint32_t nv = m_.num_vertices(), nf = m_.num_faces();
    split_pairs_.Reset(nf / 2, nv);
    removed_edges_.Reset(1024);
    groups_.clear();
    queue_.clear();
    swap_undo_.clear();
    label_.assign(nv, kFree);
    removable_.assign(nv, 0);
    on_boundary_.assign(nv, 0);
    boundary_ends_.assign(nv, {kInvalidVertexIndex, kInvalidVertexIndex});
    parents_.assign(nv, {kInvalidVertexIndex, kInvalidVertexIndex});
    mid_refs_.assign(nv, 0);
    corner_refs_.assign(nv, 0);
    face_group_.assign(nf, kNoGroup);
    face_releases_.assign(nf, 0);
    face_rounds_.assign(nf, 0);
    valence_.assign(nv, 0);
    for (uint32_t c = 0; c < m_.num_corners(); ++c) ++valence_[m_.Vertex(CornerIndex(c))];
    // Swaps touch interior edges only: boundary vertices and their boundary neighbours stay as they are.
    for (uint32_t v = 0; v < nv; ++v) {
      const VertexIndex vi(v);
      removable_[vi] = !m_.IsIsolated(vi);
      if (!removable_[vi] || !m_.IsBoundaryVertex(vi)) continue;
      removable_[vi] = options_.remove_boundary_vertices;
      on_boundary_[vi] = 1;
      ++valence_[vi];  // a boundary fan of k faces has k + 1 edges
      CornerIndex last = kInvalidCornerIndex;
      m_.ForEachCorner(vi, [&](CornerIndex c) { last = c; });
      boundary_ends_[vi] = {m_.Vertex(Previous(last)), m_.Vertex(Next(m_.VertexCorner(vi)))};
    }
  }

  draco::StatusOr<LevelCode> Run();
  void SetPositions(const std::array<int32_t, 3> *positions) { pos_ = positions; }
  // Vertices on the cuts of a level coarsened in parts (level_parts.h): they stay coarse corners, and no
  // edge between two of them is made.
  void SetFrozen(const uint8_t *frozen) {
    frozen_ = frozen;
    for (uint32_t v = 0; v < m_.num_vertices(); ++v) {
      if (frozen[v]) removable_[VertexIndex(v)] = 0;
    }
  }
  // The swaps that stand after Run(), as the corners Swap was called with, in the order made.
  std::vector<CornerIndex> SwapCorners() const {
    std::vector<CornerIndex> corners;
    corners.reserve(swap_undo_.size());
    for (const SwapUndo &undo : swap_undo_) corners.push_back(undo.corner);
    return corners;
  }

 private:
  using Group = InverseSubdivisionWorkspace::Arrays::Group;
  using SwapUndo = InverseSubdivisionWorkspace::Arrays::SwapUndo;

  bool IsOddWithParents(VertexIndex w, VertexIndex a, VertexIndex b) const {
    return label_[w] == kOdd &&
           ((parents_[w][0] == a && parents_[w][1] == b) || (parents_[w][0] == b && parents_[w][1] == a));
  }
  // An odd vertex one of whose sides no live coarse face covers yet (a boundary vertex has one side).
  bool IsOpen(VertexIndex w) const { return label_[w] == kOdd && mid_refs_[w] < (on_boundary_[w] ? 1 : 2); }
  // True when some odd vertex already splits the coarse edge (a, b).
  bool IsSplitPair(VertexIndex a, VertexIndex b) const { return split_pairs_.Contains(a, b); }
  // Whether a-b joins two frozen vertices, which only a fine edge of the level may.
  bool JoinsFrozen(VertexIndex a, VertexIndex b) const {
    return frozen_ != nullptr && frozen_[a.value()] && frozen_[b.value()];
  }
  FaceIndex FindFace(const Face &t) const {
    const CornerIndex c = m_.FindHalfEdge(t[0], t[1]);
    if (c == kInvalidCornerIndex || m_.Vertex(Previous(c)) != t[2]) return kInvalidFaceIndex;
    return FaceOf(c);
  }
  // Whether a new, interior odd vertex m, of whose faces a patch holds `held` (0: not known), can leave
  // an open side of 2 to kMaxOpenFaces faces: its valence tells before any walk.
  bool OpenSideCanFit(VertexIndex m, uint32_t held) const {
    return held == 0 || (valence_[m] >= held + 2 && valence_[m] <= held + kMaxOpenFaces);
  }
  bool Usable(FaceIndex f, bool final_pass) const {
    return face_group_[f] == kNoGroup && (final_pass || face_releases_[f] < options_.max_releases_per_face);
  }

  // The fine faces the caller has at hand (looking them up walks fans about vertices the caller has not
  // touched yet): of a 4:1 case all four in FineFaces' order; of other cases any of them, in any order,
  // matched by their vertices.
  struct KnownFaces {
    std::array<FaceIndex, 4> face;
    int count;
    bool in_case_order;  // face[k] is fine face k of a 4:1 case
  };
  bool TryGroup(const Face &corner, const Face &mid, uint8_t mask, bool final_pass = false,
                const KnownFaces *known = nullptr);
  // The face with the vertices of t (up to rotation): one of known's when it is there, else looked up.
  FaceIndex FindFace(const Face &t, const KnownFaces *known) const {
    for (int k = 0; known != nullptr && k < known->count; ++k) {
      const FaceIndex f = known->face[k];
      const Face u = m_.FaceVertices(f);
      for (int r = 0; r < 3; ++r) {
        if (u[r] == t[0] && u[(r + 1) % 3] == t[1] && u[(r + 2) % 3] == t[2]) return f;
      }
    }
    return FindFace(t);
  }
  void Commit(const CoarseFace &face, const std::array<FaceIndex, 4> &fine, int num_fine);
  void Release(uint32_t group);
  bool FindOpenSide(VertexIndex v, OpenSide *side) const;
  // first: the corner at m of the face holding m->p (kInvalidCornerIndex when there is none).
  bool CanClose(VertexIndex m, VertexIndex p, VertexIndex q, CornerIndex first) const;
  bool WalkOpenSide(VertexIndex v, VertexIndex p, VertexIndex q, OpenSide *side) const {
    return WalkOpenSideFrom(m_.FindHalfEdge(v, p), p, q, side);
  }
  // The walk from `first`, the corner at v of the face holding v->p, where the caller knows it.
  bool WalkOpenSideFrom(CornerIndex first, VertexIndex p, VertexIndex q, OpenSide *side) const;
  // The corner of face f at v, which f holds.
  CornerIndex CornerAt(FaceIndex f, VertexIndex v) const {
    const CornerIndex c = FirstCorner(f);
    return m_.Vertex(c) == v ? c : m_.Vertex(c + 1) == v ? c + 1 : c + 2;
  }
  bool TryQuadAt(FaceIndex center);
  bool TryCloseWithoutSwaps(VertexIndex v, const OpenSide &side);
  bool TrySwapOnOpenSide(VertexIndex v, const OpenSide &side);
  // first_round_only: the swap must go into round 0 (neither face touched by a swap of this level yet).
  bool SwapAllowed(CornerIndex c, bool first_round_only = false) const;
  void DoSwap(CornerIndex c);
  void UndoSwapsSince(size_t first);
  void Close(VertexIndex v);
  void GrowQuads();
  void CloseAll();
  void RemoveLeftoverVertex(VertexIndex v);
  void RemoveBoundaryVertex(VertexIndex v);
  // Starts a removal attempt at v (resets the commit budget): true when v's fan is free, whose faces then
  // get a fresh release budget; *faces gets the number of faces about v.
  bool BeginAttempt(VertexIndex v, int *faces);
  bool SwapsSinceOnFreeFaces(size_t first) const;
  static constexpr int kMaxFan = 16;
  int ReadRing(VertexIndex v, std::array<CornerIndex, kMaxFan> *fan) const;
  bool ReduceToFour(VertexIndex v, VertexIndex p, VertexIndex q);
  bool RemoveBySwaps(VertexIndex v);

  // |p - q|^2 in the guiding positions (which must be set); below 2^63.
  int64_t SquaredDistance(VertexIndex p, VertexIndex q) const {
    return static_cast<int64_t>(GuideSquaredDistance(pos_[p.value()], pos_[q.value()]));
  }
  // |2 v - p - q|^2 in the guiding positions (which must be set): how far v lies from the midpoint of p, q.
  uint64_t MidpointDeviation(VertexIndex v, VertexIndex p, VertexIndex q) const {
    return GuideMidpointOffset(pos_[v.value()], pos_[p.value()], pos_[q.value()]);
  }
  // The sum of MidpointDeviation of the three new vertices of the 4:1 seed at t (TryQuadAt); false where
  // t has a boundary edge.
  __extension__ typedef unsigned __int128 U128;  // three deviations of up to 2^64 each
  bool SeedDeviation(FaceIndex t, U128 *deviation) const;
  struct Seed {
    U128 deviation;
    uint32_t face;
  };
  std::vector<Seed> seeds_;  // step 1's seeds around irregular vertices, with positions

  // Whether v may split the coarse edge p-q under options.split_offset_limit.
  bool NearEnoughMidpoint(VertexIndex v, VertexIndex p, VertexIndex q) const {
    if (pos_ == nullptr || options_.split_offset_limit == 0) return true;
    __extension__ typedef unsigned __int128 u128;  // products of up to 96 bits (GCC and Clang)
    return u128{MidpointDeviation(v, p, q)} * 1024 <=
           u128{options_.split_offset_limit} * static_cast<uint64_t>(SquaredDistance(p, q));
  }

  CornerTable &m_;
  const InverseSubdivisionOptions options_;
  const std::array<int32_t, 3> *pos_ = nullptr;
  const uint8_t *frozen_ = nullptr;
  InverseSubdivisionWorkspace::Arrays &w_;
  template <class T>
  using PerVertex = InverseSubdivisionWorkspace::Arrays::PerVertex<T>;
  template <class T>
  using PerFace = InverseSubdivisionWorkspace::Arrays::PerFace<T>;
  // The workspace's arrays under the builder's names.
  PerVertex<uint8_t> &label_;
  PerVertex<uint8_t> &removable_;  // vertices with faces (on a boundary, if allowed): they can split a coarse edge
  PerVertex<uint8_t> &on_boundary_;
  // Of a boundary vertex: its boundary neighbours {a, b}, the ends of the coarse boundary edge a->b it
  // can split (the edge of the coarse face that covers its whole fan).
  PerVertex<std::array<VertexIndex, 2>> &boundary_ends_;
  PerVertex<std::array<VertexIndex, 2>> &parents_;
  PerVertex<uint8_t> &mid_refs_;      // live coarse faces that split an edge at the vertex (0, 1, 2)
  PerVertex<uint32_t> &corner_refs_;  // live coarse faces with the vertex as a corner
  // CornerTable::Valence of every vertex, kept up to date by DoSwap and UndoSwapsSince (the only changes
  // to the mesh): the passes over leftover vertices read it for every vertex, a fan walk each.
  PerVertex<uint32_t> &valence_;
  PerFace<uint32_t> &face_group_;
  PerFace<uint8_t> &face_releases_;
  std::vector<Group> &groups_;
  std::vector<VertexIndex> &queue_;  // odd vertices to look at, read from queue_head_
  size_t queue_head_ = 0;
  // Patches a single removal attempt may still make (its closing may chain through 3:1 patches); the
  // bound keeps a failing chain from running through the whole mesh again and again.
  int64_t commit_budget_ = INT64_MAX;
  static constexpr int64_t kCommitsPerAttempt = 16;
  // Largest open side a new odd vertex may have: 3 closes without swaps, more needs swaps.
  int max_open_faces_ = 3;
  std::vector<EdgeSwap> swaps_;
  std::vector<SwapUndo> &swap_undo_;
  PerFace<uint32_t> &face_rounds_;  // 1 + the round of the last swap on the face, 0 for none
  EdgeSet &split_pairs_;            // parents of every odd vertex
  EdgeSet &removed_edges_;          // edges swapped away at this level
};

bool LevelBuilder::TryGroup(const Face &corner, const Face &mid, uint8_t mask, bool final_pass,
                            const KnownFaces *known) {
  const bool known_quad = known != nullptr && known->in_case_order;
  if (commit_budget_ <= 0 && !final_pass) return false;
  // The checks have no side effects, so they run cheapest first: the labels, then the walks about the
  // patch's vertices (most patches tried fail at the labels or at closability), then the fine faces.
  // Every vertex of the patch is distinct; corners are not odd; midpoints are removable and either new or
  // already odd with the same parents and still open.
  std::array<VertexIndex, 6> all;
  int n = 0;
  // A new odd vertex's open side holds its valence less the patch's faces at it (a 4:1 patch holds 3, a
  // 2:1 patch 2, a 3:1 one 2 or 3 by its diagonal), which must be 2 to kMaxOpenFaces: the valence tells
  // before the walk below (most tries end at this test or the labels).
  const uint32_t held = mask == 7 ? 3 : (mask == 1 || mask == 2 || mask == 4) ? 2 : 0;
  for (int i = 0; i < 3; ++i) {
    if (corner[i] == kInvalidVertexIndex || label_[corner[i]] == kOdd) return false;
    all[n++] = corner[i];
  }
  for (int i = 0; i < 3; ++i) {
    if (!(mask >> i & 1u)) continue;
    const VertexIndex a = corner[i], b = corner[(i + 1) % 3];
    const VertexIndex m = mid[i];
    if (m == kInvalidVertexIndex || !removable_[m] || label_[m] == kEven) return false;
    if (label_[m] == kOdd) {
      if (!IsOddWithParents(m, a, b) || !IsOpen(m)) return false;
    } else if (on_boundary_[m] && (boundary_ends_[m][0] != a || boundary_ends_[m][1] != b)) {
      return false;  // a boundary vertex splits only the coarse boundary edge between its neighbours
    } else if (!on_boundary_[m] && !OpenSideCanFit(m, held)) {
      return false;
    } else if (!NearEnoughMidpoint(m, a, b) || JoinsFrozen(a, b)) {
      return false;
    }
    all[n++] = m;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (all[i] == all[j]) return false;
    }
  }
  // A new odd vertex must be closable later: the rest of its fan is free and not too large. (A boundary
  // vertex is closed by this patch, which holds its whole fan: its first and last face are present.)
  // Fine face i of a 4:1 case holds corner[i]->mid[i]: the open side of mid[i] starts across that edge,
  // with no fan walk to find it.
  for (int i = 0; i < 3; ++i) {
    if (!(mask >> i & 1u) || label_[mid[i]] != kFree || on_boundary_[mid[i]]) continue;
    const CornerIndex first =
        known_quad ? m_.SwingCcw(CornerAt(known->face[i], mid[i])) : m_.FindHalfEdge(mid[i], corner[i]);
    if (!CanClose(mid[i], corner[i], corner[(i + 1) % 3], first)) return false;
  }
  // The coarse edge a-b must not exist twice: not split by another odd vertex, and where the patch
  // splits it at a new vertex, not a fine edge either (on a boundary: a hole of 2 edges).
  for (int i = 0; i < 3; ++i) {
    const VertexIndex a = corner[i], b = corner[(i + 1) % 3];
    if (!(mask >> i & 1u)) {
      if (IsSplitPair(a, b)) return false;
    } else if (label_[mid[i]] == kFree && (m_.HasEdge(a, b) || IsSplitPair(a, b))) {
      return false;
    }
  }
  // The fine faces of the case must all be present and free; a 3:1 case tries both diagonals.
  const bool two_split = mask == 3 || mask == 5 || mask == 6;
  for (uint8_t diagonal = 0; diagonal < (two_split ? 2 : 1); ++diagonal) {
    const uint8_t code = CaseCode(mask, diagonal);
    std::array<Face, 4> fine_faces;
    const int num_fine = known_quad ? 4 : FineFaces(code, corner, mid, &fine_faces);
    std::array<FaceIndex, 4> fine;
    bool present = true;
    for (int k = 0; k < num_fine && present; ++k) {
      fine[k] = known_quad ? known->face[k] : FindFace(fine_faces[k], known);
      present = fine[k] != kInvalidFaceIndex && Usable(fine[k], final_pass);
    }
    if (!present) continue;
    Commit(CoarseFace{corner, mid, code}, fine, num_fine);
    return true;
  }
  return false;
}

bool LevelBuilder::CanClose(VertexIndex m, VertexIndex p, VertexIndex q, CornerIndex first) const {
  // m would split the coarse edge p->q of a new patch; its other side must admit one of the patches
  // that TryCloseWithoutSwaps tries, or be small enough to be swapped down to one.
  OpenSide s;
  if (!WalkOpenSideFrom(first, p, q, &s) || s.num_faces < 2) return false;
  if (s.num_faces > 3) return s.num_faces <= max_open_faces_;
  auto is = [&](VertexIndex w, uint8_t l) { return label_[w] == l; };
  const VertexIndex x = m_.Vertex(Previous(s.corner[0]));
  if (s.num_faces == 2) {
    return !is(x, kOdd) || (!on_boundary_[x] &&
                            (parents_[x][0] == p || parents_[x][1] == p || parents_[x][0] == q || parents_[x][1] == q));
  }
  const VertexIndex y = m_.Vertex(Previous(s.corner[1]));
  const CornerIndex across = m_.Opposite(s.corner[1]);
  if (across != kInvalidCornerIndex && !is(x, kEven) && !is(y, kEven)) {
    const VertexIndex c = m_.Vertex(across);
    if ((!is(x, kOdd) || IsOddWithParents(x, p, c)) && (!is(y, kOdd) || IsOddWithParents(y, c, q))) return true;
  }
  if (!is(x, kOdd) && !is(y, kEven) && (!is(y, kOdd) || IsOddWithParents(y, x, q))) return true;
  return !is(y, kOdd) && !is(x, kEven) && (!is(x, kOdd) || IsOddWithParents(x, p, y));
}

bool LevelBuilder::WalkOpenSideFrom(CornerIndex first, VertexIndex p, VertexIndex q, OpenSide *side) const {
  side->p = p;
  side->q = q;
  side->num_faces = 0;
  CornerIndex c = first;
  while (c != kInvalidCornerIndex) {
    if (side->num_faces == kMaxOpenFaces || face_group_[FaceOf(c)] != kNoGroup) return false;
    side->corner[side->num_faces++] = c;
    if (m_.Vertex(Previous(c)) == q) return true;
    c = m_.SwingCcw(c);
  }
  return false;
}

void LevelBuilder::Commit(const CoarseFace &face, const std::array<FaceIndex, 4> &fine, int num_fine) {
  --commit_budget_;
  const uint32_t g = static_cast<uint32_t>(groups_.size());
  groups_.push_back(Group{face, fine, static_cast<uint8_t>(num_fine), true});
  for (int k = 0; k < num_fine; ++k) face_group_[fine[k]] = g;
  for (int i = 0; i < 3; ++i) {
    const VertexIndex c = face.corner[i];
    label_[c] = kEven;
    ++corner_refs_[c];
    if (!(SplitMask(face.code) >> i & 1u)) continue;
    const VertexIndex m = face.midpoint[i];
    if (label_[m] == kFree) {
      label_[m] = kOdd;
      parents_[m] = {c, face.corner[(i + 1) % 3]};
      split_pairs_.Insert(parents_[m][0], parents_[m][1]);
      mid_refs_[m] = 1;
      if (!on_boundary_[m]) queue_.push_back(m);  // a boundary vertex has no other side to close
    } else {
      mid_refs_[m] = 2;
    }
  }
}

void LevelBuilder::Release(uint32_t g) {
  Group &group = groups_[g];
  group.alive = false;
  for (int k = 0; k < group.num_fine; ++k) {
    face_group_[group.fine[k]] = kNoGroup;
    ++face_releases_[group.fine[k]];
  }
  const uint8_t mask = SplitMask(group.face.code);
  for (int i = 0; i < 3; ++i) {
    const VertexIndex c = group.face.corner[i];
    if (--corner_refs_[c] == 0) label_[c] = kFree;
    if (!(mask >> i & 1u)) continue;
    const VertexIndex m = group.face.midpoint[i];
    if (--mid_refs_[m] == 0) {
      label_[m] = kFree;
      split_pairs_.Erase(parents_[m][0], parents_[m][1]);
      parents_[m] = {kInvalidVertexIndex, kInvalidVertexIndex};
    } else {
      queue_.push_back(m);
    }
  }
}

bool LevelBuilder::FindOpenSide(VertexIndex v, OpenSide *side) const {
  if (!IsOpen(v)) return false;
  // The live coarse face holding v has the directed coarse edge p->q split at v.
  uint32_t g = kNoGroup;
  m_.ForEachCorner(v, [&](CornerIndex c) {
    if (face_group_[FaceOf(c)] != kNoGroup) g = face_group_[FaceOf(c)];
  });
  if (g == kNoGroup) return false;
  const CoarseFace &face = groups_[g].face;
  int edge = 0;
  while (edge < 3 && face.midpoint[edge] != v) ++edge;
  if (edge == 3) return false;
  return WalkOpenSide(v, face.corner[edge], face.corner[(edge + 1) % 3], side);
}

bool LevelBuilder::SeedDeviation(FaceIndex t, U128 *deviation) const {
  // As in TryQuadAt: t = (m0, m1, m2) is the middle face of coarse face (a, b, c), whose corners lie
  // across t's edges; m0 splits a-b, m1 b-c, m2 c-a.
  const Face m = m_.FaceVertices(t);
  VertexIndex corner[3];
  for (int i = 0; i < 3; ++i) {
    const CornerIndex o = m_.Opposite(CornerIndex(3 * t.value() + (i + 2) % 3));
    if (o == kInvalidCornerIndex) return false;
    corner[(i + 1) % 3] = m_.Vertex(o);
  }
  *deviation = 0;
  for (int i = 0; i < 3; ++i) *deviation += MidpointDeviation(m[i], corner[i], corner[(i + 1) % 3]);
  return true;
}

bool LevelBuilder::TryQuadAt(FaceIndex t) {
  if (face_group_[t] != kNoGroup) return false;
  const Face m = m_.FaceVertices(t);
  Face corner;
  // Corner b of coarse face (a, b, c) lies across the fine edge (m0, m1), which is opposite corner 2.
  // The fine faces in FineFaces' order: (a, m0, m2), (m0, b, m1), (m2, m1, c), t.
  KnownFaces fine{{}, 4, true};
  fine.face[3] = t;
  for (int i = 0; i < 3; ++i) {
    if (!removable_[m[i]] || label_[m[i]] == kEven) return false;
    // TryGroup's valence test for a new midpoint (3 faces in the patch, 2 or 3 on the open side), before
    // the walks across the edges: most seeds tried end here.
    if (label_[m[i]] == kFree && !on_boundary_[m[i]] && !OpenSideCanFit(m[i], 3)) return false;
  }
  for (int i = 0; i < 3; ++i) {
    const CornerIndex o = m_.Opposite(CornerIndex(3 * t.value() + (i + 2) % 3));
    if (o == kInvalidCornerIndex) return false;
    corner[(i + 1) % 3] = m_.Vertex(o);
    fine.face[(i + 1) % 3] = FaceOf(o);
  }
  return TryGroup(corner, m, 7, false, &fine);
}

bool LevelBuilder::TryCloseWithoutSwaps(VertexIndex v, const OpenSide &s) {
  const VertexIndex p = s.p, q = s.q;
  // Every patch tried holds the open side's faces.
  KnownFaces side{{}, s.num_faces, false};
  for (int k = 0; k < s.num_faces; ++k) side.face[k] = FaceOf(s.corner[k]);
  if (s.num_faces == 2) {
    const VertexIndex x = m_.Vertex(Previous(s.corner[0]));
    if (label_[x] != kOdd) return TryGroup({q, p, x}, {v, kInvalidVertexIndex, kInvalidVertexIndex}, 1, false, &side);
    // x already splits an edge: of (p, c) or of (c, q); the patch is then 3:1.
    for (int e = 0; e < 2; ++e) {
      const VertexIndex a = parents_[x][e], c = parents_[x][1 - e];
      if (a == p && TryGroup({q, p, c}, {v, x, kInvalidVertexIndex}, 3, false, &side)) return true;
      if (a == q && TryGroup({q, p, c}, {v, kInvalidVertexIndex, x}, 5, false, &side)) return true;
    }
    return false;
  }
  if (s.num_faces == 3) {
    const VertexIndex x = m_.Vertex(Previous(s.corner[0]));
    const VertexIndex y = m_.Vertex(Previous(s.corner[1]));
    const CornerIndex across = m_.Opposite(s.corner[1]);
    if (across != kInvalidCornerIndex) {
      // The open side's faces (v, p, x), (v, x, y), (v, y, q) and the face (y, x, c) across x-y.
      const KnownFaces fine{{FaceOf(s.corner[2]), FaceOf(s.corner[0]), FaceOf(across), FaceOf(s.corner[1])}, 4, true};
      if (TryGroup({q, p, m_.Vertex(across)}, {v, x, y}, 7, false, &fine)) return true;
    }
    // 3:1: one of x, y is the coarse corner, the other splits its edge; the vertex of higher valence
    // is the likelier corner (coarse vertices gain edges under subdivision, new ones have 4 to 6). An
    // odd vertex cannot be the corner, so the valences matter only when neither is odd.
    const bool x_corner = label_[x] != kOdd, y_corner = label_[y] != kOdd;
    const bool x_first = x_corner && (!y_corner || valence_[x] >= valence_[y]);
    for (int k = 0; k < 2; ++k) {
      if ((k == 0) == x_first) {
        if (x_corner && TryGroup({q, p, x}, {v, kInvalidVertexIndex, y}, 5, false, &side)) return true;
      } else {
        if (y_corner && TryGroup({q, p, y}, {v, x, kInvalidVertexIndex}, 3, false, &side)) return true;
      }
    }
  }
  return false;
}

bool LevelBuilder::SwapAllowed(CornerIndex c, bool first_round_only) const {
  // Swapping the edge opposite c: both faces free, the result valid, the new edge not a split coarse
  // edge. Swaps are undone last first, so they may follow one another on the same faces.
  const CornerIndex o = m_.Opposite(c);
  if (o == kInvalidCornerIndex) return false;
  if (face_group_[FaceOf(c)] != kNoGroup || face_group_[FaceOf(o)] != kNoGroup) return false;
  // CornerTable::SwapKeepsValence from the valences at hand: b and x each lose an edge and must keep
  // three faces (interior, valence 3) or one (boundary, valence 2). Cheapest checks first.
  for (const VertexIndex &v : {m_.Vertex(Next(c)), m_.Vertex(Previous(c))}) {
    if (valence_[v] < 4u - on_boundary_[v]) return false;
  }
  if (!m_.CanSwap(c)) return false;
  if (first_round_only && (face_rounds_[FaceOf(c)] != 0 || face_rounds_[FaceOf(o)] != 0)) return false;
  // No swap may bring back an edge an earlier swap of this level removed: then undoing the rounds last
  // first, in any order within a round, never meets an edge that exists twice.
  const VertexIndex a = m_.Vertex(c), d = m_.Vertex(o);
  return !IsSplitPair(a, d) && !removed_edges_.Contains(a, d) && !JoinsFrozen(a, d);
}

void LevelBuilder::DoSwap(CornerIndex c) {
  const CornerIndex o = m_.Opposite(c);
  const FaceIndex f = FaceOf(c), g = FaceOf(o);
  // A swap on a face an earlier swap touched must be undone before it: it goes in a later round.
  const uint32_t round = std::max(face_rounds_[f], face_rounds_[g]);
  swaps_.push_back({{m_.Vertex(c), m_.Vertex(o)}, round});
  swap_undo_.push_back({c, f, g, face_rounds_[f], face_rounds_[g]});
  removed_edges_.Insert(m_.Vertex(Next(c)), m_.Vertex(Previous(c)));
  face_rounds_[f] = face_rounds_[g] = round + 1;
  // The edge b-x becomes a-d.
  ++valence_[m_.Vertex(c)];
  ++valence_[m_.Vertex(o)];
  --valence_[m_.Vertex(Next(c))];
  --valence_[m_.Vertex(Previous(c))];
  m_.Swap(c);
}

bool LevelBuilder::TrySwapOnOpenSide(VertexIndex v, const OpenSide &s) {
  // The chain edge v-x_i is shared by faces i-1 and i; swapping it takes one face off v's open side.
  // Of the edges that may go, with positions the one whose swap makes the shortest new edge
  // x_{i-1}-x_{i+1} (better shaped coarse faces predict better: 13 corpus meshes at qp 12, 374,490 ->
  // 370,595 bytes, geometry -1.2 %, connectivity +0.3 %); without, the first.
  CornerIndex best = kInvalidCornerIndex;
  int64_t best_length = INT64_MAX;
  for (int i = 1; i < s.num_faces; ++i) {
    const VertexIndex x = m_.Vertex(Next(s.corner[i]));
    if (label_[x] == kOdd) continue;
    // In face i-1 = (v, x_{i-1}, x_i) the edge x_i-v is opposite the corner at x_{i-1}.
    const CornerIndex c = Next(s.corner[i - 1]);
    if (!SwapAllowed(c)) continue;
    if (pos_ == nullptr) {
      best = c;
      break;
    }
    const int64_t length = SquaredDistance(m_.Vertex(c), m_.Vertex(Previous(s.corner[i])));
    if (length < best_length) {
      best_length = length;
      best = c;
    }
  }
  if (best == kInvalidCornerIndex) return false;
  DoSwap(best);
  return true;
}

void LevelBuilder::UndoSwapsSince(size_t first) {
  while (swaps_.size() > first) {
    const SwapUndo undo = swap_undo_.back();
    face_rounds_[undo.f] = undo.f_rounds;
    face_rounds_[undo.g] = undo.g_rounds;
    swaps_.pop_back();
    swap_undo_.pop_back();
    // Exactly undone, so that each face keeps its triangle: the rounds are kept per face.
    m_.Unswap(undo.corner);
    const CornerIndex c = undo.corner;
    removed_edges_.Erase(m_.Vertex(Next(c)), m_.Vertex(Previous(c)));  // the edge it brought back
    --valence_[m_.Vertex(c)];
    --valence_[m_.Vertex(m_.Opposite(c))];
    ++valence_[m_.Vertex(Next(c))];
    ++valence_[m_.Vertex(Previous(c))];
  }
}

void LevelBuilder::Close(VertexIndex v) {
  OpenSide side;
  const size_t first_swap = swaps_.size();
  while (FindOpenSide(v, &side)) {
    if (TryCloseWithoutSwaps(v, side)) return;
    if (!options_.allow_swaps || side.num_faces <= 2 || !TrySwapOnOpenSide(v, side)) break;
  }
  if (!IsOpen(v)) return;
  // Swaps that did not lead to a patch are undone: they would cost bits for nothing.
  UndoSwapsSince(first_swap);
  // No patch fits the open side: undo the coarse face that made v odd.
  m_.ForEachCorner(v, [&](CornerIndex c) {
    const uint32_t g = face_group_[FaceOf(c)];
    if (g != kNoGroup && groups_[g].alive) Release(g);
  });
}

void LevelBuilder::GrowQuads() {
  // Grow patches across the split edges of the patches made so far (figure 6), 4:1 first; what cannot
  // be matched without swaps is left for closing.
  while (queue_head_ < queue_.size()) {
    const VertexIndex v = queue_[queue_head_++];
    OpenSide side;
    if (!FindOpenSide(v, &side)) continue;
    // 4:1 where the other side allows it, else the best smaller patch while the neighbourhood is free.
    if (side.num_faces == 3 && TryQuadAt(FaceOf(side.corner[1]))) continue;
    TryCloseWithoutSwaps(v, side);
  }
}

void LevelBuilder::CloseAll() {
  while (queue_head_ < queue_.size()) {
    const VertexIndex v = queue_[queue_head_++];
    if (IsOpen(v)) Close(v);
  }
}

void LevelBuilder::RemoveLeftoverVertex(VertexIndex v) {
  if (label_[v] != kFree || !removable_[v]) return;
  if (on_boundary_[v]) {
    RemoveBoundaryVertex(v);
    return;
  }
  int valence;  // the faces about v, which is interior
  if (!BeginAttempt(v, &valence)) return;
  const size_t first_swap = swaps_.size();
  const bool raised = valence == 3;
  if (raised) {
    // Give v a fourth edge: swap the edge opposite v in one of its faces (with positions, the one whose
    // new edge at v is shortest: 370,595 -> 370,307 bytes on the 13 meshes).
    if (!options_.allow_swaps) return;
    CornerIndex chosen = kInvalidCornerIndex;
    int64_t best_length = INT64_MAX;
    m_.ForEachCorner(v, [&](CornerIndex c) {
      if (label_[m_.Vertex(Next(c))] != kOdd && label_[m_.Vertex(Previous(c))] != kOdd && SwapAllowed(c)) {
        const int64_t length = pos_ != nullptr ? SquaredDistance(v, m_.Vertex(m_.Opposite(c))) : 0;
        if (chosen == kInvalidCornerIndex || length < best_length) {
          chosen = c;
          best_length = length;
        }
      }
    });
    if (chosen == kInvalidCornerIndex) return;
    DoSwap(chosen);
    valence = 4;
  }
  if (valence < 4) return;
  // Start a patch on one side of v: parents r_i and r_{i+s} around a side of s = 3 faces (4:1 or 3:1)
  // or s = 2 (2:1), bigger patches first, then the parents v lies nearest the midpoint of (with
  // positions) or those of higher valence; then v's other side is closed as
  // usual. Closing may swap edges of v, so each start is checked against the fan as it is then.
  struct Start {
    int size;
    uint64_t score;  // higher first
    VertexIndex p, q;
  };
  std::array<Start, 2 * kMaxFan> starts;
  int num_starts = 0;
  {
    std::array<CornerIndex, kMaxFan> fan;
    const int n = ReadRing(v, &fan);
    if (n != valence || n > kMaxFan) return;
    for (int size = 3; size >= 2; --size) {
      if (n - size < 2) continue;
      for (int i = 0; i < n; ++i) {
        const VertexIndex p = m_.Vertex(Next(fan[i])), q = m_.Vertex(Next(fan[(i + size) % n]));
        // Nearest the midpoint of its parents, where positions are known: smaller details, and edge
        // lengths that the connectivity contexts read better (-1.3 % over 13 corpus meshes at qp 12).
        if (!NearEnoughMidpoint(v, p, q)) continue;  // the patch would be refused
        const uint64_t score =
            pos_ != nullptr ? UINT64_MAX - MidpointDeviation(v, p, q) : uint64_t{valence_[p]} + valence_[q];
        starts[num_starts++] = {size, score, p, q};
      }
    }
  }
  std::stable_sort(starts.begin(), starts.begin() + num_starts, [](const Start &a, const Start &b) {
    return a.size != b.size ? a.size > b.size : a.score > b.score;
  });
  for (int k = 0, attempts = 0; k < num_starts && attempts < 3 && label_[v] == kFree; ++k) {
    OpenSide side;
    if (!WalkOpenSide(v, starts[k].p, starts[k].q, &side) || side.num_faces != starts[k].size) continue;
    if (!TryCloseWithoutSwaps(v, side)) continue;
    ++attempts;
    CloseAll();
  }
  if (label_[v] == kFree && options_.allow_swaps && options_.remove_by_swaps && RemoveBySwaps(v)) return;
  // The swap that gave v its fourth edge is undone when v stayed and nothing was built on it since.
  if (raised && label_[v] == kFree && swaps_.size() == first_swap + 1) UndoSwapsSince(first_swap);
}

bool LevelBuilder::BeginAttempt(VertexIndex v, int *faces) {
  // The attempts at v are bounded by their callers, so v's own faces start with a fresh release budget;
  // the commit budget still bounds the closing cascades beyond them.
  bool free_fan = true;
  *faces = 0;
  m_.ForEachCorner(v, [&](CornerIndex c) {
    free_fan &= face_group_[FaceOf(c)] == kNoGroup;
    ++*faces;
  });
  if (free_fan) m_.ForEachCorner(v, [&](CornerIndex c) { face_releases_[FaceOf(c)] = 0; });
  commit_budget_ = kCommitsPerAttempt;
  return free_fan;
}

void LevelBuilder::RemoveBoundaryVertex(VertexIndex v) {
  // v's whole fan is the one side of the coarse boundary edge between its boundary neighbours: it gets a
  // 2:1, 3:1 or 4:1 patch as an odd vertex's open side does, after swaps of its interior edges where it
  // holds more than 3 faces (never fewer than 2: an ear cannot split an edge). Then the patch's other new
  // odd vertices are closed as usual.
  int faces;
  if (!BeginAttempt(v, &faces) || faces < 2) return;
  const VertexIndex q = boundary_ends_[v][0], p = boundary_ends_[v][1];
  if (!NearEnoughMidpoint(v, q, p)) return;
  const size_t first_swap = swaps_.size();
  OpenSide side;
  while (WalkOpenSide(v, p, q, &side)) {
    if (TryCloseWithoutSwaps(v, side)) {
      CloseAll();
      break;
    }
    if (!options_.allow_swaps || side.num_faces <= 2 || !TrySwapOnOpenSide(v, side)) break;
  }
  // Swaps that did not lead to a patch are undone, unless a patch was built on their faces meanwhile.
  if (label_[v] == kFree && SwapsSinceOnFreeFaces(first_swap)) UndoSwapsSince(first_swap);
}

bool LevelBuilder::SwapsSinceOnFreeFaces(size_t first) const {
  for (size_t k = first; k < swap_undo_.size(); ++k) {
    if (face_group_[swap_undo_[k].f] != kNoGroup || face_group_[swap_undo_[k].g] != kNoGroup) return false;
  }
  return true;
}

int LevelBuilder::ReadRing(VertexIndex v, std::array<CornerIndex, kMaxFan> *fan) const {
  int n = 0;
  m_.ForEachCorner(v, [&](CornerIndex c) {
    if (n < kMaxFan) (*fan)[n] = c;
    ++n;
  });
  return n;
}

bool LevelBuilder::ReduceToFour(VertexIndex v, VertexIndex p, VertexIndex q) {
  for (int guard = 0; guard < kMaxFan; ++guard) {
    std::array<CornerIndex, kMaxFan> fan;
    const int n = ReadRing(v, &fan);
    if (n > kMaxFan) return false;
    int ip = -1, iq = -1;
    for (int k = 0; k < n; ++k) {
      const VertexIndex r = m_.Vertex(Next(fan[k]));
      if (r == p) ip = k;
      if (r == q) iq = k;
    }
    if (ip < 0 || iq < 0) return false;
    const int side_a = (iq - ip + n) % n, side_b = n - side_a;  // faces on each side
    if (side_a == 2 && side_b == 2) return true;
    // Swap away one edge v-x_u inside a side of more than two faces: in face u-1 = (v, r_{u-1}, r_u)
    // the edge r_u -> v is opposite the corner at r_{u-1}.
    bool swapped = false;
    for (int side = 0; side < 2 && !swapped; ++side) {
      const int from = side == 0 ? ip : iq, len = side == 0 ? side_a : side_b;
      for (int t = 1; t < len && len > 2 && !swapped; ++t) {
        const int u = (from + t) % n;
        if (label_[m_.Vertex(Next(fan[u]))] == kOdd) continue;
        const CornerIndex c = Next(fan[(u + n - 1) % n]);
        // Only on faces no swap of the level has touched (round 0): chained swaps here cost more than the
        // vertices they remove (measured at qp 12: cheese 41,985 -> 39,639 bytes, featuretype 8,692 ->
        // 8,346; no mesh of the 13 tried got larger).
        if (SwapAllowed(c, /*first_round_only=*/true)) {
          DoSwap(c);
          swapped = true;
        }
      }
    }
    if (!swapped) return false;
  }
  return false;
}

bool LevelBuilder::RemoveBySwaps(VertexIndex v) {
  // Fallback for a vertex the patches above could not remove: two non-adjacent neighbours p and q become
  // its parents and v's other edges are swapped away until it has valence 4 (p, c, q, d); then two 2:1
  // patches.
  std::array<CornerIndex, kMaxFan> fan;
  const int n = ReadRing(v, &fan);
  if (n < 5 || n > kMaxFan) return false;
  std::array<VertexIndex, kMaxFan> ring;
  for (int k = 0; k < n; ++k) ring[k] = m_.Vertex(Next(fan[k]));
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (j - i > n - 2) continue;
      const VertexIndex p = ring[i], q = ring[j];
      if (label_[p] == kOdd || label_[q] == kOdd || !NearEnoughMidpoint(v, p, q) || m_.HasEdge(p, q) ||
          IsSplitPair(p, q)) {
        continue;
      }
      const size_t first = swaps_.size();
      commit_budget_ = kCommitsPerAttempt;
      if (ReduceToFour(v, p, q)) {
        // The face (v, p, c) and the next one (v, c, q) form the 2:1 patch (q, p, c) split at v.
        const CornerIndex cp = m_.FindHalfEdge(v, p);
        const VertexIndex c = m_.Vertex(Previous(cp));
        const CornerIndex cc = m_.SwingCcw(cp);  // in (v, c, q); v is interior
        const KnownFaces at_v{{FaceOf(cp), FaceOf(cc)}, cc != kInvalidCornerIndex ? 2 : 1, false};
        if (TryGroup({q, p, c}, {v, kInvalidVertexIndex, kInvalidVertexIndex}, 1, false, &at_v)) {
          CloseAll();
          if (label_[v] == kOdd && !IsOpen(v)) return true;
        }
      }
      if (label_[v] != kFree) return false;
      UndoSwapsSince(first);
    }
  }
  return false;
}

draco::StatusOr<LevelCode> LevelBuilder::Run() {
  const uint32_t nv = m_.num_vertices(), nf = m_.num_faces();
  const VisitOrder vertex_order(nv, options_.order_salt), face_order(nf, options_.order_salt);
  // 1. 4:1 seeds around irregular vertices, then anywhere. With positions, the seeds around irregular
  // vertices go in the order of SeedDeviation, smallest first (equal ones in visit order): the regions
  // grown from them first make the vertices nearest their edges' midpoints the new ones, which leaves
  // smaller details and coarse levels nearer the surface. Measured at qp 12 over the 43 corpus meshes:
  // 2,118,993 -> 2,103,385 bytes (-0.74 %; bunny_closed -1.3 %, dragon_vrip -0.7 %, beast -0.9 %;
  // worst mech_holes_shark +3.8 %, plane_holes +0.6 %, blade +0.5 %); by the deviation relative to the
  // edge's length instead: -0.60 %, featuretype +33 %.
  if (pos_ != nullptr) {
    seeds_.clear();
    for (uint32_t i = 0; i < nv; ++i) {
      const VertexIndex vi(vertex_order(i));
      if (m_.IsIsolated(vi) || valence_[vi] == 6) continue;
      m_.ForEachCorner(vi, [&](CornerIndex c) {
        const CornerIndex o = m_.Opposite(c);
        if (o == kInvalidCornerIndex) return;
        U128 deviation;
        if (SeedDeviation(FaceOf(o), &deviation)) seeds_.push_back({deviation, FaceOf(o).value()});
      });
    }
    std::stable_sort(seeds_.begin(), seeds_.end(),
                     [](const Seed &x, const Seed &y) { return x.deviation < y.deviation; });
    for (const Seed &seed : seeds_) {
      if (TryQuadAt(FaceIndex(seed.face))) GrowQuads();
    }
  }
  for (uint32_t i = 0; i < nv; ++i) {
    const VertexIndex vi(vertex_order(i));
    if (m_.IsIsolated(vi) || valence_[vi] == 6) continue;
    m_.ForEachCorner(vi, [&](CornerIndex c) {
      const CornerIndex o = m_.Opposite(c);
      if (o != kInvalidCornerIndex && TryQuadAt(FaceOf(o))) GrowQuads();
    });
  }
  for (uint32_t i = 0; i < nf; ++i) {
    if (TryQuadAt(FaceIndex(face_order(i)))) GrowQuads();
  }
  // 2. Close every odd vertex left open.
  queue_head_ = 0;
  CloseAll();
  // 3. Remove leftover vertices, valence 6 and more first, then 5, 4 and 3 (measured at qp 12: 13 corpus
  // meshes 370,307 -> 369,341 bytes, 12 of them smaller, dragon_vrip -0.4 %, mc_gyroid_ball -0.6 %,
  // against 4, 5, 6+, 3); their open sides may need swaps. Faces released while closing get a fresh
  // budget: these attempts are local, one vertex at a time.
  if (options_.allow_swaps) max_open_faces_ = kMaxOpenFaces;
  std::fill(face_releases_.begin(), face_releases_.end(), 0);
  for (int pass = 0; pass < 4; ++pass) {
    for (uint32_t i = 0; i < nv; ++i) {
      const VertexIndex vi(vertex_order(i));
      if (label_[vi] != kFree || !removable_[vi]) continue;
      const uint32_t valence = valence_[vi];
      const bool take = pass == 0 ? valence >= 6 : pass == 1 ? valence == 5 : pass == 2 ? valence == 4 : valence == 3;
      if (take) RemoveLeftoverVertex(vi);
    }
  }
  // 4. Every fine face still free has no odd vertex and stays as it is.
  for (uint32_t f = 0; f < nf; ++f) {
    const FaceIndex fi(f);
    if (face_group_[fi] != kNoGroup) continue;
    const Face t = m_.FaceVertices(fi);
    const KnownFaces itself{{fi}, 1, false};
    if (!TryGroup(t, {kInvalidVertexIndex, kInvalidVertexIndex, kInvalidVertexIndex}, 0, true, &itself)) {
      return draco::Status(draco::Status::DRACO_ERROR,
                           "inverse subdivision: fine face " + std::to_string(f) + " cannot be kept 1:1");
    }
  }
  LevelCode code;
  code.swaps = std::move(swaps_);
  // The coarse faces in the order of their first fine face (step 4 left every fine face in a group): the
  // fine level's locality carries over to the coarse one, whose vertices BuildHierarchy numbers by first
  // use, and which the next level's builder walks (dragon_vrip: hierarchy -9 %; in commit order the
  // faces of the later passes lay scattered).
  code.faces.reserve(groups_.size());
  for (uint32_t f = 0; f < nf; ++f) {
    Group &g = groups_[face_group_[FaceIndex(f)]];
    if (!g.alive) continue;
    code.faces.push_back(g.face);
    g.alive = false;
  }
  return code;
}

// A level of more than options.part_faces faces, coarsened in the parts of a LevelPartition, each on its
// own (on up to options.threads threads; the result does not depend on how many), then joined: the parts'
// coarse faces and swaps in part order, and the swaps made again on *fine.
draco::StatusOr<LevelCode> InverseSubdivideInParts(CornerTable *fine, const InverseSubdivisionOptions &options,
                                                   const std::vector<IntPosition> *positions,
                                                   InverseSubdivisionWorkspace *workspace) {
  const bool guided = positions != nullptr && positions->size() == fine->num_vertices();
  LevelPartition partition(*fine, options.part_faces, guided ? positions : nullptr, options.part_phase);
  const uint32_t num_parts = partition.num_parts();
  const uint32_t threads = std::min<uint32_t>(static_cast<uint32_t>(std::max(options.threads, 1)), num_parts);
  auto &pool = workspace->arrays().part_workspaces;
  while (pool.size() < threads) pool.push_back(std::make_unique<InverseSubdivisionWorkspace>());
  // Each part's code in the level's indices, and its swaps as the level corners Swap takes.
  struct PartResult {
    draco::Status status;
    LevelCode code;
    std::vector<CornerIndex> swap_corners;
  };
  std::vector<PartResult> results(num_parts);
  InverseSubdivisionOptions part_options = options;
  part_options.part_faces = 0;
  std::atomic<uint32_t> next_part{0};
  // Worker w takes the next part not taken yet, with workspace w.
  auto work = [&](uint32_t w) {
    std::vector<IntPosition> part_positions;
    for (uint32_t p = next_part++; p < num_parts; p = next_part++) {
      LevelPart part = partition.TakePart(p);
      LevelBuilder builder(&part.mesh, part_options, pool[w].get());
      if (guided) {
        part_positions.resize(part.vertex.size());
        for (size_t v = 0; v < part.vertex.size(); ++v) part_positions[v] = (*positions)[part.vertex[v].value()];
        builder.SetPositions(part_positions.data());
      }
      builder.SetFrozen(part.frozen.data());
      auto code_or = builder.Run();
      PartResult &result = results[p];
      result.status = code_or.status();
      if (!code_or.ok()) continue;
      result.code = std::move(code_or).value();
      const auto level_vertex = [&](VertexIndex v) { return v == kInvalidVertexIndex ? v : part.vertex[v.value()]; };
      for (CoarseFace &face : result.code.faces) {
        for (int i = 0; i < 3; ++i) {
          face.corner[i] = level_vertex(face.corner[i]);
          face.midpoint[i] = level_vertex(face.midpoint[i]);
        }
      }
      // Rounds stay as they are: swaps of different parts share no face.
      for (EdgeSwap &swap : result.code.swaps) swap.edge = {level_vertex(swap.edge[0]), level_vertex(swap.edge[1])};
      // Part corner 3 k + i is level corner 3 face[k] + i.
      result.swap_corners = builder.SwapCorners();
      for (CornerIndex &c : result.swap_corners) c = CornerIndex(3 * part.face[c.value() / 3].value() + c.value() % 3);
    }
  };
  // One range per worker, each on a thread of its own (worker 0 on this one).
  ForRanges(threads, static_cast<int>(threads), [&](uint32_t, uint32_t, int w) { work(static_cast<uint32_t>(w)); });

  for (uint32_t p = 0; p < num_parts; ++p) {
    if (!results[p].status.ok()) {
      return draco::Status(draco::Status::DRACO_ERROR, "part " + std::to_string(p) + " of " +
                                                           std::to_string(num_parts) + ": " +
                                                           results[p].status.error_msg_string());
    }
  }
  LevelCode code;
  size_t num_faces = 0, num_swaps = 0;
  for (const PartResult &result : results) {
    num_faces += result.code.faces.size();
    num_swaps += result.code.swaps.size();
  }
  code.faces.reserve(num_faces);
  code.swaps.reserve(num_swaps);
  for (const PartResult &result : results) {
    code.faces.insert(code.faces.end(), result.code.faces.begin(), result.code.faces.end());
    code.swaps.insert(code.swaps.end(), result.code.swaps.begin(), result.code.swaps.end());
    // The part's swaps touched its own faces only.
    for (const CornerIndex &c : result.swap_corners) fine->Swap(c);
  }
  return code;
}

}  // namespace

draco::StatusOr<LevelCode> InverseSubdivide(CornerTable *fine, const InverseSubdivisionOptions &options,
                                            const std::vector<IntPosition> *positions) {
  InverseSubdivisionWorkspace workspace;
  return InverseSubdivide(fine, options, positions, &workspace);
}

draco::StatusOr<LevelCode> InverseSubdivide(CornerTable *fine, const InverseSubdivisionOptions &options,
                                            const std::vector<IntPosition> *positions,
                                            InverseSubdivisionWorkspace *workspace) {
  if (NumLevelParts(fine->num_faces(), options.part_faces) > 1 &&
      IrregularVertexPercent(*fine) >= kMinIrregularPercentForParts) {
    return InverseSubdivideInParts(fine, options, positions, workspace);
  }
  LevelBuilder builder(fine, options, workspace);
  if (positions != nullptr && positions->size() == fine->num_vertices()) builder.SetPositions(positions->data());
  return builder.Run();
}

}  // namespace draco_iwavelet
