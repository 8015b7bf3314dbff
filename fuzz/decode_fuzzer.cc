// libFuzzer target: any bytes through the decoding facade (iwavelet.h): Inspect, Decoder::Decode and
// Decoder::DecodePrefix on the same bytes, with the properties that tie them together checked (abort()
// on a violation). Build: IWAVELET_BUILD_FUZZERS (clang, libFuzzer); replay: fuzz_replay_decode.
//
// Properties:
//  - a failure has a StreamError other than kNone, a success kNone;
//  - Inspect fails exactly when the header or the framing is bad, and then both decodes fail with the
//    same kind;
//  - a decoded mesh has one float POSITION (one value per point when it has no other attribute), every
//    point maps to existing values of every attribute (0.6 on), and its faces index existing points;
//  - Decode succeeds exactly when DecodePrefix decodes every level, and then both give the same mesh, the
//    header's counts (its vertices as position values), all the bytes used;
//  - DecodePrefix decodes the levels Inspect finds whole, and reports their end as bytes_used; when it stops
//    before the last level, Decode fails as truncated and next_level_end is Inspect's next part end;
//  - after a successful Decode, Decode with max_level k equals DecodePrefix of the first end-of-level-k
//    bytes (k = 0 and the level before the last), and DecodeMeshFromBuffer consumes the whole buffer;
//  - DecodePrefix with partial_level (on the bytes and on their first three quarters) succeeds or fails
//    cleanly; it decodes DecodePrefix's levels and at most the one they cut short, with at most its new
//    vertices' details exact, and none when every level is whole; on the bytes it succeeds wherever
//    DecodePrefix without it does.
// A stream with checksums that fails as corrupt is also decoded without verifying them, so that the
// fuzzer reaches the level decoders behind a CRC it cannot forge.
#include <cstddef>
#include <cstdint>
#include <string>

#include "draco_iwavelet/iwavelet.h"
#include "fuzz/fuzz_common.h"

namespace {

using draco_iwavelet::DecodeInfo;
using draco_iwavelet::DecodeOptions;
using draco_iwavelet::Decoder;
using draco_iwavelet::StreamError;
using draco_iwavelet::StreamInfo;
using draco_iwavelet::fuzz::CheckedPlainMesh;
using draco_iwavelet::fuzz::PlainMesh;

constexpr uint64_t kMaxFaces = uint64_t{1} << 20;

DecodeOptions Options(int max_level = -1, bool verify = true) {
  DecodeOptions options;
  options.max_faces = kMaxFaces;
  options.max_level = max_level;
  options.verify_checksums = verify;
  options.partial_level = false;  // whole levels, unless a property turns it on
  return options;
}

// The stream length up to the end of level k (0: the base) as Inspect reports it.
size_t LevelEnd(const StreamInfo &info, int k) { return k == 0 ? info.base_end : info.levels[k - 1].end; }

void CheckInspect(const StreamInfo &info, size_t size) {
  FUZZ_CHECK(info.header_bytes > 0 && info.header_bytes <= size);
  FUZZ_CHECK(info.quantization_bits >= 1 && info.quantization_bits <= 30);
  FUZZ_CHECK(info.num_levels <= 64);
  FUZZ_CHECK(info.levels.size() <= info.num_levels);
  if (!info.base_complete) {
    FUZZ_CHECK(info.levels.empty());
    FUZZ_CHECK(info.trailing_bytes == 0);
    FUZZ_CHECK(info.next_part_end == 0 || info.next_part_end > size);
    return;
  }
  FUZZ_CHECK(info.base_end > info.header_bytes && info.base_end <= size);
  size_t end = info.base_end;
  for (const auto &level : info.levels) {
    FUZZ_CHECK(level.begin == end);
    FUZZ_CHECK(level.end > level.begin && level.end <= size);
    FUZZ_CHECK(level.connectivity_bytes + level.geometry_bytes <= level.end - level.begin);
    end = level.end;
  }
  if (info.levels.size() == info.num_levels) {
    FUZZ_CHECK(info.trailing_bytes == size - end);
  } else {
    FUZZ_CHECK(info.trailing_bytes == 0);
    FUZZ_CHECK(info.next_part_end == 0 || info.next_part_end > size);
  }
}

// A failed call: an error kind other than kNone and a message.
template <typename T>
void CheckFailure(const T &result, const DecodeInfo &info) {
  FUZZ_CHECK(!result.ok());
  FUZZ_CHECK(info.error != StreamError::kNone);
  FUZZ_CHECK(!result.status().error_msg_string().empty());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  StreamError inspect_error = StreamError::kNone;
  const auto inspected = draco_iwavelet::Inspect(data, size, &inspect_error);
  if (inspected.ok()) {
    FUZZ_CHECK(inspect_error == StreamError::kNone);
    CheckInspect(inspected.value(), size);
  } else {
    FUZZ_CHECK(inspect_error != StreamError::kNone);
  }

  Decoder full;
  full.SetOptions(Options());
  auto decoded = full.Decode(data, size);
  const DecodeInfo full_info = full.last_info();
  Decoder prefix;
  prefix.SetOptions(Options());
  auto prefix_decoded = prefix.DecodePrefix(data, size);
  const DecodeInfo prefix_info = prefix.last_info();

  if (!inspected.ok()) {
    CheckFailure(decoded, full_info);
    CheckFailure(prefix_decoded, prefix_info);
    FUZZ_CHECK(full_info.error == inspect_error);
    FUZZ_CHECK(prefix_info.error == inspect_error);
    return 0;
  }
  const StreamInfo &info = inspected.value();
  const int num_levels = static_cast<int>(info.num_levels);

  PlainMesh full_mesh;
  if (decoded.ok()) {
    FUZZ_CHECK(full_info.error == StreamError::kNone);
    FUZZ_CHECK(decoded.value() != nullptr);
    full_mesh = CheckedPlainMesh(*decoded.value());
    FUZZ_CHECK(full_info.level == num_levels && full_info.num_levels == num_levels);
    FUZZ_CHECK(full_info.bytes_used == size);
    FUZZ_CHECK(full_info.next_level_end == 0);
    FUZZ_CHECK(info.base_complete && static_cast<int>(info.levels.size()) == num_levels);
    FUZZ_CHECK(info.trailing_bytes == 0);
    FUZZ_CHECK(full_mesh.faces.size() == info.num_faces);
    // One position value per vertex of the header; one point per vertex too unless attributes (0.6) split
    // points at their seams.
    FUZZ_CHECK(full_mesh.num_positions == info.num_vertices);
    if (full_mesh.attributes.empty()) FUZZ_CHECK(full_mesh.num_points == info.num_vertices);
    FUZZ_CHECK(info.num_faces <= kMaxFaces);
  } else {
    CheckFailure(decoded, full_info);
  }

  if (!prefix_decoded.ok()) {
    CheckFailure(prefix_decoded, prefix_info);
    // What the prefix cannot decode (the header, the base, a whole level, trailing bytes), neither can
    // the whole stream.
    FUZZ_CHECK(!decoded.ok());
  } else {
    FUZZ_CHECK(prefix_info.error == StreamError::kNone);
    FUZZ_CHECK(prefix_decoded.value() != nullptr);
    const PlainMesh prefix_mesh = CheckedPlainMesh(*prefix_decoded.value());
    const int level = prefix_info.level;
    FUZZ_CHECK(info.base_complete);
    FUZZ_CHECK(prefix_info.num_levels == num_levels);
    FUZZ_CHECK(level == static_cast<int>(info.levels.size()));
    FUZZ_CHECK(prefix_info.bytes_used == LevelEnd(info, level));
    FUZZ_CHECK(prefix_info.bytes_used <= size);
    if (level < num_levels) {
      FUZZ_CHECK(!decoded.ok() && full_info.error == StreamError::kTruncated);
      FUZZ_CHECK(prefix_info.next_level_end == info.next_part_end);
      FUZZ_CHECK(prefix_info.next_level_end == 0 || prefix_info.next_level_end > size);
    } else {
      FUZZ_CHECK_MSG(decoded.ok(),
                     "DecodePrefix decodes every level but Decode fails: " + decoded.status().error_msg_string());
      FUZZ_CHECK(prefix_info.next_level_end == 0);
      FUZZ_CHECK(prefix_info.bytes_used == full_info.bytes_used);
      FUZZ_CHECK(prefix_mesh == full_mesh);
    }
  }

  if (decoded.ok()) {
    // Coarser levels of the whole stream against the prefixes that end there.
    int previous = -1;
    for (const int k : {0, num_levels - 1}) {
      if (k < 0 || k >= num_levels || k == previous) continue;
      previous = k;
      Decoder coarse;
      coarse.SetOptions(Options(k));
      auto coarse_decoded = coarse.Decode(data, size);
      FUZZ_CHECK_MSG(coarse_decoded.ok(), "level " + std::to_string(k) + " of a stream that decodes: " +
                                              coarse_decoded.status().error_msg_string());
      FUZZ_CHECK(coarse.last_info().level == k);
      FUZZ_CHECK(coarse.last_info().bytes_used == LevelEnd(info, k));
      FUZZ_CHECK(coarse.last_info().next_level_end == 0);  // no next level wanted
      const PlainMesh coarse_mesh = CheckedPlainMesh(*coarse_decoded.value());
      Decoder cut;
      cut.SetOptions(Options());
      auto cut_decoded = cut.DecodePrefix(data, LevelEnd(info, k));
      FUZZ_CHECK_MSG(cut_decoded.ok(), "prefix to level " + std::to_string(k) +
                                           " of a stream that decodes: " + cut_decoded.status().error_msg_string());
      FUZZ_CHECK(cut.last_info().level == k);
      FUZZ_CHECK(cut.last_info().bytes_used == LevelEnd(info, k));
      FUZZ_CHECK(CheckedPlainMesh(*cut_decoded.value()) == coarse_mesh);
    }
    // The draco::Decoder-shaped call: the same mesh, the buffer consumed.
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char *>(data), size);
    Decoder from_buffer;
    from_buffer.SetOptions(Options());
    auto buffered = from_buffer.DecodeMeshFromBuffer(&buffer);
    FUZZ_CHECK(buffered.ok());
    FUZZ_CHECK(buffer.remaining_size() == 0);
    FUZZ_CHECK(CheckedPlainMesh(*buffered.value()) == full_mesh);
  }

  // Behind the checksums: a stream that fails one is decoded again without checking them.
  if (info.checksums && !prefix_decoded.ok() && prefix_info.error == StreamError::kCorrupt) {
    Decoder unverified;
    unverified.SetOptions(Options(-1, false));
    auto unverified_decoded = unverified.DecodePrefix(data, size);
    if (unverified_decoded.ok()) {
      FUZZ_CHECK(unverified.last_info().error == StreamError::kNone);
      CheckedPlainMesh(*unverified_decoded.value());
      FUZZ_CHECK(unverified.last_info().level == static_cast<int>(info.levels.size()));
    } else {
      CheckFailure(unverified_decoded, unverified.last_info());
    }
  }

  // A level cut short (DecodeOptions::partial_level), on the bytes and on their first three quarters: it
  // decodes the levels DecodePrefix does and at most one more, whose exact details are at most its new
  // vertices; where the bytes hold every level it is DecodePrefix.
  for (const size_t cut : {size, size - size / 4}) {
    Decoder partial;
    DecodeOptions options = Options();
    options.partial_level = true;
    partial.SetOptions(options);
    auto partial_decoded = partial.DecodePrefix(data, cut);
    const DecodeInfo &p = partial.last_info();
    if (!partial_decoded.ok()) {
      CheckFailure(partial_decoded, p);
      // Whatever happens to the level cut short, the whole levels DecodePrefix decodes are still given
      // (the fallback to whole levels).
      FUZZ_CHECK_MSG(cut != size || !prefix_decoded.ok(),
                     "DecodePrefix decodes whole levels but fails with partial_level: " +
                         partial_decoded.status().error_msg_string());
      continue;
    }
    FUZZ_CHECK(p.error == StreamError::kNone);
    CheckedPlainMesh(*partial_decoded.value());
    FUZZ_CHECK(p.partial_exact <= p.partial_vertices);
    FUZZ_CHECK(p.partial || p.partial_vertices == 0);
    if (cut == size && prefix_decoded.ok()) {
      FUZZ_CHECK(p.level == prefix_info.level + (p.partial ? 1 : 0));
      if (prefix_info.level == num_levels) FUZZ_CHECK(!p.partial);
    }
  }
  return 0;
}
