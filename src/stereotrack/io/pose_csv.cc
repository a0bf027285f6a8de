#include "stereotrack/io/pose_csv.h"

namespace stereotrack {

const std::vector<std::string>& PoseCsvColumns() {
  static const std::vector<std::string> kColumns = {
      "frame", "time_s", "x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz", "found"};
  return kColumns;
}

std::vector<double> PoseCsvRow(int frame, double time_s, const Rigid3d& pose, bool found) {
  return {static_cast<double>(frame),
          time_s,
          pose.translation.x(),
          pose.translation.y(),
          pose.translation.z(),
          pose.rotation.w(),
          pose.rotation.x(),
          pose.rotation.y(),
          pose.rotation.z(),
          found ? 1.0 : 0.0};
}

}  // namespace stereotrack
