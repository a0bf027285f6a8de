#pragma once

// What `stereotrack calibrate-time --pipeline board` measures: a board waved in front of the
// rig, found in each camera's images on their own (no stereo matching, which an unknown offset
// breaks), each corner a track of one physical point over time in each camera, stamped with
// that camera's timestamps (calib/temporal_calibration.h), and each camera's views of the whole
// board (calib/readout_calibration.h).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "stereotrack/calib/board_detector.h"
#include "stereotrack/calib/temporal_calibration.h"
#include "stereotrack/core/frame.h"

namespace stereotrack {

// One camera's view of the board in one frame: its stamp, corner ids and raw pixels.
struct StampedBoardView {
  /// The frame's name (its file, as the source names it).
  std::string name;
  double stamp_s = 0;
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> pixels;
};

// One track per corner id of `views` (an empty one for a corner never seen), for CalibrateTime.
std::vector<ImageTrack> CornerTracks(const std::vector<StampedBoardView>& views,
                                     size_t num_corners);

class BoardTimeTracks {
 public:
  // The detector checks quickly for a chessboard first (BoardDetectorOptions::fast_check).
  explicit BoardTimeTracks(const BoardSpec& board, BoardDetectorOptions options = {});

  // Finds the board in each image of the frame (either may be empty: an unpaired frame).
  void Add(const StereoFrame& frame);

  const BoardDetector& detector() const { return detector_; }
  // Every view in which `side` found the board, in the order added.
  const std::vector<StampedBoardView>& Views(RigSide side) const {
    return side == RigSide::kLeft ? left_ : right_;
  }
  std::vector<ImageTrack> Tracks(RigSide side) const {
    return CornerTracks(Views(side), detector_.CornerPositions().size());
  }
  int frames() const { return frames_; }

 private:
  BoardDetector detector_;
  std::vector<StampedBoardView> left_;
  std::vector<StampedBoardView> right_;
  int frames_ = 0;
};

}  // namespace stereotrack
