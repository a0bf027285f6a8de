#include "stereotrack/markerpen/teach_path.h"

#include <algorithm>
#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {

void TeachPathOptions::Check() const {
  THROW_CHECK(smooth_mm >= 0 && step_mm >= 0 && step_deg >= 0,
              "teach path: expected smooth_mm, step_mm and step_deg >= 0");
}

std::vector<ToolPose> TeachPath(const std::vector<ToolPose>& recorded,
                                const TeachPathOptions& options) {
  options.Check();
  const int n = static_cast<int>(recorded.size());
  auto at = [&](int i) { return recorded[i].robot_from_tool.translation; };
  // The path's length per sample, robust to noise: the median chord over 20 samples / 20.
  const int m = std::min(20, n - 1);
  std::vector<double> chords;
  for (int i = 0; i + m < n; ++i) chords.push_back((at(i + m) - at(i)).norm() / m);
  double spacing = 0;
  if (!chords.empty()) {
    std::nth_element(chords.begin(), chords.begin() + chords.size() / 2, chords.end());
    spacing = chords[chords.size() / 2];
  }
  // Neighbours out to smooth_mm / 2 on each side (the same count both sides, fewer at the ends).
  const int half =
      spacing > 0 ? std::min(50, static_cast<int>(0.5 * options.smooth_mm / spacing)) : 0;
  std::vector<ToolPose> smoothed = recorded;
  for (int i = 0; i < n; ++i) {
    const int k = std::min({half, i, n - 1 - i});
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int j = i - k; j <= i + k; ++j) sum += at(j);
    smoothed[i].robot_from_tool.translation = sum / (2 * k + 1);
  }
  // Corners: where the path turns by more than corner_deg between the stretches step_mm before
  // and after, the sharpest point of each turn.
  auto moved_to = [&](int i, int direction) {
    int j = i;
    while (
        j + direction >= 0 && j + direction < n &&
        (smoothed[j].robot_from_tool.translation - smoothed[i].robot_from_tool.translation).norm() <
            options.step_mm) {
      j += direction;
    }
    return j;
  };
  std::vector<double> turn(n, 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = smoothed[i].robot_from_tool.translation;
    const Eigen::Vector3d in = p - smoothed[moved_to(i, -1)].robot_from_tool.translation;
    const Eigen::Vector3d out = smoothed[moved_to(i, 1)].robot_from_tool.translation - p;
    if (in.norm() > 0 && out.norm() > 0) {
      turn[i] =
          std::acos(std::clamp(in.normalized().dot(out.normalized()), -1.0, 1.0)) * 180 / M_PI;
    }
  }
  std::vector<char> corner(n, 0);
  for (int i = 0; i < n; ++i) {
    if (turn[i] <= options.corner_deg) continue;
    bool sharpest = true;
    for (int j = moved_to(i, -1); j <= moved_to(i, 1) && sharpest; ++j) {
      sharpest = turn[j] < turn[i] || (turn[j] == turn[i] && j >= i);
    }
    corner[i] = sharpest;
  }
  std::vector<ToolPose> path;
  for (int i = 0; i < n; ++i) {
    if (path.empty() || i + 1 == n || corner[i]) {
      path.push_back(smoothed[i]);
      continue;
    }
    const Rigid3d& last = path.back().robot_from_tool;
    const Rigid3d& now = smoothed[i].robot_from_tool;
    const double moved = (now.translation - last.translation).norm();
    const double turned = now.rotation.angularDistance(last.rotation) * 180 / M_PI;
    if (moved >= options.step_mm || turned >= options.step_deg) path.push_back(smoothed[i]);
  }
  return path;
}

}  // namespace stereotrack
