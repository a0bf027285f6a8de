#include "stereotrack/markerpen/dense_pose_refinement.h"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>
#include <ceres/rotation.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "stereotrack/core/opencv_camera_model.h"

namespace stereotrack {
namespace {

using ImageGrid = ceres::Grid2D<uchar, 1>;
using ImageInterpolator = ceres::BiCubicInterpolator<ImageGrid>;

// One band pixel: gain x image(projection of the pen point) + offset - the design's value.
struct BandResidual {
  BandResidual(const ImageInterpolator& image,
               const Camera::Params& params,
               const Eigen::Vector3d& point,
               double value,
               double gain,
               double offset)
      : image_(image),
        params_(params),
        point_(point),
        value_(value),
        gain_(gain),
        offset_(offset) {}

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const T in_pen[3] = {T(point_.x()), T(point_.y()), T(point_.z())};
    T in_cam[3];
    ceres::AngleAxisRotatePoint(pose, in_pen, in_cam);
    for (int k = 0; k < 3; ++k) in_cam[k] += pose[3 + k];
    T params[Camera::Params().size()];
    for (size_t k = 0; k < params_.size(); ++k) params[k] = T(params_[k]);
    T pixel[2];
    OpenCvCameraModel::ImgFromCam(params, in_cam, pixel);
    T intensity;
    image_.Evaluate(pixel[1], pixel[0], &intensity);
    residual[0] = T(gain_) * intensity + T(offset_) - T(value_);
    return true;
  }

  const ImageInterpolator& image_;
  Camera::Params params_;
  Eigen::Vector3d point_;
  double value_, gain_, offset_;
};

// The point of marker `corners` (TL, TR, BR, BL in the pen frame) at (s, t) of its square:
// s along the top edge, t down the left one; outside 0..1 beyond it on its plane.
Eigen::Vector3d OnMarker(const std::array<Eigen::Vector3d, 4>& corners, double s, double t) {
  return corners[0] + s * (corners[1] - corners[0]) + t * (corners[3] - corners[0]);
}

}  // namespace

DensePoseRefiner::DensePoseRefiner(const ArucoDetector& detector,
                                   const MarkerPenModel& model,
                                   const DenseRefinementOptions& options)
    : options_(options) {
  const int ppb = options_.pixels_per_bit;
  const int bits = detector.marker_bits() + 2;  // with the black border
  const int margin_px = static_cast<int>(std::lround(options_.margin_bits * ppb));
  const int side = bits * ppb + 2 * margin_px;
  for (size_t k = 0; k < model.ids.size(); ++k) {
    // The design: white margin, then the bits (1 = white) at ppb pixels each.
    cv::Mat design(side, side, CV_8UC1, cv::Scalar(255));
    cv::Mat scaled;
    cv::resize(detector.MarkerBits(model.ids[k]) * 255,
               scaled,
               {bits * ppb, bits * ppb},
               0,
               0,
               cv::INTER_NEAREST);
    scaled.copyTo(design(cv::Rect(margin_px, margin_px, bits * ppb, bits * ppb)));
    // The Gaussian pyramid's blur: down one level and back up.
    cv::Mat down, blurred;
    cv::pyrDown(design, down);
    cv::pyrUp(down, blurred, design.size());
    Band band;
    const double marker_px = bits * ppb;
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const double value = blurred.at<uchar>(y, x);
        if (value < options_.band_low || value > options_.band_high) continue;
        const double s = (x + 0.5 - margin_px) / marker_px;
        const double t = (y + 0.5 - margin_px) / marker_px;
        band.points.push_back(OnMarker(model.corners[k], s, t));
        band.values.push_back(value);
      }
    }
    const double m = margin_px / marker_px;
    band.outline = {OnMarker(model.corners[k], -m, -m),
                    OnMarker(model.corners[k], 1 + m, -m),
                    OnMarker(model.corners[k], 1 + m, 1 + m),
                    OnMarker(model.corners[k], -m, 1 + m)};
    bands_.push_back(std::move(band));
  }
}

Rigid3d DensePoseRefiner::Refine(const cv::Mat& grey,
                                 const Camera& camera,
                                 const std::vector<int>& markers,
                                 const Rigid3d& start) const {
  CV_Assert(grey.type() == CV_8UC1 && grey.isContinuous());
  const ImageGrid grid(grey.ptr<uchar>(), 0, grey.rows, 0, grey.cols);
  const ImageInterpolator image(grid);
  std::array<double, 6> pose = ToAngleAxisTranslation(start);
  ceres::Problem problem;
  int used = 0;
  for (const int k : markers) {
    const Band& band = bands_[k];
    // The patch: the box round the projected outline, inside the image.
    std::vector<cv::Point> outline;
    for (const Eigen::Vector3d& x : band.outline) {
      const Eigen::Vector3d in_cam = start * x;
      if (in_cam.z() <= 0) break;
      const Eigen::Vector2d p = camera.Project(in_cam);
      outline.emplace_back(static_cast<int>(std::lround(p.x())),
                           static_cast<int>(std::lround(p.y())));
    }
    if (outline.size() < 4) continue;
    const cv::Rect box = cv::boundingRect(outline);
    if ((box & cv::Rect(0, 0, grey.cols, grey.rows)) != box || box.area() < 16) continue;
    // Stretch the patch to 0..255 by its darkest and brightest pixels.
    double low = 0, high = 0;
    cv::minMaxLoc(grey(box), &low, &high);
    if (high - low < 10) continue;
    const double gain = 255 / (high - low);
    for (size_t i = 0; i < band.points.size(); ++i) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<BandResidual, 1, 6>(new BandResidual(
              image, camera.params(), band.points[i], band.values[i], gain, -gain * low)),
          new ceres::HuberLoss(40),
          pose.data());
    }
    ++used;
  }
  if (used == 0) return start;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = options_.max_iterations;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return FromAngleAxisTranslation(pose);
}

}  // namespace stereotrack
