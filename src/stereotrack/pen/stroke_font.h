#pragma once

// A single-stroke font (engraving, plotter and Hershey fonts): per character the pen strokes
// that draw it and how far it advances. pen/hershey_font.h reads one; pen/text_handwriting.h
// turns text into the pen motion a writer would make.

#include <Eigen/Core>
#include <map>
#include <vector>

namespace stereotrack {

struct StrokeGlyph {
  /// The glyph's left and right edges (font units): it advances by right - left.
  double left = 0;
  double right = 0;
  /// Polylines drawn with the pen down, in order (font units, x right, y down).
  std::vector<std::vector<Eigen::Vector2d>> strokes;
};

struct StrokeFont {
  /// Printable ASCII characters; a space may have no strokes.
  std::map<char, StrokeGlyph> glyphs;
  /// Height of a capital letter in font units (the letter height scales to it).
  double cap_height = 21;
};

}  // namespace stereotrack
