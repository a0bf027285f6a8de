#include "stereotrack/core/rig_timing.h"

#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {

void RigTiming::Check(const std::string& source) const {
  THROW_CHECK(std::isfinite(time_offset_s) && std::abs(time_offset_s) < 1.0,
              "{}: time_offset_s must be under 1 s in magnitude (the right camera's exposure "
              "minus the left's), got {}",
              source,
              time_offset_s);
  THROW_CHECK(std::isfinite(clock_drift_ppm) && std::abs(clock_drift_ppm) <= 1e4,
              "{}: clock_drift_ppm must be at most 10000 in magnitude (the right clock's rate "
              "minus the left's, parts per million), got {}",
              source,
              clock_drift_ppm);
  for (const auto& [name, value] : {std::pair{"readout_left_s", readout_left_s},
                                    std::pair{"readout_right_s", readout_right_s}}) {
    THROW_CHECK(std::isfinite(value) && value >= 0 && value < 1.0,
                "{}: {} must be in [0, 1) s (a rolling shutter's top-to-bottom readout; 0 for a "
                "global shutter), got {}",
                source,
                name,
                value);
  }
}

}  // namespace stereotrack
