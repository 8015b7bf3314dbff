#include "draco_iwavelet/mesh/input_check.h"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "draco/io/mesh_io.h"
#include "draco/mesh/triangle_soup_mesh_builder.h"
#include "gtest/gtest.h"

namespace draco_iwavelet {
namespace {

using Vertex = std::array<float, 3>;

// A mesh of `positions` (one FLOAT32 value per point, identity mapping) and triangles over the points,
// taken as they are (no check).
std::unique_ptr<draco::Mesh> MeshOf(const std::vector<Vertex> &positions,
                                    const std::vector<std::array<uint32_t, 3>> &faces) {
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(static_cast<uint32_t>(positions.size()));
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(Vertex), 0);
  draco::PointAttribute *att = mesh->attribute(mesh->AddAttribute(ga, true, static_cast<uint32_t>(positions.size())));
  for (uint32_t i = 0; i < positions.size(); ++i) att->SetAttributeValue(draco::AttributeValueIndex(i), &positions[i]);
  mesh->SetNumFaces(faces.size());
  for (uint32_t f = 0; f < faces.size(); ++f) {
    mesh->SetFace(draco::FaceIndex(f),
                  {draco::PointIndex(faces[f][0]), draco::PointIndex(faces[f][1]), draco::PointIndex(faces[f][2])});
  }
  return mesh;
}

const std::vector<Vertex> kTetrahedron = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<std::array<uint32_t, 3>> kTetrahedronFaces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

// The check fails and its message contains `fragment`.
void ExpectFailure(const draco::Status &status, const std::string &fragment) {
  ASSERT_FALSE(status.ok()) << "expected a failure with '" << fragment << "'";
  EXPECT_NE(status.error_msg_string().find(fragment), std::string::npos)
      << "message: " << status.error_msg_string() << "\nexpected: " << fragment;
}

TEST(CheckMeshForEncodingTest, AGoodMeshPasses) {
  EXPECT_TRUE(CheckMeshForEncoding(*MeshOf(kTetrahedron, kTetrahedronFaces)).ok());
  // Built by Draco's triangle soup builder: points per corner, merged, an explicit point-to-value map.
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(4);
  const int att = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  for (uint32_t f = 0; f < 4; ++f) {
    const auto &t = kTetrahedronFaces[f];
    builder.SetAttributeValuesForFace(att, draco::FaceIndex(f), kTetrahedron[t[0]].data(), kTetrahedron[t[1]].data(),
                                      kTetrahedron[t[2]].data());
  }
  const std::unique_ptr<draco::Mesh> soup = builder.Finalize();
  ASSERT_NE(soup, nullptr);
  const draco::Status status = CheckMeshForEncoding(*soup);
  EXPECT_TRUE(status.ok()) << status.error_msg_string();
  // The largest finite range: max - min is FLT_MAX.
  const float big = std::numeric_limits<float>::max();
  EXPECT_TRUE(CheckMeshForEncoding(*MeshOf({{0, 0, 0}, {big, 0, 0}, {0, 1, 0}, {0, 0, 1}}, kTetrahedronFaces)).ok());
  EXPECT_TRUE(
      CheckMeshForEncoding(*MeshOf({{-1.7e38f, 0, 0}, {1.7e38f, 0, 0}, {0, 1, 0}, {0, 0, 1}}, kTetrahedronFaces)).ok());
}

TEST(CheckMeshForEncodingTest, FaceIndexNotBelowThePointCount) {
  ExpectFailure(CheckMeshForEncoding(*MeshOf(kTetrahedron, {{0, 2, 1}, {0, 1, 4}})),
                "face 1 corner 2 has point index 4, but the mesh has 4 points");
}

TEST(CheckMeshForEncodingTest, FaceIndexMinusOne) {
  ExpectFailure(CheckMeshForEncoding(*MeshOf(kTetrahedron, {{0, 2, 1}, {0, 1, 0xffffffffu}})),
                "face 1 corner 2 has point index 4294967295 (-1 as a signed int), but the mesh has 4 points");
}

TEST(CheckMeshForEncodingTest, NoPositionAttribute) {
  auto mesh = MeshOf(kTetrahedron, kTetrahedronFaces);
  mesh->DeleteAttribute(mesh->GetNamedAttributeId(draco::GeometryAttribute::POSITION));
  ExpectFailure(CheckMeshForEncoding(*mesh), "the mesh has no position attribute");
}

TEST(CheckMeshForEncodingTest, MappedValueOutOfRange) {
  auto mesh = MeshOf(kTetrahedron, kTetrahedronFaces);
  draco::PointAttribute *pos = mesh->attribute(mesh->GetNamedAttributeId(draco::GeometryAttribute::POSITION));
  pos->SetExplicitMapping(4);
  for (uint32_t p = 0; p < 4; ++p) pos->SetPointMapEntry(draco::PointIndex(p), draco::AttributeValueIndex(p));
  pos->SetPointMapEntry(draco::PointIndex(3), draco::AttributeValueIndex(7));
  ExpectFailure(CheckMeshForEncoding(*mesh),
                "face 1 corner 2: point 3 has position value 7, but the mesh has 4 positions");
  // A map shorter than the points.
  pos->SetExplicitMapping(3);
  ExpectFailure(CheckMeshForEncoding(*mesh), "the position attribute maps 3 of the mesh's 4 points");
}

TEST(CheckMeshForEncodingTest, FewerThanThreeComponents) {
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(3);
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 2, draco::DT_FLOAT32, false, 8, 0);
  mesh->AddAttribute(ga, true, 3);
  mesh->SetNumFaces(1);
  mesh->SetFace(draco::FaceIndex(0), {draco::PointIndex(0), draco::PointIndex(1), draco::PointIndex(2)});
  ExpectFailure(CheckMeshForEncoding(*mesh), "the positions have 2 components; 3 are needed");
}

TEST(CheckMeshForEncodingTest, PositionsThatAreNoFloats) {
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(3);
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_INT32, false, 12, 0);
  mesh->AddAttribute(ga, true, 3);
  mesh->SetNumFaces(1);
  mesh->SetFace(draco::FaceIndex(0), {draco::PointIndex(0), draco::PointIndex(1), draco::PointIndex(2)});
  ExpectFailure(CheckMeshForEncoding(*mesh), "the positions are not 32-bit floats but int32");
}

TEST(CheckMeshForEncodingTest, NonFiniteCoordinates) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  ExpectFailure(CheckMeshForEncoding(*MeshOf({{0, 0, 0}, {1, 0, 0}, {0, nan, 0}, {0, 0, 1}}, kTetrahedronFaces)),
                "position 2 is not a finite number (y = nan)");
  ExpectFailure(CheckMeshForEncoding(*MeshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -inf}}, kTetrahedronFaces)),
                "position 3 is not a finite number (z = -inf)");
}

TEST(CheckMeshForEncodingTest, RangeThatOverflowsAFloat) {
  ExpectFailure(CheckMeshForEncoding(*MeshOf({{-3e38f, 0, 0}, {3e38f, 0, 0}, {0, 1, 0}, {0, 0, 1}}, kTetrahedronFaces)),
                "the x range of the positions, -3.00000001e+38 to 3.00000001e+38, overflows a float");
  ExpectFailure(CheckMeshForEncoding(*MeshOf({{0, 0, 0}, {1, -2e38f, 0}, {0, 2e38f, 0}, {0, 0, 1}}, kTetrahedronFaces)),
                "the y range of the positions");
}

TEST(CheckMeshForEncodingTest, NoFaces) {
  ExpectFailure(CheckMeshForEncoding(*MeshOf(kTetrahedron, {})), "the mesh has no triangles");
}

TEST(CheckMeshForEncodingTest, TooManyPointsForDraco) {
  auto mesh = MeshOf(kTetrahedron, kTetrahedronFaces);
  mesh->set_num_points(0x80000000u);  // no memory: the points are a count
  ExpectFailure(CheckMeshForEncoding(*mesh), "the mesh has 2147483648 points; Draco takes at most 2147483647");
}

// Files in a directory of this test's own, removed afterwards.
class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "iwavelet_input_check_" + std::to_string(getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::string Write(const std::string &name, const std::string &content) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  // ReadMeshForEncoding fails on the file, with the file's path and `fragment` in its message.
  void ExpectRefused(const std::string &name, const std::string &content, const std::string &fragment) {
    SCOPED_TRACE(name);
    const std::string path = Write(name, content);
    const auto mesh = ReadMeshForEncoding(path);
    ExpectFailure(mesh.status(), fragment);
    EXPECT_NE(mesh.status().error_msg_string().find("'" + path + "'"), std::string::npos)
        << mesh.status().error_msg_string();
  }
  // ReadMeshForEncoding reads the file as Draco's reader does.
  void ExpectRead(const std::string &name, const std::string &content) {
    SCOPED_TRACE(name);
    const std::string path = Write(name, content);
    const auto mesh = ReadMeshForEncoding(path);
    ASSERT_TRUE(mesh.ok()) << mesh.status().error_msg_string();
    const auto draco_mesh = draco::ReadMeshFromFile(path);
    ASSERT_TRUE(draco_mesh.ok());
    EXPECT_EQ(mesh.value()->num_faces(), draco_mesh.value()->num_faces());
    EXPECT_EQ(mesh.value()->num_points(), draco_mesh.value()->num_points());
  }
  std::string dir_;
};

// A PLY header of `num_vertices` float vertices and `num_faces` faces of `index_type` indices.
std::string PlyHeader(const std::string &format, int64_t num_vertices, int64_t num_faces,
                      const std::string &index_type = "int") {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(num_vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(num_faces) +
         "\nproperty list uchar " + index_type + " vertex_indices\nend_header\n";
}
const char kPlyVertices[] = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

// Little-endian bytes of a value.
template <class T>
std::string Bytes(T value) {
  return std::string(reinterpret_cast<const char *>(&value), sizeof(T));
}
std::string BinaryTetrahedron(int32_t last_index) {
  std::string data;
  for (const Vertex &v : kTetrahedron) {
    for (const float x : v) data += Bytes(x);
  }
  const std::array<std::array<int32_t, 3>, 4> faces = {{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, last_index}}};
  for (const auto &f : faces) {
    data += Bytes<uint8_t>(3);
    for (const int32_t i : f) data += Bytes(i);
  }
  return PlyHeader("binary_little_endian", 4, 4) + data;
}

TEST_F(InputFileTest, CheckRegularFile) {
  EXPECT_TRUE(CheckRegularFile(Write("good.ply", "ply\n")).ok());
  ExpectFailure(CheckRegularFile(dir_ + "/missing.ply"), "'" + dir_ + "/missing.ply' does not exist");
  ExpectFailure(CheckRegularFile(dir_ + "/good.ply/below"), "does not exist");
  std::filesystem::create_directory(dir_ + "/sub.ply");
  ExpectFailure(CheckRegularFile(dir_ + "/sub.ply"), "'" + dir_ + "/sub.ply' is a directory, not a file");
  ASSERT_EQ(mkfifo((dir_ + "/fifo.ply").c_str(), 0600), 0);
  ExpectFailure(CheckRegularFile(dir_ + "/fifo.ply"), "is not a regular file (a FIFO, a socket or a device)");
  const std::string locked = Write("locked.ply", "ply\n");
  chmod(locked.c_str(), 0);
  if (geteuid() != 0) {  // root reads it anyway
    ExpectFailure(CheckRegularFile(locked), "cannot read '" + locked + "': Permission denied");
  }
}

TEST_F(InputFileTest, DirectoryIsRefusedBeforeDracoReadsIt) {
  // Draco's StdioFileReader would take the directory's seek offset as its size and allocate it.
  std::filesystem::create_directory(dir_ + "/dir.ply");
  ExpectFailure(ReadMeshForEncoding(dir_ + "/dir.ply").status(), "'" + dir_ + "/dir.ply' is a directory, not a file");
  ExpectFailure(ReadMeshForEncoding(dir_ + "/missing.obj").status(), "does not exist");
}

TEST_F(InputFileTest, PlyFaceIndexMinusOne) {
  const std::string faces = "3 0 2 1\n3 0 1 -1\n";
  ExpectRefused("minus1.ply", PlyHeader("ascii", 4, 2) + kPlyVertices + faces,
                "face 1 of the PLY has vertex index -1 at corner 2, but the file has 4 vertices");
  // With a repeated vertex Draco's reader itself reads out of bounds (Mesh::ApplyPointIdDeduplication).
  ExpectRefused("minus1_repeated.ply", PlyHeader("ascii", 5, 2) + kPlyVertices + "0 0 1\n" + faces,
                "face 1 of the PLY has vertex index -1 at corner 2, but the file has 5 vertices");
  ExpectRefused("minus1_binary.ply", BinaryTetrahedron(-1),
                "face 3 of the PLY has vertex index -1 at corner 2, but the file has 4 vertices");
}

TEST_F(InputFileTest, PlyFaceIndexFarBeyondTheVertices) {
  ExpectRefused("big.ply", PlyHeader("ascii", 4, 2) + kPlyVertices + "3 0 2 1\n3 0 1 2000000000\n",
                "face 1 of the PLY has vertex index 2000000000 at corner 2, but the file has 4 vertices");
  ExpectRefused("big_binary.ply", BinaryTetrahedron(2000000000), "vertex index 2000000000 at corner 2");
  // Exactly the vertex count; a polygon's later corner.
  ExpectRefused("four.ply", PlyHeader("ascii", 4, 1) + kPlyVertices + "4 0 1 2 4\n",
                "face 0 of the PLY has vertex index 4 at corner 3, but the file has 4 vertices");
}

TEST_F(InputFileTest, PlyFaceIndexThatIsNoIndex) {
  ExpectRefused("uchar.ply", PlyHeader("ascii", 4, 1, "uchar") + kPlyVertices + "3 0 1 300\n",
                "vertex index 300 at corner 2, which does not fit its type uchar");
  ExpectRefused("float.ply", PlyHeader("ascii", 4, 1, "float") + kPlyVertices + "3 0 1 1.5\n",
                "vertex index 1.5 at corner 2, which is no whole number");
  // Lists of fewer than 3 indices are skipped by Draco, whatever they hold.
  ExpectRead("short_list.ply",
             PlyHeader("ascii", 4, 5) + kPlyVertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n2 7 -1\n");
}

TEST_F(InputFileTest, PlyRangeThatOverflowsAFloat) {
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  ExpectRefused("huge.ply", PlyHeader("ascii", 4, 4) + "-3e38 0 0\n3e38 0 0\n0 1 0\n0 0 1\n" + faces,
                "the x range of the positions, -3.00000001e+38 to 3.00000001e+38, overflows a float");
  ExpectRefused("nan.ply", PlyHeader("ascii", 4, 4) + "0 0 0\n1 0 0\n0 nan 0\n0 0 1\n" + faces,
                "position 2 is not a finite number (y = nan)");
}

TEST_F(InputFileTest, PlyCountsBeyondTheFile) {
  // Draco reserves count * 4 bytes per property while it parses the header (std::length_error here).
  ExpectRefused("count.ply", PlyHeader("ascii", 2000000000, 1) + kPlyVertices + "3 0 1 2\n",
                "PLY element 'vertex' has too many entries for Draco's reader (2000000000)");
  ExpectRefused("negative.ply", PlyHeader("ascii", -5, 1) + kPlyVertices + "3 0 1 2\n",
                "PLY element 'vertex' declares -5 entries");
  ExpectRefused("short.ply", PlyHeader("ascii", 1000, 1) + kPlyVertices + "3 0 1 2\n",
                "the ASCII PLY data ends or has no number in PLY element 'vertex', entry 5, property 'y'");
  // Binary data shorter than its header says: Draco reads past its buffer.
  const std::string binary = BinaryTetrahedron(3);
  const std::string binary_data = binary.substr(binary.find("end_header\n") + 11);
  ExpectRefused("cut_vertices.ply", PlyHeader("binary_little_endian", 100000000, 4) + binary_data,
                "the binary PLY data ends inside PLY element 'vertex' (100000000 entries of 12 bytes)");
  ExpectRefused("cut_faces.ply", binary.substr(0, binary.size() - 2),
                "the binary PLY data ends in PLY element 'face', entry 3, property 'vertex_indices'");
  std::string long_list = binary;
  long_list[binary.size() - 13] = static_cast<char>(255);  // the last face's list length
  ExpectRefused("long_list.ply", long_list, "the binary PLY data ends in PLY element 'face', entry 3");
}

TEST_F(InputFileTest, PlyVertexPropertyThatIsAList) {
  ExpectRefused("list_x.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty list uchar float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                "1 0 0 0\n1 1 0 0\n1 0 1 0\n1 0 0 1\n3 0 1 2\n",
                "PLY vertex property 'x' is a list");
}

TEST_F(InputFileTest, GoodPlyFilesReadAsDracoReadsThem) {
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  ExpectRead("ascii.ply", PlyHeader("ascii", 4, 4) + kPlyVertices + faces);
  ExpectRead("binary.ply", BinaryTetrahedron(3));
  // A quad, CRLF line ends, a comment, an unknown element without properties, vertex_index, uint indices.
  ExpectRead("quad.ply",
             "ply\r\nformat ascii 1.0\r\ncomment a quad\r\nelement vertex 4\r\nproperty float x\r\nproperty float y\r\n"
             "property float z\r\nelement extra 5\r\nelement face 1\r\nproperty list uchar uint vertex_index\r\n"
             "end_header\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n4 0 1 2 3\r\n");
}

TEST_F(InputFileTest, ObjFaceIndexBeyondThePositions) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  ExpectRefused("nine.obj", vertices + "f 1 3 2\nf 1 2 9\n",
                "line 6: the face refers to position 9, but the file has 4");
  // With a repeated position Draco's reader reads out of bounds (PointAttribute::DeduplicateValues).
  ExpectRefused("big_repeated.obj", vertices + "v 0 0 1\nf 1 3 2\nf 1 2 2000000000\n",
                "line 7: the face refers to position 2000000000, but the file has 5");
  ExpectRefused("relative.obj", vertices + "f 1 3 2\nf 1 2 -9\n",
                "line 6: the face refers to position -9, but only 4 come before it");
  ExpectRefused("texture.obj", vertices + "vt 0 0\nf 1/1 3/1 2/1\nf 1/1 2/2 4/1\n",
                "line 7: the face refers to texture coordinate 2, but the file has 1");
  ExpectRefused("normal.obj", vertices + "vn 0 0 1\nf 1//1 3//1 2//-2\n",
                "line 6: the face refers to normal -2, but only 1 come before it");
}

TEST_F(InputFileTest, ObjLinesDracosTwoPassesReadDifferently) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 0 1\n";
  // Counted as 3 triangles, read as 1: points without a position, read out of bounds when values repeat.
  ExpectRefused("comment.obj", vertices + "f 1 3 2 # a comment\nf 1 2 4\n",
                "line 6: a face line of 6 words of which 3 are vertex indices (text after the indices?)");
  ExpectRefused("usemtl.obj", vertices + "usemtl\nf 1 3 2\n", "line 6: 'usemtl' without a material name");
  ExpectRefused("cr.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r",
                "line 1 ends in a lone carriage return (old Mac line ends)");
  ExpectRefused("many.obj", vertices + "f 1 2 3 4 5 1 2 3 4\n",
                "line 6: a face of 9 words; Draco's reader takes 3 to 8");
  std::filesystem::create_directory(dir_ + "/materials");
  ExpectRefused("mtllib.obj", "mtllib materials\n" + vertices + "f 1 3 2\n",
                "line 1: 'mtllib' names '" + dir_ + "/materials', which is not a regular file");
}

TEST_F(InputFileTest, GoodObjFilesReadAsDracoReadsThem) {
  ExpectRead("tetrahedron.obj",
             "# comment\nmtllib missing.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\n"
             "vn 0 0 1\nusemtl stone\ng group\ns 1\nf 1/1/1 3/2/1 2/1/1\r\nf 1 2 4\nf -4 -1 -2\nf 2/2 3/1 4/2\n");
  ExpectRead("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
}

TEST_F(InputFileTest, StlShorterThanItsTriangleCount) {
  ExpectRefused("short.stl", std::string(40, 'x'), "a binary STL needs at least 84 bytes; the file has 40");
  std::string stl(80, ' ');
  stl += Bytes<uint32_t>(1000);
  stl += std::string(50, '\0');
  ExpectRefused("count.stl", stl, "the STL declares 1000 triangles but holds 1");
  stl.replace(80, 4, Bytes<uint32_t>(1));
  const std::string path = Write("one.stl", stl);
  EXPECT_TRUE(PrescanMeshFile(path).ok());
}

// Every mesh of the corpus, when it is there, reads as Draco reads it (nothing refused that Draco reads).
TEST(ReadMeshForEncodingTest, CorpusMeshesRead) {
  const std::filesystem::path corpus(IWAVELET_CORPUS_DIR);
  if (!std::filesystem::exists(corpus)) GTEST_SKIP() << "no corpus at " << corpus;
  int meshes = 0;
  for (const auto &entry : std::filesystem::recursive_directory_iterator(corpus)) {
    const std::string ext = entry.path().extension().string();
    const bool mesh_file = ext == ".ply" || ext == ".obj" || ext == ".stl" || ext == ".glb" || ext == ".gltf";
    if (!entry.is_regular_file() || !mesh_file) continue;
    SCOPED_TRACE(entry.path().string());
    const auto draco_mesh = draco::ReadMeshFromFile(entry.path().string());
    const auto mesh = ReadMeshForEncoding(entry.path().string());
    if (!draco_mesh.ok() || draco_mesh.value()->num_faces() == 0) {
      EXPECT_FALSE(mesh.ok());
      continue;
    }
    ASSERT_TRUE(mesh.ok()) << mesh.status().error_msg_string();
    EXPECT_EQ(mesh.value()->num_faces(), draco_mesh.value()->num_faces());
    EXPECT_EQ(mesh.value()->num_points(), draco_mesh.value()->num_points());
    ++meshes;
  }
  EXPECT_GT(meshes, 30);
}

}  // namespace
}  // namespace draco_iwavelet
