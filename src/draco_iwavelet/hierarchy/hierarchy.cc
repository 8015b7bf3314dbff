#include "draco_iwavelet/hierarchy/hierarchy.h"

#include <algorithm>
#include <cmath>

#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/hierarchy/subdivision_cases.h"
#include "draco_iwavelet/mesh/for_ranges.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// Rotation r that brings the smallest index of t first: t[r] is the smallest.
int SmallestFirst(const Face &t) {
  if (t[0] < t[1] && t[0] < t[2]) return 0;
  return t[1] < t[2] ? 1 : 2;
}
Face Rotated(const Face &t, int r) { return {t[r], t[(r + 1) % 3], t[(r + 2) % 3]}; }
bool Less(const Face &a, const Face &b) {
  return a[0] != b[0] ? a[0] < b[0] : a[1] != b[1] ? a[1] < b[1] : a[2] < b[2];
}

double BinaryEntropyBits(uint64_t ones, uint64_t total) {
  if (ones == 0 || ones == total) return 0;
  const double p = static_cast<double>(ones) / total;
  return total * (-p * std::log2(p) - (1 - p) * std::log2(1 - p));
}

}  // namespace

namespace {

// Undoes the swaps InverseSubdivide applied to `mesh`, last first.
void UndoSwaps(const LevelCode &code, CornerTable *mesh) {
  for (auto it = code.swaps.rbegin(); it != code.swaps.rend(); ++it) {
    mesh->Swap(Previous(mesh->FindHalfEdge(it->edge[0], it->edge[1])));
  }
}

}  // namespace

Hierarchy BuildHierarchy(const CornerTable &input, const HierarchyOptions &options,
                         const std::vector<IntPosition> *positions) {
  const bool guided = positions != nullptr && positions->size() == input.num_vertices();
  std::vector<IntPosition> level_positions;  // of the current level's vertices
  Hierarchy h;
  h.num_vertices = input.num_vertices();
  // Each level is compacted to its own vertices, so that coarse levels cost what their size costs;
  // to_input maps them back to the input's indices, which the level codes use.
  CornerTable current = input;
  std::vector<VertexIndex> to_input(input.num_vertices());
  for (uint32_t v = 0; v < input.num_vertices(); ++v) to_input[v] = VertexIndex(v);
  std::vector<LevelCode> fine_to_coarse;
  std::vector<uint32_t> compact;
  InverseSubdivisionWorkspace workspace;  // sized by the first (largest) level, reused by the coarser ones
  while (options.max_levels <= 0 || static_cast<int>(fine_to_coarse.size()) < options.max_levels) {
    // The greedy merge depends on the order it visits the mesh in; where it merges too little on a small
    // level, it is tried again with removal by swaps and in a few other orders before the hierarchy stops.
    LevelCode code;
    bool merged = false;
    // Stalls that other visiting orders get past happen on the small, irregular coarse levels; on large
    // levels a retry would cost more than it could win.
    const uint32_t retries = current.num_faces() <= options.stall_retry_max_faces ? options.stall_retries : 0;
    if (guided) {
      level_positions.resize(current.num_vertices());
      for (uint32_t v = 0; v < current.num_vertices(); ++v) level_positions[v] = (*positions)[to_input[v].value()];
    }
    for (uint32_t attempt = 0; attempt <= retries && !merged; ++attempt) {
      InverseSubdivisionOptions level_options = options.level;
      // The first retry keeps the order and adds the swap-heavy removal; later ones change the order too.
      level_options.order_salt = options.level.order_salt + (attempt > 1 ? attempt * 977 : 0);
      level_options.remove_by_swaps = options.level.remove_by_swaps || attempt > 0;
      // Large levels are cut differently from one level to the next (InverseSubdivisionOptions::part_phase).
      level_options.part_phase = options.level.part_phase + static_cast<uint32_t>(fine_to_coarse.size());
      auto code_or = InverseSubdivide(&current, level_options, guided ? &level_positions : nullptr, &workspace);
      if (!code_or.ok()) {
        h.stop_reason = code_or.status().error_msg_string();
        break;
      }
      code = std::move(code_or).value();
      const double removed = static_cast<double>(current.num_faces()) - code.faces.size();
      merged = removed > 0 && removed >= options.min_merged_fraction * current.num_faces();
      if (!merged) UndoSwaps(code, &current);
    }
    if (!merged) {
      if (h.stop_reason.empty()) h.stop_reason = "too few faces can be merged";
      break;
    }
    compact.assign(current.num_vertices(), UINT32_MAX);
    std::vector<VertexIndex> coarse_to_input;
    std::vector<Face> coarse_faces(code.faces.size());
    for (size_t k = 0; k < code.faces.size(); ++k) {
      for (int i = 0; i < 3; ++i) {
        const uint32_t v = code.faces[k].corner[i].value();
        if (compact[v] == UINT32_MAX) {
          compact[v] = static_cast<uint32_t>(coarse_to_input.size());
          coarse_to_input.push_back(to_input[v]);
        }
        coarse_faces[k][i] = VertexIndex(compact[v]);
      }
    }
    auto coarse =
        CornerTable::Create(static_cast<uint32_t>(coarse_to_input.size()), coarse_faces, options.level.threads);
    const draco::Status valid = coarse.ok() ? coarse.value().Validate(options.level.threads) : coarse.status();
    if (!valid.ok()) {
      UndoSwaps(code, &current);
      h.stop_reason = "coarse level rejected: " + valid.error_msg_string();
      break;
    }
    // The code in the input's vertex indices.
    for (CoarseFace &cf : code.faces) {
      for (int i = 0; i < 3; ++i) {
        cf.corner[i] = to_input[cf.corner[i].value()];
        if (cf.midpoint[i] != kInvalidVertexIndex) cf.midpoint[i] = to_input[cf.midpoint[i].value()];
      }
    }
    for (EdgeSwap &swap : code.swaps) swap.edge = {to_input[swap.edge[0].value()], to_input[swap.edge[1].value()]};
    fine_to_coarse.push_back(std::move(code));
    current = std::move(coarse).value();
    to_input = std::move(coarse_to_input);
  }
  if (h.stop_reason.empty()) h.stop_reason = "level limit reached";
  h.base_faces = current.Faces();
  for (Face &t : h.base_faces) {
    for (VertexIndex &v : t) v = to_input[v.value()];
  }
  h.levels.assign(std::make_move_iterator(fine_to_coarse.rbegin()), std::make_move_iterator(fine_to_coarse.rend()));
  return h;
}

RebuiltLevel BaseInFirstUseOrder(const Hierarchy &h) {
  RebuiltLevel base;
  std::vector<uint32_t> compact(h.num_vertices, UINT32_MAX);
  std::vector<Face> faces = h.base_faces;
  for (Face &t : faces) {
    for (VertexIndex &v : t) {
      if (v.value() >= h.num_vertices) return base;  // RebuildLevels reports it
      if (compact[v.value()] == UINT32_MAX) {
        compact[v.value()] = static_cast<uint32_t>(base.input_vertex.size());
        base.input_vertex.push_back(v);
      }
      v = VertexIndex(compact[v.value()]);
    }
  }
  auto table = CornerTable::Create(static_cast<uint32_t>(base.input_vertex.size()), faces);
  if (table.ok()) base.mesh = std::move(table).value();
  return base;
}

draco::Status RebuildLevels(const Hierarchy &h, const std::function<void(RebuiltLevel &)> &visit) {
  for (const Face &t : h.base_faces) {
    for (const VertexIndex &v : t) {
      if (v.value() >= h.num_vertices) return Error("base face refers to a vertex out of range");
    }
  }
  RebuiltLevel base = BaseInFirstUseOrder(h);
  if (base.mesh.num_faces() != h.base_faces.size()) return Error("the base mesh is not a valid mesh");
  return RebuildLevels(h, std::move(base), visit);
}

draco::Status RebuildLevels(const Hierarchy &h, RebuiltLevel level, const std::function<void(RebuiltLevel &)> &visit) {
  std::vector<uint32_t> to_rebuilt(h.num_vertices, UINT32_MAX);
  for (uint32_t v = 0; v < level.input_vertex.size(); ++v) {
    const VertexIndex input_v = level.input_vertex[v];
    if (input_v.value() >= h.num_vertices) return Error("base vertex out of range");
    to_rebuilt[input_v.value()] = v;
  }
  // The level's faces bucketed by their smallest corner in the level's own numbering (CSR form: faces
  // by_corner[bucket[v]] .. by_corner[bucket[v + 1] - 1]), each bucket sorted by the next corner (one
  // face a half-edge), for lookup from the rebuilt faces: a scan of a small bucket, a binary search of a
  // large one (a vertex with many faces; a scan made that quadratic). A sort and a binary search of all
  // faces were a cache miss per step on large levels, and buckets over the input's vertices cost every
  // level the input's size.
  std::vector<uint32_t> bucket, by_corner;
  std::vector<Face> keys;
  for (size_t j = 0; j <= h.levels.size(); ++j) {
    level.level = static_cast<int>(j);
    level.codes.clear();
    if (j == h.levels.size()) {
      visit(level);
      break;
    }
    const LevelCode &code = h.levels[j];
    const uint32_t num_vertices = level.mesh.num_vertices();
    if (code.faces.size() != level.mesh.num_faces())
      return Error("level " + std::to_string(j) + ": face count differs");
    keys.resize(code.faces.size());
    by_corner.resize(code.faces.size());
    bucket.assign(num_vertices + 1, 0);
    for (uint32_t k = 0; k < code.faces.size(); ++k) {
      Face t;
      for (int i = 0; i < 3; ++i) {
        const uint32_t v = code.faces[k].corner[i].value();
        if (v >= h.num_vertices || to_rebuilt[v] >= num_vertices) {
          return Error("level " + std::to_string(j) + ": face " + std::to_string(k) +
                       " refers to a vertex the level does not have");
        }
        t[i] = VertexIndex(to_rebuilt[v]);
      }
      keys[k] = Rotated(t, SmallestFirst(t));
      ++bucket[keys[k][0].value() + 1];
    }
    for (uint32_t v = 0; v < num_vertices; ++v) bucket[v + 1] += bucket[v];
    for (uint32_t k = 0; k < code.faces.size(); ++k) by_corner[bucket[keys[k][0].value()]++] = k;
    for (uint32_t v = num_vertices; v > 0; --v) bucket[v] = bucket[v - 1];  // back to each bucket's start
    bucket[0] = 0;
    // Buckets up to kScanned faces are scanned; larger ones sorted and searched.
    constexpr uint32_t kScanned = 8;
    const auto by_next = [&](uint32_t a, uint32_t b) { return keys[a][1] < keys[b][1]; };
    for (uint32_t v = 0; v < num_vertices; ++v) {
      if (bucket[v + 1] - bucket[v] > kScanned)
        std::sort(by_corner.begin() + bucket[v], by_corner.begin() + bucket[v + 1], by_next);
    }
    level.codes.resize(level.mesh.num_faces());
    std::vector<std::array<int, 2>> face_frame(level.mesh.num_faces());  // (code face, rotation)
    for (uint32_t f = 0; f < level.mesh.num_faces(); ++f) {
      const Face t = level.mesh.FaceVertices(FaceIndex(f));
      const Face key = Rotated(t, SmallestFirst(t));
      uint32_t k = bucket[key[0].value()];
      const uint32_t end = bucket[key[0].value() + 1];
      if (end - k > kScanned) {
        k = static_cast<uint32_t>(
            std::lower_bound(by_corner.begin() + k, by_corner.begin() + end, key[1],
                             [&](uint32_t face, VertexIndex next) { return keys[face][1] < next; }) -
            by_corner.begin());
        if (k < end && keys[by_corner[k]] != key) k = end;
      } else {
        while (k < end && keys[by_corner[k]] != key) ++k;
      }
      if (k == end) {
        return Error("level " + std::to_string(j) + ": rebuilt face " + std::to_string(f) + " is not in the code");
      }
      const uint32_t code_face = by_corner[k];
      const CoarseFace &cf = code.faces[code_face];
      // The rebuilt face is the code face rotated by s: rebuilt corner 0 is code corner s.
      int s = 0;
      while (s < 3 && cf.corner[s] != level.input_vertex[t[0].value()]) ++s;
      face_frame[f] = {static_cast<int>(code_face), s};
      level.codes[f] = RotateCase(cf.code, s);
    }
    visit(level);

    auto sub = Subdivide(level.mesh, level.codes);
    if (!sub.ok()) return sub.status();
    SubdivisionResult result = std::move(sub).value();
    level.first_new_vertex = level.mesh.num_vertices();
    level.input_vertex.resize(result.mesh.num_vertices(), kInvalidVertexIndex);
    for (uint32_t f = 0; f < level.mesh.num_faces(); ++f) {
      const CoarseFace &cf = code.faces[face_frame[f][0]];
      for (int i = 0; i < 3; ++i) {
        const VertexIndex nv = result.edge_vertex[3 * f + i];
        if (nv == kInvalidVertexIndex) continue;
        const VertexIndex input_v = cf.midpoint[(i + face_frame[f][1]) % 3];
        if (input_v.value() >= h.num_vertices) return Error("level " + std::to_string(j) + ": bad midpoint");
        // A split edge is seen from both its faces: they must name the same new vertex, and it must be new.
        const bool named = level.input_vertex[nv.value()] != kInvalidVertexIndex;
        if ((named && level.input_vertex[nv.value()] != input_v) ||
            (!named && to_rebuilt[input_v.value()] != UINT32_MAX)) {
          return Error("level " + std::to_string(j) + ": midpoint " + std::to_string(input_v.value()) +
                       " is not one new vertex");
        }
        level.input_vertex[nv.value()] = input_v;
        to_rebuilt[input_v.value()] = nv.value();
      }
    }
    level.parents = std::move(result.parents);
    level.parent_corners = std::move(result.parent_corners);
    level.edge_vertex = std::move(result.edge_vertex);
    // The swaps by round, in this numbering; undone from the last round to the first.
    level.swap_rounds.clear();
    for (const EdgeSwap &swap : code.swaps) {
      const std::array<VertexIndex, 2> &edge = swap.edge;
      if (edge[0].value() >= h.num_vertices || edge[1].value() >= h.num_vertices ||
          to_rebuilt[edge[0].value()] == UINT32_MAX || to_rebuilt[edge[1].value()] == UINT32_MAX) {
        return Error("level " + std::to_string(j) + ": swap of an unknown vertex");
      }
      if (swap.round > code.swaps.size()) return Error("level " + std::to_string(j) + ": bad swap round");
      if (swap.round >= level.swap_rounds.size()) level.swap_rounds.resize(swap.round + 1);
      level.swap_rounds[swap.round].push_back(
          {VertexIndex(to_rebuilt[edge[0].value()]), VertexIndex(to_rebuilt[edge[1].value()])});
    }
    level.swap_corners.assign(level.swap_rounds.size(), {});
    for (size_t r = level.swap_rounds.size(); r-- > 0;) {
      DRACO_RETURN_IF_ERROR(UndoSwapRound(level.swap_rounds[r], &result.mesh, &level.swap_corners[r]));
    }
    level.mesh = std::move(result.mesh);
  }
  return draco::OkStatus();
}

draco::Status UndoSwapRound(const std::vector<std::array<VertexIndex, 2>> &edges, CornerTable *mesh,
                            std::vector<CornerIndex> *corners) {
  // The swaps of a round share no face; each is checked against the mesh as it is (edge there, interior,
  // the other diagonal not an edge yet).
  if (corners != nullptr) corners->clear();
  for (const auto &edge : edges) {
    if (edge[0].value() >= mesh->num_vertices() || edge[1].value() >= mesh->num_vertices()) {
      return Error("swapped edge out of range");
    }
    const CornerIndex c = mesh->FindHalfEdge(edge[0], edge[1]);
    if (c == kInvalidCornerIndex || !mesh->CanSwap(Previous(c))) {
      return Error("swapped edge " + std::to_string(edge[0].value()) + "-" + std::to_string(edge[1].value()) +
                   " not found or not swappable");
    }
    // Either face's corner swaps the edge the same way; the lower face's names the edge's key in a stream.
    CornerIndex s = Previous(c);
    if (mesh->Opposite(s).value() / 3 < s.value() / 3) s = mesh->Opposite(s);
    mesh->Swap(s);
    if (corners != nullptr) corners->push_back(s);
  }
  return draco::OkStatus();
}

uint32_t FarSplitPercent(const Hierarchy &h, const std::vector<IntPosition> &positions, int threads) {
  uint64_t splits = 0, far = 0;
  for (const LevelCode &level : h.levels) {
    const uint32_t n = static_cast<uint32_t>(level.faces.size());
    const int parts = RangeParts(n, threads);
    std::vector<std::array<uint64_t, 2>> counts(parts, {0, 0});  // per range: splits, far ones
    ForRanges(n, parts, [&](uint32_t begin, uint32_t end, int part) {
      uint64_t part_splits = 0, part_far = 0;
      for (uint32_t f = begin; f < end; ++f) {
        const CoarseFace &face = level.faces[f];
        for (int i = 0; i < 3; ++i) {
          const VertexIndex m = face.midpoint[i];
          if (m == kInvalidVertexIndex) continue;
          const auto &a = positions[face.corner[i].value()], &b = positions[face.corner[(i + 1) % 3].value()];
          ++part_splits;
          part_far += GuideMidpointOffset(positions[m.value()], a, b) > GuideSquaredDistance(a, b) ? 1 : 0;
        }
      }
      counts[part] = {part_splits, part_far};
    });
    for (const auto &c : counts) {
      splits += c[0];
      far += c[1];
    }
  }
  return splits == 0 ? 0 : static_cast<uint32_t>(far * 100 / splits);
}

std::vector<LevelStats> ComputeLevelStats(const Hierarchy &h) {
  const size_t n = h.levels.size();
  std::vector<LevelStats> stats(n + 1);
  std::vector<uint8_t> used(h.num_vertices, 0);
  auto count_vertices = [&](const std::vector<Face> &faces) {
    std::fill(used.begin(), used.end(), 0);
    uint32_t count = 0;
    for (const Face &t : faces) {
      for (VertexIndex v : t) count += used[v.value()] ? 0 : (used[v.value()] = 1);
    }
    return count;
  };
  stats[0].faces = static_cast<uint32_t>(h.base_faces.size());
  stats[0].vertices = count_vertices(h.base_faces);
  for (size_t j = 0; j < n; ++j) {
    const LevelCode &code = h.levels[j];
    LevelStats &s = stats[j];
    uint32_t fine_faces = 0, new_vertices = 0;
    for (const CoarseFace &cf : code.faces) {
      ++s.cases[cf.code];
      fine_faces += NumFineFaces(cf.code);
    }
    // A split interior edge is seen from its two faces, a split boundary edge from one: count midpoints.
    std::fill(used.begin(), used.end(), 0);
    for (const CoarseFace &cf : code.faces) {
      for (int i = 0; i < 3; ++i) {
        const VertexIndex m = cf.midpoint[i];
        if (!(SplitMask(cf.code) >> i & 1u) || m.value() >= h.num_vertices) continue;
        new_vertices += used[m.value()] ? 0 : (used[m.value()] = 1);
      }
    }
    s.swaps = static_cast<uint32_t>(code.swaps.size());
    // The cases either as one symbol per coarse face, or as one split flag per coarse edge plus a
    // diagonal flag per 3:1 face; a coder takes the cheaper.
    // A case's rotation depends on the face's corner order, which only the decoder's numbering fixes:
    // the case symbol is estimated as its kind (1:1, 2:1, 3:1, 4:1), plus log2(3) bits of rotation for
    // 2:1 and 3:1, plus the diagonal flag of 3:1.
    uint32_t three_to_one = 0, diagonal_ones = 0;
    for (uint8_t c = 4; c <= 9; ++c) {
      three_to_one += s.cases[c];
      diagonal_ones += Diagonal(c) ? s.cases[c] : 0;
    }
    const uint32_t two_to_one = s.cases[1] + s.cases[2] + s.cases[3];
    double case_bits = (two_to_one + three_to_one) * std::log2(3.0) + BinaryEntropyBits(diagonal_ones, three_to_one);
    for (const uint32_t kind : {s.cases[0], two_to_one, three_to_one, s.cases[10]}) {
      if (kind) case_bits -= kind * std::log2(static_cast<double>(kind) / code.faces.size());
    }
    const double edge_bits =
        BinaryEntropyBits(new_vertices, uint64_t{3} * s.faces / 2) + BinaryEntropyBits(diagonal_ones, three_to_one);
    s.case_bits = std::min(case_bits, edge_bits);
    // Swaps as one flag per fine edge and round (the rounds undone last first).
    std::vector<uint64_t> per_round;
    for (const EdgeSwap &swap : code.swaps) {
      if (swap.round >= per_round.size()) per_round.resize(swap.round + 1, 0);
      ++per_round[swap.round];
    }
    s.swap_bits = 0;
    for (const uint64_t n_round : per_round) s.swap_bits += BinaryEntropyBits(n_round, uint64_t{3} * fine_faces / 2);
    s.swap_rounds = static_cast<uint32_t>(per_round.size());
    const double bits = s.case_bits + s.swap_bits;
    s.code_bits = bits;
    s.code_bits_per_fine_face = fine_faces ? bits / fine_faces : 0;
    s.ratio = s.faces ? static_cast<double>(fine_faces) / s.faces : 0;
    stats[j + 1].faces = fine_faces;
    stats[j + 1].vertices = s.vertices + new_vertices;
  }
  return stats;
}

std::vector<Face> InputFaces(const RebuiltLevel &level) {
  std::vector<Face> faces = level.mesh.Faces();
  for (Face &t : faces) {
    for (VertexIndex &v : t) v = level.input_vertex[v.value()];
  }
  return faces;
}

bool SameOrientedTriangles(std::vector<Face> a, std::vector<Face> b) {
  if (a.size() != b.size()) return false;
  for (auto *list : {&a, &b}) {
    for (Face &t : *list) t = Rotated(t, SmallestFirst(t));
    std::sort(list->begin(), list->end(), Less);
  }
  return a == b;
}

}  // namespace draco_iwavelet
