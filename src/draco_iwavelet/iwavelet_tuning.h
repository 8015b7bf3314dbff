// Internal tuning of the encoder: the knobs the command-line tools and the experiments turn (which
// predictor, which hierarchy, how large levels are cut, which format version is written). Not part of
// the stable interface: programs use iwavelet.h's options, whose defaults are what these were measured
// to give (docs/hierarchy.md, codec/encoder.h).
#ifndef DRACO_IWAVELET_IWAVELET_TUNING_H_
#define DRACO_IWAVELET_IWAVELET_TUNING_H_

#include <cstdint>

#include "draco_iwavelet/iwavelet.h"

namespace draco_iwavelet {

struct Encoder::Tuning {
  // The wavelet's prediction: both coded and the smaller stream kept (kAuto), or one alone.
  enum class Predictor : uint8_t { kAuto, kButterfly, kMidpoint };
  Predictor predictor = Predictor::kAuto;
  // Where a vertex may split an edge of the coarser level: kAuto tries the near-midpoint hierarchy too
  // where many splits lie far from their edge's midpoint (CAD parts).
  enum class NearMidpoints : uint8_t { kAuto, kNever, kAlways };
  NearMidpoints near_midpoints = NearMidpoints::kAuto;
  bool lifting = false;  // the update step of eq. 19-20
  // With lifting: its weights from the faces, eq. 9's K(tau) (wavelet/lifting.h's UpdateSupports), where
  // the format has them (0.7 on); false: the same share of each detail for every child.
  bool weighted_update = true;
  // Levels of more than this many faces are coarsened in parts (0: whole); -1: the encoder's default.
  int64_t part_faces = -1;
  // 4 to 9 (attributes from 6 on, tangents from texture coordinates 7, geometry modes per level 8, the
  // split flags by angle classes 9)
  int format_minor = kFormatVersionMinor;
};

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_IWAVELET_TUNING_H_
