#include "stereotrack/calib/stereo_calibration.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {

StereoCalibrationView MakeStereoView(const std::string& name,
                                     const std::vector<cv::Point3f>& corners,
                                     const BoardObservation& left,
                                     const BoardObservation& right) {
  std::vector<int> right_index(corners.size(), -1);
  for (size_t i = 0; i < right.ids.size(); ++i) right_index.at(right.ids[i]) = static_cast<int>(i);
  StereoCalibrationView view;
  view.name = name;
  for (size_t i = 0; i < left.ids.size(); ++i) {
    const int r = right_index.at(left.ids[i]);
    if (r < 0) continue;
    view.object_points.push_back(corners[left.ids[i]]);
    view.left_points.push_back(left.pixels[i]);
    view.right_points.push_back(right.pixels[r]);
  }
  return view;
}

void StereoCalibrationOptions::Check() const {
  mono.Check();
  THROW_CHECK(max_view_error_px >= 0,
              "stereo calibration: the maximum view error must be >= 0, got {}",
              max_view_error_px);
}

double MeanEpipolarErrorPx(const StereoRig& rig,
                           const std::vector<StereoCalibrationView>& views,
                           const std::vector<ViewReport>& reports) {
  double sum = 0;
  int n = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    if (reports[v].rejected) continue;
    for (size_t p = 0; p < views[v].left_points.size(); ++p) {
      const cv::Point2f& l = views[v].left_points[p];
      const cv::Point2f& r = views[v].right_points[p];
      sum += rig.EpipolarDistancePx({l.x, l.y}, {r.x, r.y});
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

StereoCalibration CalibrateStereo(const std::vector<CalibrationView>& left_views,
                                  const std::vector<CalibrationView>& right_views,
                                  const std::vector<StereoCalibrationView>& stereo_views,
                                  cv::Size image_size,
                                  const StereoCalibrationOptions& options) {
  options.Check();
  StereoCalibration result;
  try {
    result.left = CalibrateMono(left_views, image_size, options.mono);
  } catch (const Error& e) {
    ThrowError("left camera: {}", e.what());
  }
  try {
    result.right = CalibrateMono(right_views, image_size, options.mono);
  } catch (const Error& e) {
    ThrowError("right camera: {}", e.what());
  }

  int usable = 0;
  for (const StereoCalibrationView& view : stereo_views) {
    ViewReport report;
    report.name = view.name;
    report.num_points = static_cast<int>(view.left_points.size());
    report.rejected = report.num_points < 4;
    usable += report.rejected ? 0 : 1;
    result.views.push_back(report);
  }
  THROW_CHECK(usable >= options.mono.min_views,
              "stereo calibration: {} view(s) show the board to both cameras, need at least {}",
              usable,
              options.mono.min_views);

  cv::Mat k1(result.left.camera.CameraMatrix());
  cv::Mat k2(result.right.camera.CameraMatrix());
  // Both vectors at the model's length, so OpenCV keeps k4..k6 in a joint refinement.
  const cv::Mat d1 = DistortionForModel(result.left.camera, options.mono.rational_model);
  const cv::Mat d2 = DistortionForModel(result.right.camera, options.mono.rational_model);
  cv::Mat r;
  cv::Mat t;
  int flags = options.refine_intrinsics
                  ? (options.mono.OpenCvFlags() | cv::CALIB_USE_INTRINSIC_GUESS)
                  : cv::CALIB_FIX_INTRINSIC;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-8);
  CalibrateRejectingOutliers(
      &result.views,
      options.max_view_error_px,
      options.mono.min_views,
      [&](const std::vector<int>& kept) {
        std::vector<std::vector<cv::Point3f>> object_points;
        std::vector<std::vector<cv::Point2f>> left_points;
        std::vector<std::vector<cv::Point2f>> right_points;
        for (int i : kept) {
          object_points.push_back(stereo_views[i].object_points);
          left_points.push_back(stereo_views[i].left_points);
          right_points.push_back(stereo_views[i].right_points);
        }
        // Each solve starts from the mono intrinsics, not from the previous solve's result.
        cv::Mat k1_run = k1.clone(), k2_run = k2.clone(), d1_run = d1.clone(), d2_run = d2.clone();
        cv::Mat e;
        cv::Mat f;
        cv::Mat per_view;
        try {
          result.rms_px = cv::stereoCalibrate(object_points,
                                              left_points,
                                              right_points,
                                              k1_run,
                                              d1_run,
                                              k2_run,
                                              d2_run,
                                              image_size,
                                              r,
                                              t,
                                              e,
                                              f,
                                              per_view,
                                              flags,
                                              criteria);
        } catch (const cv::Exception& ex) {
          ThrowError("stereo calibration: OpenCV's solver failed: {}", ex.err);
        }
        result.left.camera = Camera::FromOpenCv(cv::Matx33d(k1_run), d1_run, image_size);
        result.right.camera = Camera::FromOpenCv(cv::Matx33d(k2_run), d2_run, image_size);
        std::vector<double> errors;
        for (int v = 0; v < per_view.rows; ++v) {
          const double el = per_view.at<double>(v, 0);
          const double er = per_view.at<double>(v, 1);
          errors.push_back(std::sqrt(0.5 * (el * el + er * er)));
        }
        return errors;
      });

  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  cv::cv2eigen(r, rotation);
  cv::cv2eigen(t, translation);
  const Rigid3d right_from_left(rotation, translation);
  result.rig = StereoRig(result.left.camera, result.right.camera, right_from_left.Inverse());
  result.epipolar_px = MeanEpipolarErrorPx(result.rig, stereo_views, result.views);
  return result;
}

}  // namespace stereotrack
