#include "stereotrack/calib/calibration.h"

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// Minimum points per view that calibrateCamera's planar initialisation needs.
constexpr int kMinPointsPerView = 4;

Rigid3d PoseFromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rotation(i, j) = r(i, j);
  }
  return Rigid3d(rotation,
                 Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)));
}

}  // namespace

CalibrationView MakeView(const std::string& name,
                         const std::vector<cv::Point3f>& corners,
                         const BoardObservation& observation) {
  CalibrationView view;
  view.name = name;
  for (size_t i = 0; i < observation.ids.size(); ++i) {
    view.object_points.push_back(corners.at(observation.ids[i]));
    view.image_points.push_back(observation.pixels[i]);
  }
  return view;
}

cv::Mat DistortionForModel(const Camera& camera, bool rational_model) {
  const cv::Mat d = camera.DistortionCoeffs();
  if (!rational_model || d.cols == 8) return d;
  cv::Mat padded = cv::Mat::zeros(1, 8, CV_64F);
  d.copyTo(padded.colRange(0, d.cols));
  return padded;
}

void MonoCalibrationOptions::Check() const {
  THROW_CHECK(max_view_error_px >= 0,
              "calibration: the maximum view error must be >= 0, got {}",
              max_view_error_px);
  THROW_CHECK(min_views >= 1, "calibration: min_views must be >= 1, got {}", min_views);
}

int MonoCalibrationOptions::OpenCvFlags() const {
  int flags = 0;
  if (rational_model) flags |= cv::CALIB_RATIONAL_MODEL;
  if (fix_k3) flags |= cv::CALIB_FIX_K3;
  if (fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (zero_tangent_dist) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (initial_guess) flags |= cv::CALIB_USE_INTRINSIC_GUESS;
  return flags;
}

int MonoCalibration::NumKeptViews() const {
  int kept = 0;
  for (const ViewReport& view : views) kept += view.rejected ? 0 : 1;
  return kept;
}

MonoCalibration CalibrateMono(const std::vector<CalibrationView>& views,
                              cv::Size image_size,
                              const MonoCalibrationOptions& options) {
  options.Check();
  THROW_CHECK(image_size.width > 0 && image_size.height > 0,
              "calibration: image size {}x{} is not positive",
              image_size.width,
              image_size.height);
  MonoCalibration result;
  int usable = 0;
  for (const CalibrationView& view : views) {
    CHECK(view.object_points.size() == view.image_points.size());
    ViewReport report;
    report.name = view.name;
    report.num_points = static_cast<int>(view.image_points.size());
    // A view with too few points cannot take part; it is reported as rejected.
    report.rejected = report.num_points < kMinPointsPerView;
    usable += report.rejected ? 0 : 1;
    result.views.push_back(report);
  }
  THROW_CHECK(usable >= options.min_views,
              "calibration: {} usable view(s) (with at least {} corners), need at least {}",
              usable,
              kMinPointsPerView,
              options.min_views);

  cv::Mat camera_matrix;
  cv::Mat distortion;
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  cv::Mat std_intrinsics;
  const int flags = options.OpenCvFlags();
  const cv::TermCriteria criteria(
      cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, DBL_EPSILON);
  CalibrateRejectingOutliers(
      &result.views,
      options.max_view_error_px,
      options.min_views,
      [&](const std::vector<int>& kept) {
        std::vector<std::vector<cv::Point3f>> object_points;
        std::vector<std::vector<cv::Point2f>> image_points;
        for (int i : kept) {
          object_points.push_back(views[i].object_points);
          image_points.push_back(views[i].image_points);
        }
        if (options.initial_guess) {
          camera_matrix = cv::Mat(options.initial_guess->CameraMatrix()).clone();
          distortion = DistortionForModel(*options.initial_guess, options.rational_model);
        } else {
          camera_matrix = cv::Mat::eye(3, 3, CV_64F);
          distortion = cv::Mat();
        }
        cv::Mat std_extrinsics;
        cv::Mat per_view;
        try {
          result.rms_px = cv::calibrateCamera(object_points,
                                              image_points,
                                              image_size,
                                              camera_matrix,
                                              distortion,
                                              rvecs,
                                              tvecs,
                                              std_intrinsics,
                                              std_extrinsics,
                                              per_view,
                                              flags,
                                              criteria);
        } catch (const cv::Exception& e) {
          ThrowError("calibration: OpenCV's solver failed: {}", e.err);
        }
        return std::vector<double>(per_view.begin<double>(), per_view.end<double>());
      });

  THROW_CHECK(cv::checkRange(camera_matrix) && cv::checkRange(distortion),
              "calibration: the solver diverged (non-finite intrinsics); check the board size "
              "and the views");
  result.camera = Camera::FromOpenCv(cv::Matx33d(camera_matrix), distortion, image_size);
  for (int i = 0; i < OpenCvCameraModel::kNumParams && i < std_intrinsics.rows; ++i) {
    result.std_dev[i] = std_intrinsics.at<double>(i);
  }

  // Residual statistics and poses over the kept views.
  double sum_x = 0, sum_y = 0, sum_xx = 0, sum_yy = 0;
  int n = 0;
  int k = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    if (result.views[i].rejected) continue;
    result.cam_from_board.push_back(PoseFromRvecTvec(rvecs[k], tvecs[k]));
    std::vector<cv::Point2f> projected;
    cv::projectPoints(
        views[i].object_points, rvecs[k], tvecs[k], camera_matrix, distortion, projected);
    for (size_t p = 0; p < projected.size(); ++p) {
      const double dx = views[i].image_points[p].x - projected[p].x;
      const double dy = views[i].image_points[p].y - projected[p].y;
      sum_x += dx;
      sum_y += dy;
      sum_xx += dx * dx;
      sum_yy += dy * dy;
      ++n;
    }
    ++k;
  }
  const double mean_x = sum_x / n;
  const double mean_y = sum_y / n;
  result.residual_std_x_px = std::sqrt(std::max(0.0, sum_xx / n - mean_x * mean_x));
  result.residual_std_y_px = std::sqrt(std::max(0.0, sum_yy / n - mean_y * mean_y));
  return result;
}

}  // namespace stereotrack
