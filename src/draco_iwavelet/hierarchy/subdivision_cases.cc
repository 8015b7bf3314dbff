#include "draco_iwavelet/hierarchy/subdivision_cases.h"

namespace draco_iwavelet {

uint8_t RotateCase(uint8_t code, int r) {
  // New edge i is old edge (i + r) % 3.
  const uint8_t mask = SplitMask(code);
  uint8_t rotated = 0;
  for (int i = 0; i < 3; ++i) {
    if (mask >> ((i + r) % 3) & 1u) rotated |= static_cast<uint8_t>(1u << i);
  }
  return CaseCode(rotated, Diagonal(code));
}

int FineFaces(uint8_t code, const Face &v, const Face &m, std::array<Face, 4> *out) {
  std::array<Face, 4> &f = *out;
  if (code == 0) {
    f[0] = v;
    return 1;
  }
  if (code <= 3) {
    const int i = code - 1;
    const VertexIndex a = v[i], b = v[(i + 1) % 3], o = v[(i + 2) % 3];
    f[0] = {a, m[i], o};
    f[1] = {m[i], b, o};
    return 2;
  }
  if (code <= 9) {
    const int k = (code - 4) / 2;
    const VertexIndex a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
    const VertexIndex w = m[(k + 1) % 3], u = m[(k + 2) % 3];
    f[0] = {w, c, u};
    if (Diagonal(code) == 0) {
      f[1] = {a, b, w};
      f[2] = {a, w, u};
    } else {
      f[1] = {a, b, u};
      f[2] = {b, w, u};
    }
    return 3;
  }
  f[0] = {v[0], m[0], m[2]};
  f[1] = {m[0], v[1], m[1]};
  f[2] = {m[2], m[1], v[2]};
  f[3] = {m[0], m[1], m[2]};
  return 4;
}

}  // namespace draco_iwavelet
