#pragma once

// Background clutter: boxes, balls and rods of random sizes and colours scattered through a
// region of a scene, some of them in the colours a detector looks for (distractors).

#include <cstdint>
#include <vector>

#include "stereotrack/core/rigid3.h"
#include "stereotrack/sim/scene.h"

namespace stereotrack::sim {

struct ClutterOptions {
  /// Number of objects.
  int count = 0;
  /// Their size range (mm, largest extent).
  double min_size_mm = 30;
  double max_size_mm = 150;
  /// Colours to draw from first (the detector's own, as distractors), then random ones; every
  /// second object takes a distractor colour when any are given.
  std::vector<Colour> distractor_colours;
  uint64_t seed = 1;
};

// Adds the clutter to `scene`, inside the box [0, extent] of the region frame
// (world_from_region places it).
void AddClutter(const ClutterOptions& options,
                const Rigid3d& world_from_region,
                const Eigen::Vector3d& extent_mm,
                Scene* scene);

}  // namespace stereotrack::sim
