// Reading and writing whole glTF 2.0 assets (.gltf with its external files, or .glb) through the project's
// private tinygltf (third_party/tinygltf/tinygltf_private.h).
//
// Two things tinygltf 2.7.0 does not do as a transcoder needs are done here:
// - It refuses a primitive whose indices accessor has no bufferView, which is how every compressed
//   primitive without a fallback looks (KHR_draco_mesh_compression's and IWAVELET_mesh_compression's):
//   such indices are taken out of the JSON before tinygltf parses it and put back after.
// - It writes files in place; WriteAsset writes every file under a temporary name and renames it only
//   when all are complete, so an error leaves no partial output.
// Images are kept as the bytes they are (never decoded): Asset::image_bytes has those of images given by a
// data URI or an external file, which tinygltf would otherwise drop or leave as a path relative to the
// input.
#ifndef DRACO_IWAVELET_GLTF_GLTF_ASSET_H_
#define DRACO_IWAVELET_GLTF_GLTF_ASSET_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "draco/core/status.h"
#include "draco/core/status_or.h"
#include "third_party/tinygltf/tinygltf_private.h"

namespace draco_iwavelet {
namespace gltf {

struct Asset {
  gltf_model::Model model;
  // Per image of model.images: its encoded bytes (PNG, JPEG, ...) when the image has no bufferView (a
  // data URI or an external file, read from beside the asset), else empty.
  std::vector<std::vector<unsigned char>> image_bytes;
};

// Reads a .gltf (its buffers and images from beside it) or a .glb. External files must lie in the asset's
// folder or below it (no absolute path, no ".."), and exist. Every error names the file.
draco::StatusOr<std::unique_ptr<Asset>> ReadAsset(const std::string &path);
// The same on the bytes of a .gltf or .glb, `path` naming them in messages; external files are read from
// `folder` (a path ending in '/', or "" for the current folder) when external_files, else refused.
draco::StatusOr<std::unique_ptr<Asset>> ReadAssetFromBytes(std::vector<uint8_t> bytes, const std::string &path,
                                                           const std::string &folder, bool external_files);

// Writes the model as .glb (by the extension, case-insensitive) or as .gltf with its one buffer in
// <name>.bin beside it. The model must have at most one buffer, with its bytes in data (none for an
// asset without binary data); every image must have a bufferView or a data URI. Atomic: nothing is
// written unless every file is.
draco::Status WriteAsset(gltf_model::Model *model, const std::string &path);  // buffer 0 left without uri

// Whether the path names a .glb (else .gltf is assumed; anything else is refused by WriteAsset).
bool IsGlbPath(const std::string &path);
// The .bin WriteAsset writes beside a .gltf: the path with .bin in place of .gltf.
std::string BinPathOf(const std::string &gltf_path);
// An image's MIME type from its first bytes (PNG, JPEG, WebP, KTX2), else from its name's extension; ""
// when neither tells.
std::string ImageMimeType(const std::vector<unsigned char> &bytes, const std::string &name);

}  // namespace gltf
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_GLTF_GLTF_ASSET_H_
