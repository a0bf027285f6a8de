#include "stereotrack/planes/planes_baseline.h"

#include <fmt/format.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "stereotrack/core/epipolar_health.h"

namespace stereotrack {

PlanesBaseline::PlanesBaseline(const StereoRig& rig, const PlanesOptions& options)
    : rig_(rig), options_(options), labeller_(options.labels) {
  options_.Check();
  // Projections of normalised (undistorted) points: [I | 0] and [R | t].
  projection_left_ = cv::Mat::eye(3, 4, CV_64F);
  const Rigid3d right_from_left = rig_.right_from_left();
  Eigen::Matrix<double, 3, 4> p;
  p.leftCols<3>() = right_from_left.rotation.toRotationMatrix();
  p.col(3) = right_from_left.translation;
  cv::eigen2cv(p, projection_right_);
}

PlanesResult PlanesBaseline::Process(const StereoFrame& frame) {
  CheckPairSize(frame, rig_);
  PlanesResult result;
  result.frame = frame.index;
  result.time_s = frame.time_s;
  cv::Mat left = frame.left, right = frame.right;
  if (left.channels() == 3) cv::cvtColor(frame.left, left, cv::COLOR_BGR2GRAY);
  if (right.channels() == 3) cv::cvtColor(frame.right, right, cv::COLOR_BGR2GRAY);
  const cv::Ptr<cv::ORB> orb = cv::ORB::create(options_.features.max_features);
  std::vector<cv::KeyPoint> kl, kr;
  cv::Mat dl, dr;
  orb->detectAndCompute(left, cv::noArray(), kl, dl);
  orb->detectAndCompute(right, cv::noArray(), kr, dr);
  result.keypoints_left = static_cast<int>(kl.size());
  result.keypoints_right = static_cast<int>(kr.size());
  std::vector<cv::DMatch> found;
  if (!dl.empty() && !dr.empty()) cv::BFMatcher(cv::NORM_HAMMING).match(dl, dr, found);
  std::vector<cv::Point2f> pl, pr;
  for (const cv::DMatch& m : found) {
    if (m.distance > options_.matching.max_distance) continue;
    StereoMatch match;
    match.left_px = {kl[m.queryIdx].pt.x, kl[m.queryIdx].pt.y};
    match.right_px = {kr[m.trainIdx].pt.x, kr[m.trainIdx].pt.y};
    match.hamming = static_cast<int>(m.distance);
    result.matches.push_back(match);
    pl.push_back(kl[m.queryIdx].pt);
    pr.push_back(kr[m.trainIdx].pt);
  }
  std::vector<UncertainPoint> points;
  std::vector<int> match_of_point;
  if (!pl.empty()) {
    std::vector<cv::Point2f> nl, nr;
    cv::undistortPoints(pl, nl, rig_.left().CameraMatrix(), rig_.left().DistortionCoeffs());
    cv::undistortPoints(pr, nr, rig_.right().CameraMatrix(), rig_.right().DistortionCoeffs());
    cv::Mat homogeneous;
    cv::triangulatePoints(projection_left_, projection_right_, nl, nr, homogeneous);
    homogeneous.convertTo(homogeneous, CV_64F);
    const Eigen::Matrix3d essential = rig_.EssentialMatrix();
    for (size_t i = 0; i < nl.size(); ++i) {
      result.matches[i].epipolar_px =
          SignedEpipolarResidualPx(rig_, essential, {nl[i].x, nl[i].y}, {nr[i].x, nr[i].y});
    }
    for (int i = 0; i < homogeneous.cols; ++i) {
      const double w = homogeneous.at<double>(3, i);
      if (w == 0) continue;
      const Eigen::Vector3d x(homogeneous.at<double>(0, i) / w,
                              homogeneous.at<double>(1, i) / w,
                              homogeneous.at<double>(2, i) / w);
      if (x.z() < options_.min_depth_mm || x.z() > options_.max_depth_mm) continue;
      StereoMatch& match = result.matches[i];
      match.triangulated = true;
      match.point_mm = x;
      match.sigma_mm = options_.baseline_max_distance_mm;
      // One sigma of the fixed distance: the plane finder's threshold in sigmas becomes that
      // distance in mm for every point.
      points.push_back({x, options_.baseline_max_distance_mm / options_.planes.max_sigmas});
      match_of_point.push_back(i);
    }
  }
  // The reference's least-squares refit, not the default method's robust one.
  PlaneSetOptions planes = options_.planes;
  planes.refit_tukey_c = 0;
  labeller_.Label(ExtractPlanes(points, planes), match_of_point, &result);
  if (!result.found) {
    result.message = fmt::format("no plane among {} points", points.size());
  }
  return result;
}

}  // namespace stereotrack
