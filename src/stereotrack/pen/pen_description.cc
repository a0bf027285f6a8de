#include "stereotrack/pen/pen_description.h"

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

void CheckBox(const HsvBox& box, const std::string& name, const std::string& source) {
  const int limits[3] = {180, 255, 255};
  for (int c = 0; c < 3; ++c) {
    THROW_CHECK(box.min[c] >= 0 && box.max[c] <= limits[c] && box.min[c] <= box.max[c],
                "{}: colour box {}_hsv_min/max channel {} must satisfy 0 <= min <= max <= {}, got "
                "{}..{}",
                source,
                name,
                "HSV"[c],
                limits[c],
                box.min[c],
                box.max[c]);
  }
}

}  // namespace

void PenDescription::Check(const std::string& source) const {
  THROW_CHECK(diameter_mm > 0, "{}: diameter_mm must be positive, got {}", source, diameter_mm);
  THROW_CHECK(0 < green_start_mm && green_start_mm < green_end_mm &&
                  green_end_mm <= yellow_start_mm && yellow_start_mm < yellow_end_mm,
              "{}: expected 0 < green_start_mm ({}) < green_end_mm ({}) <= yellow_start_mm ({}) < "
              "yellow_end_mm ({})",
              source,
              green_start_mm,
              green_end_mm,
              yellow_start_mm,
              yellow_end_mm);
  CheckBox(green, "green", source);
  CheckBox(yellow, "yellow", source);
}

}  // namespace stereotrack
