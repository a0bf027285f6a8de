#pragma once

// Middlebury 2014 scenes' ground-truth planes (reference/gt_planes_and_orb_baseline.json: the
// largest planes of each scene's true disparity, n·x + d = 0 in the left camera frame, mm)
// and the plane of a planes CSV nearest to a given plane, for the CLI tests.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "stereotrack/io/csv.h"

namespace stereotrack {

inline const std::string kMiddlebury =
    std::string(STEREOTRACK_DATA_DIR) + "/middlebury2014_trainingQ/";

struct PlaneError {
  double angle_deg = 180;
  double offset_fraction = 1;
};

struct ReferencePlane {
  Eigen::Vector3d normal;
  double d_mm = 0;
};

// The scene's k-th largest ground-truth plane (k = 0, 1, 2).
inline ReferencePlane MiddleburyPlane(const std::string& scene, int k) {
  std::ifstream file(kMiddlebury + "reference/gt_planes_and_orb_baseline.json");
  const nlohmann::json reference = nlohmann::json::parse(file);
  const nlohmann::json& plane = reference.at(scene).at("top3_planes_camera_frame_mm").at(k);
  const Eigen::Vector3d n(plane["normal"][0].get<double>(),
                          plane["normal"][1].get<double>(),
                          plane["normal"][2].get<double>());
  return {n.normalized(), plane["d_mm"].get<double>()};
}

// The plane of `csv` nearest to `truth` (angle in degrees plus offset error in percent).
inline PlaneError Nearest(const CsvTable& csv, const ReferencePlane& truth) {
  PlaneError best;
  for (int r = 0; r < csv.NumRows(); ++r) {
    const Eigen::Vector3d m(csv.Number(r, "nx"), csv.Number(r, "ny"), csv.Number(r, "nz"));
    const double angle = std::acos(std::min(1.0, std::abs(m.dot(truth.normal)))) * 180 / M_PI;
    const double offset = std::abs(csv.Number(r, "d_mm") - truth.d_mm) / truth.d_mm;
    if (angle + 100 * offset < best.angle_deg + 100 * best.offset_fraction) {
      best = {angle, offset};
    }
  }
  return best;
}

}  // namespace stereotrack
