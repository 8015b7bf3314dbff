#include "draco_iwavelet/mesh/face_orientation.h"

#include <algorithm>
#include <map>
#include <random>
#include <utility>

#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

// The faces with those marked turned round.
std::vector<Face> Applied(const std::vector<Face> &faces, const std::vector<uint8_t> &reversed) {
  std::vector<Face> out = faces;
  for (size_t f = 0; f < out.size(); ++f) {
    if (reversed[f]) out[f] = Reversed(out[f]);
  }
  return out;
}

// Edges with exactly two faces that run them the same way (an oriented surface has none).
int DisagreeingEdges(const std::vector<Face> &faces) {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<bool>> edges;  // (low, high) -> forward per face
  for (const Face &t : faces) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k].value(), b = t[(k + 1) % 3].value();
      edges[{std::min(a, b), std::max(a, b)}].push_back(a < b);
    }
  }
  int n = 0;
  for (const auto &e : edges) n += e.second.size() == 2 && e.second[0] == e.second[1];
  return n;
}

// A random `count` of the faces turned round (seeded).
std::vector<Face> Scrambled(const std::vector<Face> &faces, size_t count, uint32_t seed) {
  std::vector<uint8_t> turn(faces.size(), 0);
  std::fill(turn.begin(), turn.begin() + static_cast<std::ptrdiff_t>(count), 1);
  std::shuffle(turn.begin(), turn.end(), std::mt19937(seed));
  return Applied(faces, turn);
}

TEST(FaceOrientationTest, AnOrientedMeshTurnsNoFace) {
  const IndexedMesh sphere = testdata::SubdivideUniformly(testdata::Icosahedron(), 3, true);
  std::vector<uint8_t> reversed;
  EXPECT_EQ(OrientFaces(static_cast<uint32_t>(sphere.positions.size()), sphere.faces, &reversed), 0u);
  EXPECT_EQ(reversed, std::vector<uint8_t>(sphere.faces.size(), 0));
}

// A closed surface with k of its F faces turned round at random: the fewer of k and F - k are turned
// back, exactly those (or their complement), and then every edge agrees.
TEST(FaceOrientationTest, RandomlyTurnedFacesAreTurnedBack) {
  const IndexedMesh genus = testdata::GenusSurface(3, 24);
  const uint32_t n = static_cast<uint32_t>(genus.positions.size());
  const size_t nf = genus.faces.size();
  for (const size_t k : {size_t{1}, nf / 10, nf / 2 - 1, nf - 3}) {
    SCOPED_TRACE(std::to_string(k) + " of " + std::to_string(nf) + " faces turned");
    const std::vector<Face> scrambled = Scrambled(genus.faces, k, static_cast<uint32_t>(k));
    ASSERT_GT(DisagreeingEdges(scrambled), 0);
    std::vector<uint8_t> reversed;
    EXPECT_EQ(OrientFaces(n, scrambled, &reversed), std::min(k, nf - k));
    const std::vector<Face> oriented = Applied(scrambled, reversed);
    EXPECT_EQ(DisagreeingEdges(oriented), 0);
    // The majority's orientation: the input's own where fewer than half were turned.
    EXPECT_EQ(oriented == genus.faces, k < nf / 2);
  }
}

// Each connected patch keeps its own majority; an edge of three faces (non-manifold) pairs none of them.
TEST(FaceOrientationTest, EachPatchKeepsItsMajorityAndNonManifoldEdgesPairNothing) {
  std::vector<Face> faces;
  const auto fan = [&](uint32_t centre, uint32_t first, int count, const std::vector<int> &turned) {
    for (int i = 0; i < count; ++i) {
      const Face t = {VertexIndex(centre), VertexIndex(first + i), VertexIndex(first + i + 1)};
      const bool turn = std::find(turned.begin(), turned.end(), i) != turned.end();
      faces.push_back(turn ? Reversed(t) : t);
    }
  };
  fan(0, 1, 5, {2});          // faces 0-4: one of five turned
  fan(10, 11, 4, {1, 2, 3});  // faces 5-8: three of four turned, so its first face is the odd one
  // Two more faces on the first fan's edge 0-1: three faces there, each a patch of its own.
  faces.push_back({VertexIndex(1), VertexIndex(0), VertexIndex(20)});
  faces.push_back({VertexIndex(0), VertexIndex(1), VertexIndex(21)});
  std::vector<uint8_t> reversed;
  EXPECT_EQ(OrientFaces(22, faces, &reversed), 2u);
  EXPECT_EQ(reversed, (std::vector<uint8_t>{0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(DisagreeingEdges(Applied(faces, reversed)), 0);
}

// A Moebius strip cannot be oriented: one edge keeps its disagreement, and nothing breaks.
TEST(FaceOrientationTest, AMoebiusStripKeepsOneDisagreement) {
  const uint32_t n = 12;  // quads of the strip, each two triangles; vertices 2 i (bottom), 2 i + 1 (top)
  std::vector<Face> faces;
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * (i + 1), d = 2 * (i + 1) + 1;
    if (i + 1 == n) c = 1, d = 0;  // the half twist
    faces.push_back({VertexIndex(a), VertexIndex(c), VertexIndex(b)});
    faces.push_back({VertexIndex(b), VertexIndex(c), VertexIndex(d)});
  }
  std::vector<uint8_t> reversed;
  const uint32_t turned = OrientFaces(2 * n, faces, &reversed);
  EXPECT_LE(turned, n);
  EXPECT_EQ(DisagreeingEdges(Applied(faces, reversed)), 1);
}

// Faces repeating a vertex, or naming a vertex out of range, are left alone and pair with nothing.
TEST(FaceOrientationTest, DegenerateFacesAreLeftAlone) {
  std::vector<Face> faces = {{VertexIndex(0), VertexIndex(1), VertexIndex(2)},
                             {VertexIndex(1), VertexIndex(2), VertexIndex(3)},  // runs 1-2 as face 0 does
                             {VertexIndex(0), VertexIndex(0), VertexIndex(1)},
                             {VertexIndex(1), VertexIndex(2), VertexIndex(99)}};
  std::vector<uint8_t> reversed;
  EXPECT_EQ(OrientFaces(4, faces, &reversed), 1u);
  EXPECT_EQ(reversed[0] + reversed[1], 1);
  EXPECT_EQ(reversed[2], 0);
  EXPECT_EQ(reversed[3], 0);
  std::vector<uint8_t> none;
  EXPECT_EQ(OrientFaces(0, {}, &none), 0u);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace draco_iwavelet
