#include "draco_iwavelet/bitstream/checksum.h"

#include <array>

namespace draco_iwavelet {
namespace {

// tables[k][b]: the CRC of byte b followed by k zero bytes.
using Tables = std::array<std::array<uint32_t, 256>, 4>;

Tables MakeTables() {
  Tables t{};
  for (uint32_t b = 0; b < 256; ++b) {
    uint32_t c = b;
    for (int i = 0; i < 8; ++i) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[0][b] = c;
  }
  for (uint32_t b = 0; b < 256; ++b) {
    for (int k = 1; k < 4; ++k) t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFFu];
  }
  return t;
}

}  // namespace

uint32_t Crc32(const uint8_t *data, size_t size) {
  static const Tables t = MakeTables();
  uint32_t c = 0xFFFFFFFFu;
  for (; size >= 4; size -= 4, data += 4) {
    c ^= uint32_t{data[0]} | uint32_t{data[1]} << 8 | uint32_t{data[2]} << 16 | uint32_t{data[3]} << 24;
    c = t[3][c & 0xFFu] ^ t[2][(c >> 8) & 0xFFu] ^ t[1][(c >> 16) & 0xFFu] ^ t[0][c >> 24];
  }
  for (; size > 0; --size, ++data) c = (c >> 8) ^ t[0][(c ^ *data) & 0xFFu];
  return c ^ 0xFFFFFFFFu;
}

}  // namespace draco_iwavelet
