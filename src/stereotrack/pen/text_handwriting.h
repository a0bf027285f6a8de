#pragma once

// Handwriting from text: the pen motion that writes a string in a single-stroke font (e.g. a
// Hershey font, pen/hershey_font.h), as the tablet samples that drive the pen scene. Each stroke
// is drawn at a steady writing speed; between strokes the pen lifts and travels to the next
// one; a newline starts a new line below. x runs along the line, y up the page (mm).

#include <string>
#include <vector>

#include "stereotrack/pen/handwriting_sample.h"
#include "stereotrack/pen/stroke_font.h"

namespace stereotrack::sim {

struct TextHandwritingOptions {
  /// Height of a capital letter (mm).
  double letter_height_mm = 7;
  /// Tip speed with the pen down, and travelling between strokes with the pen up (mm/s).
  double writing_speed_mm_s = 30;
  double travel_speed_mm_s = 80;
  /// The shortest lift between two strokes (s): a hand lifts and sets down again.
  double min_lift_s = 0.12;
  /// Distance between the base lines of two lines of text, in letter heights.
  double line_spacing = 1.8;
  /// Samples per second (a tablet's rate).
  double rate_hz = 125;
  /// The pen's mean altitude and azimuth (degrees, HandwritingSample's convention); they
  /// sway by 5 and 10 degrees as a writer's hand does.
  double altitude_deg = 55;
  double azimuth_deg = 50;

  // Throws Error for values outside their ranges, naming the field.
  void Check() const;
};

// Throws Error for an empty text or a character the font has no glyph for (naming it).
std::vector<HandwritingSample> TextHandwriting(const StrokeFont& font,
                                               const std::string& text,
                                               const TextHandwritingOptions& options = {});

}  // namespace stereotrack::sim
