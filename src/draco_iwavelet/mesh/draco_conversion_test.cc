#include "draco_iwavelet/mesh/draco_conversion.h"

#include <cstdio>
#include <fstream>

#include "gtest/gtest.h"
#include "testdata/generators.h"

namespace draco_iwavelet {
namespace {

std::string TempPath(const std::string &name) {
  const char *dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/iwavelet_conversion_" + name;
}

TEST(DracoConversionTest, DracoMeshRoundTrip) {
  const IndexedMesh m = testdata::SubdivideUniformly(testdata::Icosahedron(), 1, true);
  const std::unique_ptr<draco::Mesh> mesh = ToDracoMesh(m.positions, m.faces);
  EXPECT_EQ(mesh->num_faces(), 80u);
  EXPECT_EQ(mesh->num_points(), 42u);
  auto back = FromDracoMesh(*mesh);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.value().faces, m.faces);
  EXPECT_EQ(back.value().positions, m.positions);
}

TEST(DracoConversionTest, PlyAndObjFilesRoundTripThroughDracoIo) {
  const IndexedMesh m = testdata::Icosahedron();
  for (const std::string ext : {".ply", ".obj"}) {
    const std::string path = TempPath("ico" + ext);
    ASSERT_TRUE(WriteIndexedMesh(path, m.positions, m.faces).ok());
    auto read = ReadIndexedMesh(path);
    ASSERT_TRUE(read.ok()) << read.status().error_msg_string();
    EXPECT_EQ(read.value().faces.size(), 20u);
    EXPECT_EQ(read.value().positions.size(), 12u);
    // Same triangles over the same positions (Draco may renumber).
    for (size_t f = 0; f < 20; ++f) {
      for (int i = 0; i < 3; ++i) {
        const Position &p = read.value().positions[read.value().faces[f][i].value()];
        const Position &q = m.positions[m.faces[f][i].value()];
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], q[k], 1e-5f);
      }
    }
    std::remove(path.c_str());
  }
}

TEST(DracoConversionTest, ErrorsNameTheProblem) {
  auto missing = ReadIndexedMesh(TempPath("does_not_exist.ply"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().error_msg_string().find("does_not_exist.ply"), std::string::npos);
  const std::string bad = TempPath("x.stl");
  EXPECT_FALSE(WriteIndexedMesh(bad, {}, {}).ok());
  EXPECT_FALSE(std::ifstream(bad).good());
  // A point cloud: no faces.
  const std::string cloud = TempPath("cloud.ply");
  {
    std::ofstream out(cloud);
    out << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
           "end_header\n0 0 0\n1 0 0\n";
  }
  auto read = ReadIndexedMesh(cloud);
  EXPECT_FALSE(read.ok());
  std::remove(cloud.c_str());
}

}  // namespace
}  // namespace draco_iwavelet
