#include "tools/compare/lod_anchor.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "draco/compression/encode.h"

#if MESHOPTIMIZER_VERSION < 180
#error "meshoptimizer 0.18 or later is needed (meshopt_simplify with its options argument)"
#endif

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// The triangles of `indices` (3 per face) over the used vertices of `positions`, renumbered in first-use order.
IndexedMesh Compact(const std::vector<Position> &positions, const std::vector<unsigned> &indices) {
  IndexedMesh out;
  std::vector<uint32_t> remap(positions.size(), std::numeric_limits<uint32_t>::max());
  out.faces.reserve(indices.size() / 3);
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    Face f;
    for (int k = 0; k < 3; ++k) {
      uint32_t &to = remap[indices[i + k]];
      if (to == std::numeric_limits<uint32_t>::max()) {
        to = static_cast<uint32_t>(out.positions.size());
        out.positions.push_back(positions[indices[i + k]]);
      }
      f[k] = VertexIndex(to);
    }
    out.faces.push_back(f);
  }
  return out;
}

}  // namespace

draco::StatusOr<Lod> SimplifyLod(const IndexedMesh &mesh, int divisor, const LodAnchorOptions &options) {
  const size_t faces = mesh.faces.size();
  if (faces == 0 || mesh.positions.empty()) return Error("LOD: the mesh has no faces");
  if (faces < options.min_faces) {
    return Error("LOD: " + std::to_string(faces) + " faces, fewer than " + std::to_string(options.min_faces));
  }
  if (divisor < 1) return Error("LOD: the divisor must be positive");
  std::vector<unsigned> indices;
  indices.reserve(3 * faces);
  for (const Face &f : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      if (f[k].value() >= mesh.positions.size()) return Error("LOD: a face's vertex is out of range");
      indices.push_back(f[k].value());
    }
  }
  Lod lod;
  lod.divisor = divisor;
  lod.target_faces = static_cast<uint32_t>(std::max<size_t>(1, faces / static_cast<size_t>(divisor)));
  const float *xyz = mesh.positions[0].data();
  static_assert(sizeof(Position) == 3 * sizeof(float), "positions must be packed float triples");
  std::vector<unsigned> simplified(indices.size());
  size_t count =
      meshopt_simplify(simplified.data(), indices.data(), indices.size(), xyz, mesh.positions.size(), sizeof(Position),
                       3 * size_t{lod.target_faces}, options.target_error, 0, &lod.simplifier_error);
  if (static_cast<double>(count / 3) > options.max_overshoot * lod.target_faces) {
    // Vertex clustering lands on the largest grid under its target, which can be far below it: asked for
    // the target and for max_overshoot times it, the result nearer the target is kept.
    const auto miss = [&](size_t n) { return std::llabs(static_cast<long long>(n / 3) - lod.target_faces); };
    std::vector<unsigned> sloppy(indices.size());
    for (const double factor : {1.0, options.max_overshoot}) {
      float sloppy_error = 0;
      const size_t target = 3 * static_cast<size_t>(std::floor(factor * lod.target_faces));
      const size_t sloppy_count =
          meshopt_simplifySloppy(sloppy.data(), indices.data(), indices.size(), xyz, mesh.positions.size(),
                                 sizeof(Position), target, options.target_error, &sloppy_error);
      if (sloppy_count >= 3 && miss(sloppy_count) < miss(count)) {
        std::copy(sloppy.begin(), sloppy.begin() + static_cast<std::ptrdiff_t>(sloppy_count), simplified.begin());
        count = sloppy_count;
        lod.sloppy = true;
        lod.simplifier_error = sloppy_error;
      }
    }
  }
  if (count < 3) return Error("LOD 1/" + std::to_string(divisor) + ": the simplifier left no face");
  simplified.resize(count);
  lod.mesh = Compact(mesh.positions, simplified);
  return lod;
}

draco::StatusOr<CodedLod> CodeLod(const IndexedMesh &mesh, int divisor, int quantization_bits,
                                  const LodAnchorOptions &options) {
  CodedLod out;
  DRACO_ASSIGN_OR_RETURN(out.lod, SimplifyLod(mesh, divisor, options));
  const std::unique_ptr<draco::Mesh> draco_mesh = ToDracoMesh(out.lod.mesh.positions, out.lod.mesh.faces);
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, quantization_bits);
  encoder.SetSpeedOptions(0, 0);  // cl 10
  draco::EncoderBuffer buffer;
  const draco::Status encoded = encoder.EncodeMeshToBuffer(*draco_mesh, &buffer);
  if (!encoded.ok()) return Error("LOD 1/" + std::to_string(divisor) + ": Draco: " + encoded.error_msg_string());
  out.draco.assign(buffer.data(), buffer.data() + buffer.size());
  auto decoded = DecodeWithDraco(out.draco);
  if (!decoded.ok()) {
    return Error("LOD 1/" + std::to_string(divisor) + ": Draco's decode: " + decoded.status().error_msg_string());
  }
  DRACO_ASSIGN_OR_RETURN(out.decoded, FromDracoMesh(*decoded.value()));
  return out;
}

std::vector<LodPrefixComparison> CompareLodsWithPrefixes(const std::vector<RdPoint> &points) {
  return ComparePointsWithPrefixes(points, kLodCodec);
}

std::vector<LodPrefixComparison> ComparePointsWithPrefixes(const std::vector<RdPoint> &points,
                                                           const std::string &codec) {
  std::vector<LodPrefixComparison> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const RdPoint &lod : points) {
    if (lod.codec != codec) continue;
    LodPrefixComparison c;
    c.lod = lod;
    for (const RdPoint &p : points) {
      if ((p.codec != "iwavelet" && p.codec != kCutCodec) || p.bytes > lod.bytes) continue;
      if (!c.prefix_fits || p.error.rms < c.prefix.error.rms) c.prefix = p;
      c.prefix_fits = true;
    }
    c.rms_ratio = c.prefix_fits && lod.error.rms > 0 ? c.prefix.error.rms / lod.error.rms : nan;
    c.hausdorff_ratio = c.prefix_fits && lod.error.hausdorff > 0 ? c.prefix.error.hausdorff / lod.error.hausdorff : nan;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace draco_iwavelet
