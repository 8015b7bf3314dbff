#include "draco_iwavelet/hierarchy/inverse_subdivision.h"

#include <cmath>
#include <random>

#include "draco_iwavelet/hierarchy/forward_subdivision.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/hierarchy/level_parts.h"
#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

// The icosahedron with face 0 subdivided by `code`; each neighbour across a split edge becomes 2:1.
CornerTable IcosahedronWithCase(uint8_t code) {
  const IndexedMesh ico = testdata::Icosahedron();
  const CornerTable coarse = CornerTable::Create(12, ico.faces).value();
  std::vector<uint8_t> codes(20, 0);
  codes[0] = code;
  for (int i = 0; i < 3; ++i) {
    if (!(SplitMask(code) >> i & 1)) continue;
    const CornerIndex o = coarse.Opposite(CornerIndex((i + 2) % 3));
    codes[o.value() / 3] = static_cast<uint8_t>(1 + (o.value() % 3 + 1) % 3);
  }
  return Subdivide(coarse, codes).value().mesh;
}

// Builds one level, checks it rebuilds `fine` exactly, and returns it.
Hierarchy OneLevel(const CornerTable &fine, bool allow_swaps) {
  HierarchyOptions options;
  options.max_levels = 1;
  options.level.allow_swaps = allow_swaps;
  Hierarchy h = BuildHierarchy(fine, options);
  bool exact = false;
  const draco::Status s = RebuildLevels(h, [&](const RebuiltLevel &level) {
    EXPECT_TRUE(level.mesh.Validate().ok()) << level.mesh.Validate().error_msg_string();
    if (level.level != static_cast<int>(h.levels.size())) return;
    exact = SameOrientedTriangles(InputFaces(level), fine.Faces());
  });
  EXPECT_TRUE(s.ok()) << s.error_msg_string();
  EXPECT_TRUE(exact);
  return h;
}

TEST(InverseSubdivisionTest, EveryCaseOnTheIcosahedronIsInverted) {
  for (uint8_t code = 1; code < kNumSubdivisionCases; ++code) {
    SCOPED_TRACE("case " + std::to_string(code));
    const CornerTable fine = IcosahedronWithCase(code);
    const Hierarchy h = OneLevel(fine, /*allow_swaps=*/false);
    ASSERT_EQ(h.levels.size(), 1u);
    // At least as coarse as the icosahedron it came from, and every fine face in exactly one patch.
    EXPECT_LE(h.levels[0].faces.size(), 20u);
    uint32_t fine_faces = 0;
    for (const CoarseFace &cf : h.levels[0].faces) fine_faces += NumFineFaces(cf.code);
    EXPECT_EQ(fine_faces, fine.num_faces());
  }
}

TEST(InverseSubdivisionTest, RandomIrregularSubdivisionsAreInvertedWithEveryMerge) {
  // Random consistent subdivisions of a subdivided icosahedron: random split edges, random diagonals.
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);
  const CornerTable coarse = CornerTable::Create(42, m.faces).value();
  std::array<int, 5> merges{};
  for (uint32_t trial = 0; trial < 40; ++trial) {
    const std::vector<uint8_t> codes = testdata::RandomSubdivisionCodes(coarse, 2.0 / 3.0, 12345 + trial);
    auto sub = Subdivide(coarse, codes);
    ASSERT_TRUE(sub.ok()) << sub.status().error_msg_string();
    const Hierarchy h = OneLevel(sub.value().mesh, true);
    ASSERT_EQ(h.levels.size(), 1u);
    // The known answer has 80 faces (r near 3); the greedy must reach r >= 1.6.
    const uint32_t fine_faces = sub.value().mesh.num_faces();
    EXPECT_LE(h.levels[0].faces.size() * 8, fine_faces * 5) << "trial " << trial << ", " << fine_faces << " fine faces";
    for (const CoarseFace &cf : h.levels[0].faces) ++merges[NumFineFaces(cf.code)];
  }
  for (int size = 1; size <= 4; ++size) EXPECT_GT(merges[size], 0) << size << ":1 merges never used";
}

TEST(InverseSubdivisionTest, UniformSubdivisionComesBackAsFourToOne) {
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 2, true);
  const CornerTable fine = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  const Hierarchy h = OneLevel(fine, true);
  ASSERT_EQ(h.levels[0].faces.size(), 80u);
  for (const CoarseFace &cf : h.levels[0].faces) EXPECT_EQ(cf.code, 10);
  EXPECT_TRUE(h.levels[0].swaps.empty());
}

TEST(InverseSubdivisionTest, SwapsAreRecordedAndNeededForTheRebuild) {
  const IndexedMesh m = testdata::GenusSurface(3, 40);
  const CornerTable fine = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  Hierarchy h = OneLevel(fine, true);
  ASSERT_FALSE(h.levels[0].swaps.empty());
  // Dropping the swaps must break the rebuild: they carry information.
  h.levels[0].swaps.pop_back();
  bool exact = true;
  draco::Status s = RebuildLevels(h, [&](const RebuiltLevel &level) {
    if (level.level != 1) return;
    exact = SameOrientedTriangles(InputFaces(level), fine.Faces());
  });
  EXPECT_TRUE(s.ok());
  EXPECT_FALSE(exact);
}

TEST(InverseSubdivisionTest, SwapsMergeMoreThanNoSwaps) {
  const IndexedMesh m = testdata::Blob(32);
  const CornerTable fine = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  const Hierarchy with = OneLevel(fine, true);
  const Hierarchy without = OneLevel(fine, false);
  EXPECT_TRUE(without.levels.empty() || without.levels[0].swaps.empty());
  const size_t without_faces = without.levels.empty() ? fine.num_faces() : without.levels[0].faces.size();
  EXPECT_LT(with.levels[0].faces.size(), without_faces);
}

// The number of coarse faces of a level with a split edge on the boundary of `fine`.
int FacesWithSplitBoundaryEdges(const LevelCode &level, const CornerTable &fine) {
  int count = 0;
  for (const CoarseFace &cf : level.faces) {
    bool found = false;
    for (int i = 0; i < 3; ++i) {
      const VertexIndex m = cf.midpoint[i];
      found |= (SplitMask(cf.code) >> i & 1u) && fine.IsBoundaryVertex(m);
    }
    count += found;
  }
  return count;
}

TEST(InverseSubdivisionTest, UniformSubdivisionOfOpenMeshesComesBackAsFourToOne) {
  // The true inverse is known: every face 4:1, boundary edges split, no swaps.
  const IndexedMesh grid = testdata::Grid(3);
  for (const IndexedMesh &coarse : {testdata::IcosphereWithHole(0), grid}) {
    const IndexedMesh m = testdata::SubdivideUniformly(coarse, 1, false);
    const CornerTable fine = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
    const Hierarchy h = OneLevel(fine, true);
    ASSERT_EQ(h.levels.size(), 1u);
    EXPECT_EQ(h.levels[0].faces.size(), coarse.faces.size());
    for (const CoarseFace &cf : h.levels[0].faces) EXPECT_EQ(cf.code, 10);
    EXPECT_TRUE(h.levels[0].swaps.empty());
    EXPECT_GT(FacesWithSplitBoundaryEdges(h.levels[0], fine), 0);
  }
}

TEST(InverseSubdivisionTest, RandomSubdivisionsWithBoundarySplitsAreInverted) {
  // Random consistent subdivisions of open meshes, boundary edges split too: the inverse must find
  // boundary vertices (midpoints of split boundary edges) and coarsen about as far as the closed case.
  const IndexedMesh open_sphere = testdata::IcosphereWithHole(1);
  const IndexedMesh grid = testdata::Grid(5);
  for (const IndexedMesh *m : {&open_sphere, &grid}) {
    const CornerTable coarse = CornerTable::Create(static_cast<uint32_t>(m->positions.size()), m->faces).value();
    int boundary_merges = 0;
    for (uint32_t trial = 0; trial < 30; ++trial) {
      const std::vector<uint8_t> codes = testdata::RandomSubdivisionCodes(coarse, 2.0 / 3.0, 2.0 / 3.0, 777 + trial);
      auto sub = Subdivide(coarse, codes);
      ASSERT_TRUE(sub.ok()) << sub.status().error_msg_string();
      const CornerTable &fine = sub.value().mesh;
      const Hierarchy h = OneLevel(fine, true);
      ASSERT_EQ(h.levels.size(), 1u);
      EXPECT_LE(h.levels[0].faces.size() * 8, fine.num_faces() * 5)
          << "trial " << trial << ", " << fine.num_faces() << " fine faces";
      boundary_merges += FacesWithSplitBoundaryEdges(h.levels[0], fine);
    }
    EXPECT_GT(boundary_merges, 30) << "boundary vertices are rarely removed";
  }
}

TEST(InverseSubdivisionTest, BoundaryVertexOfTwoOrThreeFacesIsRemoved) {
  // A split boundary edge of a 2:1 face: its midpoint has 2 faces and goes, the coarse edge joins its
  // boundary neighbours.
  const std::vector<Face> two = {{VertexIndex(0), VertexIndex(3), VertexIndex(2)},
                                 {VertexIndex(3), VertexIndex(1), VertexIndex(2)}};
  Hierarchy h = OneLevel(CornerTable::Create(4, two).value(), true);
  ASSERT_EQ(h.levels.size(), 1u);
  ASSERT_EQ(h.base_faces.size(), 1u);
  // A 4:1 single triangle: three boundary midpoints of 3 faces each.
  const std::vector<Face> tri = {{VertexIndex(0), VertexIndex(3), VertexIndex(5)},
                                 {VertexIndex(3), VertexIndex(1), VertexIndex(4)},
                                 {VertexIndex(5), VertexIndex(4), VertexIndex(2)},
                                 {VertexIndex(3), VertexIndex(4), VertexIndex(5)}};
  h = OneLevel(CornerTable::Create(6, tri).value(), true);
  ASSERT_EQ(h.levels.size(), 1u);
  ASSERT_EQ(h.base_faces.size(), 1u);
  EXPECT_EQ(h.levels[0].faces[0].code, 10);
}

TEST(InverseSubdivisionTest, OpenCornerCasesStayValid) {
  // Several components in one mesh: a single triangle (three ears), a quad of two triangles, the
  // icosahedron without a face (a hole of 3 edges: its three vertices must stay) and two 1:4 subdivided
  // grids side by side. Every level rebuilds exactly (OneLevel checks it) and keeps its boundary loops.
  std::vector<Face> faces;
  uint32_t offset = 0;
  auto add = [&](const std::vector<Face> &part, uint32_t vertices) {
    for (Face t : part) {
      for (VertexIndex &v : t) v = VertexIndex(v.value() + offset);
      faces.push_back(t);
    }
    offset += vertices;
  };
  add({{VertexIndex(0), VertexIndex(1), VertexIndex(2)}}, 3);
  add({{VertexIndex(0), VertexIndex(1), VertexIndex(2)}, {VertexIndex(0), VertexIndex(2), VertexIndex(3)}}, 4);
  const uint32_t hole_first = offset;
  add(testdata::IcosphereWithHole(0).faces, 12);
  for (int k = 0; k < 2; ++k) {
    const IndexedMesh g = testdata::SubdivideUniformly(testdata::Grid(2), 2, false);
    add(g.faces, static_cast<uint32_t>(g.positions.size()));
  }
  const CornerTable input = CornerTable::Create(offset, faces).value();
  for (int levels = 1; levels <= 3; ++levels) {
    HierarchyOptions options;
    options.max_levels = levels;
    const Hierarchy h = BuildHierarchy(input, options);
    ASSERT_GE(h.levels.size(), 1u);
    bool exact = false;
    ASSERT_TRUE(RebuildLevels(h, [&](const RebuiltLevel &level) {
                  EXPECT_TRUE(level.mesh.Validate().ok()) << level.mesh.Validate().error_msg_string();
                  if (level.level == static_cast<int>(h.levels.size())) {
                    exact = SameOrientedTriangles(InputFaces(level), input.Faces());
                  }
                }).ok());
    EXPECT_TRUE(exact);
    // The hole's three vertices (0, 11, 5 of the icosahedron) stay in the base.
    const CornerTable base = CornerTable::Create(offset, h.base_faces).value();
    for (const uint32_t v : {0u, 11u, 5u}) EXPECT_FALSE(base.IsIsolated(VertexIndex(hole_first + v))) << v;
    // The single triangle stays, the quad and each grid become one triangle at most levels.
    EXPECT_LT(h.base_faces.size(), faces.size() / 2);
  }
}

// Positions in integer units (1/4096), as the encoder's quantized ones.
std::vector<IntPosition> Guide(const IndexedMesh &m) {
  std::vector<IntPosition> guide(m.positions.size());
  for (size_t v = 0; v < guide.size(); ++v) {
    for (int i = 0; i < 3; ++i) guide[v][i] = static_cast<int32_t>(std::lround(m.positions[v][i] * 4096.0f));
  }
  return guide;
}

// Builds the whole hierarchy, checks that it rebuilds the input, and returns it.
Hierarchy Exact(const CornerTable &input, const HierarchyOptions &options, const std::vector<IntPosition> *guide) {
  Hierarchy h = BuildHierarchy(input, options, guide);
  bool exact = false;
  EXPECT_TRUE(RebuildLevels(h, [&](const RebuiltLevel &level) {
                if (level.level == static_cast<int>(h.levels.size())) {
                  exact = SameOrientedTriangles(InputFaces(level), input.Faces());
                }
              }).ok());
  EXPECT_TRUE(exact);
  return h;
}

// fn(a, b, m) for the split coarse edge a-b at m of each coarse face of every level (input indices).
template <class Fn>
void ForEachSplit(const Hierarchy &h, Fn fn) {
  for (const LevelCode &level : h.levels) {
    for (const CoarseFace &cf : level.faces) {
      for (int i = 0; i < 3; ++i) {
        if (SplitMask(cf.code) >> i & 1u) fn(cf.corner[i], cf.corner[(i + 1) % 3], cf.midpoint[i]);
      }
    }
  }
}

TEST(InverseSubdivisionTest, PositionsPutNewVerticesNearerTheMidpointsOfTheirParents) {
  // Sum over every level of |2 m - a - b|^2 for each split coarse edge (a, b) at m: guided by positions,
  // the vertices removed on their own get the parents they lie nearest the midpoint of.
  const IndexedMesh m = testdata::Blob(40);
  const CornerTable input = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
  const std::vector<IntPosition> guide = Guide(m);
  auto deviation = [&](const Hierarchy &h) {
    double sum = 0;
    ForEachSplit(h, [&](VertexIndex a, VertexIndex b, VertexIndex mid) {
      for (int k = 0; k < 3; ++k)
        sum += std::pow(2.0 * guide[mid.value()][k] - guide[a.value()][k] - guide[b.value()][k], 2);
    });
    return sum;
  };
  const Hierarchy guided = Exact(input, HierarchyOptions(), &guide);
  const Hierarchy blind = Exact(input, HierarchyOptions(), nullptr);
  EXPECT_LT(deviation(guided), 0.9 * deviation(blind));  // measured: 0.67
}

TEST(InverseSubdivisionTest, SplitOffsetLimitBoundsEverySplit) {
  // With split_offset_limit L, every split coarse edge (a, b) at m has |2 m - a - b|^2 <= L / 1024 |a - b|^2,
  // boundary splits included; without it some do not. FarSplitPercent against the same count made here.
  // One vertex in three is moved by up to a few edge lengths, so that many splits lie far from their
  // edge's midpoint.
  for (const IndexedMesh &m : {testdata::Blob(40), testdata::IcosphereWithHole(4)}) {
    const CornerTable input = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
    std::vector<IntPosition> guide = Guide(m);
    double edge = 0;  // the mean |x| of an edge vector's components
    for (const Face &f : m.faces) {
      for (int k = 0; k < 3; ++k) edge += std::abs(guide[f[0].value()][k] - guide[f[1].value()][k]);
    }
    const uint32_t jitter = 4 * static_cast<uint32_t>(edge / (3.0 * m.faces.size())) + 1;
    std::mt19937 rng(5);
    for (auto &p : guide) {
      if (rng() % 3 != 0) continue;
      for (int32_t &x : p) x += static_cast<int32_t>(rng() % (2 * jitter + 1)) - static_cast<int32_t>(jitter);
    }
    struct Count {
      uint64_t splits = 0, over_limit = 0, outside_sphere = 0;
    };
    auto count = [&](const Hierarchy &h, uint64_t limit) {
      Count n;
      ForEachSplit(h, [&](VertexIndex a, VertexIndex b, VertexIndex mid) {
        int64_t offset = 0, length = 0;
        for (int k = 0; k < 3; ++k) {
          const int64_t o = 2 * int64_t{guide[mid.value()][k]} - guide[a.value()][k] - guide[b.value()][k];
          const int64_t e = int64_t{guide[b.value()][k]} - guide[a.value()][k];
          offset += o * o;
          length += e * e;
        }
        ++n.splits;
        n.over_limit += offset * 1024 > static_cast<int64_t>(limit) * length;
        n.outside_sphere += offset > length;
      });
      return n;
    };
    HierarchyOptions bounded;
    bounded.level.split_offset_limit = 16;
    const Hierarchy near = Exact(input, bounded, &guide);
    const Hierarchy anywhere = Exact(input, HierarchyOptions(), &guide);
    const Count n = count(near, 16), any = count(anywhere, 16);
    ASSERT_GT(n.splits, 100u);
    EXPECT_EQ(n.over_limit, 0u);
    EXPECT_GT(any.over_limit, 0u);
    EXPECT_GT(any.splits, n.splits);  // the bound leaves vertices in coarser levels
    EXPECT_EQ(FarSplitPercent(near, guide), 0u);
    EXPECT_GT(any.outside_sphere * 100, any.splits) << "a case where the count is not 0";
    EXPECT_EQ(FarSplitPercent(anywhere, guide), any.outside_sphere * 100 / any.splits);
  }
}

TEST(InverseSubdivisionTest, MostSwapsAreInTheFirstRound) {
  // Open sides of at most 3 faces and remove-by-swaps in round 0 keep chained swaps (later rounds, which
  // cost ~10 bits a swap against ~3 in round 0) few.
  for (const IndexedMesh &m : {testdata::GenusSurface(3, 40), testdata::Blob(40)}) {
    const CornerTable input = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
    const Hierarchy h = Exact(input, HierarchyOptions(), nullptr);
    size_t later = 0, all = 0;
    for (const LevelCode &level : h.levels) {
      for (const EdgeSwap &swap : level.swaps) later += swap.round > 0;
      all += level.swaps.size();
    }
    ASSERT_GT(all, 100u);
    EXPECT_LT(later * 10, all) << later << " of "
                               << all;  // measured: 25 of 1133, 22 of 1147 (4-face sides: 250 of 1330)
  }
}

bool SameCode(const LevelCode &a, const LevelCode &b) {
  if (a.faces.size() != b.faces.size() || a.swaps.size() != b.swaps.size()) return false;
  for (size_t k = 0; k < a.faces.size(); ++k) {
    if (a.faces[k].corner != b.faces[k].corner || a.faces[k].midpoint != b.faces[k].midpoint ||
        a.faces[k].code != b.faces[k].code) {
      return false;
    }
  }
  for (size_t k = 0; k < a.swaps.size(); ++k) {
    if (a.swaps[k].edge != b.swaps[k].edge || a.swaps[k].round != b.swaps[k].round) return false;
  }
  return true;
}

TEST(InverseSubdivisionTest, LevelsInPartsAreExactKeepTheirCutsAndDoNotDependOnTheThreads) {
  // Closed, open, many components, random boundary splits; guided and not; a few parts and very many.
  // The semi-regular open icosphere is coarsened whole whatever part_faces says.
  const std::vector<IndexedMesh> meshes = {testdata::Blob(32), testdata::GenusSurface(3, 32),
                                           testdata::IcosphereWithHole(4), testdata::GyroidBall(24, 2.0f),
                                           testdata::SubdivideRandomly(testdata::Grid(12), 2, 0.5, 0.5, 7)};
  int cut_levels = 0;
  for (size_t i = 0; i < meshes.size(); ++i) {
    const IndexedMesh &m = meshes[i];
    const CornerTable input = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces).value();
    const std::vector<IntPosition> positions = Guide(m);
    const bool irregular = IrregularVertexPercent(input) >= kMinIrregularPercentForParts;
    for (const uint32_t part_faces : {input.num_faces() / 5, 64u}) {
      for (const std::vector<IntPosition> *guide :
           {&positions, static_cast<const std::vector<IntPosition> *>(nullptr)}) {
        SCOPED_TRACE("mesh " + std::to_string(i) + ", parts of at most " + std::to_string(part_faces) + " faces" +
                     (guide ? ", guided" : ""));
        HierarchyOptions options;
        options.stall_retries = 0;
        options.level.part_faces = part_faces;
        options.level.threads = 1;
        const Hierarchy one = Exact(input, options, guide);
        ASSERT_FALSE(one.levels.empty());
        options.level.threads = 3;
        const Hierarchy three = BuildHierarchy(input, options, guide);
        ASSERT_EQ(three.levels.size(), one.levels.size());
        EXPECT_EQ(three.base_faces, one.base_faces);
        for (size_t j = 0; j < one.levels.size(); ++j)
          EXPECT_TRUE(SameCode(three.levels[j], one.levels[j])) << "level " << j;
        const LevelCode &first = one.levels.back();
        if (!irregular) {
          options.level.part_faces = 0;
          EXPECT_TRUE(SameCode(BuildHierarchy(input, options, guide).levels.back(), first));
          continue;
        }
        ++cut_levels;
        // The first level (the last code) was cut as LevelPartition cuts the input at phase 0: its cut
        // vertices split no edge, and no split coarse edge or swapped-in edge joins two of them.
        LevelPartition partition(input, part_faces, guide, 0);
        ASSERT_GT(partition.num_parts(), 1u);
        std::vector<uint8_t> frozen(input.num_vertices(), 0);
        for (uint32_t p = 0; p < partition.num_parts(); ++p) {
          const LevelPart part = partition.TakePart(p);
          for (size_t v = 0; v < part.vertex.size(); ++v) frozen[part.vertex[v].value()] |= part.frozen[v];
        }
        int cut_corners = 0;
        for (const CoarseFace &cf : first.faces) {
          for (int k = 0; k < 3; ++k) {
            cut_corners += frozen[cf.corner[k].value()];
            if (!(SplitMask(cf.code) >> k & 1u)) continue;
            EXPECT_FALSE(frozen[cf.midpoint[k].value()]) << "a cut vertex splits an edge";
            EXPECT_FALSE(frozen[cf.corner[k].value()] && frozen[cf.corner[(k + 1) % 3].value()])
                << "a split coarse edge joins two cut vertices";
          }
        }
        EXPECT_GT(cut_corners, 0);
        for (const EdgeSwap &swap : first.swaps) {
          EXPECT_FALSE(frozen[swap.edge[0].value()] && frozen[swap.edge[1].value()]) << "a swap joins two cut vertices";
        }
      }
    }
  }
  EXPECT_GE(cut_levels, 12);  // at least three of the five meshes are cut, four ways each
}

}  // namespace
}  // namespace draco_iwavelet
