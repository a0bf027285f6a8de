#include "stereotrack/core/stereo_rig.h"

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

Eigen::Matrix3d CameraMatrixEigen(const Camera& camera) {
  Eigen::Matrix3d k;
  k << camera.fx(), 0, camera.cx(), 0, camera.fy(), camera.cy(), 0, 0, 1;
  return k;
}

double PointLineDistance(const Eigen::Vector3d& line, const Eigen::Vector2d& point) {
  return std::abs(line.dot(point.homogeneous())) / line.head<2>().norm();
}

}  // namespace

StereoRig::StereoRig(Camera left, Camera right, const Rigid3d& left_from_right)
    : left_(std::move(left)), right_(std::move(right)), left_from_right_(left_from_right) {
  THROW_CHECK(left_.size() == right_.size(),
              "stereo rig: left and right images differ in size ({}x{} vs {}x{})",
              left_.width(),
              left_.height(),
              right_.width(),
              right_.height());
  THROW_CHECK(BaselineMm() > 0, "stereo rig: the baseline is zero");
}

void StereoRig::set_timing(const RigTiming& timing) {
  timing.Check("stereo rig");
  timing_ = timing;
}

Eigen::Matrix3d StereoRig::EssentialMatrix() const {
  return stereotrack::EssentialMatrix(right_from_left());
}

Eigen::Matrix3d StereoRig::FundamentalMatrix() const {
  return CameraMatrixEigen(right_).inverse().transpose() * EssentialMatrix() *
         CameraMatrixEigen(left_).inverse();
}

double StereoRig::EpipolarDistancePx(const Eigen::Vector2d& left_pixel,
                                     const Eigen::Vector2d& right_pixel) const {
  const Eigen::Matrix3d f = FundamentalMatrix();
  const Eigen::Vector2d left_ideal = left_.UndistortPixel(left_pixel);
  const Eigen::Vector2d right_ideal = right_.UndistortPixel(right_pixel);
  const Eigen::Vector3d line_in_right = f * left_ideal.homogeneous();
  const Eigen::Vector3d line_in_left = f.transpose() * right_ideal.homogeneous();
  return 0.5 * (PointLineDistance(line_in_right, right_ideal) +
                PointLineDistance(line_in_left, left_ideal));
}

}  // namespace stereotrack
