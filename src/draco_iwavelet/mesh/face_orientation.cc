#include "draco_iwavelet/mesh/face_orientation.h"

#include <algorithm>

namespace draco_iwavelet {

uint32_t OrientFaces(uint32_t num_vertices, const std::vector<Face> &faces, std::vector<uint8_t> *reversed) {
  const uint32_t nf = static_cast<uint32_t>(faces.size());
  const auto usable = [&](const Face &t) {
    return t[0].value() < num_vertices && t[1].value() < num_vertices && t[2].value() < num_vertices && t[0] != t[1] &&
           t[1] != t[2] && t[2] != t[0];
  };
  // Half-edge 3 f + k runs from corner k of face f to corner k + 1. Bucketed by its lower end (a counting
  // sort), each bucket sorted by the higher end, so that the half-edges of an edge lie side by side.
  std::vector<uint32_t> start(static_cast<size_t>(num_vertices) + 1, 0);
  for (const Face &t : faces) {
    if (!usable(t)) continue;
    for (int k = 0; k < 3; ++k) ++start[std::min(t[k].value(), t[(k + 1) % 3].value()) + 1];
  }
  for (uint32_t v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  std::vector<uint64_t> bucket(start[num_vertices]);  // (higher end << 32) | half-edge
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t f = 0; f < nf; ++f) {
      const Face &t = faces[f];
      if (!usable(t)) continue;
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = t[k].value(), b = t[(k + 1) % 3].value();
        bucket[fill[std::min(a, b)]++] = uint64_t{std::max(a, b)} << 32 | (3 * f + static_cast<uint32_t>(k));
      }
    }
  }
  // partner[h]: the other half-edge of h's edge when the edge has exactly two, in two faces; else none.
  constexpr uint32_t kNone = UINT32_MAX;
  std::vector<uint32_t> partner(3 * static_cast<size_t>(nf), kNone);
  for (uint32_t v = 0; v < num_vertices; ++v) {
    std::sort(bucket.begin() + start[v], bucket.begin() + start[v + 1]);
    for (uint32_t i = start[v]; i < start[v + 1];) {
      uint32_t j = i + 1;
      while (j < start[v + 1] && bucket[j] >> 32 == bucket[i] >> 32) ++j;
      if (j == i + 2) {
        const uint32_t h0 = static_cast<uint32_t>(bucket[i]), h1 = static_cast<uint32_t>(bucket[i + 1]);
        if (h0 / 3 != h1 / 3) {
          partner[h0] = h1;
          partner[h1] = h0;
        }
      }
      i = j;
    }
  }
  // Across paired edges from the lowest face of each patch: a neighbour running the edge the same way
  // takes the opposite choice. Each patch then keeps the orientation most of its faces have.
  constexpr uint8_t kUnvisited = 2;
  std::vector<uint8_t> &r = *reversed;
  r.assign(nf, kUnvisited);
  std::vector<uint32_t> patch;  // the faces of the current patch in visiting order, also the queue
  patch.reserve(nf);
  uint32_t total = 0;
  for (uint32_t seed = 0; seed < nf; ++seed) {
    if (r[seed] != kUnvisited) continue;
    patch.clear();
    patch.push_back(seed);
    r[seed] = 0;
    uint32_t turned = 0;
    for (size_t q = 0; q < patch.size(); ++q) {
      const uint32_t f = patch[q];
      turned += r[f];
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t h = 3 * f + k, p = partner[h];
        if (p == kNone) continue;
        const uint32_t g = p / 3;
        if (r[g] != kUnvisited) continue;
        const Face &s = faces[f], &t = faces[g];
        // The same direction when both half-edges start at the same vertex.
        const bool same = s[k] == t[p % 3];
        r[g] = static_cast<uint8_t>(r[f] ^ (same ? 1 : 0));
        patch.push_back(g);
      }
    }
    if (2 * uint64_t{turned} > patch.size()) {
      for (const uint32_t f : patch) r[f] ^= 1;
      turned = static_cast<uint32_t>(patch.size()) - turned;
    }
    total += turned;
  }
  return total;
}

}  // namespace draco_iwavelet
