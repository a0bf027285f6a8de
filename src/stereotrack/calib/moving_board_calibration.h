#pragma once

// Stereo calibration from a video of a board waved in front of two cameras that do not expose
// together (`stereotrack calibrate --left --right --time`): the intrinsics, the pose between the
// cameras, the right camera's time offset and, with `rolling`, each camera's readout, from one
// recording. A pair of frames from such cameras shows the board at two instants, and a rolling
// shutter's image shows it at as many instants as rows, so the pose from raw pairs is off by how
// far the board moved in between. The steps:
// 1. In each stretch of the video, the view where the board moves least (each camera on its own,
//    then the pairs): these calibrate each camera and give a first pose between them.
// 2. With that rig, each camera's readout (calib/readout_calibration.h) and the offset
//    (calib/temporal_calibration.h) from the corners' tracks over the whole video.
// 3. Every view used moved to one instant: each corner along its own track (the cubic through
//    the samples around it, calib/track_interpolation.h) to the left frame's middle row's time,
//    the right camera's tracks interpolated to that same instant; the cameras and the pose
//    calibrated again from these, and step 2 repeated with the result.

#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/calib/board_time_tracks.h"
#include "stereotrack/calib/stereo_calibration.h"
#include "stereotrack/calib/temporal_calibration.h"

namespace stereotrack {

struct MovingBoardCalibrationOptions {
  /// Model and rejection, as for photographs.
  StereoCalibrationOptions calibration;
  /// Also each camera's rolling-shutter readout, within [0, max_readout_s] (s).
  bool rolling = false;
  double max_readout_s = 0.04;
  /// Search the offset within +-max_offset_s (s).
  double max_offset_s = 0.04;
  /// Views per camera, and pairs, that calibrate (one per stretch of the video).
  int max_views = 30;
  /// Views further apart than this in time do not interpolate each other (s).
  double max_gap_s = 0.1;
  /// How many times steps 2 and 3 run (each on the rig the one before gave).
  int passes = 2;

  void Check() const;
};

struct MovingBoardCalibration {
  /// The calibration from the views moved to one instant; `stereo.rig` carries the timing.
  StereoCalibration stereo;
  /// The offset's estimate on that rig (its sigma, the epipolar RMS before and after).
  TemporalCalibrationResult time;
  double readout_left_sigma_s = 0;
  double readout_right_sigma_s = 0;
  /// The views that calibrated each camera, and the pairs, with their corners moved.
  std::vector<CalibrationView> left_views;
  std::vector<CalibrationView> right_views;
  std::vector<StereoCalibrationView> stereo_views;
  /// What moving the views changed against the first calibration from the raw stillest
  /// pairs: the rotation between the cameras (degrees) and the baseline vector (mm).
  double rotation_change_deg = 0;
  double translation_change_mm = 0;
};

// `left` and `right` are each camera's views of the board over the whole video, in time order,
// stamped by that camera (BoardTimeTracks::Views), with corner ids into `corners` (the board's
// corner positions, mm); `image_size` is the frames' size. Throws Error where the video cannot
// determine what is asked (too few views, a board held still, views without neighbours in
// time: photographs).
MovingBoardCalibration CalibrateMovingBoard(const std::vector<cv::Point3f>& corners,
                                            const std::vector<StampedBoardView>& left,
                                            const std::vector<StampedBoardView>& right,
                                            cv::Size image_size,
                                            const MovingBoardCalibrationOptions& options = {});

}  // namespace stereotrack
