#pragma once

// The rigid motion that maps one set of points onto their partners (Umeyama 1991, no scale),
// inside RANSAC (3 pairs per sample), with each pair's residual and its leave-one-out error
// (the pair's distance under the motion fitted to all the other inliers): how a camera-to-robot
// calibration from a handful of touched points is judged.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stereotrack/core/rigid3.h"

namespace stereotrack {

// b_from_a with b_i ≈ b_from_a * a_i in least squares; nothing for fewer than 3 pairs or
// (nearly) collinear points, whose rotation about their line is not determined.
std::optional<Rigid3d> AlignRigid(const std::vector<Eigen::Vector3d>& a,
                                  const std::vector<Eigen::Vector3d>& b);

struct RigidAlignmentOptions {
  /// A pair is an inlier within this distance (mm).
  double max_residual_mm = 2.0;
  uint64_t seed = 1;
};

struct RigidAlignmentResult {
  bool success = false;
  std::string message;
  Rigid3d b_from_a;
  /// Per pair: |b_from_a * a_i - b_i| (mm), inlier or not, and the leave-one-out error (mm;
  /// NaN where fewer than 3 other inliers remain or they are collinear).
  std::vector<double> residuals_mm;
  std::vector<char> inliers;
  std::vector<double> leave_one_out_mm;
  double rms_mm = 0;
};

RigidAlignmentResult AlignRigidRobust(const std::vector<Eigen::Vector3d>& a,
                                      const std::vector<Eigen::Vector3d>& b,
                                      const RigidAlignmentOptions& options = {});

}  // namespace stereotrack
