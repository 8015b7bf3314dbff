// An installed-package consumer of draco_iwavelet::iwavelet (tests/test_install_consumer.cmake builds it
// against an installed prefix, with CMake's find_package and with pkg-config): it builds an icosphere of
// 320 faces in memory, codes it with draco_iwavelet::Encoder at qp 12, decodes it with
// draco_iwavelet::Decoder and checks that the faces and their positions are the ones draco::Encoder and
// draco::Decoder give for the same mesh at qp 12.
//
//   iwavelet_consumer [stream_file]   also writes the stream there (for iwavelet_decoder_consumer)
//
// Exits 0 when every check passes, 1 otherwise.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/iwavelet.h"

namespace {

using Position = std::array<float, 3>;
using FacePositions = std::array<Position, 3>;

// The icosahedron subdivided `times` times (each triangle into four), projected onto the unit sphere:
// 20 * 4^times faces, closed and manifold.
void Icosphere(int times, std::vector<Position> *positions, std::vector<std::array<uint32_t, 3>> *faces) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<uint32_t, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto normalize = [](std::array<double, 3> v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return std::array<double, 3>{v[0] / n, v[1] / n, v[2] / n};
  };
  for (auto &v : p) v = normalize(v);
  for (int k = 0; k < times; ++k) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
    auto mid = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      p.push_back(normalize({(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2}));
      const uint32_t m = static_cast<uint32_t>(p.size() - 1);
      midpoint.emplace(key, m);
      return m;
    };
    std::vector<std::array<uint32_t, 3>> fine;
    for (const auto &face : f) {
      const uint32_t ab = mid(face[0], face[1]), bc = mid(face[1], face[2]), ca = mid(face[2], face[0]);
      fine.push_back({face[0], ab, ca});
      fine.push_back({face[1], bc, ab});
      fine.push_back({face[2], ca, bc});
      fine.push_back({ab, bc, ca});
    }
    f = std::move(fine);
  }
  positions->clear();
  for (const auto &v : p) {
    positions->push_back({static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])});
  }
  *faces = std::move(f);
}

std::unique_ptr<draco::Mesh> ToDraco(const std::vector<Position> &positions,
                                     const std::vector<std::array<uint32_t, 3>> &faces) {
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(static_cast<uint32_t>(positions.size()));
  draco::GeometryAttribute attribute;
  attribute.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  const int id = mesh->AddAttribute(attribute, true, static_cast<uint32_t>(positions.size()));
  for (size_t i = 0; i < positions.size(); ++i) {
    mesh->attribute(id)->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), positions[i].data());
  }
  for (const auto &face : faces) {
    mesh->AddFace({draco::PointIndex(face[0]), draco::PointIndex(face[1]), draco::PointIndex(face[2])});
  }
  return mesh;
}

// The faces as position triples, each rotated to start at its smallest position (the orientation is kept),
// sorted.
bool FaceTriples(const draco::Mesh &mesh, std::vector<FacePositions> *out) {
  const draco::PointAttribute *att = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (att == nullptr || att->num_components() != 3) return false;
  out->clear();
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    FacePositions t;
    for (int c = 0; c < 3; ++c) {
      if (!att->ConvertValue<float, 3>(att->mapped_index(mesh.face(f)[c]), t[c].data())) return false;
    }
    const int first = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
    std::rotate(t.begin(), t.begin() + first, t.end());
    out->push_back(t);
  }
  std::sort(out->begin(), out->end());
  return true;
}

int Fail(const char *what, const draco::Status &status = draco::OkStatus()) {
  std::fprintf(stderr, "iwavelet_consumer: FAILED: %s %s\n", what, status.ok() ? "" : status.error_msg());
  return 1;
}

}  // namespace

int main(int argc, char **argv) {
  constexpr int kQp = 12;
  std::vector<Position> positions;
  std::vector<std::array<uint32_t, 3>> faces;
  Icosphere(2, &positions, &faces);
  const std::unique_ptr<draco::Mesh> mesh = ToDraco(positions, faces);

  // draco_iwavelet round trip.
  draco_iwavelet::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, kQp);
  draco::EncoderBuffer stream;
  const draco::Status encoded = encoder.EncodeMeshToBuffer(*mesh, &stream);
  if (!encoded.ok()) return Fail("draco_iwavelet::Encoder", encoded);
  draco::DecoderBuffer in;
  in.Init(stream.data(), stream.size());
  draco_iwavelet::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&in);
  if (!decoded.ok()) return Fail("draco_iwavelet::Decoder", decoded.status());
  const std::unique_ptr<draco::Mesh> ours = std::move(decoded).value();

  // Draco's round trip of the same mesh at the same quantization.
  draco::Encoder draco_encoder;
  draco_encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, kQp);
  draco::EncoderBuffer draco_stream;
  const draco::Status draco_encoded = draco_encoder.EncodeMeshToBuffer(*mesh, &draco_stream);
  if (!draco_encoded.ok()) return Fail("draco::Encoder", draco_encoded);
  draco::DecoderBuffer draco_in;
  draco_in.Init(draco_stream.data(), draco_stream.size());
  auto draco_decoded = draco::Decoder().DecodeMeshFromBuffer(&draco_in);
  if (!draco_decoded.ok()) return Fail("draco::Decoder", draco_decoded.status());
  const std::unique_ptr<draco::Mesh> theirs = std::move(draco_decoded).value();

  if (ours->num_faces() != faces.size() || theirs->num_faces() != faces.size()) {
    std::fprintf(stderr, "iwavelet_consumer: FAILED: faces: input %zu, draco_iwavelet %u, Draco %u\n", faces.size(),
                 ours->num_faces(), theirs->num_faces());
    return 1;
  }
  std::vector<FacePositions> ours_triples, theirs_triples;
  if (!FaceTriples(*ours, &ours_triples)) return Fail("draco_iwavelet's decoded mesh has no 3-component POSITION");
  if (!FaceTriples(*theirs, &theirs_triples)) return Fail("Draco's decoded mesh has no 3-component POSITION");
  if (ours_triples != theirs_triples) {
    size_t differ = 0;
    for (size_t i = 0; i < ours_triples.size(); ++i) differ += ours_triples[i] != theirs_triples[i];
    std::fprintf(stderr, "iwavelet_consumer: FAILED: %zu of %zu sorted face position triples differ from Draco's\n",
                 differ, ours_triples.size());
    return 1;
  }

  if (argc > 1) {
    std::ofstream out(argv[1], std::ios::binary);
    out.write(stream.data(), static_cast<std::streamsize>(stream.size()));
    if (!out) return Fail("cannot write the stream file");
  }
  const draco_iwavelet::EncodeStats &stats = encoder.last_stats();
  std::printf(
      "iwavelet_consumer: OK: %u faces, %u vertices; draco_iwavelet %zu bytes (%u levels), Draco %zu bytes; "
      "positions equal Draco's at qp %d\n",
      ours->num_faces(), stats.vertices, stream.size(), stats.levels, draco_stream.size(), kQp);
  return 0;
}
