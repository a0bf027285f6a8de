#pragma once

// One camera's rolling-shutter readout from a board waved in front of it (`calibrate-time
// --pipeline board --rolling`). A rolling shutter exposes each row at its own time, so a moving
// board's image is not the image of a board at one instant: sheared when it moves sideways,
// stretched when it moves up or down, bent when it turns. For a trial readout, each corner is
// moved along its own image track (calib/track_interpolation.h, through the views before and
// after) to where it was at the middle row's time; with the right readout the moved corners are
// an image of the board (flat or not: the corners of a marker pen too) of known geometry at one
// instant, and the board's pose fits them
// to the noise (solvePnP with the camera's intrinsics). The readout with the smallest fit
// residual is the estimate, its uncertainty from the residual's curvature (Gauss-Newton). The
// approach is that of Oth et al. 2013 (rolling-shutter calibration from a known target) with
// the pose trajectory replaced by each corner's own image track. Needs a camera calibrated
// beforehand and corners seen in consecutive frames.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "stereotrack/calib/board_time_tracks.h"
#include "stereotrack/core/camera.h"

namespace stereotrack {

struct ReadoutCalibrationOptions {
  /// Readouts searched: 0 .. max_readout_s (s).
  double max_readout_s = 0.04;
  /// Views further apart than this in time do not interpolate each other (s).
  double max_gap_s = 0.1;
  /// Fewest views with a view before and after them that determine the readout, and fewest
  /// corners a view must share with a view before and after it to be used (a pose from
  /// solvePnP: at least 4 of a flat board, 6 otherwise).
  int min_views = 10;
  int min_corners = 6;

  void Check() const;
};

struct ReadoutCalibrationResult {
  bool success = false;
  /// Why not, when not.
  std::string message;
  double readout_s = 0;
  double sigma_s = 0;
  /// The board fit's RMS (px) over the views used, as a global shutter and with the readout.
  double rms_global_px = 0;
  double rms_px = 0;
  int views = 0;
};

// `views` are one camera's views of the board (corner ids into `corners`, the board's corner
// positions, mm), in time order; `image_height` is the height of the images they come from.
ReadoutCalibrationResult CalibrateReadout(const Camera& camera,
                                          const std::vector<cv::Point3f>& corners,
                                          const std::vector<StampedBoardView>& views,
                                          const ReadoutCalibrationOptions& options = {});

}  // namespace stereotrack
