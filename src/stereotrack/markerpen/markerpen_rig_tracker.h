#pragma once

// The default marker-pen method (markerpen_pipeline.h) over one or more calibrated cameras (a
// rig, `markerpen track --rig`): each camera finds the markers in a window around the pen as
// the previous frame saw it (its whole frame where that shows fewer than two), and one pose in
// the first camera's frame fits the corners every camera saw (estimate/multi_view_pose.h). The
// first pose of a track is the best planar pose of a single marker in any camera, judged by
// the reprojection of all corners in all cameras.

#include <optional>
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
  void Reset() { previous_.reset(); }

 private:
  // The markers camera `view` shows in `grey`, around the previous pose where there is one;
  // *whole set where the whole frame was searched.
  MarkerCorrespondences See(int view, const cv::Mat& grey, bool* whole) const;
  // The image box of every model corner in camera `view` under reference_from_pen, grown by
  // the window margin and clipped (the whole frame where the pen is not in front of it).
  cv::Rect Window(int view, const Rigid3d& reference_from_pen) const;

  std::vector<Camera> cameras_;
  std::vector<Rigid3d> view_from_reference_;
  MarkerPenModel model_;
  MarkerPenOptions options_;
  ArucoDetector detector_;
  std::optional<Rigid3d> previous_;
};

}  // namespace stereotrack
