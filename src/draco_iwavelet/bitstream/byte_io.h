// Little-endian byte writer and a bounded reader for the iwavelet bitstream. The reader never reads past
// its end: every Get* reports failure instead, and the caller turns that into a draco::Status.
#ifndef DRACO_IWAVELET_BITSTREAM_BYTE_IO_H_
#define DRACO_IWAVELET_BITSTREAM_BYTE_IO_H_

#include <cstdint>
#include <cstring>
#include <vector>

namespace draco_iwavelet {

class ByteWriter {
 public:
  void PutU8(uint8_t v) { data_.push_back(v); }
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
  void PutChunk(const std::vector<uint8_t> &chunk) {
    PutVarint(chunk.size());
    PutBytes(chunk.data(), chunk.size());
  }
  const std::vector<uint8_t> &data() const { return data_; }
  std::vector<uint8_t> &mutable_data() { return data_; }

 private:
  std::vector<uint8_t> data_;
};

class ByteReader {
 public:
  ByteReader(const uint8_t *data, size_t size) : p_(data), end_(data + size) {}
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }
  bool GetU8(uint8_t *v) {
    if (p_ == end_) return false;
    *v = *p_++;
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
  bool GetVarint(uint64_t *v) {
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
  // A chunk written by PutChunk; fails when it declares more bytes than are left.
  bool GetChunk(const uint8_t **data, size_t *size) {
    uint64_t n;
    if (!GetVarint(&n) || n > remaining()) return false;
    *data = p_;
    *size = static_cast<size_t>(n);
    p_ += n;
    return true;
  }

 private:
  const uint8_t *p_;
  const uint8_t *end_;
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_BITSTREAM_BYTE_IO_H_
