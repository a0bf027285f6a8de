#pragma once

// How far apart the rig places the pen's bands, against pen.yaml, over a run: the second half
// of the pen's rig health. A right camera turned about its y axis (for a side-by-side rig)
// moves the images along their epipolar lines, which the epipolar health hardly sees (0.3
// degrees: -0.20 px), yet it scales every depth, and with it every tip (0.3 degrees: 5 mm off,
// the pen still found). The band edges' spacing scales with them: the first and last edge both
// images measured, triangulated, against their distance in pen.yaml.

#include <string>
#include <vector>

#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/pen/pen_description.h"
#include "stereotrack/pen/pen_result.h"

namespace stereotrack {

struct BandSpacingReport {
  /// Frames taken: one in four of those with two band edges or more in both images.
  int frames = 0;
  /// The median over those frames of the triangulated spacing over pen.yaml's, minus 1.
  double median_scale_error = 0;
  /// The median over those frames of how much that share changes for each degree the right
  /// camera turns about its y axis (the geometry's: depth, slant, baseline).
  double scale_error_per_deg = 0;
};

class BandSpacingHealth {
 public:
  // Keeps the last `keep` frames (a run of hours stays bounded).
  BandSpacingHealth(const StereoRig& rig, const PenDescription& pen, int keep = 5000);

  void Add(const PenResult& result);
  BandSpacingReport Report() const;
  // Empty while the spacing agrees with pen.yaml's within `limit` (a share); else what the
  // misfit says: the rig turned about y by the scale error over its change per degree, or the
  // bands not where pen.yaml puts them.
  std::string Warning(double limit = 0.005) const;

 private:
  void Keep(double error, double per_deg);

  StereoRig rig_;
  // The rig with its right camera turned a little about y, which says how much each frame's
  // spacing responds to such a turn.
  StereoRig turned_rig_;
  std::array<double, 4> edges_mm_;
  int keep_;
  std::vector<double> scale_errors_, per_deg_;
  size_t next_ = 0;
  long seen_ = 0;
  int frames_ = 0;
};

}  // namespace stereotrack
