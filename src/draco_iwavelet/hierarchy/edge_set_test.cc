#include "draco_iwavelet/hierarchy/edge_set.h"

#include <random>
#include <set>
#include <utility>

#include "gtest/gtest.h"

namespace draco_iwavelet {
namespace {

using Edge = std::pair<uint32_t, uint32_t>;
Edge Undirected(uint32_t a, uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

// The set against std::set under a random mix of inserts, erases (tombstones) and lookups, with the
// table growing from its smallest size; both directions of an edge name it.
TEST(EdgeSetTest, AgreesWithAnOrderedSetUnderInsertsErasesAndGrowth) {
  for (const uint32_t num_vertices : {8u, 1000u, 100000u}) {
    SCOPED_TRACE(num_vertices);
    std::mt19937 rng(num_vertices);
    std::uniform_int_distribution<uint32_t> vertex(0, num_vertices - 1);
    EdgeSet set(1);
    std::set<Edge> reference;
    for (int step = 0; step < 200000; ++step) {
      const uint32_t a = vertex(rng), b = vertex(rng);
      if (a == b) continue;
      const VertexIndex va(a), vb(b);
      switch (rng() % 3) {
        case 0:
          set.Insert(va, vb);
          reference.insert(Undirected(a, b));
          break;
        case 1:
          set.Erase(vb, va);
          reference.erase(Undirected(a, b));
          break;
        default:
          ASSERT_EQ(set.Contains(va, vb), reference.count(Undirected(a, b)) == 1) << a << "-" << b;
          ASSERT_EQ(set.Contains(vb, va), reference.count(Undirected(a, b)) == 1) << b << "-" << a;
      }
    }
    for (const Edge &e : reference) EXPECT_TRUE(set.Contains(VertexIndex(e.first), VertexIndex(e.second)));
  }
}

// Edges that all start at the slots of one vertex (a fan about vertex 0, and about the vertex whose
// slots wrap to the table's end) probe on into other slots: still found, still erasable, and the
// neighbours' own edges too; so are the edges of a hub of 50,000.
TEST(EdgeSetTest, CrowdedSlotsAndWrapAroundKeepEveryEdge) {
  const uint32_t n = 64;
  EdgeSet set;
  set.Reset(16, n);  // 2 slots a vertex: 128 slots
  for (uint32_t b = 1; b < n; ++b) set.Insert(VertexIndex(0), VertexIndex(b));
  for (uint32_t b = 0; b < n - 1; ++b) set.Insert(VertexIndex(n - 1), VertexIndex(n + b));  // wraps
  set.Insert(VertexIndex(1), VertexIndex(2));
  for (uint32_t b = 1; b < n; ++b) EXPECT_TRUE(set.Contains(VertexIndex(b), VertexIndex(0))) << b;
  for (uint32_t b = 0; b < n - 1; ++b) EXPECT_TRUE(set.Contains(VertexIndex(n + b), VertexIndex(n - 1))) << b;
  EXPECT_TRUE(set.Contains(VertexIndex(2), VertexIndex(1)));
  EXPECT_FALSE(set.Contains(VertexIndex(2), VertexIndex(3)));
  for (uint32_t b = 1; b < n; b += 2) set.Erase(VertexIndex(0), VertexIndex(b));
  for (uint32_t b = 1; b < n; ++b) EXPECT_EQ(set.Contains(VertexIndex(0), VertexIndex(b)), b % 2 == 0) << b;
  EXPECT_TRUE(set.Contains(VertexIndex(1), VertexIndex(2)));
  set.Reset(16, n);
  EXPECT_FALSE(set.Contains(VertexIndex(0), VertexIndex(2)));
  // A hub: 50,000 edges at one vertex (the apex of a large fan), growing the table as they come.
  const uint32_t k = 50000;
  for (uint32_t b = 1; b <= k; ++b) set.Insert(VertexIndex(b), VertexIndex(0));
  uint32_t found = 0;
  for (uint32_t b = 1; b <= 2 * k; ++b) found += set.Contains(VertexIndex(0), VertexIndex(b)) ? 1 : 0;
  EXPECT_EQ(found, k);
}

}  // namespace
}  // namespace draco_iwavelet
