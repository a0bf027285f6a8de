#pragma once

// A taught robot path from a recorded tool trajectory (issue "marker pen": robot teaching):
// positions smoothed by averaging each recorded pose with as many neighbours in time on either
// side as cover smooth_mm / 2 of path at its typical pace (so a straight run is not pulled and
// a corner is cut by about a sixth of smooth_mm), then down-sampled by distance and
// angle (a pose kept once the tool has moved step_mm or turned step_deg since the last kept
// one; the first, the last and the sharpest point of every turn by more than corner_deg
// always). Orientations are kept as recorded.

#include <vector>

#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct ToolPose {
  double time_s = 0;
  Rigid3d robot_from_tool;
};

struct TeachPathOptions {
  double smooth_mm = 1;
  double step_mm = 2;
  double step_deg = 2;
  double corner_deg = 30;

  void Check() const;
};

std::vector<ToolPose> TeachPath(const std::vector<ToolPose>& recorded,
                                const TeachPathOptions& options = {});

}  // namespace stereotrack
