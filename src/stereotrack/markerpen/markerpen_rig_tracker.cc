#include "stereotrack/markerpen/markerpen_rig_tracker.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <set>

#include "stereotrack/estimate/multi_view_pose.h"
#include "stereotrack/markerpen/marker_pose.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

// The correspondences of every camera as the pose refinement takes them.
std::vector<PoseView> PoseViews(const std::vector<Camera>& cameras,
                                const std::vector<Rigid3d>& view_from_reference,
                                const std::vector<MarkerCorrespondences>& seen) {
  std::vector<PoseView> views;
  for (size_t v = 0; v < cameras.size(); ++v) {
    PoseView view{cameras[v], view_from_reference[v], {}, {}};
    for (size_t i = 0; i < seen[v].object.size(); ++i) {
      view.object.emplace_back(seen[v].object[i].x, seen[v].object[i].y, seen[v].object[i].z);
      view.image.emplace_back(seen[v].image[i].x, seen[v].image[i].y);
    }
    views.push_back(std::move(view));
  }
  return views;
}

// The points of `views` whose residual is at most `limit` px.
std::vector<PoseView> Inliers(const std::vector<PoseView>& views,
                              const std::vector<std::vector<double>>& residuals,
                              double limit) {
  std::vector<PoseView> kept;
  for (size_t v = 0; v < views.size(); ++v) {
    PoseView view{views[v].camera, views[v].view_from_reference, {}, {}};
    for (size_t i = 0; i < views[v].object.size(); ++i) {
      if (residuals[v][i] > limit) continue;
      view.object.push_back(views[v].object[i]);
      view.image.push_back(views[v].image[i]);
    }
    kept.push_back(std::move(view));
  }
  return kept;
}

size_t CountPoints(const std::vector<PoseView>& views) {
  size_t n = 0;
  for (const PoseView& view : views) n += view.object.size();
  return n;
}

}  // namespace

namespace {

// A corner's previous sighting further back than this gives no motion (s).
constexpr double kMaxMotionGapS = 0.2;

}  // namespace

MarkerPenRigTracker::MarkerPenRigTracker(std::vector<Camera> cameras,
                                         std::vector<Rigid3d> view_from_reference,
                                         const MarkerPenModel& model,
                                         const MarkerPenOptions& options)
    : cameras_(std::move(cameras)),
      view_from_reference_(std::move(view_from_reference)),
      model_(model),
      options_(options),
      detector_(model.dictionary, true) {
  model_.Check("marker pen model");
  options_.Check();
  THROW_CHECK(!cameras_.empty() && cameras_.size() == view_from_reference_.size(),
              "marker pen: expected one pose per camera, got {} cameras and {} poses",
              cameras_.size(),
              view_from_reference_.size());
}

MarkerPenResult MarkerPenRigTracker::Process(const std::vector<Frame>& frames) {
  THROW_CHECK(frames.size() == cameras_.size(),
              "marker pen: expected a frame from each of {} cameras, got {}",
              cameras_.size(),
              frames.size());
  MarkerPenResult result;
  result.frame = frames[0].index;
  result.time_s = frames[0].time_s;
  std::vector<MarkerCorrespondences> seen(cameras_.size());
  bool moved_all = true;
  std::set<int> markers;
  for (size_t v = 0; v < cameras_.size(); ++v) {
    CheckFrameSize(frames[v], cameras_[v]);
    bool whole = false;
    const MarkerCorrespondences raw = See(static_cast<int>(v), frames[v].image, &whole);
    bool at_time = false;
    seen[v] = AtTime(static_cast<int>(v), raw, frames[v].time_s, frames[0].time_s, &at_time);
    moved_all &= at_time;
    Remember(static_cast<int>(v), raw, frames[v].time_s);
    result.acquired |= whole;
    markers.insert(seen[v].markers.begin(), seen[v].markers.end());
  }
  result.markers = static_cast<int>(markers.size());
  if (seen.size() >= 2) {
    for (size_t a = 0; a < seen[0].markers.size(); ++a) {
      for (size_t b = 0; b < seen[1].markers.size(); ++b) {
        if (seen[0].markers[a] != seen[1].markers[b]) continue;
        for (int c = 0; c < 4; ++c) {
          const cv::Point2d& p = seen[0].image[4 * a + c];
          const cv::Point2d& q = seen[1].image[4 * b + c];
          result.corner_matches.emplace_back(Eigen::Vector2d(p.x, p.y), Eigen::Vector2d(q.x, q.y));
        }
      }
    }
  }
  if (markers.empty()) {
    previous_.reset();
    result.message = "no marker of the pen's dictionary and ids in view";
    return result;
  }
  const std::vector<PoseView> views = PoseViews(cameras_, view_from_reference_, seen);
  // Start: the previous pose, or the best single-marker pose of any camera.
  Rigid3d start;
  double best = INFINITY;
  if (previous_) best = MultiViewRms(views, *previous_), start = *previous_;
  for (size_t v = 0; v < cameras_.size(); ++v) {
    const Rigid3d reference_from_view = view_from_reference_[v].Inverse();
    for (size_t k = 0; k < seen[v].markers.size(); ++k) {
      for (const Rigid3d& pose : MarkerPoses(seen[v], static_cast<int>(k), cameras_[v])) {
        const Rigid3d candidate = reference_from_view * pose;
        const double rms = MultiViewRms(views, candidate);
        if (rms < best) best = rms, start = candidate;
      }
    }
  }
  MultiViewPose pose = RefineMultiViewPose(views, start);
  std::vector<double> residuals;
  for (const auto& view : pose.residuals)
    residuals.insert(residuals.end(), view.begin(), view.end());
  const double limit =
      std::max(options_.outlier_factor * Median(residuals), options_.min_outlier_px);
  const std::vector<PoseView> kept = Inliers(views, pose.residuals, limit);
  const size_t used = CountPoints(kept);
  if (used < residuals.size() && used >= 4)
    pose = RefineMultiViewPose(kept, pose.reference_from_object);
  result.found = true;
  result.cam_from_pen = pose.reference_from_object;
  result.tip_mm = pose.reference_from_object * model_.tip_mm;
  result.corners_used = static_cast<int>(used >= 4 ? used : residuals.size());
  result.rms_px = pose.rms_px;
  result.tip_sigma_mm = PointSigma(pose, model_.tip_mm);
  previous_ = pose.reference_from_object;
  // A rolling-shutter image whose corners could not be moved to the frame's time (the first
  // frame of a track: no motion yet) puts the pen millimetres off (3 mm at 0.6 m with a 30 ms
  // readout): it starts the track and is not reported.
  if (!moved_all) {
    result.found = false;
    result.message =
        "pen seen but not reported: the rolling shutter's rows are moved to the frame's time "
        "from the second frame on";
  }
  return result;
}

double MarkerPenRigTracker::RowTime(int view, double stamp_s, double row) const {
  return stamp_s + row / cameras_[view].height() * options_.readout_s;
}

void MarkerPenRigTracker::Remember(int view, const MarkerCorrespondences& seen, double stamp_s) {
  if (options_.readout_s <= 0) return;
  for (size_t i = 0; i < seen.image.size(); ++i) {
    const Corner corner{view, seen.markers[i / 4], static_cast<int>(i % 4)};
    sighting_[corner] = {RowTime(view, stamp_s, seen.image[i].y), seen.image[i]};
  }
}

MarkerCorrespondences MarkerPenRigTracker::AtTime(int view,
                                                  const MarkerCorrespondences& seen,
                                                  double stamp_s,
                                                  double time_s,
                                                  bool* at_time) const {
  *at_time = options_.readout_s <= 0;
  if (options_.readout_s <= 0) return seen;
  MarkerCorrespondences moved;
  for (size_t k = 0; k < seen.markers.size(); ++k) {
    bool all = true;
    std::array<cv::Point2d, 4> corners;
    for (int c = 0; c < 4 && all; ++c) {
      const size_t i = 4 * k + c;
      const auto before = sighting_.find({view, seen.markers[k], c});
      const double seen_s = RowTime(view, stamp_s, seen.image[i].y);
      const double dt = before == sighting_.end() ? 0 : seen_s - before->second.first;
      all = dt > 0 && dt <= kMaxMotionGapS;
      if (all) {
        const cv::Point2d velocity = (seen.image[i] - before->second.second) / dt;
        corners[c] = seen.image[i] - velocity * (seen_s - time_s);
      }
    }
    if (!all) continue;
    moved.markers.push_back(seen.markers[k]);
    for (int c = 0; c < 4; ++c) {
      moved.object.push_back(seen.object[4 * k + c]);
      moved.image.push_back(corners[c]);
    }
  }
  // Markers new to the view have no motion yet: left out while two others have theirs (mixed
  // with moved ones, their corners pulled poses a degree off); with fewer, nothing is moved.
  if (moved.markers.size() < 2) return seen;
  *at_time = true;
  return moved;
}

MarkerCorrespondences MarkerPenRigTracker::See(int view, const cv::Mat& image, bool* whole) {
  const Camera& camera = cameras_[view];
  const cv::Rect frame(0, 0, image.cols, image.rows);
  cv::Mat grey = image;
  if (image.channels() == 3) {
    if (grey_.size() <= static_cast<size_t>(view)) grey_.resize(view + 1);
    grey_[view].create(image.size(), CV_8UC1);
    grey = grey_[view];
  }
  auto detect = [&](const cv::Rect& window, int threshold_window_px) {
    if (image.channels() == 3) {
      // The border lines are sampled a little beyond the markers, still inside the window's
      // margin; a few pixels more keep every sample on converted pixels.
      const int pad = 8;
      const cv::Rect region =
          cv::Rect(
              window.x - pad, window.y - pad, window.width + 2 * pad, window.height + 2 * pad) &
          frame;
      cv::Mat target = grey(region);
      cv::cvtColor(image(region), target, cv::COLOR_BGR2GRAY);
    }
    return Correspond(DetectMarkers(detector_,
                                    grey,
                                    window,
                                    camera,
                                    options_.edge_refinement,
                                    threshold_window_px,
                                    options_.step_edges),
                      model_);
  };
  MarkerCorrespondences c;
  if (previous_) {
    c = detect(Window(view, *previous_),
               options_.one_threshold_while_tracking ? ThresholdWindow(view, *previous_) : 0);
  }
  // The whole frame where the window shows fewer than two markers (the pen lost, or moved
  // further than the window's margin): one marker alone gives a weak pose.
  if (c.markers.size() < 2) {
    *whole = true;
    for (const int size : {options_.acquisition_threshold_px, 0}) {
      MarkerCorrespondences all = detect(frame, size);
      if (all.markers.size() > c.markers.size()) c = std::move(all);
      if (c.markers.size() >= 2 || size == 0) break;
    }
  }
  return c;
}

cv::Rect MarkerPenRigTracker::Window(int view, const Rigid3d& reference_from_pen) const {
  const Camera& camera = cameras_[view];
  const Rigid3d cam_from_pen = view_from_reference_[view] * reference_from_pen;
  const cv::Rect frame(0, 0, camera.width(), camera.height());
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto& marker : model_.corners) {
    for (const Eigen::Vector3d& x : marker) {
      const Eigen::Vector3d in_cam = cam_from_pen * x;
      if (in_cam.z() <= 0) continue;
      const Eigen::Vector2d p = camera.Project(in_cam);
      x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
      x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
    }
  }
  if (!(x1 > x0 && y1 > y0)) return frame;
  const double mx = options_.window_margin * (x1 - x0), my = options_.window_margin * (y1 - y0);
  const cv::Rect grown(cv::Point(static_cast<int>(x0 - mx), static_cast<int>(y0 - my)),
                       cv::Point(static_cast<int>(x1 + mx) + 1, static_cast<int>(y1 + my) + 1));
  const cv::Rect clipped = grown & frame;
  return clipped.area() > 0 ? clipped : frame;
}

int MarkerPenRigTracker::ThresholdWindow(int view, const Rigid3d& reference_from_pen) const {
  const Camera& camera = cameras_[view];
  const Rigid3d cam_from_pen = view_from_reference_[view] * reference_from_pen;
  double sides_px = 0;
  int sides = 0;
  for (const auto& marker : model_.corners) {
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d a = cam_from_pen * marker[k], b = cam_from_pen * marker[(k + 1) % 4];
      if (a.z() <= 0 || b.z() <= 0) continue;
      sides_px += (camera.Project(a) - camera.Project(b)).norm();
      ++sides;
    }
  }
  if (sides == 0) return 0;
  // The mean over every marker, those turned away or edge-on included, runs short of the sides
  // of the markers that are found. Measured on free motion at 0.35-1 m: the same tip and
  // rotation errors and no extra acquisitions as with OpenCV's three sizes.
  const double cell_px = sides_px / sides / (detector_.marker_bits() + 2);
  const int window = 2 * static_cast<int>(std::lround((1.5 * cell_px - 1) / 2)) + 1;
  return std::clamp(window, 5, 23);
}

}  // namespace stereotrack
