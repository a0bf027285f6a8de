#pragma once

// The `calibration` scene: a printed board at varied poses that cover the image, seen by a
// stereo rig (or its left camera alone), in front of a textured wall. Every pose keeps the
// whole pattern inside every image, so each frame is a usable view. Waved (`wave_s` > 0), the
// board moves on from one pose to the next every `wave_s` seconds, as a hand waves it in front
// of the rig for temporal calibration: it eases out of each pose and into the next (smoothstep
// in time, the rotation along the shortest arc), so it pauses at each and moves fastest between;
// between poses part of it may leave an image.

#include <cstdint>
#include <string>
#include <vector>

#include "stereotrack/calib/board.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/sim/scene.h"

namespace stereotrack::sim {

struct CalibrationSceneOptions {
  /// The board string (calib/board.h).
  std::string board = "chessboard:9x6:25";
  /// Number of views (the poses the waved board passes through).
  int frames = 20;
  /// The waved board's time from one pose to the next (s); 0: still, one pose a frame.
  double wave_s = 0;
  /// Left camera only.
  bool mono = false;
  /// Seed of the poses.
  uint64_t seed = 1;
  /// Range of distances of the board centre from the left camera (mm).
  double min_distance_mm = 250;
  double max_distance_mm = 600;
  /// Largest tilt of the board out of the image plane (degrees).
  double max_tilt_deg = 40;
  /// Pattern corners stay at least this far inside each image (px).
  double image_margin_px = 12;
  /// White paper around the pattern (mm).
  double paper_margin_mm = 15;
  /// Objects of random shape and colour (half of them black or white) between board and wall.
  int clutter = 0;

  void Check() const;
};

class CalibrationScene {
 public:
  // Chooses the poses; throws Error if the board cannot be placed in view (too big or too
  // small for the distances given).
  CalibrationScene(const StereoRig& rig, const CalibrationSceneOptions& options);

  const BoardSpec& board() const { return board_; }
  int NumFrames() const { return static_cast<int>(rig_from_board_.size()); }
  // The board pose of a frame (rig = left camera frame).
  const Rigid3d& RigFromBoard(int frame) const { return rig_from_board_[frame]; }
  // The waved board's pose at time t (s; the last pose after the last); needs wave_s > 0.
  Rigid3d RigFromBoardAt(double time_s) const;
  // The scene of a frame (world = rig frame).
  Scene SceneOf(int frame) const { return SceneWith(RigFromBoard(frame)); }
  // The waved board's scene at time t (s).
  Scene SceneAt(double time_s) const { return SceneWith(RigFromBoardAt(time_s)); }

 private:
  Scene SceneWith(const Rigid3d& rig_from_board) const;

  StereoRig rig_;
  CalibrationSceneOptions options_;
  BoardSpec board_;
  Texture board_texture_;
  Texture wall_texture_;
  std::vector<Rigid3d> rig_from_board_;
};

}  // namespace stereotrack::sim
