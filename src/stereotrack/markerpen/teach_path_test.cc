#include "stereotrack/markerpen/teach_path.h"

#include <gtest/gtest.h>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

TEST(TeachPath, DownSamplesSmoothsAndKeepsTheCorner) {
  // An L: 100 mm along x, then 100 mm along y, 0.1 mm steps with 0.2 mm noise.
  Random random(2);
  std::vector<ToolPose> recorded;
  for (int i = 0; i <= 2000; ++i) {
    const double s = 0.1 * i;
    Eigen::Vector3d p = s <= 100 ? Eigen::Vector3d(s, 0, 0) : Eigen::Vector3d(100, s - 100, 0);
    if (i > 0 && i < 2000 && i != 1000) {
      p += 0.2 * Eigen::Vector3d(random.Gaussian(), random.Gaussian(), random.Gaussian());
    }
    recorded.push_back({i * 0.01, Rigid3d(Eigen::Quaterniond::Identity(), p)});
  }
  const std::vector<ToolPose> path = TeachPath(recorded);
  EXPECT_GT(path.size(), 60u);
  EXPECT_LT(path.size(), 140u);
  // Smoothed: nearer the true lines than the recording; the corner where it was.
  auto off_line = [](const Eigen::Vector3d& x) {
    return std::min(std::hypot(x.y(), x.z()) + (x.x() > 100.5 ? 1e9 : 0),
                    std::hypot(x.x() - 100, x.z()) + (x.y() < -0.5 ? 1e9 : 0));
  };
  double smoothed = 0, raw = 0, nearest_corner = 1e9;
  for (const ToolPose& p : path) {
    smoothed += std::pow(off_line(p.robot_from_tool.translation), 2) / path.size();
    nearest_corner = std::min(nearest_corner,
                              (p.robot_from_tool.translation - Eigen::Vector3d(100, 0, 0)).norm());
  }
  for (const ToolPose& p : recorded) {
    raw += std::pow(off_line(p.robot_from_tool.translation), 2) / recorded.size();
  }
  EXPECT_LT(std::sqrt(smoothed), 0.7 * std::sqrt(raw));
  EXPECT_LT(nearest_corner, 0.6);
  EXPECT_EQ(path.front().time_s, 0.0);
  EXPECT_EQ(path.back().time_s, 20.0);
}

}  // namespace
}  // namespace stereotrack
