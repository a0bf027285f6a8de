#pragma once

// What the pen pipeline reports for one stereo frame, before the writing surface turns it into
// handwriting (pen-down, altitude, azimuth, strokes: see WritingSurface).

#include <Eigen/Core>
#include <array>
#include <string>

#include "stereotrack/pen/pen_image.h"

namespace stereotrack {

struct PenResult {
  int frame = 0;
  double time_s = 0;
  bool found = false;
  /// Why not found (empty when found).
  std::string message;
  /// The tip in the rig (left camera) frame (mm).
  Eigen::Vector3d tip_mm = Eigen::Vector3d::Zero();
  /// Unit axis from the tip towards the back end, rig frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Quality: RMS of the per-edge tip estimates about their mean (mm), how many were used,
  /// the left/right disagreement of the tip along the axis (mm), and whether the whole frame
  /// was searched (acquisition) rather than only around the prediction.
  double tip_spread_mm = 0;
  int edges_used = 0;
  double stereo_disagreement_mm = 0;
  bool acquired = false;
  /// Where the pen was measured in each image (raw pixels), for overlays.
  std::array<PenImageSeed, 2> image_seeds;
};

}  // namespace stereotrack
