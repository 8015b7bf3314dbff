#include "draco_iwavelet/codec/reversed_faces.h"

#include <utility>

#include "draco_iwavelet/entropy/range_coder.h"

namespace draco_iwavelet {
namespace {

constexpr int kReversedContexts = 4;

// Face f's context: bit 0 set when a face before it across one of its edges is reversed, bit 1 when one
// is not.
int ReversedContext(const CornerTable &mesh, const std::vector<uint8_t> &reversed, uint32_t f) {
  int context = 0;
  for (uint32_t k = 0; k < 3; ++k) {
    const CornerIndex o = mesh.Opposite(CornerIndex(3 * f + k));
    if (o == kInvalidCornerIndex || o.value() / 3 >= f) continue;
    context |= reversed[o.value() / 3] != 0 ? 1 : 2;
  }
  return context;
}

}  // namespace

std::vector<uint8_t> EncodeReversedFaces(const CornerTable &mesh, const std::vector<uint8_t> &reversed) {
  std::vector<uint8_t> bytes;
  RangeEncoder coder(&bytes);
  BitModel models[kReversedContexts];
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    coder.EncodeBit(&models[ReversedContext(mesh, reversed, f)], reversed[f] != 0 ? 1 : 0);
  }
  coder.Finish();
  return bytes;
}

draco::Status DecodeReversedFaces(const CornerTable &mesh, const uint8_t *data, size_t size,
                                  std::vector<uint8_t> *reversed) {
  reversed->assign(mesh.num_faces(), 0);
  RangeDecoder coder(data, size);
  BitModel models[kReversedContexts];
  for (uint32_t f = 0; f < mesh.num_faces() && !coder.overrun(); ++f) {
    (*reversed)[f] = static_cast<uint8_t>(coder.DecodeBit(&models[ReversedContext(mesh, *reversed, f)]));
  }
  if (!coder.Finish()) return draco::Status(draco::Status::DRACO_ERROR, "reversed faces: truncated or corrupt");
  return draco::OkStatus();
}

void TurnFacesRound(const std::vector<uint8_t> &reversed, std::vector<Face> *faces,
                    const std::vector<std::vector<uint32_t> *> &corner_lists) {
  for (size_t f = 0; f < reversed.size(); ++f) {
    if (reversed[f] == 0) continue;
    std::swap((*faces)[f][1], (*faces)[f][2]);
    for (std::vector<uint32_t> *list : corner_lists) std::swap((*list)[3 * f + 1], (*list)[3 * f + 2]);
  }
}

}  // namespace draco_iwavelet
