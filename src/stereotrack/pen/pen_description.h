#pragma once

// The stereo pen as `pen.yaml` describes it (issue "stereo pen"): a cylinder with a green band
// near the tip and a yellow band behind it, all lengths in mm along the axis from the tip, and
// the colour classes as OpenCV HSV boxes (H 0..180, S and V 0..255).

#include <array>
#include <string>

#include "stereotrack/imgproc/hsv_box.h"

namespace stereotrack {

struct PenDescription {
  /// Body diameter (mm).
  double diameter_mm = 10;
  /// The bands, from the tip (mm).
  double green_start_mm = 25;
  double green_end_mm = 40;
  double yellow_start_mm = 48;
  double yellow_end_mm = 63;
  /// Correction of the tip along the axis (mm, positive = further from the bands), e.g. from a
  /// pivot calibration; 0 when the band positions are measured from the real tip.
  double tip_offset_mm = 0;
  /// Colour classes; the defaults are the reference system's rule.
  HsvBox green{{45, 100, 50}, {90, 255, 255}};
  HsvBox yellow{{20, 100, 50}, {30, 255, 255}};

  // Throws Error, naming `source` (a file), unless the diameter is positive, 0 < green start <
  // green end <= yellow start < yellow end, and each colour box is within range with min <= max.
  void Check(const std::string& source) const;

  // Band edges from the tip in axis order: green start, green end, yellow start, yellow end.
  std::array<double, 4> Edges() const {
    return {green_start_mm, green_end_mm, yellow_start_mm, yellow_end_mm};
  }
};

}  // namespace stereotrack
