#pragma once

// A Universal Robots script (URScript) that moves the tool through a path with `movel`: each
// waypoint as p[x, y, z, rx, ry, rz] in metres and a rotation vector in radians (base frame),
// as UR expects.

#include <string>
#include <vector>

#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct UrScriptOptions {
  /// Tool speed (m/s) and acceleration (m/s^2) of every move; blend radius (m) between them.
  double speed_m_s = 0.05;
  double acceleration_m_s2 = 0.5;
  double blend_m = 0.0005;
  std::string program = "taught_path";
};

// `base_from_tool` in mm.
std::string UrScript(const std::vector<Rigid3d>& base_from_tool, const UrScriptOptions& options);

}  // namespace stereotrack
