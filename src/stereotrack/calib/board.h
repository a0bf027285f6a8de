#pragma once

// Calibration boards described by a string, as users type them:
//   chessboard:COLSxROWS:SQUARE_MM                 inner corners, e.g. chessboard:9x6:25
//   charuco:SX xSY:SQUARE_MM:MARKER_MM:DICTIONARY  squares, e.g. charuco:5x7:40:20:DICT_6X6_250

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace stereotrack {

struct BoardSpec {
  enum class Type { kChessboard, kCharuco };
  Type type = Type::kChessboard;
  /// As written: inner corners for a chessboard, squares for a ChArUco board.
  int cols = 9;
  int rows = 6;
  /// Side of one square (mm).
  double square_mm = 25.0;
  /// Side of one ArUco marker (mm), ChArUco only.
  double marker_mm = 0.0;
  /// OpenCV dictionary name, ChArUco only.
  std::string dictionary;

  // Inner-corner grid (cols x rows) and the grid of squares.
  cv::Size InnerCorners() const;
  cv::Size Squares() const;
  // Size of the pattern, without margin (mm).
  cv::Size2d SizeMm() const;
  // Where the board frame's origin (corner id 0's frame, see CornerPositions) sits on the
  // pattern, measured from the pattern's top-left (mm): one square in for a chessboard (its
  // first inner corner), the top-left itself for ChArUco (OpenCV's convention).
  cv::Point2d OriginInPatternMm() const;
  // Board-frame positions (mm, z = 0) of every corner a detection can report, by corner id.
  std::vector<cv::Point3f> CornerPositions() const;
  // The string this spec parses from.
  std::string ToString() const;
};

// Parses a board string; throws Error saying what is wrong and what was expected.
BoardSpec ParseBoardSpec(const std::string& text);

}  // namespace stereotrack
