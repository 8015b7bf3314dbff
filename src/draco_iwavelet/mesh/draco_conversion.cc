#include "draco_iwavelet/mesh/draco_conversion.h"

#include <algorithm>
#include <cstdio>

#include "draco/compression/decode.h"
#include "draco/compression/expert_encode.h"
#include "draco/io/mesh_io.h"
#include "draco/io/obj_encoder.h"
#include "draco/io/ply_encoder.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

bool EndsWith(const std::string &s, const std::string &suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i) {
    if (std::tolower(s[s.size() - suffix.size() + i]) != suffix[i]) return false;
  }
  return true;
}

}  // namespace

std::vector<PositionTriangle> CanonicalTriangles(const IndexedMesh &m) {
  std::vector<PositionTriangle> out;
  out.reserve(m.faces.size());
  for (const Face &f : m.faces) {
    const PositionTriangle t = {m.positions[f[0].value()], m.positions[f[1].value()], m.positions[f[2].value()]};
    // The least of the three rotations (corners may share a position after quantization).
    PositionTriangle best = t;
    for (int r = 1; r < 3; ++r) best = std::min(best, PositionTriangle{t[r], t[(r + 1) % 3], t[(r + 2) % 3]});
    out.push_back(best);
  }
  std::sort(out.begin(), out.end());
  return out;
}

draco::StatusOr<IndexedMesh> FromDracoMesh(const draco::Mesh &mesh) {
  const draco::PointAttribute *pos = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (pos == nullptr) return Error("the mesh has no position attribute");
  if (mesh.num_faces() == 0) return Error("the mesh has no triangles (a point cloud?)");
  IndexedMesh out;
  out.positions.resize(pos->size());
  for (uint32_t i = 0; i < pos->size(); ++i) {
    if (!pos->ConvertValue<float, 3>(draco::AttributeValueIndex(i), out.positions[i].data())) {
      return Error("position " + std::to_string(i) + " cannot be read as three floats");
    }
  }
  out.faces.resize(mesh.num_faces());
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face &face = mesh.face(draco::FaceIndex(f));
    for (int i = 0; i < 3; ++i) out.faces[f][i] = VertexIndex(pos->mapped_index(face[i]).value());
  }
  return out;
}

std::unique_ptr<draco::Mesh> ToDracoMesh(const std::vector<Position> &positions, const std::vector<Face> &faces) {
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(static_cast<uint32_t>(positions.size()));
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(Position), 0);
  const int att_id = mesh->AddAttribute(ga, true, static_cast<uint32_t>(positions.size()));
  draco::PointAttribute *att = mesh->attribute(att_id);
  for (uint32_t i = 0; i < positions.size(); ++i) {
    att->SetAttributeValue(draco::AttributeValueIndex(i), positions[i].data());
  }
  mesh->SetNumFaces(faces.size());
  for (uint32_t f = 0; f < faces.size(); ++f) {
    draco::Mesh::Face face;
    for (int i = 0; i < 3; ++i) face[i] = draco::PointIndex(faces[f][i].value());
    mesh->SetFace(draco::FaceIndex(f), face);
  }
  return mesh;
}

std::unique_ptr<draco::Mesh> ToIntegerDracoMesh(const std::vector<std::array<int32_t, 3>> &positions,
                                                const std::vector<Face> &faces) {
  auto mesh = std::make_unique<draco::Mesh>();
  const uint32_t n = static_cast<uint32_t>(positions.size());
  mesh->set_num_points(n);
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_INT32, false, 3 * sizeof(int32_t), 0);
  draco::PointAttribute *att = mesh->attribute(mesh->AddAttribute(ga, true, n));
  for (uint32_t i = 0; i < n; ++i) att->SetAttributeValue(draco::AttributeValueIndex(i), positions[i].data());
  mesh->SetNumFaces(faces.size());
  for (uint32_t f = 0; f < faces.size(); ++f) {
    const Face &t = faces[f];
    mesh->SetFace(draco::FaceIndex(f),
                  {draco::PointIndex(t[0].value()), draco::PointIndex(t[1].value()), draco::PointIndex(t[2].value())});
  }
  return mesh;
}

draco::StatusOr<std::vector<char>> EncodeWithDraco(const draco::Mesh &mesh, int compression_level,
                                                   draco::MeshEncoderMethod method) {
  draco::ExpertEncoder encoder(mesh);
  encoder.SetSpeedOptions(10 - compression_level, 10 - compression_level);
  encoder.SetEncodingMethod(method);
  draco::EncoderBuffer buffer;
  DRACO_RETURN_IF_ERROR(encoder.EncodeToBuffer(&buffer));
  return std::vector<char>(buffer.data(), buffer.data() + buffer.size());
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> DecodeWithDraco(const std::vector<char> &bytes) {
  draco::DecoderBuffer in;
  in.Init(bytes.data(), bytes.size());
  return draco::Decoder().DecodeMeshFromBuffer(&in);
}

draco::StatusOr<IndexedMesh> ReadIndexedMesh(const std::string &path) {
  auto mesh_or = draco::ReadMeshFromFile(path);
  if (!mesh_or.ok()) {
    return Error("cannot read '" + path + "': " + mesh_or.status().error_msg_string());
  }
  auto out = FromDracoMesh(*mesh_or.value());
  if (!out.ok()) return Error("'" + path + "': " + out.status().error_msg_string());
  return out;
}

draco::Status WriteIndexedMesh(const std::string &path, const std::vector<Position> &positions,
                               const std::vector<Face> &faces) {
  const std::unique_ptr<draco::Mesh> mesh = ToDracoMesh(positions, faces);
  const std::string temp = path + ".partial";
  bool ok = false;
  if (EndsWith(path, ".ply")) {
    ok = draco::PlyEncoder().EncodeToFile(*mesh, temp);
  } else if (EndsWith(path, ".obj")) {
    ok = draco::ObjEncoder().EncodeToFile(*mesh, temp);
  } else {
    return Error("cannot write '" + path + "': the extension must be .ply or .obj");
  }
  if (!ok || std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    return Error("cannot write '" + path + "'");
  }
  return draco::OkStatus();
}

}  // namespace draco_iwavelet
