#pragma once

// Printable boards at exact size: the black areas of a board as rectangles in mm, drawn into
// a PNG at a chosen DPI and into an SVG whose width/height are given in mm.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "stereotrack/calib/board.h"

namespace stereotrack {

struct BoardRenderOptions {
  /// Print resolution of the PNG (dots per inch).
  double dpi = 300.0;
  /// White margin around the pattern (mm); a quiet zone helps detection.
  double margin_mm = 10.0;

  // Throws Error unless dpi > 0 and margin_mm >= 0.
  void Check() const;
};

// The black areas of the pattern (squares and marker bits) in mm, with the pattern's top-left
// at (0, 0) and y down, the same frame as BoardSpec::CornerPositions() shifted by one square.
std::vector<cv::Rect2d> BoardBlackAreasMm(const BoardSpec& spec);

// 8-bit grey image of the board with its margin; pixel edges are rounded from mm, so each
// edge is within half a pixel of its true place. PNG metadata carries no DPI, so print at the
// DPI given here (the size in mm is width_px / dpi * 25.4).
cv::Mat RenderBoardImage(const BoardSpec& spec, const BoardRenderOptions& options = {});

// SVG text of the board with its margin, sized in mm (exact at any printer resolution).
std::string RenderBoardSvg(const BoardSpec& spec, const BoardRenderOptions& options = {});

}  // namespace stereotrack
