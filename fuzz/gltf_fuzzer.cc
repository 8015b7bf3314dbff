// libFuzzer target: any bytes as a .glb or .gltf (by the magic) through the glTF side (src/draco_iwavelet/gltf):
// gltf::ReadAssetFromBytes without external files, then, when the asset loads, gltf::Transcode with
// Output::kPlain (--decode: every primitive with IWAVELET_mesh_compression or KHR_draco_mesh_compression
// decoded, hostile extension objects and hostile streams included) and, for small inputs, Output::kWavelet
// with Fallback::kRaw (every triangle primitive coded). Nothing is written. The transcoded model's
// invariants are checked, abort() on a violation. A failure with a draco::Status is fine. Build:
// IWAVELET_BUILD_FUZZERS (clang, libFuzzer); replay: fuzz_replay_gltf.
//
// Checked after each Transcode that succeeds:
//  - the binary data is one buffer (none when there is no data), every bufferView lies in buffer 0, every
//    accessor's bufferView (and a sparse accessor's two) and every image's is -1 or an existing one;
//  - the report names existing primitives; a primitive reported compressed has IWAVELET_mesh_compression,
//    no primitive keeps KHR_draco_mesh_compression (neither output writes it) and, after kPlain, none keeps
//    IWAVELET_mesh_compression;
//  - a transcoded primitive is TRIANGLES (strips and fans become lists; the streams hold triangles);
//  - a transcoded primitive's accessors exist, their data lies inside their bufferViews (with kPlain and
//    kRaw they all have data), the indices accessor has 3 x faces elements and every attribute accessor
//    one per vertex, as the report says;
//  - a compressed primitive has no morph targets (the codec reorders the vertices);
//  - every compressed primitive's extension object parses with ParseWaveletExtension against its
//    bufferView's length, DecodeCompressedPrimitive gives a mesh (the decoder facade's contract: one float
//    POSITION, faces and attribute maps in range) whose point and face counts are the last level's
//    vertexCount and faceCount and the accessors' counts, with the extension's attributes, and the mesh of
//    every coarser level has that level's counts.
// The wavelet pass runs only for inputs under kMaxWaveletInputBytes whose primitives (as the plain pass
// leaves them) come to at most kMaxWaveletFaces faces and kMaxWaveletPoints points in all, so that each
// input runs well under libFuzzer's -timeout of tools/fuzz.sh (1 s) under ASan.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "draco_iwavelet/gltf/gltf_asset.h"
#include "draco_iwavelet/gltf/primitive_mesh.h"
#include "draco_iwavelet/gltf/transcoder.h"
#include "draco_iwavelet/gltf/wavelet_extension.h"
#include "fuzz/fuzz_common.h"
#include "third_party/tinygltf/tinygltf_private.h"

namespace {

namespace gltf = draco_iwavelet::gltf;
using draco_iwavelet::fuzz::CheckedPlainMesh;

constexpr size_t kMaxWaveletInputBytes = 4096;
constexpr uint64_t kMaxWaveletFaces = 400;
constexpr uint64_t kMaxWaveletPoints = 1200;
constexpr size_t kMaxWaveletPrimitives = 16;

std::string Where(size_t m, size_t p) { return "mesh " + std::to_string(m) + " primitive " + std::to_string(p); }

// The model's references to bufferViews and buffers.
void CheckBuffers(const gltf_model::Model &model) {
  FUZZ_CHECK(model.buffers.size() <= 1);
  const size_t buffer_bytes = model.buffers.empty() ? 0 : model.buffers[0].data.size();
  for (size_t i = 0; i < model.bufferViews.size(); ++i) {
    const gltf_model::BufferView &view = model.bufferViews[i];
    FUZZ_CHECK_MSG(view.buffer == 0 && !model.buffers.empty(), "bufferView " + std::to_string(i) + " names buffer " +
                                                                   std::to_string(view.buffer) + " of " +
                                                                   std::to_string(model.buffers.size()));
    FUZZ_CHECK_MSG(view.byteOffset <= buffer_bytes && view.byteLength <= buffer_bytes - view.byteOffset,
                   "bufferView " + std::to_string(i) + " at " + std::to_string(view.byteOffset) + " + " +
                       std::to_string(view.byteLength) + " in a buffer of " + std::to_string(buffer_bytes));
  }
  const auto view_ok = [&](int index) {
    return index == -1 || (index >= 0 && static_cast<size_t>(index) < model.bufferViews.size());
  };
  for (size_t i = 0; i < model.accessors.size(); ++i) {
    const gltf_model::Accessor &accessor = model.accessors[i];
    FUZZ_CHECK_MSG(view_ok(accessor.bufferView), "accessor " + std::to_string(i) + " names bufferView " +
                                                     std::to_string(accessor.bufferView) + " of " +
                                                     std::to_string(model.bufferViews.size()));
    if (accessor.sparse.isSparse) {
      FUZZ_CHECK(view_ok(accessor.sparse.indices.bufferView));
      FUZZ_CHECK(view_ok(accessor.sparse.values.bufferView));
    }
  }
  for (size_t i = 0; i < model.images.size(); ++i) {
    FUZZ_CHECK_MSG(view_ok(model.images[i].bufferView),
                   "image " + std::to_string(i) + " names bufferView " + std::to_string(model.images[i].bufferView));
  }
}

// An accessor made by the transcoder: it exists, has `count` elements, and its data (when it has a
// bufferView, which with_data requires) lies inside the bufferView.
void CheckAccessor(const gltf_model::Model &model, int index, uint64_t count, bool with_data, const std::string &what) {
  FUZZ_CHECK_MSG(index >= 0 && static_cast<size_t>(index) < model.accessors.size(),
                 what + ": accessor " + std::to_string(index) + " of " + std::to_string(model.accessors.size()));
  const gltf_model::Accessor &accessor = model.accessors[static_cast<size_t>(index)];
  FUZZ_CHECK_MSG(accessor.count == count,
                 what + ": " + std::to_string(accessor.count) + " elements, not " + std::to_string(count));
  FUZZ_CHECK(!accessor.sparse.isSparse);
  if (with_data) FUZZ_CHECK_MSG(accessor.bufferView >= 0, what + ": no data");
  if (accessor.bufferView < 0) return;
  const int component = gltf_model::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
  const int components = gltf_model::GetNumComponentsInType(static_cast<uint32_t>(accessor.type));
  FUZZ_CHECK(component > 0 && components > 0);
  const uint64_t element = static_cast<uint64_t>(component) * static_cast<uint64_t>(components);
  const gltf_model::BufferView &view = model.bufferViews[static_cast<size_t>(accessor.bufferView)];
  const uint64_t stride = view.byteStride != 0 ? view.byteStride : element;
  FUZZ_CHECK(stride >= element);
  if (accessor.count > 0) {
    FUZZ_CHECK_MSG(accessor.byteOffset + stride * (accessor.count - 1) + element <= view.byteLength,
                   what + ": data outside its bufferView");
  }
}

// passed_through: the report says the primitive was kept as it was (a KHR_draco primitive with attributes
// outside its stream keeps its extension).
void CheckExtensionsLeft(const gltf_model::Primitive &primitive, bool wavelet_allowed, bool passed_through,
                         const std::string &where) {
  FUZZ_CHECK_MSG(passed_through || primitive.extensions.count(gltf::kDracoExtension) == 0,
                 where + " keeps KHR_draco_mesh_compression");
  if (!wavelet_allowed) {
    FUZZ_CHECK_MSG(primitive.extensions.count(gltf::kWaveletExtension) == 0,
                   where + " keeps IWAVELET_mesh_compression after --decode");
  }
}

// A primitive with IWAVELET_mesh_compression in the output.
void CheckCompressed(const gltf_model::Model &model, const gltf_model::Primitive &primitive,
                     const gltf::PrimitiveReport *report, const std::string &where) {
  // WhyNotCompressible refuses morph targets: the codec reorders the vertices, the targets would not follow.
  FUZZ_CHECK_MSG(primitive.targets.empty(), where + " is compressed with morph targets");
  const gltf_model::Value &value = primitive.extensions.at(gltf::kWaveletExtension);
  FUZZ_CHECK_MSG(value.IsObject() && value.Has("bufferView") && value.Get("bufferView").IsInt(), where);
  const int view = value.Get("bufferView").GetNumberAsInt();
  FUZZ_CHECK_MSG(view >= 0 && static_cast<size_t>(view) < model.bufferViews.size(),
                 where + ": bufferView " + std::to_string(view));
  const auto parsed =
      gltf::ParseWaveletExtension(value, model.bufferViews[static_cast<size_t>(view)].byteLength, where);
  FUZZ_CHECK_MSG(parsed.ok(), parsed.status().error_msg_string());
  const gltf::WaveletExtension &extension = parsed.value();
  FUZZ_CHECK(extension.buffer_view == view && !extension.levels.empty());
  const gltf::ExtensionLevel &last = extension.levels.back();

  bool found = false;
  auto decoded = gltf::DecodeCompressedPrimitive(model, primitive, where, &found);
  FUZZ_CHECK_MSG(decoded.ok(), decoded.status().error_msg_string());
  FUZZ_CHECK(found && decoded.value().mesh != nullptr);
  const draco::Mesh &mesh = *decoded.value().mesh;
  CheckedPlainMesh(mesh);
  FUZZ_CHECK_MSG(mesh.num_points() == last.vertex_count && mesh.num_faces() == last.face_count,
                 where + ": decoded " + std::to_string(mesh.num_points()) + " points " +
                     std::to_string(mesh.num_faces()) + " faces, the last level says " +
                     std::to_string(last.vertex_count) + " and " + std::to_string(last.face_count));
  if (report != nullptr) FUZZ_CHECK(report->vertices == mesh.num_points() && report->faces == mesh.num_faces());

  // The primitive's accessors describe that mesh, with the extension's attributes (kRaw: with data).
  const std::set<std::string> semantics(decoded.value().semantics.begin(), decoded.value().semantics.end());
  FUZZ_CHECK(semantics.size() == extension.attributes.size());
  FUZZ_CHECK(primitive.attributes.size() == extension.attributes.size());
  CheckAccessor(model, primitive.indices, 3 * uint64_t{mesh.num_faces()}, /*with_data=*/true, where + " indices");
  for (const auto &a : extension.attributes) {
    FUZZ_CHECK_MSG(semantics.count(a.first) == 1, where + ": " + a.first + " not decoded");
    const auto it = primitive.attributes.find(a.first);
    FUZZ_CHECK_MSG(it != primitive.attributes.end(), where + ": no accessor for " + a.first);
    CheckAccessor(model, it->second, mesh.num_points(), /*with_data=*/true, where + " " + a.first);
  }

  // Every coarser level decodes to its counts.
  for (size_t k = 0; k + 1 < extension.levels.size(); ++k) {
    bool level_found = false;
    auto level = gltf::DecodeCompressedPrimitive(model, primitive, where, &level_found, static_cast<int>(k));
    FUZZ_CHECK_MSG(level.ok(), "level " + std::to_string(k) + ": " + level.status().error_msg_string());
    FUZZ_CHECK(level_found && level.value().mesh != nullptr);
    CheckedPlainMesh(*level.value().mesh);
    FUZZ_CHECK_MSG(level.value().mesh->num_points() == extension.levels[k].vertex_count &&
                       level.value().mesh->num_faces() == extension.levels[k].face_count,
                   where + ": level " + std::to_string(k) + " decodes to other counts than the extension's");
  }
}

// The model after a successful Transcode with the given output (kPlain or kWavelet with kRaw).
void CheckTranscoded(const gltf_model::Model &model, const gltf::TranscodeReport &report, gltf::Output output) {
  CheckBuffers(model);
  const bool wavelet = output == gltf::Output::kWavelet;
  std::map<std::pair<int, int>, const gltf::PrimitiveReport *> reported;
  for (const gltf::PrimitiveReport &entry : report.primitives) {
    FUZZ_CHECK(entry.mesh >= 0 && static_cast<size_t>(entry.mesh) < model.meshes.size());
    const auto &primitives = model.meshes[static_cast<size_t>(entry.mesh)].primitives;
    FUZZ_CHECK(entry.primitive >= 0 && static_cast<size_t>(entry.primitive) < primitives.size());
    FUZZ_CHECK(reported.emplace(std::make_pair(entry.mesh, entry.primitive), &entry).second);
    const gltf_model::Primitive &primitive = primitives[static_cast<size_t>(entry.primitive)];
    const std::string where = Where(static_cast<size_t>(entry.mesh), static_cast<size_t>(entry.primitive));
    FUZZ_CHECK_MSG(entry.compressed == (primitive.extensions.count(gltf::kWaveletExtension) != 0),
                   where + ": reported compressed " + std::to_string(entry.compressed));
    if (entry.compressed) FUZZ_CHECK(wavelet && entry.transcoded);
    if (!entry.transcoded) continue;
    FUZZ_CHECK(primitive.mode == TINYGLTF_MODE_TRIANGLES);
    if (entry.compressed) {
      CheckCompressed(model, primitive, &entry, where);
    } else {
      // Decoded into plain accessors with data.
      CheckAccessor(model, primitive.indices, 3 * entry.faces, /*with_data=*/true, where + " indices");
      for (const auto &a : primitive.attributes) {
        CheckAccessor(model, a.second, entry.vertices, /*with_data=*/true, where + " " + a.first);
      }
    }
  }
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      const gltf_model::Primitive &primitive = model.meshes[m].primitives[p];
      const auto entry = reported.find({static_cast<int>(m), static_cast<int>(p)});
      FUZZ_CHECK_MSG(entry != reported.end(), Where(m, p) + " not reported");
      CheckExtensionsLeft(primitive, wavelet, !entry->second->transcoded, Where(m, p));
    }
  }
}

// The faces and points the wavelet pass would encode: every primitive of the plain pass's output that the
// transcoder can compress, read as it reads them. False when over the bounds.
bool SmallEnoughToEncode(const gltf_model::Model &model) {
  uint64_t faces = 0, points = 0;
  size_t primitives = 0;
  for (const gltf_model::Mesh &mesh : model.meshes) {
    for (const gltf_model::Primitive &primitive : mesh.primitives) {
      if (++primitives > kMaxWaveletPrimitives) return false;
      if (!gltf::WhyNotCompressible(model, primitive).empty()) continue;
      const auto read = gltf::PrimitiveToMesh(model, primitive);
      if (!read.ok()) continue;
      faces += read.value().mesh->num_faces();
      points += read.value().mesh->num_points();
      if (faces > kMaxWaveletFaces || points > kMaxWaveletPoints) return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  auto read = gltf::ReadAssetFromBytes(std::vector<uint8_t>(data, data + size), "fuzz.glb", "",
                                       /*external_files=*/false);
  if (!read.ok()) {
    FUZZ_CHECK(!read.status().error_msg_string().empty());
    return 0;
  }
  std::unique_ptr<gltf::Asset> plain = std::move(read).value();
  FUZZ_CHECK(plain != nullptr);
  FUZZ_CHECK(plain->image_bytes.size() == plain->model.images.size());
  const bool small = size < kMaxWaveletInputBytes;
  std::unique_ptr<gltf::Asset> wavelet;
  if (small) wavelet = std::make_unique<gltf::Asset>(*plain);

  gltf::TranscodeOptions plain_options;
  plain_options.output = gltf::Output::kPlain;
  plain_options.encode.threads = 1;
  gltf::TranscodeReport plain_report;
  const draco::Status decoded = gltf::Transcode(plain.get(), plain_options, &plain_report);
  if (!decoded.ok()) {
    FUZZ_CHECK(!decoded.error_msg_string().empty());
    return 0;
  }
  CheckTranscoded(plain->model, plain_report, gltf::Output::kPlain);
  if (!small || !SmallEnoughToEncode(plain->model)) return 0;

  gltf::TranscodeOptions wavelet_options;
  wavelet_options.output = gltf::Output::kWavelet;
  wavelet_options.fallback = gltf::Fallback::kRaw;
  wavelet_options.encode.threads = 1;
  gltf::TranscodeReport wavelet_report;
  const draco::Status coded = gltf::Transcode(wavelet.get(), wavelet_options, &wavelet_report);
  if (!coded.ok()) {
    FUZZ_CHECK(!coded.error_msg_string().empty());
    return 0;
  }
  CheckTranscoded(wavelet->model, wavelet_report, gltf::Output::kWavelet);
  return 0;
}
