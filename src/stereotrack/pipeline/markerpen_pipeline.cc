#include "stereotrack/pipeline/markerpen_pipeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "stereotrack/pipeline/marker_pose.h"
#include "stereotrack/pipeline/markerpen_baseline.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

class MarkerPenTracker final : public MarkerPenPipeline {
 public:
  MarkerPenTracker(const Camera& camera,
                   const MarkerPenModel& model,
                   const MarkerPenOptions& options)
      : camera_(camera), model_(model), options_(options), detector_(model.dictionary, true) {
    model_.Check("marker pen model");
    options_.Check();
  }

  MarkerPenResult Process(const Frame& frame) override {
    CheckFrameSize(frame, camera_);
    MarkerPenResult result;
    result.frame = frame.index;
    result.time_s = frame.time_s;
    cv::Mat grey = frame.image;
    if (grey.channels() == 3) cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
    MarkerCorrespondences c;
    if (previous_) {
      const cv::Rect window = Window(*previous_);
      c = Correspond(Detect(grey, window), model_);
    }
    // The whole frame where the window shows fewer than two markers (the pen lost, or moved
    // further than the window's margin): one marker alone gives a weak pose.
    if (c.markers.size() < 2) {
      result.acquired = true;
      MarkerCorrespondences whole =
          Correspond(Detect(grey, cv::Rect(0, 0, grey.cols, grey.rows)), model_);
      if (whole.markers.size() > c.markers.size()) c = std::move(whole);
    }
    result.markers = static_cast<int>(c.markers.size());
    if (c.markers.empty()) {
      previous_.reset();
      result.message = "no marker of the pen's dictionary and ids in view";
      return result;
    }
    // Start: the previous pose, or the best single-marker pose.
    Rigid3d start;
    double best = INFINITY;
    if (previous_) best = ReprojectionRms(c, camera_, *previous_), start = *previous_;
    for (size_t k = 0; k < c.markers.size(); ++k) {
      for (const Rigid3d& pose : MarkerPoses(c, static_cast<int>(k), camera_)) {
        const double rms = ReprojectionRms(c, camera_, pose);
        if (rms < best) best = rms, start = pose;
      }
    }
    std::vector<double> residuals;
    Rigid3d pose = RefinePose(c, camera_, start, &residuals);
    const double limit =
        std::max(options_.outlier_factor * Median(residuals), options_.min_outlier_px);
    const MarkerCorrespondences kept = Inliers(c, residuals, limit);
    if (kept.object.size() < c.object.size() && kept.object.size() >= 4) {
      pose = RefinePose(kept, camera_, pose);
    }
    const MarkerCorrespondences& used = kept.object.size() >= 4 ? kept : c;
    result.found = true;
    result.cam_from_pen = pose;
    result.tip_mm = pose * model_.tip_mm;
    result.corners_used = static_cast<int>(used.object.size());
    result.rms_px = ReprojectionRms(used, camera_, pose);
    result.tip_sigma_mm = PointSigma(used, camera_, pose, model_.tip_mm);
    previous_ = pose;
    return result;
  }

  void Reset() override { previous_.reset(); }

 private:
  MarkerDetections Detect(const cv::Mat& grey, const cv::Rect& window) const {
    return DetectMarkers(detector_, grey, window, camera_, options_.edge_refinement);
  }

  // The image box of every model corner under `pose`, grown by the margin, clipped.
  cv::Rect Window(const Rigid3d& pose) const {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const auto& marker : model_.corners) {
      for (const Eigen::Vector3d& x : marker) {
        const Eigen::Vector3d in_cam = pose * x;
        if (in_cam.z() <= 0) continue;
        const Eigen::Vector2d p = camera_.Project(in_cam);
        x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
        x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
      }
    }
    if (!(x1 > x0 && y1 > y0)) return cv::Rect(0, 0, camera_.width(), camera_.height());
    const double mx = options_.window_margin * (x1 - x0), my = options_.window_margin * (y1 - y0);
    const cv::Rect grown(cv::Point(static_cast<int>(x0 - mx), static_cast<int>(y0 - my)),
                         cv::Point(static_cast<int>(x1 + mx) + 1, static_cast<int>(y1 + my) + 1));
    const cv::Rect clipped = grown & cv::Rect(0, 0, camera_.width(), camera_.height());
    return clipped.area() > 0 ? clipped : cv::Rect(0, 0, camera_.width(), camera_.height());
  }

  Camera camera_;
  MarkerPenModel model_;
  MarkerPenOptions options_;
  ArucoDetector detector_;
  std::optional<Rigid3d> previous_;
};

}  // namespace

void MarkerPenOptions::Check() const {
  THROW_CHECK(outlier_factor > 0 && min_outlier_px > 0 && window_margin >= 0,
              "marker pen: expected outlier_factor > 0, min_outlier_px > 0, window_margin >= 0");
}

void CheckFrameSize(const Frame& frame, const Camera& camera) {
  THROW_CHECK(frame.image.size() == camera.size(),
              "frame {} ({}): {}x{}, but the camera file is for {}x{}",
              frame.index,
              frame.name,
              frame.image.cols,
              frame.image.rows,
              camera.width(),
              camera.height());
}

std::unique_ptr<MarkerPenPipeline> CreateMarkerPenPipeline(const std::string& method,
                                                           const Camera& camera,
                                                           const MarkerPenModel& model,
                                                           const MarkerPenOptions& options) {
  if (method == "default") return std::make_unique<MarkerPenTracker>(camera, model, options);
  if (method == "baseline") return std::make_unique<MarkerPenBaseline>(camera, model);
  throw Error(fmt::format("markerpen: unknown method '{}' (expected default or baseline)", method));
}

}  // namespace stereotrack
