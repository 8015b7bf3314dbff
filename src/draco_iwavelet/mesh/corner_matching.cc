#include "draco_iwavelet/mesh/corner_matching.h"

#include <algorithm>
#include <array>
#include <string>

namespace draco_iwavelet {
namespace {

// A triangle rotated so that its least vertex comes first, with the rotation that did it.
struct Key {
  std::array<uint32_t, 3> v;
  uint32_t face;
  uint8_t rotation;  // the corner of the face that holds v[0]
};

Key MakeKey(const Face &t, uint32_t face) {
  int r = 0;
  if (t[1].value() < t[r].value()) r = 1;
  if (t[2].value() < t[r].value()) r = 2;
  return {{t[r].value(), t[(r + 1) % 3].value(), t[(r + 2) % 3].value()}, face, static_cast<uint8_t>(r)};
}

}  // namespace

draco::StatusOr<std::vector<uint32_t>> MatchCorners(const std::vector<Face> &from, const std::vector<Face> &to) {
  std::vector<Key> keys(to.size());
  for (uint32_t f = 0; f < to.size(); ++f) keys[f] = MakeKey(to[f], f);
  std::sort(keys.begin(), keys.end(),
            [](const Key &a, const Key &b) { return a.v != b.v ? a.v < b.v : a.face < b.face; });
  std::vector<uint8_t> used(keys.size(), 0);
  std::vector<uint32_t> corners(3 * from.size());
  for (uint32_t f = 0; f < from.size(); ++f) {
    const Key k = MakeKey(from[f], f);
    auto it = std::lower_bound(keys.begin(), keys.end(), k.v,
                               [](const Key &a, const std::array<uint32_t, 3> &v) { return a.v < v; });
    while (it != keys.end() && it->v == k.v && used[it - keys.begin()]) ++it;
    if (it == keys.end() || it->v != k.v) {
      return draco::Status(draco::Status::DRACO_ERROR, "face " + std::to_string(f) + " has no equal to match");
    }
    used[it - keys.begin()] = 1;
    // Corner (k.rotation + i) of `from` face f and corner (it->rotation + i) of `to` face it->face hold v[i].
    for (int i = 0; i < 3; ++i) {
      corners[3 * f + (k.rotation + i) % 3] = 3 * it->face + (it->rotation + i) % 3;
    }
  }
  return corners;
}

}  // namespace draco_iwavelet
