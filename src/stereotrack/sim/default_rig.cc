#include "stereotrack/sim/default_rig.h"

#include <cmath>

namespace stereotrack::sim {

StereoRig DefaultStereoRig() {
  const Camera left(
      1280, 720, {910.0, 908.0, 641.5, 358.2, -0.085, 0.021, 0.0004, -0.0002, 0.0, 0, 0, 0});
  const Camera right(
      1280, 720, {905.0, 904.0, 636.8, 362.9, -0.078, 0.017, -0.0003, 0.0001, 0.0, 0, 0, 0});
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(-1.5 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.3 * M_PI / 180, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  const Rigid3d right_from_left(rotation, Eigen::Vector3d(-100.0, 0.6, 1.1));
  return StereoRig(left, right, right_from_left.Inverse());
}

StereoRig ZedLikeRig() {
  // fx = 640 / tan(45 deg) gives 90 degrees across 1280 pixels.
  const Camera left(1280, 720, {640.0, 640.0, 639.5, 359.5, -0.02, 0.004, 0, 0, 0, 0, 0, 0});
  const Camera right(1280, 720, {640.5, 640.5, 641.0, 358.8, -0.021, 0.0042, 0, 0, 0, 0, 0, 0});
  const Rigid3d right_from_left(
      Eigen::AngleAxisd(0.05 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix(),
      Eigen::Vector3d(-120.0, 0.0, 0.0));
  return StereoRig(left, right, right_from_left.Inverse());
}

Camera MarkerPenCamera() {
  const double f = 8.0 / 11.3 * 1920;  // focal length in pixels
  return Camera(1920, 1200, {f, f, 959.5, 599.5, -0.06, 0.012, 0.0002, -0.0001, 0, 0, 0, 0});
}

}  // namespace stereotrack::sim
