#include "stereotrack/markerpen/hand_eye.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace stereotrack {
namespace {

void Split(const Rigid3d& pose,
           std::vector<cv::Mat>* rotations,
           std::vector<cv::Mat>* translations) {
  cv::Mat r, t;
  cv::eigen2cv(Eigen::Matrix3d(pose.rotation.toRotationMatrix()), r);
  cv::eigen2cv(pose.translation, t);
  rotations->push_back(r);
  translations->push_back(t);
}

Rigid3d Join(const cv::Mat& r, const cv::Mat& t) {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  cv::cv2eigen(r, rotation);
  cv::cv2eigen(t, translation);
  return Rigid3d(rotation, translation);
}

}  // namespace

HandEyeResult RobotWorldHandEye(const std::vector<Rigid3d>& cam_from_pen,
                                const std::vector<Rigid3d>& base_from_gripper) {
  HandEyeResult result;
  if (cam_from_pen.size() != base_from_gripper.size() || cam_from_pen.size() < 3) {
    result.message = fmt::format(
        "{} pen poses and {} robot poses; hand-eye calibration needs 3 or more stations of both",
        cam_from_pen.size(),
        base_from_gripper.size());
    return result;
  }
  // OpenCV's names: world = the pen, base2gripper taken as our base_from_gripper, so that its
  // base2world is pen_from_gripper and its gripper2cam is cam_from_base.
  std::vector<cv::Mat> r_world, t_world, r_robot, t_robot;
  for (size_t i = 0; i < cam_from_pen.size(); ++i) {
    Split(cam_from_pen[i], &r_world, &t_world);
    Split(base_from_gripper[i], &r_robot, &t_robot);
  }
  cv::Mat r_x, t_x, r_z, t_z;
  cv::calibrateRobotWorldHandEye(r_world, t_world, r_robot, t_robot, r_x, t_x, r_z, t_z);
  result.pen_from_gripper = Join(r_x, t_x);
  result.cam_from_base = Join(r_z, t_z);
  double sum_mm = 0, sum_deg = 0;
  for (size_t i = 0; i < cam_from_pen.size(); ++i) {
    const Rigid3d a = cam_from_pen[i] * result.pen_from_gripper;
    const Rigid3d b = result.cam_from_base * base_from_gripper[i];
    sum_mm += (a.translation - b.translation).squaredNorm();
    sum_deg += std::pow(a.rotation.angularDistance(b.rotation) * 180 / M_PI, 2);
  }
  result.rms_mm = std::sqrt(sum_mm / cam_from_pen.size());
  result.rms_deg = std::sqrt(sum_deg / cam_from_pen.size());
  result.success = std::isfinite(result.rms_mm);
  if (!result.success) result.message = "the poses do not determine the calibration";
  return result;
}

}  // namespace stereotrack
