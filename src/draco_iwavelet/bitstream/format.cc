#include "draco_iwavelet/bitstream/format.h"

#include <string>

namespace draco_iwavelet {

draco::StatusOr<FormatFeatures> FeaturesOfVersion(uint8_t major, uint8_t minor) {
  if (major != kVersionMajor || minor < kOldestVersionMinor || minor > kVersionMinor) {
    return draco::Status(draco::Status::UNSUPPORTED_VERSION,
                         "unsupported version " + std::to_string(major) + "." + std::to_string(minor));
  }
  FormatFeatures features;
  features.split_boundary_edges = minor >= 2;
  features.geometric_contexts = minor >= 2;
  features.context_geometry = minor >= 2;
  features.fan_split_contexts = minor >= 3;
  features.rounding_contexts = minor >= 4;
  features.level_frames = minor >= 5;
  features.attributes = minor >= 6;
  features.attribute_references = minor >= 7;
  features.weighted_update = minor >= 7;
  features.normal_parent_contexts = minor >= 7;
  features.affine_deviation_contexts = minor >= 7;
  features.geometry_modes = minor >= 8;
  features.diagonal_contexts = minor >= 8;
  features.unsplit_contexts = minor >= 8;
  features.angle_contexts = minor >= 9;
  features.carried_flag_models = minor >= 9;
  features.reversed_faces = minor >= 9;
  return features;
}

}  // namespace draco_iwavelet
