#include "stereotrack/pen/pen_self_calibration.h"

#include "stereotrack/pen/pen_rig_matches.h"

namespace stereotrack {

OnlineRigOptions PenSelfCalibrationOptions() {
  OnlineRigOptions options;
  options.every = 10;
  options.window = 24;
  options.min_turn_deg = 0.02;
  options.refinement.direction = false;
  return options;
}

PenSelfCalibration::PenSelfCalibration(const PenDescription& pen, const OnlineRigOptions& options)
    : pen_(pen), options_(options), online_(options) {}

void PenSelfCalibration::Reset() {
  online_.Reset();
  frames_ = 0;
  matches_.clear();
  distances_.clear();
}

std::optional<RigUpdate> PenSelfCalibration::Observe(const PenResult& result,
                                                     const StereoRig& rig) {
  AppendPenRigMatches(result, pen_, &matches_, &distances_);
  if (++frames_ % options_.every != 0) return std::nullopt;
  std::optional<RigUpdate> update =
      online_.AddSample(std::move(matches_), std::move(distances_), rig);
  matches_.clear();
  distances_.clear();
  if (update) Reset();
  return update;
}

}  // namespace stereotrack
