// The glTF transcoder: every triangle primitive of an asset coded as an IWAVELET_mesh_compression stream
// (docs/extensions/IWAVELET_mesh_compression/README.md), everything else kept as it was; and the way
// back, primitives with the extension (or KHR_draco_mesh_compression) decoded into plain accessors.
//
// Per primitive: the source mesh (the primitive's accessors, or the decode of a compressed primitive's
// stream), the codec's stream and its decode, level by level (each level's byte range and counts go in
// the extension), then new accessors that describe the decoded data, with the data itself for
// Fallback::kRaw, and KHR_draco_mesh_compression's stream beside for Fallback::kDraco. Primitives that
// share their accessors share the result. Primitives it cannot compress (points, lines, morph targets,
// sparse accessors, data the encoder refuses) pass through untouched, with a message in the report.
// Last, the asset's binary data is rebuilt as one buffer: the bufferViews still referenced, the new
// streams and accessors, and images given by URI or data URI embedded (so that the output stands alone);
// accessors and bufferViews nothing references any more are left out.
#ifndef DRACO_IWAVELET_GLTF_TRANSCODER_H_
#define DRACO_IWAVELET_GLTF_TRANSCODER_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "draco/core/status.h"
#include "draco_iwavelet/gltf/gltf_asset.h"
#include "draco_iwavelet/gltf/primitive_mesh.h"
#include "draco_iwavelet/iwavelet.h"

namespace draco_iwavelet {
namespace gltf {

enum class Fallback : uint8_t {
  kNone,   // accessors without data; the extension required
  kRaw,    // accessors with the decoded data; the extension only used
  kDraco,  // KHR_draco_mesh_compression too (required), the extension only used
};

enum class Output : uint8_t {
  kWavelet,  // IWAVELET_mesh_compression (with the fallback asked for)
  kDraco,    // KHR_draco_mesh_compression alone, as draco_transcoder writes: the comparison's other side
  kPlain,    // no compression: compressed primitives decoded into plain accessors (--decode)
};

struct TranscodeOptions {
  // The codec's settings; the quantization applies to KHR_draco_mesh_compression's streams too.
  // Defaults: draco_transcoder's (-qp 11 -qt 10 -qn 8 -qc 8 -qtg 8 -qw 8 -qg 8).
  EncodeOptions encode;
  int draco_compression_level = 7;  // KHR_draco_mesh_compression's streams (draco_transcoder's default)
  Fallback fallback = Fallback::kNone;
  Output output = Output::kWavelet;
  // Output::kPlain: decode IWAVELET_mesh_compression streams up to this level (0 the base; a stream with
  // fewer levels is decoded whole); -1: every level.
  int decode_level = -1;
};

struct PrimitiveReport {
  int mesh = 0, primitive = 0;
  std::string mesh_name;
  bool compressed = false;  // written compressed
  bool transcoded = false;  // compressed or (--decode) decoded; false: passed through untouched (message says why)
  bool shared = false;      // the same accessors as an earlier primitive: its result reused
  std::string message;
  uint64_t vertices = 0, faces = 0;  // decoded, finest level
  int levels = 0;                    // of the wavelet stream, the base included
  size_t stream_bytes = 0;           // the primitive's stream (wavelet, or Draco's with Output::kDraco)
  size_t draco_bytes = 0;            // KHR_draco_mesh_compression's stream, where written
};

struct TranscodeReport {
  std::vector<PrimitiveReport> primitives;
  std::vector<std::string> notes;            // what was dropped or kept as it was, and why
  size_t stream_bytes = 0, draco_bytes = 0;  // over the primitives, each shared stream once
};

// Transcodes the asset in place. Fails, with a message naming the mesh and primitive, on an option out of
// range, an asset that uses EXT_ or KHR_meshopt_compression (decompress it first), a compressed primitive
// whose stream does not decode or whose extension disagrees with it, a reference to an object that does
// not exist, bufferViews that overlap beyond twice the buffers' bytes, or data outside its buffer.
draco::Status Transcode(Asset *asset, const TranscodeOptions &options, TranscodeReport *report);

// The mesh of a primitive compressed with IWAVELET_mesh_compression (up to max_level, -1: all; the
// prefix the extension's levels say) or else KHR_draco_mesh_compression, with the semantics its
// extension maps; *found is false (and the result empty) when it has neither. Fails, with `where` in the
// message, on an extension object or stream that is not valid.
draco::StatusOr<PrimitiveMesh> DecodeCompressedPrimitive(const gltf_model::Model &model,
                                                         const gltf_model::Primitive &primitive,
                                                         const std::string &where, bool *found, int max_level = -1);

}  // namespace gltf
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_GLTF_TRANSCODER_H_
