#pragma once

// The default marker-pen method (markerpen_pipeline.h) over one or more calibrated cameras (a
// rig, `markerpen track --rig`): each camera finds the markers in a window around the pen as
// the previous frame saw it (its whole frame where that shows fewer than two), and one pose in
// the first camera's frame fits the corners every camera saw (estimate/multi_view_pose.h). The
// first pose of a track is the best planar pose of a single marker in any camera, judged by
// the reprojection of all corners in all cameras.

#include <array>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/frame.h"
#include "stereotrack/core/rigid3.h"
#include "stereotrack/detect/aruco.h"
#include "stereotrack/markerpen/marker_pen_model.h"
#include "stereotrack/markerpen/marker_pose.h"
#include "stereotrack/markerpen/markerpen_pipeline.h"

namespace stereotrack {

class MarkerPenRigTracker {
 public:
  // cameras[0] is the reference; view_from_reference[i] maps it into camera i (the identity
  // first). Throws Error for a bad model or options, or lists of different lengths.
  MarkerPenRigTracker(std::vector<Camera> cameras,
                      std::vector<Rigid3d> view_from_reference,
                      const MarkerPenModel& model,
                      const MarkerPenOptions& options);

  // One frame per camera, in the cameras' order (each of its camera's size: another size
  // throws Error). The result's pose and tip are in the first camera's frame; `markers` counts
  // the model's markers seen by any camera.
  MarkerPenResult Process(const std::vector<Frame>& frames);
  void Reset() {
    previous_.reset();
    sighting_.clear();
  }

 private:
  // The markers camera `view` shows in `image` (grey or BGR), around the previous pose where
  // there is one; *whole set where the whole frame was searched. A BGR image is turned grey
  // only where it is searched (into grey_[view]): the whole frame's conversion took 16 % of the
  // tracking time.
  MarkerCorrespondences See(int view, const cv::Mat& image, bool* whole);
  // The image box of every model corner in camera `view` under reference_from_pen, grown by
  // the window margin and clipped (the whole frame where the pen is not in front of it).
  cv::Rect Window(int view, const Rigid3d& reference_from_pen) const;
  // The adaptive threshold's window for camera `view` under reference_from_pen: 1.5 of the
  // markers' cells as they project (their mean side over the bits and border), odd, 5-23 px.
  int ThresholdWindow(int view, const Rigid3d& reference_from_pen) const;

  std::vector<Camera> cameras_;
  std::vector<Rigid3d> view_from_reference_;
  MarkerPenModel model_;
  MarkerPenOptions options_;
  ArucoDetector detector_;
  // With a rolling shutter (options_.readout_s), the corners of `seen` (camera `view`, stamped
  // `stamp_s`) moved back to `time_s` along their own image motion since their last sighting
  // (a corner's image position is exact to a tenth of a pixel, so this motion is free of the
  // depth noise that a velocity of consecutive poses carries: fed back into the next pose, that
  // one swung between half and all of the true shift, frame to frame). Markers with a corner not
  // seen in the last 0.2 s are left out while two others remain; with fewer, nothing is moved.
  // *at_time says whether the corners now hold for `time_s` (moved, or no rolling shutter).
  MarkerCorrespondences AtTime(int view,
                               const MarkerCorrespondences& seen,
                               double stamp_s,
                               double time_s,
                               bool* at_time) const;
  // Keeps where and when camera `view` saw each corner of `seen` (raw, not moved).
  void Remember(int view, const MarkerCorrespondences& seen, double stamp_s);
  // When camera `view` exposed image row `row` of a frame stamped `stamp_s`.
  double RowTime(int view, double stamp_s, double row) const;

  std::optional<Rigid3d> previous_;
  /// Per camera: the grey frame, valid only where See converted it.
  std::vector<cv::Mat> grey_;
  /// Each corner's last sighting (its row's time, raw pixel), by camera, marker, corner.
  using Corner = std::tuple<int, int, int>;
  std::map<Corner, std::pair<double, cv::Point2d>> sighting_;
};

}  // namespace stereotrack
