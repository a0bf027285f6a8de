#include "stereotrack/markerpen/markerpen_baseline.h"

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "stereotrack/markerpen/marker_pose.h"
#include "stereotrack/util/median.h"

namespace stereotrack {

MarkerPenBaseline::MarkerPenBaseline(const Camera& camera, const MarkerPenModel& model, bool dense)
    : camera_(camera),
      model_(model),
      detector_(model.dictionary, false),
      dense_(dense),
      refiner_(detector_, model_) {
  model_.Check("marker pen model");
}

MarkerPenResult MarkerPenBaseline::Process(const Frame& frame) {
  CheckFrameSize(frame, camera_);
  MarkerPenResult result;
  result.frame = frame.index;
  result.time_s = frame.time_s;
  result.acquired = true;
  cv::Mat grey = frame.image, filtered;
  if (grey.channels() == 3) cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
  cv::bilateralFilter(grey, filtered, 5, 30, 5);
  const MarkerCorrespondences c = Correspond(detector_.Detect(filtered), model_);
  result.markers = static_cast<int>(c.markers.size());
  if (c.markers.empty()) {
    result.message = "no marker of the pen's dictionary and ids in view";
    return result;
  }
  // A pen pose per marker: of its two planar solutions, the one that fits its own corners best.
  std::vector<Rigid3d> poses;
  for (size_t k = 0; k < c.markers.size(); ++k) {
    MarkerCorrespondences one;
    one.object.assign(c.object.begin() + 4 * k, c.object.begin() + 4 * k + 4);
    one.image.assign(c.image.begin() + 4 * k, c.image.begin() + 4 * k + 4);
    double best = INFINITY;
    Rigid3d chosen;
    for (const Rigid3d& pose : MarkerPoses(c, static_cast<int>(k), camera_)) {
      const double rms = ReprojectionRms(one, camera_, pose);
      if (rms < best) best = rms, chosen = pose;
    }
    if (std::isfinite(best)) poses.push_back(chosen);
  }
  if (poses.empty()) {
    result.message = "no marker pose";
    return result;
  }
  // Clustering: centres within max(3 x their median distance from the median, 5 mm) of it.
  std::vector<double> xs, ys, zs;
  for (const Rigid3d& p : poses) {
    xs.push_back(p.translation.x()), ys.push_back(p.translation.y()),
        zs.push_back(p.translation.z());
  }
  const Eigen::Vector3d median(Median(xs), Median(ys), Median(zs));
  std::vector<double> distances;
  for (const Rigid3d& p : poses) distances.push_back((p.translation - median).norm());
  const double limit = std::max(3 * Median(distances), 5.0);
  // Averaging: the mean centre, and the quaternion of largest weight in sum q q^T.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix4d outer = Eigen::Matrix4d::Zero();
  int kept = 0;
  for (const Rigid3d& p : poses) {
    if ((p.translation - median).norm() > limit) continue;
    mean += p.translation;
    const Eigen::Vector4d q = p.rotation.coeffs();
    outer += q * q.transpose();
    ++kept;
  }
  mean /= kept;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(outer);
  const Eigen::Vector4d q = solver.eigenvectors().col(3);
  const Rigid3d average(Eigen::Quaterniond(q(3), q(0), q(1), q(2)).normalized(), mean);
  // Least squares over all corners from the average.
  Rigid3d pose = RefinePose(c, camera_, average);
  if (dense_) pose = refiner_.Refine(filtered, camera_, c.markers, pose);
  result.found = true;
  result.cam_from_pen = pose;
  result.tip_mm = pose * model_.tip_mm;
  result.corners_used = static_cast<int>(c.object.size());
  result.rms_px = ReprojectionRms(c, camera_, pose);
  result.tip_sigma_mm = PointSigma(c, camera_, pose, model_.tip_mm);
  return result;
}

}  // namespace stereotrack
