// Little-endian byte writer and a bounded reader for the iwavelet bitstream, and the format's one chunk
// framing (a varint byte count, then the bytes), on these and on Draco's buffers alike. The reader never
// reads past its end: every Get* reports failure instead, and the caller turns that into a draco::Status.
#ifndef DRACO_IWAVELET_BITSTREAM_BYTE_IO_H_
#define DRACO_IWAVELET_BITSTREAM_BYTE_IO_H_

#include <cstdint>
#include <cstring>
#include <vector>

#include "draco/compression/config/compression_shared.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/encoder_buffer.h"

namespace draco_iwavelet {

class ByteWriter {
 public:
  void PutU8(uint8_t v) { data_.push_back(v); }
  void PutU32(uint32_t v) {
    for (int i = 0; i < 4; ++i) data_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void PutF32(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    for (int i = 0; i < 4; ++i) data_.push_back(static_cast<uint8_t>(bits >> (8 * i)));
  }
  // LEB128: 7 bits a byte, low first.
  void PutVarint(uint64_t v) {
    while (v >= 0x80) {
      data_.push_back(static_cast<uint8_t>(v | 0x80));
      v >>= 7;
    }
    data_.push_back(static_cast<uint8_t>(v));
  }
  void PutBytes(const void *bytes, size_t size) {
    const uint8_t *p = static_cast<const uint8_t *>(bytes);
    data_.insert(data_.end(), p, p + size);
  }
  // A chunk: its size as a varint, then its bytes.
  void PutChunk(const uint8_t *chunk, size_t size) {
    PutVarint(size);
    PutBytes(chunk, size);
  }
  void PutChunk(const std::vector<uint8_t> &chunk) { PutChunk(chunk.data(), chunk.size()); }
  const std::vector<uint8_t> &data() const { return data_; }
  std::vector<uint8_t> &mutable_data() { return data_; }

 private:
  std::vector<uint8_t> data_;
};

class ByteReader {
 public:
  ByteReader(const uint8_t *data, size_t size) : p_(data), end_(data + size) {}
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }
  const uint8_t *position() const { return p_; }
  bool GetU8(uint8_t *v) {
    if (p_ == end_) return false;
    *v = *p_++;
    return true;
  }
  bool GetU32(uint32_t *v) {
    if (remaining() < 4) return false;
    uint32_t bits = 0;
    for (int i = 0; i < 4; ++i) bits |= uint32_t{p_[i]} << (8 * i);
    p_ += 4;
    *v = bits;
    return true;
  }
  bool GetF32(float *v) {
    if (remaining() < 4) return false;
    uint32_t bits = 0;
    for (int i = 0; i < 4; ++i) bits |= uint32_t{p_[i]} << (8 * i);
    p_ += 4;
    std::memcpy(v, &bits, 4);
    return true;
  }
  // Fails when the bytes end first, and on a malformed varint (MalformedVarint).
  bool GetVarint(uint64_t *v) {
    if (MalformedVarint()) return false;
    uint64_t out = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      uint8_t byte;
      if (!GetU8(&byte)) return false;
      out |= uint64_t{byte & 0x7Fu} << shift;
      if (!(byte & 0x80)) {
        *v = out;
        return true;
      }
    }
    return false;  // more than 10 bytes
  }
  // Whether the bytes here cannot start a varint however many bytes follow: ten bytes that all have the
  // continuation bit, or a tenth byte with bits beyond 64. (False when the bytes end before that can be
  // told: more bytes may complete the varint.)
  bool MalformedVarint() const {
    for (size_t i = 0; i < 10 && i < remaining(); ++i) {
      const uint8_t b = p_[i];
      if (i == 9) return b > 1;
      if (!(b & 0x80)) return false;
    }
    return false;
  }
  // A chunk written by PutChunk; fails when it declares more bytes than are left.
  bool GetChunk(const uint8_t **data, size_t *size) {
    uint64_t n;
    if (!GetVarint(&n) || n > remaining()) return false;
    *data = p_;
    *size = static_cast<size_t>(n);
    p_ += n;
    return true;
  }
  // Whether a chunk starts here, all of it there; *end (when it is known, else unchanged) gets how many
  // bytes from here the chunk takes, size field included, so that a reader of a prefix can say how long
  // the stream must be. Reads nothing.
  bool PeekChunk(size_t *end) const {
    ByteReader probe = *this;
    uint64_t n;
    if (!probe.GetVarint(&n)) return false;
    const uint64_t size_field = static_cast<uint64_t>(probe.p_ - p_);
    *end = n > SIZE_MAX - size_field ? SIZE_MAX : static_cast<size_t>(size_field + n);
    return n <= probe.remaining();
  }

 private:
  const uint8_t *p_;
  const uint8_t *end_;
};

// A chunk's bytes as a Draco buffer, for Draco's bit and symbol decoders (which need the mesh bitstream
// version: with the default 0, DecodeSymbols fails and RAnsBitDecoder misreads its size field).
inline draco::DecoderBuffer DracoDecoderBuffer(const uint8_t *data, size_t size) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char *>(data), size, draco::kDracoMeshBitstreamVersion);
  return buffer;
}

// The same chunk framing on Draco's buffers (the connectivity code's sections).
inline void PutChunk(const uint8_t *chunk, size_t size, draco::EncoderBuffer *out) {
  ByteWriter size_field;
  size_field.PutVarint(size);
  out->Encode(size_field.data().data(), size_field.data().size());
  out->Encode(chunk, size);
}
inline bool GetChunk(draco::DecoderBuffer *in, const uint8_t **data, size_t *size) {
  ByteReader reader(reinterpret_cast<const uint8_t *>(in->data_head()), static_cast<size_t>(in->remaining_size()));
  if (!reader.GetChunk(data, size)) return false;
  in->Advance(static_cast<int64_t>(reader.position() - reinterpret_cast<const uint8_t *>(in->data_head())));
  return true;
}

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_BITSTREAM_BYTE_IO_H_
