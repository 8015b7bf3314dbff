// The reversed-faces chunk (format 0.9 on, docs/bitstream.md "Reversed faces"): which faces of the finest
// level the encoder turned round to orient the input consistently (mesh/face_orientation.h), one bit per
// face in the level's order, range-coded. Both halves are here, so that their contexts cannot disagree:
// a face's bit by what the faces before it across its three edges have (none of them, all 0, all 1, or
// both), since a consistently oriented patch of the input is one run of equal bits in the level's
// oriented corner table. A mesh oriented at random costs about a bit a face; one with a few flipped
// patches, a few bytes.
#ifndef DRACO_IWAVELET_CODEC_REVERSED_FACES_H_
#define DRACO_IWAVELET_CODEC_REVERSED_FACES_H_

#include <cstdint>
#include <vector>

#include "draco/core/status.h"
#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

// The chunk's bytes for reversed[f] (0 or 1) of every face f of `mesh`.
std::vector<uint8_t> EncodeReversedFaces(const CornerTable &mesh, const std::vector<uint8_t> &reversed);

// The bit of every face of `mesh` from the chunk's `size` bytes; fails (corrupt) when the chunk does not end
// where its bits do. Safe for untrusted input: reads no byte outside the chunk, allocates one byte a face.
draco::Status DecodeReversedFaces(const CornerTable &mesh, const uint8_t *data, size_t size,
                                  std::vector<uint8_t> *reversed);

// Turns face f round (its corners 1 and 2 exchanged) wherever reversed[f] is 1: faces[f], and every
// per-corner index list in corner_lists (3 entries a face).
void TurnFacesRound(const std::vector<uint8_t> &reversed, std::vector<Face> *faces,
                    const std::vector<std::vector<uint32_t> *> &corner_lists);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_CODEC_REVERSED_FACES_H_
