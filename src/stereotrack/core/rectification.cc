#include "stereotrack/core/rectification.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace stereotrack {
namespace {

double RotationAngleDeg(const cv::Matx33d& r) {
  const double cos_angle = std::clamp((cv::trace(r) - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(cos_angle) * 180.0 / M_PI;
}

}  // namespace

double Rectification::LeftRotationDeg() const { return RotationAngleDeg(r1); }
double Rectification::RightRotationDeg() const { return RotationAngleDeg(r2); }

double Rectification::ValidAreaFraction() const {
  const double area = static_cast<double>(size.area());
  if (area <= 0) return 0;
  return std::min(valid_left.area(), valid_right.area()) / area;
}

Rectification Rectify(const StereoRig& rig, const RectifyOptions& options) {
  const Rigid3d right_from_left = rig.right_from_left();
  cv::Matx33d r;
  cv::Vec3d t;
  cv::eigen2cv(Eigen::Matrix3d(right_from_left.rotation.toRotationMatrix()), r);
  cv::eigen2cv(right_from_left.translation, t);
  Rectification result;
  result.size = options.new_size.empty() ? rig.image_size() : options.new_size;
  cv::stereoRectify(rig.left().CameraMatrix(),
                    rig.left().DistortionCoeffs(),
                    rig.right().CameraMatrix(),
                    rig.right().DistortionCoeffs(),
                    rig.image_size(),
                    r,
                    t,
                    result.r1,
                    result.r2,
                    result.p1,
                    result.p2,
                    result.q,
                    cv::CALIB_ZERO_DISPARITY,
                    options.alpha,
                    result.size,
                    &result.valid_left,
                    &result.valid_right);
  return result;
}

RectificationQuality AssessRectification(const StereoRig& rig) {
  const Rectification tight = Rectify(rig);
  RectifyOptions keep_all;
  keep_all.alpha = 1.0;
  RectificationQuality quality;
  quality.left_rotation_deg = tight.LeftRotationDeg();
  quality.right_rotation_deg = tight.RightRotationDeg();
  quality.rectified_focal_px = tight.p1(0, 0);
  quality.valid_area_fraction = Rectify(rig, keep_all).ValidAreaFraction();
  return quality;
}

RectifyMaps MakeRectifyMaps(const StereoRig& rig, const Rectification& rectification) {
  RectifyMaps maps;
  cv::initUndistortRectifyMap(rig.left().CameraMatrix(),
                              rig.left().DistortionCoeffs(),
                              rectification.r1,
                              rectification.p1,
                              rectification.size,
                              CV_16SC2,
                              maps.left_map1,
                              maps.left_map2);
  cv::initUndistortRectifyMap(rig.right().CameraMatrix(),
                              rig.right().DistortionCoeffs(),
                              rectification.r2,
                              rectification.p2,
                              rectification.size,
                              CV_16SC2,
                              maps.right_map1,
                              maps.right_map2);
  return maps;
}

}  // namespace stereotrack
