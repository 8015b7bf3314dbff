// The IWAVELET_mesh_compression extension object of a mesh primitive (docs/extensions/
// IWAVELET_mesh_compression/README.md): where the stream is, which stream attribute each glTF attribute
// is, and each level's byte range and counts for progressive loading. Written and read by one pair of
// functions, so that the transcoder and its --decode agree with the specification.
#ifndef DRACO_IWAVELET_GLTF_WAVELET_EXTENSION_H_
#define DRACO_IWAVELET_GLTF_WAVELET_EXTENSION_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "draco/core/status_or.h"
#include "third_party/tinygltf/tinygltf_private.h"

namespace draco_iwavelet {
namespace gltf {

inline constexpr char kWaveletExtension[] = "IWAVELET_mesh_compression";
inline constexpr char kDracoExtension[] = "KHR_draco_mesh_compression";

struct ExtensionLevel {
  uint64_t byte_offset = 0, byte_length = 0;  // inside the bufferView; level 0 is the header and the base
  uint64_t vertex_count = 0, face_count = 0;  // of the mesh decoded at this level
};

struct WaveletExtension {
  int buffer_view = -1;
  std::map<std::string, int> attributes;  // glTF semantic -> the attribute's unique id in the stream
  std::vector<ExtensionLevel> levels;     // coarse to fine, contiguous from byte 0
};

gltf_model::Value ToValue(const WaveletExtension &extension);

// An index property's value (a bufferView, an accessor): the integer, or -2 when it is not a whole number
// from 0 to 2^31 - 1 (a string, 1e30, 2.5: hostile input reads as no index instead of undefined behaviour).
int ValueIndex(const gltf_model::Value &value);

// Checks what the specification requires of the object alone (types, ranges, levels contiguous from 0 and
// ending at buffer_view_length); `where` names it in messages.
draco::StatusOr<WaveletExtension> ParseWaveletExtension(const gltf_model::Value &value, uint64_t buffer_view_length,
                                                        const std::string &where);

// KHR_draco_mesh_compression's object: {bufferView, attributes}.
gltf_model::Value DracoExtensionValue(int buffer_view, const std::map<std::string, int> &attributes);
// Reads one; fails on a missing or mistyped property.
draco::Status ParseDracoExtension(const gltf_model::Value &value, const std::string &where, int *buffer_view,
                                  std::map<std::string, int> *attributes);

}  // namespace gltf
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_GLTF_WAVELET_EXTENSION_H_
