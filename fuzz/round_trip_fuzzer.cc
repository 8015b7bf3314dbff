// libFuzzer target: a small triangle mesh built from the fuzz bytes (structured: the bytes are read as
// choices, never as a file), encoded by draco_iwavelet::Encoder and decoded by the facade, with abort()
// on any violated property. Build: IWAVELET_BUILD_FUZZERS (clang, libFuzzer); replay:
// fuzz_replay_round_trip.
//
// The bytes, read in order (missing bytes read as 0):
//   qp byte         qp = 1 + b % 20
//   options byte    bits 0-1 progression (auto, all levels, smallest; 3: auto), bit 2 no checksums,
//                   bit 3 a fixed compression level (then a byte, % 11), bits 4-6 the shape, bit 7 a
//                   byte of coordinate offset follows the scale
//   scale byte      coordinates times 2^((b % 33) - 16)
//   shape 0-2       a soup: a byte of vertex count (1 + b: 1..256), two of face count (1 + (u16 % 512)),
//                   then 3 coordinates a vertex (shape 0: int8, 1: int16, 2: a control byte, < 64 repeats
//                   vertex ctl % i's position, else an int8 triple) and 3 index bytes a face (% count)
//   shape 3-7       a generated surface (grid, torus, icosphere, double cone, random irregular
//                   subdivision; a parameter byte or two), then up to 64 edits of 4 bytes: move a
//                   coordinate, give a vertex another's position, flip, delete, duplicate or degenerate
//                   a face, merge two vertices (non-manifold), add a face
// Checked: (a) encoding twice gives the same bytes (or the same refusal); a refusal only for a mesh
// Draco's own round trip keeps no triangle of; (b) the stream decodes; (c) lossless: the decoded
// triangles over positions, as a multiset of oriented triangles, equal Draco's edgebreaker round trip at
// the same qp (testdata::DracoRoundTrip), with the same vertex and face counts; the encoder's statistics
// agree with the stream; (d) every level end Inspect finds decodes with DecodePrefix to that level, one
// byte less to the level before, and the last to the mesh of Decode.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "draco/core/encoder_buffer.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "fuzz/fuzz_common.h"
#include "testdata/draco_reference.h"
#include "testdata/generators.h"

namespace {

using draco_iwavelet::Face;
using draco_iwavelet::IndexedMesh;
using draco_iwavelet::Position;
using draco_iwavelet::VertexIndex;
using draco_iwavelet::fuzz::CheckedPlainMesh;
using draco_iwavelet::fuzz::PlainMesh;
namespace testdata = draco_iwavelet::testdata;

constexpr uint32_t kMaxVertices = 256;
constexpr uint32_t kMaxFaces = 512;

// The fuzz bytes as a sequence of choices; past the end every byte reads 0.
class Choices {
 public:
  Choices(const uint8_t *data, size_t size) : data_(data), size_(size) {}
  uint8_t U8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint16_t U16() { return static_cast<uint16_t>(U8() | (U8() << 8)); }
  int8_t I8() { return static_cast<int8_t>(U8()); }
  int16_t I16() { return static_cast<int16_t>(U16()); }
  size_t remaining() const { return size_ - pos_; }

 private:
  const uint8_t *data_;
  size_t size_;
  size_t pos_ = 0;
};

Face MakeFace(uint32_t a, uint32_t b, uint32_t c) { return {VertexIndex(a), VertexIndex(b), VertexIndex(c)}; }

IndexedMesh Soup(Choices *in, int kind) {
  IndexedMesh m;
  const uint32_t num_vertices = 1 + in->U8();
  const uint32_t num_faces = 1 + in->U16() % kMaxFaces;
  m.positions.resize(num_vertices);
  for (uint32_t v = 0; v < num_vertices; ++v) {
    Position &p = m.positions[v];
    if (kind == 1) {
      for (float &x : p) x = in->I16();
    } else if (kind == 2 && v > 0) {
      const uint8_t control = in->U8();
      if (control < 64) {
        p = m.positions[control % v];
      } else {
        for (float &x : p) x = in->I8();
      }
    } else {
      for (float &x : p) x = in->I8();
    }
  }
  m.faces.resize(num_faces);
  for (Face &f : m.faces) {
    for (int i = 0; i < 3; ++i) f[i] = VertexIndex(in->U8() % num_vertices);
  }
  return m;
}

IndexedMesh Generated(Choices *in, int shape) {
  const uint8_t a = in->U8(), b = in->U8();
  switch (shape) {
    case 3:  // a flat grid, 2..11 quads a side (boundary, valence 6 inside)
      return testdata::Grid(2 + a % 10);
    case 4: {  // a torus of nu x nv <= 256 vertices, 3..16 each way
      const int nu = 3 + a % 14, nv = 3 + b % 14;
      return nu * nv <= static_cast<int>(kMaxVertices) ? testdata::Torus(nu, nv, 1.0f, 0.25f + (b >> 4) / 32.0f)
                                                       : testdata::Torus(nu, 256 / nu, 1.0f, 0.4f);
    }
    case 5:  // the icosahedron subdivided 0..2 times, closed or with a hole
      return a & 4 ? testdata::IcosphereWithHole(a % 3)
                   : testdata::SubdivideUniformly(testdata::Icosahedron(), a % 3, true);
    case 6:  // two apexes about a ring of 3..254 vertices
      return testdata::DoubleCone(3 + a % 252);
    default: {  // random irregular subdivision (what the hierarchy inverts), with boundary splits
      IndexedMesh base = a % 4 == 0   ? testdata::Icosahedron()
                         : a % 4 == 1 ? testdata::IcosphereWithHole(0)
                         : a % 4 == 2 ? testdata::Grid(3)
                                      : testdata::Torus(4, 4, 1.0f, 0.4f);
      const int times = 1 + ((a >> 2) & 1);
      return testdata::SubdivideRandomly(base, times, (b & 15) / 15.0, (b >> 4) / 15.0, in->U8());
    }
  }
}

// Up to 64 edits of 4 bytes each on a generated surface.
void Edit(Choices *in, IndexedMesh *m) {
  const int edits = std::min<int>(64, static_cast<int>(in->remaining() / 4));
  for (int e = 0; e < edits; ++e) {
    const uint8_t op = in->U8(), x = in->U8(), y = in->U8(), z = in->U8();
    const uint32_t nv = static_cast<uint32_t>(m->positions.size());
    const uint32_t nf = static_cast<uint32_t>(m->faces.size());
    switch (op % 8) {
      case 0:  // move one coordinate by a multiple of 1/512
        m->positions[x % nv][y % 3] += static_cast<int8_t>(z) / 512.0f;
        break;
      case 1:  // a second vertex at the same position
        m->positions[x % nv] = m->positions[y % nv];
        break;
      case 2:  // a face turned over
        std::swap(m->faces[(x | y << 8) % nf][1], m->faces[(x | y << 8) % nf][2]);
        break;
      case 3:  // a face removed (a hole)
        if (nf > 1) m->faces.erase(m->faces.begin() + (x | y << 8) % nf);
        break;
      case 4:  // a face twice (a non-manifold edge)
        if (nf < kMaxFaces) m->faces.push_back(m->faces[(x | y << 8) % nf]);
        break;
      case 5:  // a face with a repeated vertex
        m->faces[(x | y << 8) % nf][1 + z % 2] = m->faces[(x | y << 8) % nf][z % 2];
        break;
      case 6:  // vertex y merged into vertex x (pinches, degenerate faces)
        for (Face &f : m->faces) {
          for (VertexIndex &v : f) {
            if (v.value() == y % nv) v = VertexIndex(x % nv);
          }
        }
        break;
      default:  // any new face
        if (nf < kMaxFaces) m->faces.push_back(MakeFace(x % nv, y % nv, z % nv));
        break;
    }
  }
}

IndexedMesh ToIndexed(const PlainMesh &p) {
  IndexedMesh m;
  m.positions.resize(p.num_points);
  for (uint32_t i = 0; i < p.num_points; ++i) std::memcpy(m.positions[i].data(), p.position_bits[i].data(), 12);
  m.faces.reserve(p.faces.size());
  for (const auto &f : p.faces) m.faces.push_back(MakeFace(f[0], f[1], f[2]));
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  Choices in(data, size);
  draco_iwavelet::EncodeOptions options;
  options.position_quantization_bits = 1 + in.U8() % 20;
  const uint8_t flags = in.U8();
  const int progression = flags & 3;
  options.progression = progression == 1   ? draco_iwavelet::Progression::kAllLevels
                        : progression == 2 ? draco_iwavelet::Progression::kSmallest
                                           : draco_iwavelet::Progression::kAuto;
  options.checksums = (flags & 4) == 0;
  if (flags & 8) options.compression_level = in.U8() % 11;
  options.threads = 1;
  const int shape = (flags >> 4) & 7;
  const float scale = std::ldexp(1.0f, static_cast<int>(in.U8() % 33) - 16);
  const float offset = (flags & 128) ? in.I8() * 4 * scale : 0.0f;

  IndexedMesh mesh;
  if (shape <= 2) {
    mesh = Soup(&in, shape);
  } else {
    mesh = Generated(&in, shape);
    Edit(&in, &mesh);
  }
  FUZZ_CHECK(mesh.positions.size() <= kMaxVertices + 2 && mesh.faces.size() <= kMaxFaces);
  for (Position &p : mesh.positions) {
    for (float &x : p) x = x * scale + offset;
  }
  const std::unique_ptr<draco::Mesh> input = draco_iwavelet::ToDracoMesh(mesh.positions, mesh.faces);
  const int qp = options.position_quantization_bits;

  // (a) Deterministic: two encoders, the same bytes or the same refusal.
  draco::EncoderBuffer stream, again;
  draco_iwavelet::Encoder encoder, second;
  encoder.SetOptions(options);
  second.SetOptions(options);
  const draco::Status status = encoder.EncodeMeshToBuffer(*input, &stream);
  const draco::Status status_again = second.EncodeMeshToBuffer(*input, &again);
  FUZZ_CHECK(status.ok() == status_again.ok());
  auto reference = testdata::DracoRoundTrip(*input, qp);
  static const bool verbose = std::getenv("IWAVELET_FUZZ_VERBOSE") != nullptr;
  if (verbose) {
    std::fprintf(stderr, "round trip: shape %d, %zu vertices, %zu faces, qp %d: %s", shape, mesh.positions.size(),
                 mesh.faces.size(), qp, status.ok() ? "" : status.error_msg_string().c_str());
    if (status.ok()) {
      std::fprintf(stderr, "%zu bytes, %u levels, %u vertices, %u faces (base %u), %s", stream.size(),
                   encoder.last_stats().levels, encoder.last_stats().vertices, encoder.last_stats().faces,
                   encoder.last_stats().base_faces, encoder.last_stats().predictor);
    }
    std::fprintf(stderr, "\n");
  }
  if (!status.ok()) {
    const std::string message = status.error_msg_string();
    FUZZ_CHECK(!message.empty());
    FUZZ_CHECK(message == status_again.error_msg_string());
    // Refused only what Draco's own round trip keeps no triangle of.
    FUZZ_CHECK_MSG(!reference.ok() || reference.value().faces.empty(),
                   "the encoder refuses a mesh Draco round-trips (" +
                       std::to_string(reference.ok() ? reference.value().faces.size() : 0) + " faces): " + message);
    return 0;
  }
  FUZZ_CHECK(stream.size() == again.size());
  FUZZ_CHECK(std::memcmp(stream.data(), again.data(), stream.size()) == 0);
  FUZZ_CHECK_MSG(reference.ok(),
                 "the encoder codes a mesh Draco's round trip fails on: " + reference.status().error_msg_string());
  const uint8_t *bytes = reinterpret_cast<const uint8_t *>(stream.data());
  const size_t length = stream.size();
  const draco_iwavelet::EncodeStats &stats = encoder.last_stats();
  FUZZ_CHECK(stats.total_bytes == length);

  // (b) It decodes.
  draco_iwavelet::Decoder decoder;
  auto decoded = decoder.Decode(bytes, length);
  FUZZ_CHECK_MSG(decoded.ok(), "the encoder's stream does not decode: " + decoded.status().error_msg_string());
  const PlainMesh decoded_mesh = CheckedPlainMesh(*decoded.value());
  FUZZ_CHECK(decoder.last_info().bytes_used == length);
  FUZZ_CHECK(decoder.last_info().level == static_cast<int>(stats.levels));
  FUZZ_CHECK(decoded_mesh.num_points == stats.vertices && decoded_mesh.faces.size() == stats.faces);

  // (c) Lossless against Draco's round trip at the same qp.
  const IndexedMesh ours = ToIndexed(decoded_mesh);
  const IndexedMesh &theirs = reference.value();
  FUZZ_CHECK_MSG(
      ours.faces.size() == theirs.faces.size(),
      std::to_string(ours.faces.size()) + " faces decoded, Draco's round trip " + std::to_string(theirs.faces.size()));
  FUZZ_CHECK_MSG(ours.positions.size() == theirs.positions.size(), std::to_string(ours.positions.size()) +
                                                                       " vertices decoded, Draco's round trip " +
                                                                       std::to_string(theirs.positions.size()));
  FUZZ_CHECK_MSG(draco_iwavelet::CanonicalTriangles(ours) == draco_iwavelet::CanonicalTriangles(theirs),
                 "the decoded triangles differ from Draco's round trip at qp " + std::to_string(qp));

  // (d) Every level end decodes as a prefix.
  draco_iwavelet::StreamError error = draco_iwavelet::StreamError::kNone;
  const auto inspected = draco_iwavelet::Inspect(bytes, length, &error);
  FUZZ_CHECK(inspected.ok());
  const draco_iwavelet::StreamInfo &info = inspected.value();
  FUZZ_CHECK(info.base_complete && info.num_levels == stats.levels && info.levels.size() == info.num_levels);
  FUZZ_CHECK(info.trailing_bytes == 0 && info.checksums == options.checksums);
  FUZZ_CHECK(info.quantization_bits == qp);
  FUZZ_CHECK(stats.level_end_bytes.size() == info.levels.size() + 1);
  for (size_t k = 0; k <= info.levels.size(); ++k) {
    const size_t end = k == 0 ? info.base_end : info.levels[k - 1].end;
    FUZZ_CHECK(stats.level_end_bytes[k] == end);
    draco_iwavelet::Decoder prefix;
    auto level = prefix.DecodePrefix(bytes, end);
    FUZZ_CHECK_MSG(level.ok(), "the prefix to level " + std::to_string(k) + " (" + std::to_string(end) +
                                   " bytes) does not decode: " + level.status().error_msg_string());
    FUZZ_CHECK(prefix.last_info().level == static_cast<int>(k));
    FUZZ_CHECK(prefix.last_info().bytes_used == end);
    const PlainMesh level_mesh = CheckedPlainMesh(*level.value());
    if (k == info.levels.size()) {
      FUZZ_CHECK(level_mesh == decoded_mesh);
      FUZZ_CHECK(prefix.last_info().next_level_end == 0);
    } else {
      FUZZ_CHECK(prefix.last_info().next_level_end == 0 || prefix.last_info().next_level_end == info.levels[k].end);
    }
    // One byte short of this level's end: the level before (or, for the base, truncated).
    draco_iwavelet::Decoder short_prefix;
    auto shorter = short_prefix.DecodePrefix(bytes, end - 1);
    if (k == 0) {
      FUZZ_CHECK(!shorter.ok() && short_prefix.last_info().error == draco_iwavelet::StreamError::kTruncated);
    } else {
      FUZZ_CHECK_MSG(shorter.ok(), "the prefix one byte short of level " + std::to_string(k) +
                                       " does not decode: " + shorter.status().error_msg_string());
      FUZZ_CHECK(short_prefix.last_info().level == static_cast<int>(k) - 1);
      FUZZ_CHECK(short_prefix.last_info().next_level_end == 0 || short_prefix.last_info().next_level_end == end);
      CheckedPlainMesh(*shorter.value());
    }
  }
  return 0;
}
