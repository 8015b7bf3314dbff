#include "draco_iwavelet/hierarchy/level_parts.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

using Positions = std::vector<std::array<int32_t, 3>>;

CornerTable Table(const IndexedMesh &m) {
  auto table = CornerTable::Create(static_cast<uint32_t>(m.positions.size()), m.faces);
  EXPECT_TRUE(table.ok()) << table.status().error_msg_string();
  return table.ok() ? std::move(table).value() : CornerTable();
}

Positions IntegerPositions(const IndexedMesh &m) {
  Positions out(m.positions.size());
  for (size_t v = 0; v < m.positions.size(); ++v) {
    for (int i = 0; i < 3; ++i) out[v][i] = static_cast<int32_t>(std::lround(m.positions[v][i] * 4096.0f));
  }
  return out;
}

struct Shape {
  std::string name;
  IndexedMesh mesh;
};

std::vector<Shape> Shapes() {
  return {{"blob", testdata::Blob(24)},
          {"genus 3", testdata::GenusSurface(3, 24)},
          {"open icosphere", testdata::IcosphereWithHole(4)},
          {"grid", testdata::Grid(40)},
          {"gyroid ball (many components)", testdata::GyroidBall(24, 2.0f)},
          {"random with boundary splits", testdata::SubdivideRandomly(testdata::Grid(12), 2, 0.5, 0.5, 7)}};
}

// The level faces of each part, every face once, and each part's table a faithful copy of its faces.
void ExpectFaithfulParts(const CornerTable &level, uint32_t max_part_faces, const Positions *positions,
                         uint32_t phase) {
  LevelPartition partition(level, max_part_faces, positions, phase);
  const uint32_t num_parts = partition.num_parts();
  ASSERT_EQ(num_parts, NumLevelParts(level.num_faces(), max_part_faces));
  std::vector<uint32_t> part_of(level.num_faces(), UINT32_MAX);
  std::vector<LevelPart> parts;
  for (uint32_t p = 0; p < num_parts; ++p) parts.push_back(partition.TakePart(p));
  for (uint32_t p = 0; p < num_parts; ++p) {
    const LevelPart &part = parts[p];
    ASSERT_TRUE(std::is_sorted(part.face.begin(), part.face.end()));
    for (const FaceIndex &f : part.face) {
      ASSERT_EQ(part_of[f.value()], UINT32_MAX) << "face " << f.value() << " in two parts";
      part_of[f.value()] = p;
    }
  }
  for (uint32_t f = 0; f < level.num_faces(); ++f) ASSERT_NE(part_of[f], UINT32_MAX) << "face " << f << " in no part";
  // The parts of each level vertex's faces, independently of the partition's own bookkeeping.
  std::vector<std::vector<uint32_t>> vertex_parts(level.num_vertices());
  for (uint32_t c = 0; c < level.num_corners(); ++c) {
    vertex_parts[level.Vertex(CornerIndex(c)).value()].push_back(part_of[c / 3]);
  }
  std::vector<uint32_t> fan_faces(level.num_vertices(), 0);  // summed over the part vertices of each
  for (uint32_t p = 0; p < num_parts; ++p) {
    const LevelPart &part = parts[p];
    SCOPED_TRACE("part " + std::to_string(p) + " of " + std::to_string(num_parts));
    ASSERT_EQ(part.mesh.num_faces(), part.face.size());
    ASSERT_EQ(part.mesh.num_vertices(), part.vertex.size());
    ASSERT_EQ(part.frozen.size(), part.vertex.size());
    const draco::Status valid = part.mesh.Validate();
    ASSERT_TRUE(valid.ok()) << valid.error_msg_string();
    ASSERT_TRUE(std::is_sorted(part.vertex.begin(), part.vertex.end()));
    for (uint32_t k = 0; k < part.face.size(); ++k) {
      for (uint32_t i = 0; i < 3; ++i) {
        const CornerIndex c(3 * k + i), level_c(3 * part.face[k].value() + i);
        ASSERT_EQ(part.vertex[part.mesh.Vertex(c).value()], level.Vertex(level_c));
        // Opposites kept inside the part, cut at its border.
        const CornerIndex o = part.mesh.Opposite(c), level_o = level.Opposite(level_c);
        if (level_o == kInvalidCornerIndex || part_of[level_o.value() / 3] != p) {
          EXPECT_EQ(o, kInvalidCornerIndex);
        } else {
          ASSERT_NE(o, kInvalidCornerIndex);
          EXPECT_EQ(3 * part.face[o.value() / 3].value() + o.value() % 3, level_o.value());
        }
      }
    }
    for (uint32_t v = 0; v < part.vertex.size(); ++v) {
      const VertexIndex level_v = part.vertex[v];
      const std::vector<uint32_t> &in = vertex_parts[level_v.value()];
      const bool cut = std::any_of(in.begin(), in.end(), [&](uint32_t q) { return q != in.front(); });
      EXPECT_EQ(part.frozen[v], cut ? 1 : 0) << "level vertex " << level_v.value();
      int faces = 0;
      part.mesh.ForEachCorner(VertexIndex(v), [&](CornerIndex) { ++faces; });
      fan_faces[level_v.value()] += faces;
      if (!cut) {
        EXPECT_EQ(part.mesh.Valence(VertexIndex(v)), level.Valence(level_v));
        EXPECT_EQ(part.mesh.IsBoundaryVertex(VertexIndex(v)), level.IsBoundaryVertex(level_v));
      } else {
        EXPECT_TRUE(part.mesh.IsBoundaryVertex(VertexIndex(v))) << "a cut vertex is on its parts' borders";
      }
    }
  }
  for (uint32_t v = 0; v < level.num_vertices(); ++v) {
    EXPECT_EQ(fan_faces[v], vertex_parts[v].size()) << "the pieces of vertex " << v << " hold all its faces";
  }
}

TEST(LevelPartsTest, PartCountIsThePowerOfTwoThatFitsTheBound) {
  EXPECT_EQ(NumLevelParts(1000, 0), 1u);
  EXPECT_EQ(NumLevelParts(1000, 1000), 1u);
  EXPECT_EQ(NumLevelParts(1001, 1000), 2u);
  EXPECT_EQ(NumLevelParts(4000, 1000), 4u);
  EXPECT_EQ(NumLevelParts(4001, 1000), 8u);
  EXPECT_EQ(NumLevelParts(871306, 1u << 17), 8u);
  EXPECT_EQ(NumLevelParts(0, 1), 1u);
}

TEST(LevelPartsTest, IrregularVerticesAreCountedByValence) {
  // The icosahedron's twelve vertices have valence 5; an icosphere adds valence-6 vertices only.
  EXPECT_EQ(IrregularVertexPercent(Table(testdata::Icosahedron())), 100u);
  const CornerTable sphere = Table(testdata::SubdivideUniformly(testdata::Icosahedron(), 3, true));
  EXPECT_EQ(IrregularVertexPercent(sphere), 12u * 100 / sphere.num_vertices());
  // A grid: interior valence 6, boundary valence 4 (three faces), but for its four corners.
  EXPECT_EQ(IrregularVertexPercent(Table(testdata::Grid(4))), 4u * 100 / 25);
  EXPECT_EQ(IrregularVertexPercent(Table(testdata::Torus(12, 8, 1.0f, 0.3f))), 0u);
  EXPECT_GE(IrregularVertexPercent(Table(testdata::Blob(24))), kMinIrregularPercentForParts);
}

TEST(LevelPartsTest, EveryFaceIsInOnePartWhoseTableCopiesIt) {
  for (const Shape &shape : Shapes()) {
    const CornerTable level = Table(shape.mesh);
    const Positions positions = IntegerPositions(shape.mesh);
    for (const uint32_t max_part_faces : {level.num_faces() / 3, 97u, 16u}) {
      for (const uint32_t phase : {0u, 1u}) {
        for (const Positions *guide : {&positions, static_cast<const Positions *>(nullptr)}) {
          SCOPED_TRACE(shape.name + ", parts of at most " + std::to_string(max_part_faces) + " faces, phase " +
                       std::to_string(phase) + (guide ? ", by position" : ", by face index"));
          ExpectFaithfulParts(level, max_part_faces, guide, phase);
        }
      }
    }
  }
}

TEST(LevelPartsTest, PartsAreEvenAndEachPhaseParityCutsItsOwnWay) {
  const IndexedMesh mesh = testdata::GenusSurface(3, 32);
  const CornerTable level = Table(mesh);
  ASSERT_LE(level.num_faces(), 16384u);  // every face in the sample: exact medians
  const Positions positions = IntegerPositions(mesh);
  const uint32_t max_part_faces = level.num_faces() / 7;  // 8 parts
  auto faces_of = [&](uint32_t phase) {
    LevelPartition partition(level, max_part_faces, &positions, phase);
    std::vector<std::vector<FaceIndex>> faces;
    for (uint32_t p = 0; p < partition.num_parts(); ++p) faces.push_back(partition.TakePart(p).face);
    return faces;
  };
  const auto even = faces_of(0);
  ASSERT_EQ(even.size(), 8u);
  for (const auto &part : even) {
    // Medians cut the faces in halves, so sizes differ by at most one per cut above them.
    EXPECT_LE(part.size(), level.num_faces() / 8 + 3);
    EXPECT_GE(part.size() + 3, level.num_faces() / 8);
  }
  EXPECT_EQ(faces_of(2), even);
  EXPECT_NE(faces_of(1), even);
  EXPECT_EQ(faces_of(3), faces_of(1));
}

}  // namespace
}  // namespace draco_iwavelet
