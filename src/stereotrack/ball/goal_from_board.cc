#include "stereotrack/ball/goal_from_board.h"

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace stereotrack {

GoalFromBoardResult GoalFromBoard(const Camera& left,
                                  const BoardDetector& detector,
                                  const cv::Mat& image,
                                  const Eigen::Vector3d& origin_in_goal_mm) {
  GoalFromBoardResult result;
  const BoardObservation seen = detector.Detect(image);
  result.board_found = seen.found;
  if (!seen.found) return result;
  std::vector<cv::Point3f> object;
  for (int id : seen.ids) object.push_back(detector.CornerPositions()[id]);
  cv::Mat rvec, tvec;
  const cv::Matx33d k = left.CameraMatrix();
  const cv::Mat d = left.DistortionCoeffs();
  result.pose_solved = cv::solvePnP(object, seen.pixels, k, d, rvec, tvec);
  if (!result.pose_solved) return result;
  std::vector<cv::Point2f> reprojected;
  cv::projectPoints(object, rvec, tvec, k, d, reprojected);
  double sum = 0;
  for (size_t i = 0; i < object.size(); ++i) {
    const cv::Point2f e = reprojected[i] - seen.pixels[i];
    sum += e.dot(e);
  }
  result.corners = static_cast<int>(object.size());
  result.reprojection_rms_px = std::sqrt(sum / object.size());
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d rotation;
  cv::cv2eigen(r, rotation);
  const Rigid3d rig_from_board(
      rotation, Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)));
  Eigen::Matrix3d goal_from_board_rotation;
  goal_from_board_rotation << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Rigid3d goal_from_board(goal_from_board_rotation, origin_in_goal_mm);
  result.goal_from_rig = goal_from_board * rig_from_board.Inverse();
  return result;
}

}  // namespace stereotrack
