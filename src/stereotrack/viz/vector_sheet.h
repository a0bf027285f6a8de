#pragma once

// A sheet of vector drawing in millimetres (origin top left, y down) and its two writers: SVG
// (one sheet) and PDF (sheet after sheet, one page each, through cairo), both at true size, so
// what is printed at 100 % measures what the drawing says. The printable nets of the marker
// pen are drawn on them.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace stereotrack::viz {

struct VectorSheet {
  /// A polygon or polyline.
  struct Shape {
    std::vector<Eigen::Vector2d> points;
    /// Closed: a polygon (and can be filled); open: a polyline.
    bool closed = true;
    /// Grey level of the fill, 0 black to 1 white; negative: not filled.
    double fill_grey = -1;
    /// Outline width (mm); 0: no outline.
    double stroke_mm = 0;
    /// Grey level of the outline.
    double stroke_grey = 0;
    /// Dash (and gap) length of the outline (mm); 0: solid.
    double dash_mm = 0;
  };
  struct Text {
    /// The baseline's start, or the text's middle where `centred`.
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    /// Font size (mm).
    double size_mm = 3;
    /// Turns the sheet's x axis onto the baseline (y down: positive turns clockwise).
    double angle_rad = 0;
    /// Centred on `at` along and across the baseline.
    bool centred = false;
    std::string text;
  };
  /// Width and height (mm).
  Eigen::Vector2d size_mm = Eigen::Vector2d::Zero();
  std::vector<Shape> shapes;
  std::vector<Text> texts;
};

// The sheet as an SVG document whose width and height are in mm; `comment` (if any) goes into
// a comment at its top.
std::string SheetSvg(const VectorSheet& sheet, const std::string& comment = "");

// Writes the sheets as the pages of one PDF, each page the sheet's size, through a temporary
// beside `path` (an existing file is only replaced once the whole document is written). Throws
// Error naming `path` if it cannot be written.
void WriteSheetsPdf(const std::string& path, const std::vector<VectorSheet>& sheets);

}  // namespace stereotrack::viz
