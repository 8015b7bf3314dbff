// The 11 subdivision cases of one coarse face (Valette, Kim and Prost, figure 3), shared by the inverse
// subdivision (encoder) and the forward subdivision (decoder) so that both build the same fine faces.
//
// A coarse face (v0, v1, v2) has edges e_i = (v_i, v_{i+1}); a split edge e_i gets a new vertex m_i.
//   code 0          no edge split: the face itself (1:1)
//   code 1 + i      e_i split: (v_i, m_i, v_{i+2}), (m_i, v_{i+1}, v_{i+2})                    (2:1)
//   code 4 + 2k + d e_k unsplit, the other two split (w = m_{k+1}, u = m_{k+2}): the corner face
//                   (w, v_{k+2}, u) and the quad (v_k, v_{k+1}, w, u) cut by its diagonal
//                   d = 0: v_k-w   -> (v_k, v_{k+1}, w), (v_k, w, u)
//                   d = 1: v_{k+1}-u -> (v_k, v_{k+1}, u), (v_{k+1}, w, u)                  (3:1)
//   code 10         all split: (v0, m0, m2), (m0, v1, m1), (m2, m1, v2), (m0, m1, m2)        (4:1)
// Fine faces keep the coarse face's orientation and come in the order listed, corner face first for 3:1.
// Rotating a face's corners rotates the split mask and keeps the diagonal bit (RotateCase).
#ifndef DRACO_IWAVELET_HIERARCHY_SUBDIVISION_CASES_H_
#define DRACO_IWAVELET_HIERARCHY_SUBDIVISION_CASES_H_

#include <array>
#include <cstdint>

#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

constexpr int kNumSubdivisionCases = 11;

// These four run per face and edge in the decoder's and the level builder's inner loops, so they are
// inline here.
// Bit i set when edge e_i is split (codes above 9 read as 4:1); a table, as the codes are unpredictable.
struct SplitMaskTable {
  constexpr SplitMaskTable() : mask() {
    for (int code = 0; code < 256; ++code) {
      mask[code] = code == 0   ? 0
                   : code <= 3 ? static_cast<uint8_t>(1u << (code - 1))
                   : code <= 9 ? static_cast<uint8_t>(7u & ~(1u << ((code - 4) / 2)))
                               : 7;
    }
  }
  uint8_t mask[256];
};
inline constexpr SplitMaskTable kSplitMasks{};
constexpr uint8_t SplitMask(uint8_t code) { return kSplitMasks.mask[code]; }
// Diagonal bit of a 3:1 case, 0 otherwise.
constexpr uint8_t Diagonal(uint8_t code) { return code >= 4 && code <= 9 ? (code - 4) % 2 : 0; }
// Code from a split mask and a diagonal bit (ignored unless exactly two edges are split).
constexpr uint8_t CaseCode(uint8_t split_mask, uint8_t diagonal) {
  switch (split_mask & 7u) {
    case 0:
      return 0;
    case 1:
      return 1;
    case 2:
      return 2;
    case 4:
      return 3;
    case 7:
      return 10;
    default: {
      const int unsplit = (split_mask & 1u) == 0 ? 0 : (split_mask & 2u) == 0 ? 1 : 2;
      return static_cast<uint8_t>(4 + 2 * unsplit + (diagonal & 1u));
    }
  }
}
// Number of fine faces: 1, 2, 3 or 4.
constexpr int NumFineFaces(uint8_t code) {
  const uint8_t mask = SplitMask(code);
  return 1 + (mask & 1u) + (mask >> 1 & 1u) + (mask >> 2 & 1u);
}
// The code of the same subdivision seen from a frame whose corner 0 is this frame's corner r.
uint8_t RotateCase(uint8_t code, int r);

// Writes the fine faces of coarse face `corner` under `code` into `out`, in the order documented above;
// `midpoint[i]` is the new vertex of e_i (ignored for unsplit edges). Returns the number of faces.
int FineFaces(uint8_t code, const Face &corner, const Face &midpoint, std::array<Face, 4> *out);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_HIERARCHY_SUBDIVISION_CASES_H_
