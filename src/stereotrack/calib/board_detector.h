#pragma once

// Finds a board's corners in an image, to subpixel precision.

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "stereotrack/calib/board.h"

namespace stereotrack {

class CharucoBoard;

struct BoardDetectorOptions {
  /// cornerSubPix winSize for chessboards, as OpenCV's samples pass it: the half side, so the
  /// search window is (2N+1) x (2N+1) pixels. OpenCV's samples use 11, its calibration test 5.
  int subpix_window = 11;
  /// Chessboards: first OpenCV's quick test for a board (CALIB_CB_FAST_CHECK), so that a frame
  /// without one costs milliseconds instead of most of a second (for video).
  bool fast_check = false;

  // Throws Error unless subpix_window >= 1.
  void Check() const;
};

struct BoardObservation {
  /// True if enough corners were found to use the view (a whole chessboard; >= 6 ChArUco corners).
  bool found = false;
  /// Corner ids (indices into BoardSpec::CornerPositions()) and their pixels.
  std::vector<int> ids;
  std::vector<cv::Point2f> pixels;
};

class BoardDetector {
 public:
  BoardDetector(const BoardSpec& spec, const BoardDetectorOptions& options = {});
  ~BoardDetector();

  // Detects the board in an image (grey or BGR).
  BoardObservation Detect(const cv::Mat& image) const;
  const BoardSpec& spec() const { return spec_; }
  // BoardSpec::CornerPositions(), computed once.
  const std::vector<cv::Point3f>& CornerPositions() const { return corners_; }
  // Fewest corners a ChArUco view must show to be used.
  static constexpr int kMinCharucoCorners = 6;

 private:
  BoardSpec spec_;
  BoardDetectorOptions options_;
  std::vector<cv::Point3f> corners_;
  std::unique_ptr<CharucoBoard> charuco_;
};

// The cornerSubPix half window (BoardDetectorOptions::subpix_window) that keeps each corner's
// search within its own squares: half the smallest spacing of neighbouring corners in
// `observation` (a board seen at a grazing angle, lying on the ground 3 m away, has corners 7 px
// apart across its rows, where the default 11 pulls them a square's height off), at least 1 and
// at most `largest`.
int SubpixWindowFor(const BoardObservation& observation,
                    const BoardSpec& board,
                    int largest = BoardDetectorOptions().subpix_window);

// The inner-corner count of a chessboard that `image` shows wholly, for the user whose count
// `given` finds none: the counts within two of it in each direction (the usual slips: squares
// counted instead of inner corners, a row too many), the largest first (the detector also finds
// a smaller count within a board); nullopt if none is found. About a second (images are
// searched at most 640 pixels wide).
std::optional<cv::Size> FindChessboardSizeNear(const cv::Mat& image, cv::Size given);

}  // namespace stereotrack
