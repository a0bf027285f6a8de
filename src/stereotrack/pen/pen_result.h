#pragma once

// What the pen pipeline reports for one stereo frame, before the writing surface turns it into
// handwriting (pen-down, altitude, azimuth, strokes: see WritingSurface).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "stereotrack/pen/pen_image.h"

namespace stereotrack {

// A band edge both images measured (PenResult::edge_px_by_view).
struct PenEdgePixels {
  /// Which edge: 0 the tip side of the green band, 1 its far side, 2 and 3 the yellow's.
  int edge = 0;
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_px = Eigen::Vector2d::Zero();
};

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
  /// Both images measured the one pen (found or not: two images that disagree by more than
  /// the tracker accepts are not found, and a knocked rig makes them disagree). Then
  /// `tip_px_by_view` holds the tip on the axis where each image's band edges alone put it,
  /// projected into that image (raw pixels; left, right): a match whose distance from its
  /// epipolar line is their disagreement across the epipolar lines (EpipolarHealth), 0 for a
  /// rig that fits.
  bool measured_in_both = false;
  std::array<Eigen::Vector2d, 2> tip_px_by_view{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  /// The same for each band edge both images measured: its point on the axis where that
  /// image's pixels of it put it. Points off the writing surface at known distances apart,
  /// matched in both images, that refine a rig where the desk's own features lie on one plane
  /// (pen_rig_matches.h).
  std::vector<PenEdgePixels> edge_px_by_view;
};

}  // namespace stereotrack
