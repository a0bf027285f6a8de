#pragma once

// JSON pieces that several commands print.

#include <nlohmann/json.hpp>

#include "stereotrack/core/rectification.h"

namespace stereotrack::apps {

inline nlohmann::json RectificationJson(const StereoRig& rig) {
  const RectificationQuality quality = AssessRectification(rig);
  return {{"left_rotation_deg", quality.left_rotation_deg},
          {"right_rotation_deg", quality.right_rotation_deg},
          {"rectified_focal_px", quality.rectified_focal_px},
          {"valid_area_fraction_alpha1", quality.valid_area_fraction}};
}

}  // namespace stereotrack::apps
