// Where each part of a stream lies, read from its framing alone (docs/bitstream.md): the header, the
// base, and every level's connectivity and geometry chunks, with the checksums of 0.5. Nothing is decoded,
// so this is cheap, and it works on any prefix of a stream: it says which parts the prefix holds whole
// and how long the stream must be to hold the next one. The decoder, the facade's Inspect and the tests
// read streams through it.
#ifndef DRACO_IWAVELET_BITSTREAM_LAYOUT_H_
#define DRACO_IWAVELET_BITSTREAM_LAYOUT_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "draco/core/status.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/bitstream/stream_error.h"

namespace draco_iwavelet {

// A chunk's bytes inside the stream (offset from the stream's start).
struct ChunkSpan {
  size_t offset = 0, size = 0;
};

struct BaseLayout {
  ChunkSpan mesh;        // the embedded Draco stream
  ChunkSpan low_bits;    // only when qp > 16 (size 0 otherwise)
  ChunkSpan attributes;  // 0.6 on, only when the header declares attributes (size 0 otherwise)
  // 0.9 on, only with the header's reversed-faces flag and no level after the base (size 0 otherwise).
  ChunkSpan reversed_faces;
  size_t end = 0;  // after the base (and its checksum)
  bool has_checksum = false;
  uint32_t checksum = 0;  // CRC-32 of bytes [0, checksum's offset): header and base
};

struct LevelLayout {
  size_t begin = 0, end = 0;  // the level's bytes, framing and checksum included
  // One chunk per stage: the connectivity, the geometry, then one per attribute of the header; the
  // finest level of a stream with the reversed-faces flag (0.9 on) has one more, the faces turned round.
  std::vector<ChunkSpan> chunks;
  bool has_checksum = false;
  uint32_t checksum = 0;  // CRC-32 of bytes [begin, end - 4)
};

struct StreamLayout {
  StreamHeader header;
  size_t header_bytes = 0;
  bool base_complete = false;
  BaseLayout base;
  // The levels the bytes hold whole, coarse to fine (at most header.num_levels).
  std::vector<LevelLayout> levels;
  // The stream length at which the next part (the base, or the level after the last whole one) is whole,
  // when the bytes tell (its size field is there); 0 when they do not yet, or when every level is whole.
  size_t next_part_end = 0;
  // Bytes after the last level (only when every level is whole).
  size_t trailing_bytes = 0;
  // The level after the last whole one, when the bytes cut it short but hold its frame's size field, its
  // connectivity chunk whole and its geometry chunk's size field (0.5 on): begin, chunks[0] the
  // connectivity chunk, chunks[1] the geometry chunk's bytes that are there; the others and end unset.
  bool has_partial = false;
  LevelLayout partial;

  bool complete() const { return base_complete && levels.size() == header.num_levels; }
};

// Reads the header and the framing of the first `size` bytes of a stream. Fails (with *error) only when
// the header is not whole or not valid, or a size field is malformed; a part cut short is not a failure
// but shows in the layout. Safe for untrusted input; allocates one LevelLayout per declared level at most.
draco::Status ReadLayout(const uint8_t *data, size_t size, StreamLayout *layout, StreamError *error);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_BITSTREAM_LAYOUT_H_
