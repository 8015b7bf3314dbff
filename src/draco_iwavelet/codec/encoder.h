// The iwavelet encoder: a draco::Mesh in, the progressive stream of docs/bitstream.md out.
#ifndef DRACO_IWAVELET_CODEC_ENCODER_H_
#define DRACO_IWAVELET_CODEC_ENCODER_H_

#include <cstdint>
#include <vector>

#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/hierarchy/hierarchy.h"
#include "draco_iwavelet/wavelet/lifting.h"

namespace draco_iwavelet {

struct EncoderOptions {
  int quantization_bits = 11;  // 1..30, as draco_encoder -qp
  int compression_level = 7;   // 0..10, as draco_encoder -cl; sets Draco's effort on the base mesh
  Predictor predictor = Predictor::kButterfly;
  bool lifting = false;  // the update step of eq. 19-20 (measured: it does not pay for lossless coding)
  HierarchyOptions hierarchy;
};

struct EncodeStats {
  uint32_t vertices = 0, faces = 0;  // of the input as coded (non-manifold vertices split)
  uint32_t levels = 0, base_vertices = 0, base_faces = 0;
  size_t header_bytes = 0, base_bytes = 0, connectivity_bytes = 0, geometry_bytes = 0, total_bytes = 0;
};

// Encodes the positions and triangles of `mesh`. Deterministic: the same mesh and options give the same
// bytes. Fails with a message on meshes it cannot code yet (no triangles, a non-manifold edge, a face with
// a repeated vertex, inconsistent orientation).
draco::StatusOr<std::vector<uint8_t>> Encode(const draco::Mesh &mesh, const EncoderOptions &options,
                                             EncodeStats *stats);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_ENCODER_H_
