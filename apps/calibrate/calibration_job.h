#pragma once

// The work of `stereotrack calibrate` (and of the demo): read the images, find the board,
// calibrate, write the rig/camera file and the coverage picture, and summarise as JSON.

#include <nlohmann/json.hpp>
#include <string>

#include "stereotrack/calib/board.h"
#include "stereotrack/calib/stereo_calibration.h"

namespace stereotrack::apps {

struct CalibrationJob {
  /// Mono: one source of images (folder, glob, list).
  std::string images;
  /// Stereo: the two sides, or `list` alone (OpenCV's stereo image list).
  std::string left;
  std::string right;
  std::string list;
  /// The board string (board.h).
  std::string board = "chessboard:9x6:25";
  /// cornerSubPix half window (OpenCV's samples: 11).
  int subpix_window = 11;
  /// Calibration model and rejection.
  StereoCalibrationOptions calibration;
  /// Rig or camera file to write (empty: none).
  std::string out;
  /// Board poses in the (left) camera as a trajectory CSV (empty: none).
  std::string poses;
  /// Coverage PNG to write (empty: beside `out` as <stem>_coverage.png, or none).
  std::string coverage;
  /// Stereo from a video of a moving board whose cameras need not expose together: the time
  /// offset too, and with `rolling` each camera's readout (calib/moving_board_calibration.h);
  /// `fps` for folders without timestamps.csv.
  bool time = false;
  bool rolling = false;
  double fps = 30;
  /// Views per camera, and pairs, that calibrate (OpenCV's solver takes time with the cube of
  /// their count): with `time` the stillest of each of that many stretches of the video, else
  /// that many spread evenly over the views found; 0 keeps all (not with `time`), -1 the
  /// default of the mode.
  int max_views = -1;

  bool IsStereo() const { return images.empty(); }
  int MaxViews() const { return max_views >= 0 ? max_views : time ? 30 : 60; }
  // Throws UsageError for a contradictory or incomplete set of sources.
  void Check() const;
};

// Runs the job; returns the JSON summary. Throws Error for bad input.
nlohmann::json RunCalibration(const CalibrationJob& job);

// A few lines for a person, from the summary.
std::string DescribeCalibration(const nlohmann::json& summary);

}  // namespace stereotrack::apps
