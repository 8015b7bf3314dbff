#include "draco_iwavelet/gltf/gltf_asset.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include "draco_iwavelet/mesh/input_check.h"
#include "nlohmann/json.hpp"

namespace draco_iwavelet {
namespace gltf {
namespace {

using Json = nlohmann::json;

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;

draco::Status Error(const std::string &path, const std::string &message) {
  return draco::Status(draco::Status::DRACO_ERROR, "'" + path + "': " + message);
}

uint32_t ReadU32(const uint8_t *p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}
void AppendU32(uint32_t v, std::string *out) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

std::string Lowercase(std::string s) {
  for (char &c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// %XX escapes decoded (a URI's path, as glTF writes relative file names).
std::string UriDecode(const std::string &uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out.push_back(static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

// The path of an external file named by a URI, when it lies in the asset's folder or below; "" otherwise
// (absolute, a scheme, a ".." segment).
std::string LocalFile(const std::string &uri) {
  const std::string path = UriDecode(uri);
  if (path.empty() || path[0] == '/' || path[0] == '\\' || path.find(':') != std::string::npos) return "";
  size_t begin = 0;
  while (begin <= path.size()) {
    size_t end = path.find_first_of("/\\", begin);
    if (end == std::string::npos) end = path.size();
    if (path.compare(begin, end - begin, "..") == 0) return "";
    begin = end + 1;
  }
  return path;
}

std::string FolderOf(const std::string &path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// Keeps the bytes of every image tinygltf hands over (data URIs and bufferViews) as they are.
bool KeepImageBytes(gltf_model::Image *image, const int, std::string *, std::string *, int, int,
                    const unsigned char *bytes, int size, void *) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// Takes out of the JSON the indices of primitives whose indices accessor has no bufferView (tinygltf 2.7.0
// refuses them), into *taken as (mesh, primitive, accessor); checks the external files' URIs.
draco::Status PrepareJson(const std::string &path, bool external_files, Json *json,
                          std::vector<std::array<int, 3>> *taken) {
  if (!json->is_object()) return Error(path, "the glTF JSON is not an object");
  for (const char *list : {"buffers", "images"}) {
    const auto it = json->find(list);
    if (it == json->end() || !it->is_array()) continue;
    for (size_t i = 0; i < it->size(); ++i) {
      const Json &item = (*it)[i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      if (!external_files) {
        return Error(path, std::string(list) + "[" + std::to_string(i) + "] names the file '" + uri +
                               "' (external files are not read here)");
      }
      if (LocalFile(uri).empty()) {
        return Error(path, std::string(list) + "[" + std::to_string(i) + "] names '" + uri +
                               "', outside the asset's folder (only relative paths without '..' are read)");
      }
    }
  }
  const auto accessors = json->find("accessors");
  const auto meshes = json->find("meshes");
  if (accessors == json->end() || !accessors->is_array() || meshes == json->end() || !meshes->is_array()) {
    return draco::OkStatus();
  }
  for (size_t m = 0; m < meshes->size(); ++m) {
    Json &mesh = (*meshes)[m];
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    Json &primitives = mesh["primitives"];
    for (size_t p = 0; p < primitives.size(); ++p) {
      Json &primitive = primitives[p];
      if (!primitive.is_object() || !primitive.contains("indices") || !primitive["indices"].is_number_unsigned()) {
        continue;
      }
      const uint64_t index = primitive["indices"].get<uint64_t>();
      if (index >= accessors->size()) continue;  // tinygltf reports it
      const Json &accessor = (*accessors)[index];
      if (accessor.is_object() && !accessor.contains("bufferView") && !accessor.contains("sparse")) {
        taken->push_back({static_cast<int>(m), static_cast<int>(p), static_cast<int>(index)});
        primitive.erase("indices");
      }
    }
  }
  return draco::OkStatus();
}

// The name a file is written under before it is renamed over path: unique to this process and call, so
// that concurrent writers of the same output do not mix their bytes.
std::string TemporaryPath(const std::string &path) {
  static std::atomic<uint64_t> counter{0};
  return path + ".partial-" + std::to_string(static_cast<long long>(getpid())) + "-" + std::to_string(counter++);
}

// Writes the bytes to temp; false on any failure (the file removed).
bool WriteTemporary(const std::string &temp, const char *data, size_t size) {
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (out) out.write(data, static_cast<std::streamsize>(size));
  if (out) out.close();
  if (!out) {
    std::remove(temp.c_str());
    return false;
  }
  return true;
}

// A file name as a relative URI: every byte but the unreserved characters percent-encoded.
std::string UriEncode(const std::string &name) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out.push_back(ch);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

// Whether a path names a directory (a rename over it fails, after the .bin would have been replaced).
bool IsDirectory(const std::string &path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

std::string ImageMimeType(const std::vector<unsigned char> &bytes, const std::string &name) {
  const auto starts = [&](const char *magic, size_t offset, size_t size) {
    return bytes.size() >= offset + size && std::memcmp(bytes.data() + offset, magic, size) == 0;
  };
  if (starts("\x89PNG\r\n\x1a\n", 0, 8)) return "image/png";
  if (starts("\xff\xd8\xff", 0, 3)) return "image/jpeg";
  if (starts("RIFF", 0, 4) && starts("WEBP", 8, 4)) return "image/webp";
  if (starts("\xabKTX 20\xbb\r\n\x1a\n", 0, 12)) return "image/ktx2";
  const std::string lower = Lowercase(name);
  const auto ends = [&](const char *suffix) {
    const size_t n = std::strlen(suffix);
    return lower.size() >= n && lower.compare(lower.size() - n, n, suffix) == 0;
  };
  if (ends(".png")) return "image/png";
  if (ends(".jpg") || ends(".jpeg")) return "image/jpeg";
  if (ends(".webp")) return "image/webp";
  if (ends(".ktx2")) return "image/ktx2";
  return "";
}

std::string BinPathOf(const std::string &gltf_path) {
  const std::string lower = Lowercase(gltf_path);
  const bool gltf = lower.size() >= 5 && lower.compare(lower.size() - 5, 5, ".gltf") == 0;
  return (gltf ? gltf_path.substr(0, gltf_path.size() - 5) : gltf_path) + ".bin";
}

bool IsGlbPath(const std::string &path) {
  const std::string lower = Lowercase(path);
  return lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".glb") == 0;
}

draco::StatusOr<std::unique_ptr<Asset>> ReadAsset(const std::string &path) {
  std::vector<uint8_t> file;
  DRACO_RETURN_IF_ERROR(ReadRegularFile(path, &file));
  return ReadAssetFromBytes(std::move(file), path, FolderOf(path), /*external_files=*/true);
}

draco::StatusOr<std::unique_ptr<Asset>> ReadAssetFromBytes(std::vector<uint8_t> file, const std::string &path,
                                                           const std::string &folder, bool external_files) {
  if (file.size() > 0xffffffffu) return Error(path, "larger than 4 GiB");
  const bool binary = file.size() >= 4 && ReadU32(file.data()) == kGlbMagic;
  // The JSON, and for a .glb everything after its JSON chunk.
  std::string text;
  size_t rest = file.size();
  if (binary) {
    if (file.size() < 20) return Error(path, "a .glb shorter than its header");
    const uint32_t version = ReadU32(file.data() + 4), length = ReadU32(file.data() + 8);
    if (version != 2) return Error(path, "a .glb of version " + std::to_string(version) + " (only 2 is read)");
    if (length != file.size()) {
      return Error(path, "the .glb header says " + std::to_string(length) + " bytes, the file has " +
                             std::to_string(file.size()));
    }
    const uint32_t json_length = ReadU32(file.data() + 12);
    if (ReadU32(file.data() + 16) != kChunkJson || json_length > file.size() - 20) {
      return Error(path, "the .glb's first chunk is not a whole JSON chunk");
    }
    text.assign(reinterpret_cast<const char *>(file.data() + 20), json_length);
    rest = 20 + size_t{json_length};
    if (rest < file.size() && (file.size() - rest < 8 || ReadU32(file.data() + rest + 4) != kChunkBin)) {
      return Error(path, "the .glb's second chunk is not a BIN chunk");
    }
    // tinygltf 2.7.0 checks the BIN chunk's length without its 8-byte header, and would read past the end.
    if (rest < file.size() && ReadU32(file.data() + rest) > file.size() - rest - 8) {
      return Error(path, "the .glb's BIN chunk says " + std::to_string(ReadU32(file.data() + rest)) +
                             " bytes, the file has " + std::to_string(file.size() - rest - 8) + " after its header");
    }
  } else {
    text.assign(reinterpret_cast<const char *>(file.data()), file.size());
  }
  Json json = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) return Error(path, "the glTF JSON does not parse");
  std::vector<std::array<int, 3>> taken;
  DRACO_RETURN_IF_ERROR(PrepareJson(path, external_files, &json, &taken));
  if (!taken.empty()) {
    text = json.dump();
    while (binary && text.size() % 4 != 0) text.push_back(' ');
  }

  auto asset = std::make_unique<Asset>();
  gltf_model::TinyGLTF loader;
  loader.SetImageLoader(&KeepImageBytes, nullptr);
  std::string error, warning;
  bool loaded = false;
  try {
    if (binary) {
      std::string glb;
      AppendU32(kGlbMagic, &glb);
      AppendU32(2, &glb);
      AppendU32(static_cast<uint32_t>(20 + text.size() + (file.size() - rest)), &glb);
      AppendU32(static_cast<uint32_t>(text.size()), &glb);
      AppendU32(kChunkJson, &glb);
      glb += text;
      glb.append(reinterpret_cast<const char *>(file.data() + rest), file.size() - rest);
      file.clear();
      file.shrink_to_fit();
      loaded = loader.LoadBinaryFromMemory(&asset->model, &error, &warning,
                                           reinterpret_cast<const unsigned char *>(glb.data()),
                                           static_cast<unsigned int>(glb.size()), folder);
    } else {
      file.clear();
      file.shrink_to_fit();
      loaded = loader.LoadASCIIFromString(&asset->model, &error, &warning, text.data(),
                                          static_cast<unsigned int>(text.size()), folder);
    }
  } catch (const std::exception &e) {
    error = e.what();
    loaded = false;
  }
  if (!loaded) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    return Error(path, "not a valid glTF: " + (error.empty() ? std::string("tinygltf refused it") : error));
  }
  gltf_model::Model &model = asset->model;
  // tinygltf drops a primitive it cannot parse (one without attributes, say) and keeps the mesh: the
  // primitives would no longer be the JSON's.
  const auto meshes = json.find("meshes");
  const size_t json_meshes = meshes != json.end() && meshes->is_array() ? meshes->size() : 0;
  if (model.meshes.size() != json_meshes) return Error(path, "a mesh that does not parse");
  for (size_t m = 0; m < json_meshes; ++m) {
    const Json &mesh = (*meshes)[m];
    const size_t primitives = mesh.is_object() && mesh.contains("primitives") && mesh["primitives"].is_array()
                                  ? mesh["primitives"].size()
                                  : 0;
    if (model.meshes[m].primitives.size() != primitives) {
      return Error(path, "mesh " + std::to_string(m) + " has a primitive that does not parse");
    }
  }
  for (const auto &t : taken)
    model.meshes[static_cast<size_t>(t[0])].primitives[static_cast<size_t>(t[1])].indices = t[2];

  asset->image_bytes.resize(model.images.size());
  for (size_t i = 0; i < model.images.size(); ++i) {
    gltf_model::Image &image = model.images[i];
    if (image.bufferView >= 0) {
      image.image.clear();
    } else if (!image.image.empty()) {
      asset->image_bytes[i] = std::move(image.image);  // a data URI
      image.image.clear();
    } else if (!image.uri.empty()) {
      const std::string file_path = folder + LocalFile(image.uri);
      std::vector<uint8_t> bytes;
      const draco::Status read = ReadRegularFile(file_path, &bytes);
      if (!read.ok()) return Error(path, "image " + std::to_string(i) + ": " + read.error_msg_string());
      asset->image_bytes[i].assign(bytes.begin(), bytes.end());
      if (image.mimeType.empty()) image.mimeType = ImageMimeType(asset->image_bytes[i], image.uri);
    }
  }
  return asset;
}

draco::Status WriteAsset(gltf_model::Model *model, const std::string &path) {
  const bool glb = IsGlbPath(path);
  const std::string lower = Lowercase(path);
  if (!glb && (lower.size() < 5 || lower.compare(lower.size() - 5, 5, ".gltf") != 0)) {
    return Error(path, "the output must end in .gltf or .glb");
  }
  if (model->buffers.size() > 1) return Error(path, "more than one buffer to write");
  for (size_t i = 0; i < model->images.size(); ++i) {
    const gltf_model::Image &image = model->images[i];
    if (image.bufferView < 0 && image.uri.rfind("data:", 0) != 0) {
      return Error(path, "image " + std::to_string(i) + " has neither a bufferView nor a data URI");
    }
  }
  // The binary data: GLB's BIN chunk, or <name>.bin beside the .gltf (tinygltf's stream writer would
  // embed it as base64, so it is held out while the JSON is written).
  const bool with_bin = !glb && !model->buffers.empty();
  const std::string bin_path = with_bin ? BinPathOf(path) : std::string();
  if (glb && !model->buffers.empty() && model->buffers[0].data.size() > (uint64_t{1} << 32) - (uint64_t{1} << 20)) {
    return Error(path, "a .glb holds at most 4 GiB (its lengths are 32-bit): write .gltf");
  }
  // A rename over a directory fails: found before the .bin is replaced.
  if (IsDirectory(path) || (with_bin && IsDirectory(bin_path))) return Error(path, "a directory is in the way");
  if (!model->buffers.empty()) model->buffers[0].uri.clear();  // GLB: the BIN chunk
  std::vector<unsigned char> bin;
  if (with_bin) bin.swap(model->buffers[0].data);
  std::ostringstream out;
  gltf_model::TinyGLTF writer;
  bool written = false;
  try {
    written = writer.WriteGltfSceneToStream(model, out, /*prettyPrint=*/!glb, /*writeBinary=*/glb);
  } catch (const std::exception &) {
    written = false;
  }
  if (with_bin) model->buffers[0].data.swap(bin);
  if (!written) return Error(path, "tinygltf could not serialize the asset");
  std::string text = out.str();
  if (with_bin) {
    Json json = Json::parse(text, nullptr, false);
    if (json.is_discarded() || !json.contains("buffers")) return Error(path, "tinygltf wrote JSON that does not parse");
    const size_t slash = bin_path.find_last_of('/');
    json["buffers"][0]["uri"] = UriEncode(bin_path.substr(slash == std::string::npos ? 0 : slash + 1));
    json["buffers"][0]["byteLength"] = model->buffers[0].data.size();
    text = json.dump(2) + "\n";
  }
  const std::string temp = TemporaryPath(path), bin_temp = with_bin ? TemporaryPath(bin_path) : std::string();
  const auto &data = model->buffers.empty() ? bin : model->buffers[0].data;
  if (with_bin && !WriteTemporary(bin_temp, reinterpret_cast<const char *>(data.data()), data.size())) {
    return Error(bin_path, "cannot write");
  }
  if (!WriteTemporary(temp, text.data(), text.size())) {
    if (with_bin) std::remove(bin_temp.c_str());
    return Error(path, "cannot write");
  }
  if (with_bin && std::rename(bin_temp.c_str(), bin_path.c_str()) != 0) {
    std::remove(bin_temp.c_str());
    std::remove(temp.c_str());
    return Error(bin_path, "cannot write");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    return Error(path, "cannot write (" + std::string(with_bin ? "its .bin was written" : "nothing was written") + ")");
  }
  return draco::OkStatus();
}

}  // namespace gltf
}  // namespace draco_iwavelet
