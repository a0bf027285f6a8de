#pragma once

// Two calibrated cameras, the pose between them and when they expose (rig_timing.h). The rig
// frame is the left camera. Files keep OpenCV's R, T (right_from_left); in code the rig carries
// `left_from_right`.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/rig_timing.h"
#include "stereotrack/core/rigid3.h"

namespace stereotrack {

class StereoRig {
 public:
  StereoRig() = default;
  // Throws Error unless both cameras have the same image size and the baseline is non-zero.
  StereoRig(Camera left, Camera right, const Rigid3d& left_from_right);

  const Camera& left() const { return left_; }
  const Camera& right() const { return right_; }
  const Rigid3d& left_from_right() const { return left_from_right_; }
  Rigid3d right_from_left() const { return left_from_right_.Inverse(); }
  cv::Size image_size() const { return left_.size(); }
  // Distance between the optical centres (mm).
  double BaselineMm() const { return left_from_right_.translation.norm(); }
  const Camera& camera(RigSide side) const { return side == RigSide::kLeft ? left_ : right_; }

  // When the cameras expose; all zero (a synchronised global-shutter pair) unless set.
  const RigTiming& timing() const { return timing_; }
  // Throws Error (RigTiming::Check, naming "stereo rig") for values out of range.
  void set_timing(const RigTiming& timing);

  // Essential matrix E with x_right^T E x_left = 0 for normalised coordinates, E = [t]x R
  // from right_from_left (OpenCV's convention).
  Eigen::Matrix3d EssentialMatrix() const;
  // Fundamental matrix for ideal (undistorted) pixels: F = K_r^-T E K_l^-1.
  Eigen::Matrix3d FundamentalMatrix() const;

  // Epipolar distance of a raw pixel pair: both are undistorted, then the mean of the distance
  // of each point to the epipolar line of the other, in ideal pixels (per image; OpenCV's
  // stereo_calib sample reports the sum of both, twice this figure).
  double EpipolarDistancePx(const Eigen::Vector2d& left_pixel,
                            const Eigen::Vector2d& right_pixel) const;

 private:
  Camera left_;
  Camera right_;
  Rigid3d left_from_right_;
  RigTiming timing_;
};

}  // namespace stereotrack
