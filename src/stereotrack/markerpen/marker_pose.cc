#include "stereotrack/markerpen/marker_pose.h"

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "stereotrack/markerpen/marker_edges.h"

namespace stereotrack {
namespace {

void ToRvecTvec(const Rigid3d& pose, cv::Mat* rvec, cv::Mat* tvec) {
  cv::Mat r;
  cv::eigen2cv(Eigen::Matrix3d(pose.rotation.toRotationMatrix()), r);
  cv::Rodrigues(r, *rvec);
  *tvec =
      (cv::Mat_<double>(3, 1) << pose.translation.x(), pose.translation.y(), pose.translation.z());
}

Rigid3d FromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d rotation;
  cv::cv2eigen(r, rotation);
  return Rigid3d(rotation,
                 Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)));
}

}  // namespace

MarkerDetections DetectMarkers(const ArucoDetector& detector,
                               const cv::Mat& grey,
                               const cv::Rect& window,
                               const Camera& camera,
                               bool edge_refinement,
                               int threshold_window_px,
                               bool step_fit) {
  MarkerDetections found = detector.Detect(grey(window), threshold_window_px);
  MarkerDetections refined;
  MarkerEdgeOptions edges;
  edges.cells_per_side = detector.marker_bits() + 2;
  edges.step_fit = step_fit;
  for (size_t k = 0; k < found.ids.size(); ++k) {
    for (cv::Point2f& p : found.corners[k]) p += cv::Point2f(window.x, window.y);
    if (!edge_refinement) continue;
    if (const auto lines = RefineMarkerCorners(grey, camera, found.corners[k], edges)) {
      refined.ids.push_back(found.ids[k]);
      refined.corners.push_back(*lines);
    }
  }
  return refined.ids.size() >= 2 ? refined : found;
}

MarkerCorrespondences Correspond(const MarkerDetections& detections,
                                 const MarkerPenModel& model,
                                 cv::Point2f offset) {
  MarkerCorrespondences c;
  for (size_t d = 0; d < detections.ids.size(); ++d) {
    const std::optional<int> k = model.IndexOf(detections.ids[d]);
    if (!k) continue;
    c.markers.push_back(*k);
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector3d& x = model.corners[*k][corner];
      c.object.emplace_back(x.x(), x.y(), x.z());
      const cv::Point2f p = detections.corners[d][corner] + offset;
      c.image.emplace_back(p.x, p.y);
    }
  }
  return c;
}

std::vector<Rigid3d> MarkerPoses(const MarkerCorrespondences& c, int k, const Camera& camera) {
  const std::vector<cv::Point3d> object(c.object.begin() + 4 * k, c.object.begin() + 4 * k + 4);
  const std::vector<cv::Point2d> image(c.image.begin() + 4 * k, c.image.begin() + 4 * k + 4);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::solvePnPGeneric(object,
                      image,
                      cv::Mat(camera.CameraMatrix()),
                      camera.DistortionCoeffs(),
                      rvecs,
                      tvecs,
                      false,
                      cv::SOLVEPNP_IPPE);
  std::vector<Rigid3d> poses;
  for (size_t s = 0; s < rvecs.size(); ++s) poses.push_back(FromRvecTvec(rvecs[s], tvecs[s]));
  return poses;
}

double ReprojectionRms(const MarkerCorrespondences& c,
                       const Camera& camera,
                       const Rigid3d& cam_from_pen) {
  double sum = 0;
  for (size_t i = 0; i < c.object.size(); ++i) {
    const Eigen::Vector3d x =
        cam_from_pen * Eigen::Vector3d(c.object[i].x, c.object[i].y, c.object[i].z);
    if (x.z() <= 0) return INFINITY;
    const Eigen::Vector2d p = camera.Project(x);
    sum += (p - Eigen::Vector2d(c.image[i].x, c.image[i].y)).squaredNorm();
  }
  return c.object.empty() ? INFINITY : std::sqrt(sum / c.object.size());
}

Rigid3d RefinePose(const MarkerCorrespondences& c,
                   const Camera& camera,
                   const Rigid3d& start,
                   std::vector<double>* residuals) {
  cv::Mat rvec, tvec;
  ToRvecTvec(start, &rvec, &tvec);
  cv::solvePnPRefineLM(
      c.object,
      c.image,
      cv::Mat(camera.CameraMatrix()),
      camera.DistortionCoeffs(),
      rvec,
      tvec,
      cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-10));
  const Rigid3d pose = FromRvecTvec(rvec, tvec);
  if (residuals) {
    residuals->clear();
    for (size_t i = 0; i < c.object.size(); ++i) {
      const Eigen::Vector2d p =
          camera.Project(pose * Eigen::Vector3d(c.object[i].x, c.object[i].y, c.object[i].z));
      residuals->push_back((p - Eigen::Vector2d(c.image[i].x, c.image[i].y)).norm());
    }
  }
  return pose;
}

MarkerCorrespondences Inliers(const MarkerCorrespondences& c,
                              const std::vector<double>& residuals,
                              double limit) {
  MarkerCorrespondences kept;
  for (size_t i = 0; i < c.object.size(); ++i) {
    if (residuals[i] > limit) continue;
    kept.object.push_back(c.object[i]);
    kept.image.push_back(c.image[i]);
  }
  kept.markers = c.markers;
  return kept;
}

Eigen::Vector3d PointSigma(const MarkerCorrespondences& c,
                           const Camera& camera,
                           const Rigid3d& cam_from_pen,
                           const Eigen::Vector3d& x_in_pen) {
  const int n = static_cast<int>(c.object.size());
  if (n < 4) return Eigen::Vector3d::Constant(INFINITY);
  cv::Mat rvec, tvec;
  ToRvecTvec(cam_from_pen, &rvec, &tvec);
  std::vector<cv::Point2d> projected;
  cv::Mat jacobian;
  cv::projectPoints(c.object,
                    rvec,
                    tvec,
                    cv::Mat(camera.CameraMatrix()),
                    camera.DistortionCoeffs(),
                    projected,
                    jacobian);
  Eigen::MatrixXd j(2 * n, 6);
  double sum = 0;
  for (int i = 0; i < 2 * n; ++i) {
    for (int k = 0; k < 6; ++k) j(i, k) = jacobian.at<double>(i, k);
  }
  for (int i = 0; i < n; ++i) {
    sum += std::pow(projected[i].x - c.image[i].x, 2) + std::pow(projected[i].y - c.image[i].y, 2);
  }
  const double sigma2 = sum / std::max(1, 2 * n - 6);
  const Eigen::Matrix<double, 6, 6> covariance =
      sigma2 * (j.transpose() * j).inverse();  // over (rvec, tvec)
  // The point's Jacobian in (rvec, tvec) by central differences of the rotation vector.
  Eigen::Matrix<double, 3, 6> d;
  d.rightCols<3>().setIdentity();
  for (int k = 0; k < 3; ++k) {
    cv::Mat plus = rvec.clone(), minus = rvec.clone();
    const double h = 1e-6;
    plus.at<double>(k) += h;
    minus.at<double>(k) -= h;
    d.col(k) =
        (FromRvecTvec(plus, tvec) * x_in_pen - FromRvecTvec(minus, tvec) * x_in_pen) / (2 * h);
  }
  const Eigen::Matrix3d point_covariance = d * covariance * d.transpose();
  return point_covariance.diagonal().cwiseMax(0).cwiseSqrt();
}

}  // namespace stereotrack
