#pragma once

// A knocked rig refined as the pen pipeline runs, from the pen's own band edges (one match per
// edge both images measured and the known distances between them, pen_rig_matches.h): every
// `every` frames they are one sample for OnlineRigRefinement, which refits the right camera's
// rotation (the baseline's direction kept, and any turn the samples leave undetermined held)
// and changes the rig only for a clear turn that fits the matches clearly better. The matches are
// placed on the axis through the rig in use, so after a change the samples start again from the new
// rig.
//
// A rig turned 0.1 degrees about x loses the pen in every frame (the images disagree along the
// axis by more than the tracker accepts), yet both images still measure it: those frames' band
// edges are what turns the rig back.

#include <optional>
#include <vector>

#include "stereotrack/calib/online_rig_refinement.h"
#include "stereotrack/pen/pen_result.h"

namespace stereotrack {

// OnlineRigOptions for the pen: a sample every 10 frames (up to 40 matches), 24 kept, the
// rotation alone, undetermined turns held.
OnlineRigOptions PenSelfCalibrationOptions();

class PenSelfCalibration {
 public:
  explicit PenSelfCalibration(const PenDescription& pen,
                              const OnlineRigOptions& options = PenSelfCalibrationOptions());

  // One frame's result, measured with `rig`. Returns the rig to use from now on where it
  // changes.
  std::optional<RigUpdate> Observe(const PenResult& result, const StereoRig& rig);
  void Reset();

 private:
  PenDescription pen_;
  OnlineRigOptions options_;
  OnlineRigRefinement online_;
  int frames_ = 0;
  std::vector<RigMatch> matches_;
  std::vector<RigDistance> distances_;
};

}  // namespace stereotrack
