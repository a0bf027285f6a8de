#pragma once

// JSON pieces that several commands print.

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>
#include <string>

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

// The run's epipolar health for the summary, its warning (if any) logged as "`what`: warning
// `aside`" and kept in the JSON.
inline nlohmann::json HealthSummary(const EpipolarHealth& health,
                                    const std::string& what,
                                    const std::string& aside = "") {
  nlohmann::json json = HealthJson(health.Report());
  const std::string warning = health.Warning();
  if (!warning.empty()) {
    spdlog::warn("{}: {}{}", what, warning, aside);
    json["warning"] = warning;
  }
  return json;
}

}  // namespace stereotrack::apps
