// A flat open-addressing set of undirected edges (vertex pairs), for the hot paths of inverse
// subdivision: one allocation up front, no allocation per insert.
#ifndef DRACO_IWAVELET_HIERARCHY_EDGE_SET_H_
#define DRACO_IWAVELET_HIERARCHY_EDGE_SET_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

class EdgeSet {
 public:
  // Room for about `expected` edges before the table grows.
  explicit EdgeSet(size_t expected = 16) { Reset(expected); }

  // Empties the set, with room for about `expected` edges and, where `num_vertices` is given, two slots
  // for each vertex (see Hash).
  void Reset(size_t expected, size_t num_vertices = 0) {
    size_t capacity = 16;
    while (capacity < 2 * expected || capacity < 2 * num_vertices) capacity *= 2;
    slots_.assign(capacity, kEmpty);
    used_ = 0;
  }
  bool Contains(VertexIndex a, VertexIndex b) const {
    const uint64_t key = Key(a, b);
    const size_t step = Step(key);
    for (size_t i = Hash(key);; i = (i + step) & (slots_.size() - 1)) {
      if (slots_[i] == key) return true;
      if (slots_[i] == kEmpty) return false;
    }
  }
  void Insert(VertexIndex a, VertexIndex b) {
    if (2 * (used_ + 1) > slots_.size()) Grow();
    const uint64_t key = Key(a, b);
    const size_t step = Step(key);
    size_t tomb = SIZE_MAX;
    for (size_t i = Hash(key);; i = (i + step) & (slots_.size() - 1)) {
      if (slots_[i] == key) return;
      if (slots_[i] == kTomb && tomb == SIZE_MAX) tomb = i;
      if (slots_[i] == kEmpty) {
        if (tomb != SIZE_MAX) {
          slots_[tomb] = key;
        } else {
          slots_[i] = key;
          ++used_;
        }
        return;
      }
    }
  }
  void Erase(VertexIndex a, VertexIndex b) {
    const uint64_t key = Key(a, b);
    const size_t step = Step(key);
    for (size_t i = Hash(key);; i = (i + step) & (slots_.size() - 1)) {
      if (slots_[i] == key) {
        slots_[i] = kTomb;
        return;
      }
      if (slots_[i] == kEmpty) return;
    }
  }

 private:
  static constexpr uint64_t kEmpty = UINT64_MAX;
  static constexpr uint64_t kTomb = UINT64_MAX - 1;
  static uint64_t Key(VertexIndex a, VertexIndex b) {
    if (b < a) std::swap(a, b);
    return uint64_t{a.value()} << 32 | b.value();
  }
  // The first probe for an edge at the smaller vertex a is slot 2 a or 2 a + 1, in vertex order: the
  // builder visits the mesh in index order and nearby vertices mostly have nearby indices, so on large
  // meshes the lookups about the part it works on stay in a few cached lines (with the slots spread at
  // random, most lookups of dragon_vrip's first levels missed the cache). The sets hold far fewer edges
  // than slots, so most lookups end there. Later probes step by an odd stride drawn from the whole edge
  // (every slot is reached): the edges of a vertex with many, which all start at its two slots, then
  // scatter instead of piling up into one run that every lookup would have to walk.
  size_t Hash(uint64_t key) const {
    const uint64_t a = key >> 32, b = key & 0xffffffffu;
    return static_cast<size_t>(a << 1 | (b & 1)) & (slots_.size() - 1);
  }
  static size_t Step(uint64_t key) { return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 33) | 1; }
  void Grow() {
    std::vector<uint64_t> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, kEmpty);
    used_ = 0;
    for (const uint64_t key : old) {
      if (key == kEmpty || key == kTomb) continue;
      Insert(VertexIndex(static_cast<uint32_t>(key >> 32)), VertexIndex(static_cast<uint32_t>(key)));
    }
  }

  std::vector<uint64_t> slots_;
  size_t used_ = 0;  // slots ever filled (keys and tombstones)
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_HIERARCHY_EDGE_SET_H_
