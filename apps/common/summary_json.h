#pragma once

// JSON pieces that several commands print.

#include <nlohmann/json.hpp>

#include "stereotrack/core/epipolar_health.h"
#include "stereotrack/core/rectification.h"

namespace stereotrack::apps {

inline nlohmann::json RectificationJson(const StereoRig& rig) {
  const RectificationQuality quality = AssessRectification(rig);
  return {{"left_rotation_deg", quality.left_rotation_deg},
          {"right_rotation_deg", quality.right_rotation_deg},
          {"rectified_focal_px", quality.rectified_focal_px},
          {"valid_area_fraction_alpha1", quality.valid_area_fraction}};
}

// EpipolarHealth's report: how the run's matches fit the rig's epipolar geometry.
inline nlohmann::json HealthJson(const EpipolarHealthReport& report) {
  return {{"matches", report.matches},
          {"rms_px", report.rms_px},
          {"median_px", report.median_px},
          {"regions", {report.cols, report.rows}},
          {"region_median_px", report.region_median_px},
          {"region_matches", report.region_matches}};
}

}  // namespace stereotrack::apps
