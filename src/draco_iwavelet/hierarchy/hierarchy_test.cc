#include "draco_iwavelet/hierarchy/hierarchy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>

#include "draco_iwavelet/codec/encoder.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "gtest/gtest.h"
#include "testdata/corpus.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

CornerTable Table(const IndexedMesh &m) {
  auto table = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces);
  if (!table.ok()) {
    ADD_FAILURE() << "the test mesh is no manifold table: " << table.status().error_msg_string();
    return CornerTable();
  }
  return std::move(table).value();
}

// Fewest faces of a closed surface of genus g: 2 (v + 2g - 2) with v = ceil((7 + sqrt(1 + 48 g)) / 2).
uint32_t FewestFaces(int genus) {
  const int v = static_cast<int>(std::ceil((7 + std::sqrt(1.0 + 48.0 * genus)) / 2));
  return static_cast<uint32_t>(2 * (v + 2 * genus - 2));
}

// V - E + F over the vertices with faces, E = (3 F + boundary edges) / 2.
int EulerCharacteristic(const CornerTable &m) {
  int used = 0, boundary_edges = 0;
  for (uint32_t v = 0; v < m.num_vertices(); ++v) used += !m.IsIsolated(VertexIndex(v));
  for (uint32_t c = 0; c < m.num_corners(); ++c) boundary_edges += m.Opposite(CornerIndex(c)) == kInvalidCornerIndex;
  const int faces = static_cast<int>(m.num_faces());
  return used - (3 * faces + boundary_edges) / 2 + faces;
}

// The number of boundary loops (every boundary vertex of a manifold table has one outgoing boundary edge).
int BoundaryLoops(const CornerTable &m) {
  std::vector<uint32_t> next(m.num_vertices(), UINT32_MAX);
  for (uint32_t c = 0; c < m.num_corners(); ++c) {
    const CornerIndex ci(c);
    if (m.Opposite(ci) == kInvalidCornerIndex) next[m.Vertex(Next(ci)).value()] = m.Vertex(Previous(ci)).value();
  }
  int loops = 0;
  for (uint32_t v = 0; v < m.num_vertices(); ++v) {
    if (next[v] == UINT32_MAX) continue;
    ++loops;
    for (uint32_t w = v; next[w] != UINT32_MAX;) {
      const uint32_t n = next[w];
      next[w] = UINT32_MAX;
      w = n;
    }
  }
  return loops;
}

// Rebuilds every level from the base; checks each is a valid mesh of the input's Euler characteristic
// and boundary loops, and the finest equals the input, oriented triangle for oriented triangle.
void ExpectExactRebuild(const Hierarchy &h, const CornerTable &input) {
  const int euler = EulerCharacteristic(input), loops = BoundaryLoops(input);
  bool exact = false;
  int visited = 0;
  const draco::Status s = RebuildLevels(h, [&](const RebuiltLevel &level) {
    ++visited;
    ASSERT_TRUE(level.mesh.Validate().ok())
        << "level " << level.level << ": " << level.mesh.Validate().error_msg_string();
    EXPECT_EQ(EulerCharacteristic(level.mesh), euler) << "level " << level.level;
    EXPECT_EQ(BoundaryLoops(level.mesh), loops) << "level " << level.level;
    if (level.level != static_cast<int>(h.levels.size())) return;
    exact = SameOrientedTriangles(InputFaces(level), input.Faces());
  });
  ASSERT_TRUE(s.ok()) << s.error_msg_string();
  EXPECT_EQ(visited, static_cast<int>(h.levels.size()) + 1);
  EXPECT_TRUE(exact) << "the finest rebuilt level differs from the input";
}

TEST(HierarchyTest, IcosphereCollapsesToTheIcosahedronInFiveLevels) {
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 5, true);
  const CornerTable input = Table(m);
  HierarchyOptions options;
  options.max_levels = 5;
  const Hierarchy h = BuildHierarchy(input, options);
  ASSERT_EQ(h.levels.size(), 5u);
  ASSERT_EQ(h.base_faces.size(), 20u);
  const CornerTable base = CornerTable::Create(input.num_vertices(), h.base_faces).value();
  uint32_t base_vertices = 0;
  for (uint32_t v = 0; v < base.num_vertices(); ++v) {
    if (base.IsIsolated(VertexIndex(v))) continue;
    ++base_vertices;
    EXPECT_EQ(base.Valence(VertexIndex(v)), 5);
  }
  EXPECT_EQ(base_vertices, 12u);
  const std::vector<LevelStats> stats = ComputeLevelStats(h);
  for (int j = 0; j < 5; ++j) {
    EXPECT_EQ(stats[j].faces, 20u << (2 * j));
    EXPECT_EQ(stats[j].cases[10], stats[j].faces) << "level " << j << " is not all 4:1";
    EXPECT_DOUBLE_EQ(stats[j].ratio, 4.0);
    EXPECT_EQ(stats[j].swaps, 0u);
  }
  ExpectExactRebuild(h, input);
  // Without a level limit the same five 4:1 levels sit on top of whatever the icosahedron becomes.
  const Hierarchy deep = BuildHierarchy(input, HierarchyOptions());
  ASSERT_GE(deep.levels.size(), 5u);
  for (size_t j = deep.levels.size() - 5; j < deep.levels.size(); ++j) {
    for (const CoarseFace &cf : deep.levels[j].faces) ASSERT_EQ(cf.code, 10);
  }
  ExpectExactRebuild(deep, input);
}

TEST(HierarchyTest, RegularTorus) {
  const CornerTable input = Table(testdata::Torus(48, 24, 1.0f, 0.35f));
  const Hierarchy h = BuildHierarchy(input, HierarchyOptions());
  ASSERT_GE(h.levels.size(), 3u);
  const std::vector<LevelStats> stats = ComputeLevelStats(h);
  for (size_t j = h.levels.size() - 3; j < h.levels.size(); ++j) EXPECT_DOUBLE_EQ(stats[j].ratio, 4.0);
  ExpectExactRebuild(h, input);
}

TEST(HierarchyTest, IrregularGenusThreeSurface) {
  const CornerTable input = Table(testdata::GenusSurface(3, 56));
  const Hierarchy h = BuildHierarchy(input, HierarchyOptions());
  ExpectExactRebuild(h, input);
  EXPECT_LE(h.base_faces.size(), std::max<size_t>(input.num_faces() / 100, 2 * FewestFaces(3)));
}

TEST(HierarchyTest, IrregularMarchingTetrahedraBlob) {
  const CornerTable input = Table(testdata::Blob(40));
  const Hierarchy h = BuildHierarchy(input, HierarchyOptions());
  ExpectExactRebuild(h, input);
  EXPECT_LE(h.base_faces.size(), std::max<size_t>(input.num_faces() / 100, 2 * FewestFaces(0)));
}

TEST(HierarchyTest, OpenIcosphereCollapsesThroughItsBoundary) {
  // The icosahedron without a face, 1:4 subdivided four times: four 4:1 levels, boundary edges split,
  // back to the 19 faces it came from.
  const CornerTable input = Table(testdata::IcosphereWithHole(4));
  HierarchyOptions options;
  options.max_levels = 4;
  const Hierarchy h = BuildHierarchy(input, options);
  ASSERT_EQ(h.levels.size(), 4u);
  EXPECT_EQ(h.base_faces.size(), 19u);
  const std::vector<LevelStats> stats = ComputeLevelStats(h);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(stats[j].cases[10], stats[j].faces) << "level " << j << " is not all 4:1";
  }
  EXPECT_EQ(stats[4].vertices, input.num_vertices());  // split boundary edges counted once
  ExpectExactRebuild(h, input);
  const Hierarchy deep = BuildHierarchy(input, HierarchyOptions());
  EXPECT_LE(deep.base_faces.size(), 19u);
  ExpectExactRebuild(deep, input);
}

TEST(HierarchyTest, IrregularOpenSurfaces) {
  // A grid and an open sphere, each subdivided three times by random codes that split boundary edges
  // too: coarsened to about where they came from.
  for (const IndexedMesh &coarse : {testdata::Grid(4), testdata::IcosphereWithHole(1)}) {
    const IndexedMesh m = testdata::SubdivideRandomly(coarse, 3, 0.7, 0.7, 99);
    const CornerTable input = Table(m);
    const Hierarchy h = BuildHierarchy(input, HierarchyOptions());
    ExpectExactRebuild(h, input);
    EXPECT_LE(h.base_faces.size(), 2 * coarse.faces.size()) << input.num_faces() << " input faces";
  }
}

TEST(HierarchyTest, NoSwapsStillExact) {
  const CornerTable input = Table(testdata::Blob(24));
  HierarchyOptions options;
  options.level.allow_swaps = false;
  const Hierarchy h = BuildHierarchy(input, options);
  for (const LevelCode &level : h.levels) EXPECT_TRUE(level.swaps.empty());
  ExpectExactRebuild(h, input);
}

TEST(HierarchyTest, EncoderStopKeepsTheLevelsThatRemoveAFifth) {
  // The encoder's options stop at the first level that would remove less than a fifth of its faces;
  // without retries, the deepest default's fraction builds on through it. Both make the same finest levels.
  HierarchyOptions deeper;
  deeper.stall_retries = 0;
  int shorter = 0;
  for (const IndexedMesh &m :
       {testdata::GenusSurface(3, 56), testdata::Blob(40), testdata::Torus(48, 24, 1.0f, 0.35f)}) {
    const CornerTable input = Table(m);
    const Hierarchy codec = BuildHierarchy(input, CodecHierarchyOptions());
    const Hierarchy deep = BuildHierarchy(input, deeper);
    ExpectExactRebuild(codec, input);
    const std::vector<LevelStats> kept = ComputeLevelStats(codec), all = ComputeLevelStats(deep);
    ASSERT_LE(codec.levels.size(), deep.levels.size());
    const size_t levels = codec.levels.size(), skipped = deep.levels.size() - levels;
    SCOPED_TRACE(std::to_string(input.num_faces()) + " faces: " + std::to_string(levels) + " levels, base " +
                 std::to_string(codec.base_faces.size()) + " (deeper: " + std::to_string(deep.levels.size()) +
                 " levels, base " + std::to_string(deep.base_faces.size()) + ")");
    for (size_t j = 0; j < levels; ++j) {
      EXPECT_LE(5 * uint64_t{kept[j].faces}, 4 * uint64_t{kept[j + 1].faces}) << "level " << j;
      EXPECT_EQ(kept[j].faces, all[skipped + j].faces) << "level " << j;
      EXPECT_EQ(kept[j].swaps, all[skipped + j].swaps) << "level " << j;
    }
    if (skipped == 0) continue;
    ++shorter;
    // The level the encoder refused removes less than a fifth.
    EXPECT_GT(5 * uint64_t{all[skipped - 1].faces}, 4 * uint64_t{all[skipped].faces});
  }
  EXPECT_GT(shorter, 0);
}

TEST(HierarchyTest, FarSplitPercentDoesNotDependOnTheThreads) {
  // A level of CornerTable::kParallelFaces coarse faces or more is counted in ranges on several threads.
  const IndexedMesh mesh = testdata::GyroidBall(110, 2.0f);
  const CornerTable input = Table(mesh);
  // Positions in units of 1/1000, every coordinate moved by -8 to +7 units (a linear congruential
  // generator): some splits then lie far from their edges (checked below: the share is not 0).
  std::vector<IntPosition> guide(mesh.positions.size());
  uint32_t state = 12345;
  for (size_t v = 0; v < guide.size(); ++v) {
    for (int i = 0; i < 3; ++i) {
      state = state * 1664525u + 1013904223u;
      const int32_t jitter = static_cast<int32_t>(state >> 28) - 8;
      guide[v][i] = static_cast<int32_t>(std::lround(mesh.positions[v][i] * 1000.0f)) + jitter;
    }
  }
  const Hierarchy h = BuildHierarchy(input, HierarchyOptions(), &guide);
  ASSERT_FALSE(h.levels.empty());
  ASSERT_GE(h.levels.back().faces.size(), CornerTable::kParallelFaces);
  const uint32_t one = FarSplitPercent(h, guide);
  EXPECT_GT(one, 0u);
  for (const int threads : {2, 3, 8}) EXPECT_EQ(FarSplitPercent(h, guide, threads), one) << threads << " threads";
}

TEST(HierarchyTest, CorruptHierarchiesFailCleanly) {
  const CornerTable input = Table(testdata::GenusSurface(3, 40));
  const Hierarchy good = BuildHierarchy(input, HierarchyOptions());
  ASSERT_GE(good.levels.size(), 2u);
  auto fails = [](const Hierarchy &h) { return !RebuildLevels(h, [](const RebuiltLevel &) {}).ok(); };
  Hierarchy h = good;
  h.levels[0].faces.pop_back();
  EXPECT_TRUE(fails(h));
  h = good;
  {
    // A 1:1 face made 4:1 splits edges its neighbours do not split.
    auto &faces = h.levels.back().faces;
    auto it = std::find_if(faces.begin(), faces.end(), [](const CoarseFace &cf) { return cf.code == 0; });
    ASSERT_NE(it, faces.end());
    it->code = 10;
    EXPECT_TRUE(fails(h));
  }
  h = good;
  h.base_faces[0][0] = VertexIndex(input.num_vertices() + 5);
  EXPECT_TRUE(fails(h));
  h = good;
  size_t j = 0;
  while (j < h.levels.size() && h.levels[j].swaps.empty()) ++j;
  ASSERT_LT(j, h.levels.size());
  h.levels[j].swaps[0].edge = {h.base_faces[0][0], h.base_faces[0][0]};
  EXPECT_TRUE(fails(h));
}

using testdata::CorpusDir;

// Every mesh of the corpus manifest either gets an exact hierarchy or is refused with a message that
// names the problem (what cannot be refused yet: inconsistent orientation, non-manifold edges, faces
// with a repeated vertex); none crashes.
TEST(CorpusTest, EveryMeshIsExactOrRefusedWithAReason) {
  std::ifstream manifest(CorpusDir() + "/manifest.tsv");
  if (!manifest.good()) GTEST_SKIP() << "no corpus manifest";
  std::string line;
  std::getline(manifest, line);  // header
  int exact = 0, refused = 0;
  while (std::getline(manifest, line)) {
    const size_t a = line.find('\t'), b = line.find('\t', a + 1);
    const std::string file = line.substr(a + 1, b - a - 1);
    SCOPED_TRACE(file);
    auto read = ReadIndexedMesh(CorpusDir() + "/" + file);
    ASSERT_TRUE(read.ok()) << read.status().error_msg_string();
    std::vector<VertexIndex> split;
    auto table = CornerTable::Create(static_cast<uint32_t>(read.value().positions.size()), read.value().faces, &split);
    if (!table.ok()) {
      const std::string why = table.status().error_msg_string();
      EXPECT_TRUE(why.find("repeats a vertex") != std::string::npos || why.find("same direction") != std::string::npos)
          << why;
      ++refused;
      continue;
    }
    const Hierarchy h = BuildHierarchy(table.value(), HierarchyOptions());
    ExpectExactRebuild(h, table.value());
    ++exact;
  }
  EXPECT_GT(exact, 0);
  std::printf("corpus: %d exact, %d refused\n", exact, refused);
}

// Every closed single-component mesh of ../shared/corpus, when it is there.
class CorpusHierarchyTest : public ::testing::TestWithParam<const char *> {};

TEST_P(CorpusHierarchyTest, FinestLevelRebuiltFromTheBaseEqualsTheInput) {
  const std::string path = CorpusDir() + "/" + GetParam() + ".ply";
  if (!std::ifstream(path).good()) GTEST_SKIP() << path << " not found";
  auto read = ReadIndexedMesh(path);
  ASSERT_TRUE(read.ok()) << read.status().error_msg_string();
  std::vector<VertexIndex> split;
  auto table = CornerTable::Create(static_cast<uint32_t>(read.value().positions.size()), read.value().faces, &split);
  ASSERT_TRUE(table.ok()) << table.status().error_msg_string();
  const Hierarchy h = BuildHierarchy(table.value(), HierarchyOptions());
  EXPECT_GE(h.levels.size(), 3u);
  EXPECT_LT(h.base_faces.size(), table.value().num_faces() / 4);
  ExpectExactRebuild(h, table.value());
}

INSTANTIATE_TEST_SUITE_P(ClosedSingleComponent, CorpusHierarchyTest,
                         ::testing::ValuesIn(testdata::kClosedCorpusMeshes));

}  // namespace
}  // namespace draco_iwavelet
