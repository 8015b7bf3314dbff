#include "draco_iwavelet/hierarchy/level_parts.h"

#include <algorithm>
#include <utility>

namespace draco_iwavelet {
namespace {

using Positions = std::vector<std::array<int32_t, 3>>;
constexpr uint32_t kNone = UINT32_MAX;

// Three times the centroid of face f, in integers.
std::array<int64_t, 3> Centroid(const CornerTable &m, const Positions &positions, uint32_t f) {
  const Face t = m.FaceVertices(FaceIndex(f));
  std::array<int64_t, 3> c;
  for (int i = 0; i < 3; ++i) {
    c[i] = int64_t{positions[t[0].value()][i]} + positions[t[1].value()][i] + positions[t[2].value()][i];
  }
  return c;
}

// A face goes to the second half of a cut when (centroid[axis], face index) is not below (key, face):
// ties by face index, so that the cut does not depend on how a sort orders equal keys.
struct Cut {
  int axis = 0;
  int64_t key = INT64_MAX;
  uint32_t face = kNone;
};

// Gives each face a part in [0, num_parts), num_parts a power of two: recursive bisection along the
// longest extent of the faces in hand, or on odd phases the second longest. The cuts are the medians of
// a fixed sample of the faces (every nf / 16384-th), so the work is one pass over the faces after a sort
// of the sample; parts come out within a few per cent of equal. cuts[] is a complete binary tree in heap
// order whose leaves are the parts, the first half's first.
void BisectByPosition(const CornerTable &m, const Positions &positions, uint32_t num_parts, bool odd_phase,
                      std::vector<uint32_t> *part_of) {
  const uint32_t nf = m.num_faces();
  const uint32_t num_samples = std::min<uint32_t>(nf, 1u << 14);
  struct Sample {
    std::array<int64_t, 3> centroid;
    uint32_t face;
  };
  std::vector<Sample> samples(num_samples);
  for (uint32_t k = 0; k < num_samples; ++k) {
    const uint32_t f = static_cast<uint32_t>(uint64_t{k} * nf / num_samples);
    samples[k] = {Centroid(m, positions, f), f};
  }
  std::vector<Cut> cuts(num_parts - 1);
  // (node, sample range) still to cut, breadth first.
  struct Range {
    uint32_t node, begin, end;
  };
  std::vector<Range> ranges = {{0, 0, num_samples}};
  for (size_t r = 0; r < ranges.size(); ++r) {
    const Range range = ranges[r];
    if (range.node >= num_parts - 1) continue;  // a leaf
    Cut &cut = cuts[range.node];
    const uint32_t half = range.begin + (range.end - range.begin) / 2;
    if (range.end > range.begin) {
      std::array<int64_t, 3> lo = samples[range.begin].centroid, hi = lo;
      for (uint32_t k = range.begin; k < range.end; ++k) {
        for (int i = 0; i < 3; ++i) {
          lo[i] = std::min(lo[i], samples[k].centroid[i]);
          hi[i] = std::max(hi[i], samples[k].centroid[i]);
        }
      }
      std::array<int, 3> axes = {0, 1, 2};
      std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
      cut.axis = axes[odd_phase ? 1 : 0];
      const auto before = [&](const Sample &a, const Sample &b) {
        return a.centroid[cut.axis] != b.centroid[cut.axis] ? a.centroid[cut.axis] < b.centroid[cut.axis]
                                                            : a.face < b.face;
      };
      std::nth_element(samples.begin() + range.begin, samples.begin() + half, samples.begin() + range.end, before);
      if (half < range.end) cut = {cut.axis, samples[half].centroid[cut.axis], samples[half].face};
    }
    ranges.push_back({2 * range.node + 1, range.begin, half});
    ranges.push_back({2 * range.node + 2, half, range.end});
  }
  for (uint32_t f = 0; f < nf; ++f) {
    const std::array<int64_t, 3> c = Centroid(m, positions, f);
    uint32_t node = 0;
    while (node < num_parts - 1) {
      const Cut &cut = cuts[node];
      const bool second = c[cut.axis] != cut.key ? c[cut.axis] > cut.key : f >= cut.face;
      node = 2 * node + (second ? 2 : 1);
    }
    (*part_of)[f] = node - (num_parts - 1);
  }
}

}  // namespace

uint32_t IrregularVertexPercent(const CornerTable &m) {
  std::vector<uint32_t> faces(m.num_vertices(), 0);
  for (uint32_t c = 0; c < m.num_corners(); ++c) ++faces[m.Vertex(CornerIndex(c)).value()];
  uint64_t used = 0, irregular = 0;
  for (uint32_t v = 0; v < m.num_vertices(); ++v) {
    if (faces[v] == 0) continue;
    ++used;
    irregular += faces[v] != (m.IsBoundaryVertex(VertexIndex(v)) ? 3u : 6u);
  }
  return used == 0 ? 0 : static_cast<uint32_t>(irregular * 100 / used);
}

uint32_t NumLevelParts(uint32_t num_faces, uint32_t max_part_faces) {
  if (max_part_faces == 0) return 1;
  uint32_t parts = 1;
  while (parts < (1u << 16) && (uint64_t{num_faces} + parts - 1) / parts > max_part_faces) parts *= 2;
  return parts;
}

LevelPartition::LevelPartition(const CornerTable &m, uint32_t max_part_faces, const Positions *positions,
                               uint32_t phase)
    : level_(m) {
  const uint32_t nf = m.num_faces(), nv = m.num_vertices();
  const uint32_t num_parts = NumLevelParts(nf, max_part_faces);
  part_of_.assign(nf, 0);
  if (num_parts > 1 && positions != nullptr && positions->size() == nv) {
    BisectByPosition(m, *positions, num_parts, phase % 2 == 1, &part_of_);
  } else if (num_parts > 1) {
    // Runs of consecutive faces (a level's face order follows its surface); odd phases shifted by half a
    // part, which makes the first and the last run one part.
    const uint64_t shift = phase % 2 == 1 ? nf / (2 * num_parts) : 0;
    for (uint32_t f = 0; f < nf; ++f) part_of_[f] = static_cast<uint32_t>((f + shift) % nf * num_parts / nf);
  }
  faces_.resize(num_parts);
  vertices_.resize(num_parts);
  frozen_.resize(num_parts);
  local_face_.resize(nf);
  for (uint32_t f = 0; f < nf; ++f) {
    std::vector<FaceIndex> &faces = faces_[part_of_[f]];
    local_face_[f] = static_cast<uint32_t>(faces.size());
    faces.push_back(FaceIndex(f));
  }
  // A vertex is cut when its faces lie in more than one part.
  std::vector<uint32_t> first_part(nv, kNone);
  cut_.assign(nv, 0);
  for (uint32_t c = 0; c < m.num_corners(); ++c) {
    const uint32_t v = m.Vertex(CornerIndex(c)).value(), p = part_of_[c / 3];
    if (first_part[v] == kNone) {
      first_part[v] = p;
    } else if (first_part[v] != p) {
      cut_[v] = 1;
    }
  }
  // Part vertices in level vertex order: one for an uncut vertex, one per piece of fan (the faces of one
  // part between two of another) for a cut one, whose corners say which.
  vertex_in_part_.assign(nv, kNone);
  corner_vertex_.assign(m.num_corners(), kNone);
  std::vector<CornerIndex> fan;
  for (uint32_t v = 0; v < nv; ++v) {
    if (first_part[v] == kNone) continue;
    if (!cut_[v]) {
      vertex_in_part_[v] = static_cast<uint32_t>(vertices_[first_part[v]].size());
      vertices_[first_part[v]].push_back(VertexIndex(v));
      frozen_[first_part[v]].push_back(0);
      continue;
    }
    fan.clear();
    m.ForEachCorner(VertexIndex(v), [&](CornerIndex c) { fan.push_back(c); });
    const auto part_at = [&](size_t k) { return part_of_[FaceOf(fan[k]).value()]; };
    // An interior fan is a cycle: start it where the part changes, so that no piece wraps around.
    size_t start = 0;
    if (!m.IsBoundaryVertex(VertexIndex(v))) {
      while (start < fan.size() && part_at(start) == part_at((start + fan.size() - 1) % fan.size())) ++start;
    }
    uint32_t piece = kNone, piece_part = kNone;
    for (size_t n = 0; n < fan.size(); ++n) {
      const size_t k = (start + n) % fan.size();
      if (piece == kNone || part_at(k) != piece_part) {
        piece_part = part_at(k);
        piece = static_cast<uint32_t>(vertices_[piece_part].size());
        vertices_[piece_part].push_back(VertexIndex(v));
        frozen_[piece_part].push_back(1);
      }
      corner_vertex_[fan[k].value()] = piece;
    }
  }
}

LevelPart LevelPartition::TakePart(uint32_t p) {
  LevelPart part;
  part.face = std::move(faces_[p]);
  part.vertex = std::move(vertices_[p]);
  part.frozen = std::move(frozen_[p]);
  const uint32_t n = static_cast<uint32_t>(part.face.size());
  draco::IndexTypeVector<CornerIndex, VertexIndex> vertices(3 * n);
  draco::IndexTypeVector<CornerIndex, CornerIndex> opposites(3 * n);
  for (uint32_t k = 0; k < n; ++k) {
    for (uint32_t i = 0; i < 3; ++i) {
      const CornerIndex c(3 * part.face[k].value() + i), local(3 * k + i);
      const uint32_t v = level_.Vertex(c).value();
      vertices[local] = VertexIndex(cut_[v] ? corner_vertex_[c.value()] : vertex_in_part_[v]);
      const CornerIndex o = level_.Opposite(c);
      opposites[local] = o == kInvalidCornerIndex || part_of_[FaceOf(o).value()] != p
                             ? kInvalidCornerIndex
                             : CornerIndex(3 * local_face_[FaceOf(o).value()] + o.value() % 3);
    }
  }
  part.mesh = CornerTable::AdoptCornersAndOpposites(static_cast<uint32_t>(part.vertex.size()), &vertices, &opposites);
  return part;
}

}  // namespace draco_iwavelet
