// An installed-package consumer of draco_iwavelet::decoder alone (it must link without the encoder's
// objects): decodes a stream file, as iwavelet_consumer writes it.
//
//   iwavelet_decoder_consumer stream_file [expected_faces]
//
// Checks that the stream's header (Inspect) and the decoded mesh agree on the face count (and that it is
// expected_faces when given), that the base level alone decodes to no more faces, and that the stream cut
// in half is refused as truncated. Exits 0 when every check passes, 1 otherwise.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <vector>

#include "draco_iwavelet/iwavelet.h"

int main(int argc, char **argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s stream_file [expected_faces]\n", argv[0]);
    return 1;
  }
  std::ifstream file(argv[1], std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (bytes.empty()) {
    std::fprintf(stderr, "iwavelet_decoder_consumer: FAILED: cannot read %s\n", argv[1]);
    return 1;
  }

  draco_iwavelet::StreamError error = draco_iwavelet::StreamError::kNone;
  const auto info = draco_iwavelet::Inspect(bytes.data(), bytes.size(), &error);
  if (!info.ok()) {
    std::fprintf(stderr, "iwavelet_decoder_consumer: FAILED: Inspect: %s (%s)\n", info.status().error_msg(),
                 draco_iwavelet::StreamErrorName(error));
    return 1;
  }

  draco_iwavelet::Decoder decoder;
  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char *>(bytes.data()), bytes.size());
  auto decoded = decoder.DecodeMeshFromBuffer(&in);
  if (!decoded.ok()) {
    std::fprintf(stderr, "iwavelet_decoder_consumer: FAILED: decode: %s\n", decoded.status().error_msg());
    return 1;
  }
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  const uint64_t expected = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : info.value().num_faces;
  if (mesh->num_faces() != info.value().num_faces || mesh->num_faces() != expected ||
      mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION) == nullptr) {
    std::fprintf(stderr, "iwavelet_decoder_consumer: FAILED: %u faces decoded, the header says %llu, expected %llu\n",
                 mesh->num_faces(), static_cast<unsigned long long>(info.value().num_faces),
                 static_cast<unsigned long long>(expected));
    return 1;
  }

  draco_iwavelet::Decoder base_decoder;
  base_decoder.SetMaxLevel(0);
  auto base = base_decoder.Decode(bytes.data(), bytes.size());
  if (!base.ok() || base.value()->num_faces() > mesh->num_faces()) {
    std::fprintf(stderr, "iwavelet_decoder_consumer: FAILED: the base level alone\n");
    return 1;
  }

  draco_iwavelet::Decoder cut_decoder;
  const auto cut = cut_decoder.Decode(bytes.data(), bytes.size() / 2);
  if (cut.ok() || cut_decoder.last_info().error != draco_iwavelet::StreamError::kTruncated) {
    std::fprintf(stderr, "iwavelet_decoder_consumer: FAILED: half the stream was not refused as truncated (%s)\n",
                 draco_iwavelet::StreamErrorName(cut_decoder.last_info().error));
    return 1;
  }

  std::printf("iwavelet_decoder_consumer: OK: %zu bytes, %llu levels, %u faces (base %u)\n", bytes.size(),
              static_cast<unsigned long long>(info.value().num_levels), mesh->num_faces(), base.value()->num_faces());
  return 0;
}
