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

Rigid3d PoseFromCsvRow(const CsvTable& table, int row, const std::string& prefix) {
  auto cell = [&](const char* column) { return table.Number(row, prefix + column); };
  return Rigid3d(Eigen::Quaterniond(cell("qw"), cell("qx"), cell("qy"), cell("qz")).normalized(),
                 Eigen::Vector3d(cell("x_mm"), cell("y_mm"), cell("z_mm")));
}

}  // namespace stereotrack
