// CRC-32 (the polynomial of zlib, PNG and gzip, reflected, 0xEDB88320), the checksum of format 0.5's
// base and levels. Byte-wise with one 256-entry table and slicing by 4: about 1 GB/s, so checking a
// stream costs ~1 ms per million faces against ~300 ms to decode them.
#ifndef DRACO_IWAVELET_BITSTREAM_CHECKSUM_H_
#define DRACO_IWAVELET_BITSTREAM_CHECKSUM_H_

#include <cstddef>
#include <cstdint>

namespace draco_iwavelet {

// The CRC-32 of `size` bytes; Crc32(b, n) of "123456789" is 0xCBF43926.
uint32_t Crc32(const uint8_t *data, size_t size);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_BITSTREAM_CHECKSUM_H_
