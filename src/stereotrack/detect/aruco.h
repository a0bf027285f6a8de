#pragma once

// The one place that calls OpenCV's ArUco module. OpenCV here is 4.6, whose ArUco API is the
// pre-4.7 one from contrib (cv::aruco::detectMarkers, DetectorParameters::create(),
// CharucoBoard::create); an upgrade touches this file only (STYLE.md).

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace stereotrack {

// The id of a predefined dictionary by its OpenCV name ("DICT_6X6_250"); throws Error listing
// the valid names otherwise.
int ArucoDictionaryId(const std::string& name);

struct MarkerDetections {
  std::vector<int> ids;
  /// Per marker its 4 corners: top-left, top-right, bottom-right, bottom-left of the marker.
  std::vector<std::array<cv::Point2f, 4>> corners;
};

class ArucoDetector {
 public:
  // OpenCV's default detector parameters, as its tests use them; with refine_corners, each
  // corner is refined to subpixel (CORNER_REFINE_SUBPIX), otherwise corners are where the
  // contour's polygon puts them, to about half a pixel.
  explicit ArucoDetector(const std::string& dictionary_name, bool refine_corners = false);
  ~ArucoDetector();

  // With `threshold_window_px` 0, OpenCV's adaptive threshold at its three window sizes (3, 13
  // and 23 px), each followed by a contour search; an odd size from 3 instead runs that one
  // alone (a third of the work, for a caller who knows the markers' size in the image).
  MarkerDetections Detect(const cv::Mat& gray, int threshold_window_px = 0) const;
  // The marker's bit matrix including its one-bit black border ((n + 2) x (n + 2), 1 = white).
  cv::Mat MarkerBits(int id) const;
  int marker_bits() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A ChArUco board (OpenCV's layout: markers in the white squares, ids row-major).
class CharucoBoard {
 public:
  CharucoBoard(int squares_x,
               int squares_y,
               double square_length,
               double marker_length,
               const std::string& dictionary_name);
  ~CharucoBoard();

  // The inner chessboard corners in board coordinates, indexed by ChArUco corner id.
  const std::vector<cv::Point3f>& CornerPositions() const;
  // Per marker: its id and its 4 corners in board coordinates (z = 0).
  const std::vector<int>& MarkerIds() const;
  const std::vector<std::vector<cv::Point3f>>& MarkerCorners() const;
  const ArucoDetector& detector() const;

  // Detects markers and interpolates the ChArUco corners with the board's homography;
  // returns the corner ids into CornerPositions() and their image positions.
  void DetectCorners(const cv::Mat& gray,
                     std::vector<int>* ids,
                     std::vector<cv::Point2f>* corners) const;
  // OpenCV's own drawing of the board (cv::aruco::CharucoBoard::draw), for cross-checks.
  cv::Mat DrawWithOpenCv(cv::Size size, int margin_px) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stereotrack
