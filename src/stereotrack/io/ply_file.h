#pragma once

// Point clouds as ASCII PLY (readable by MeshLab, CloudCompare, Open3D): x y z in mm, a colour,
// and an integer label per vertex (the planes pipeline's plane index, -1 for none).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace stereotrack {

struct PlyPoint {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  cv::Vec3b rgb{255, 255, 255};
  int label = -1;
};

// Writes `points` to `path` through a temporary (an existing file is replaced whole or left as
// it was). Throws Error naming the file if it cannot be written.
void WritePly(const std::string& path, const std::vector<PlyPoint>& points);

}  // namespace stereotrack
