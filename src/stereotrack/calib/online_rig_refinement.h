#pragma once

// RefineRig as a pipeline runs: every few pairs, the pair's corners are matched within a wide
// band about the epipolar lines of the rig in use (RigMatch), the matches of the last samples
// kept; the rig is refitted to them, often until it settles and then now and then, and
// changed only where the fit turns it by a clear amount and fits the matches clearly better.
// The matches are raw pixels, so those sampled before a change stay valid after it.

#include <deque>
#include <optional>
#include <vector>

#include "stereotrack/calib/rig_matches.h"
#include "stereotrack/calib/rig_refinement.h"

namespace stereotrack {

struct OnlineRigOptions {
  /// Pairs from one sample to the next.
  int every = 20;
  /// Samples kept, and the matches kept of each (spread over its matches).
  int window = 12;
  int per_sample = 1000;
  /// Once a refit changes nothing, the next is this many samples later.
  int settled_every = 10;
  /// A change needs a turn of the right camera of at least this (deg) and an epipolar RMS
  /// lower by this share.
  double min_turn_deg = 0.01;
  double min_gain = 0.02;
  RigMatchOptions matching;
  RigRefinementOptions refinement;

  void Check() const;
};

// A change of the rig in use.
struct RigUpdate {
  StereoRig rig;
  /// The right camera's turn (deg) from the rig before.
  double turn_deg = 0;
  /// The kept matches' epipolar RMS under the rig before and the new one, and how many.
  double epipolar_rms_before_px = 0;
  double epipolar_rms_after_px = 0;
  int matches = 0;
};

class OnlineRigRefinement {
 public:
  explicit OnlineRigRefinement(const OnlineRigOptions& options = {});

  // One pair: its 8-bit grey images and ORB corners, and the rig in use. Returns the rig to use
  // from now on where it changes.
  std::optional<RigUpdate> Observe(const cv::Mat& left,
                                   const cv::Mat& right,
                                   const BinaryFeatures& left_corners,
                                   const BinaryFeatures& right_corners,
                                   const StereoRig& rig);
  // One sample of matches found otherwise (a pen's band edges over some frames: `every`,
  // `per_sample` and `matching` do not apply), with known distances between them (indices into
  // this sample's matches), kept and refitted as Observe's are.
  std::optional<RigUpdate> AddSample(std::vector<RigMatch> matches,
                                     std::vector<RigDistance> distances,
                                     const StereoRig& rig);
  void Reset();

 private:
  OnlineRigOptions options_;
  int pairs_ = 0;
  int samples_ = 0;
  int since_refit_ = 0;
  bool settled_ = false;
  struct Sample {
    std::vector<RigMatch> matches;
    std::vector<RigDistance> distances;
  };
  std::deque<Sample> kept_;
};

}  // namespace stereotrack
