#include "draco_iwavelet/bitstream/layout.h"

#include <algorithm>
#include <string>

namespace draco_iwavelet {
namespace {

ChunkSpan SpanOf(const uint8_t *stream, const uint8_t *chunk, size_t size) {
  return {static_cast<size_t>(chunk - stream), size};
}

// The stream length at which the chunk starting at `in` is whole, if its size field is there (else 0).
size_t ChunkEnd(const uint8_t *stream, const ByteReader &in) {
  size_t end = 0;
  in.PeekChunk(&end);
  const size_t here = static_cast<size_t>(in.position() - stream);
  return end == 0 ? 0 : (end > SIZE_MAX - here ? SIZE_MAX : here + end);
}

draco::Status Malformed(const std::string &where, StreamError *error) {
  *error = StreamError::kCorrupt;
  return draco::Status(draco::Status::DRACO_ERROR, "iwavelet stream: " + where + ": a malformed size field");
}

// The level whose frame starts at `in` but is cut short: what of it the bytes hold (StreamLayout::partial).
void ReadPartialLevel(const uint8_t *data, ByteReader in, LevelLayout *level, StreamLayout *layout) {
  uint64_t frame_size = 0;
  if (!in.GetVarint(&frame_size)) return;
  ByteReader body(in.position(), static_cast<size_t>(std::min<uint64_t>(frame_size, in.remaining())));
  const uint8_t *chunk;
  size_t chunk_size;
  uint64_t geometry_size = 0;
  if (!body.GetChunk(&chunk, &chunk_size)) return;
  level->chunks[0] = SpanOf(data, chunk, chunk_size);
  if (body.MalformedVarint() || !body.GetVarint(&geometry_size)) return;
  level->chunks[1] =
      SpanOf(data, body.position(), static_cast<size_t>(std::min<uint64_t>(geometry_size, body.remaining())));
  layout->partial = *level;
  layout->has_partial = true;
}

}  // namespace

draco::Status ReadLayout(const uint8_t *data, size_t size, StreamLayout *layout, StreamError *error) {
  *layout = StreamLayout();
  ByteReader in(data, size);
  DRACO_RETURN_IF_ERROR(ReadHeader(&in, &layout->header, error));
  const StreamHeader &h = layout->header;
  layout->header_bytes = static_cast<size_t>(in.position() - data);
  const bool checksums = h.checksums();

  // The base: one or two chunks, then (0.5, with checksums) its CRC-32.
  BaseLayout &base = layout->base;
  const uint8_t *chunk;
  size_t chunk_size;
  // The stream length at which the base is whole, once the size fields tell it.
  const bool low = BaseLowBits(h.quantization_bits) > 0;
  const size_t checksum_bytes = checksums ? 4 : 0;
  const auto base_end_after = [&](size_t chunk_end) {
    return chunk_end == 0 ? 0 : (chunk_end > SIZE_MAX - checksum_bytes ? SIZE_MAX : chunk_end + checksum_bytes);
  };
  // The base's chunks: the Draco stream, then those the header says are there; the last one's size field
  // tells where the base ends.
  const bool base_reversed = h.reversed_faces() && h.num_levels == 0;
  struct BasePart {
    bool present;
    ChunkSpan *span;
    const char *name;
  };
  const BasePart parts[] = {{true, &base.mesh, "base mesh"},
                            {low, &base.low_bits, "base low bits"},
                            {!h.attributes.empty(), &base.attributes, "base attributes"},
                            {base_reversed, &base.reversed_faces, "base reversed faces"}};
  int last_part = 0;
  for (int i = 0; i < 4; ++i) last_part = parts[i].present ? i : last_part;
  for (int i = 0; i <= last_part; ++i) {
    if (!parts[i].present) continue;
    layout->next_part_end = i == last_part ? base_end_after(ChunkEnd(data, in)) : 0;
    if (in.MalformedVarint()) return Malformed(parts[i].name, error);
    if (!in.GetChunk(&chunk, &chunk_size)) return draco::OkStatus();
    *parts[i].span = SpanOf(data, chunk, chunk_size);
  }
  if (checksums) {
    layout->next_part_end = static_cast<size_t>(in.position() - data) + 4;
    if (!in.GetU32(&base.checksum)) return draco::OkStatus();
    base.has_checksum = true;
  }
  base.end = static_cast<size_t>(in.position() - data);
  layout->base_complete = true;

  layout->levels.reserve(static_cast<size_t>(h.num_levels));
  const size_t num_chunks = kLevelChunks + h.attributes.size();
  for (uint64_t j = 0; j < h.num_levels; ++j) {
    LevelLayout level;
    // The finest level's frame holds the reversed faces' chunk last (0.9 on, flag bit 1).
    level.chunks.resize(num_chunks + (h.reversed_faces() && j + 1 == h.num_levels ? 1 : 0));
    level.begin = static_cast<size_t>(in.position() - data);
    ByteReader body = in;
    if (h.features.level_frames) {
      // One chunk holding the level's chunks, then the checksum.
      const size_t frame_end = ChunkEnd(data, in);
      layout->next_part_end =
          frame_end == 0 || !checksums ? frame_end : (frame_end > SIZE_MAX - 4 ? SIZE_MAX : frame_end + 4);
      const uint8_t *frame;
      size_t frame_size;
      if (in.MalformedVarint()) return Malformed("level " + std::to_string(j + 1), error);
      const ByteReader frame_start = in;  // GetChunk may consume the size field of a frame cut short
      if (!in.GetChunk(&frame, &frame_size)) {
        ReadPartialLevel(data, frame_start, &level, layout);
        return draco::OkStatus();
      }
      if (checksums) {
        if (!in.GetU32(&level.checksum)) {
          ReadPartialLevel(data, frame_start, &level, layout);  // the frame without its checksum
          return draco::OkStatus();
        }
        level.has_checksum = true;
      }
      body = ByteReader(frame, frame_size);
      const auto corrupt = [&] {
        *error = StreamError::kCorrupt;
        return draco::Status(draco::Status::DRACO_ERROR,
                             "iwavelet stream: level " + std::to_string(j + 1) + ": its chunks do not fill its frame");
      };
      for (ChunkSpan &span : level.chunks) {
        if (!body.GetChunk(&chunk, &chunk_size)) return corrupt();
        span = SpanOf(data, chunk, chunk_size);
      }
      if (body.remaining() != 0) return corrupt();
    } else {
      // 0.1 to 0.4: the two chunks one after the other; the level's length is known once the first is
      // whole and the second's size field is there.
      layout->next_part_end = 0;
      for (size_t i = 0; i < kLevelChunks; ++i) {
        if (i + 1 == kLevelChunks) layout->next_part_end = ChunkEnd(data, in);
        if (in.MalformedVarint()) return Malformed("level " + std::to_string(j + 1), error);
        if (!in.GetChunk(&chunk, &chunk_size)) return draco::OkStatus();
        level.chunks[i] = SpanOf(data, chunk, chunk_size);
      }
    }
    level.end = static_cast<size_t>(in.position() - data);
    layout->levels.push_back(level);
  }
  layout->next_part_end = 0;
  layout->trailing_bytes = in.remaining();
  return draco::OkStatus();
}

}  // namespace draco_iwavelet
