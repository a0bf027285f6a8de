#include "stereotrack/calib/online_rig_refinement.h"

#include "stereotrack/util/error.h"

namespace stereotrack {

void OnlineRigOptions::Check() const {
  THROW_CHECK(every >= 1 && window >= 1 && per_sample >= 1 && settled_every >= 1 &&
                  min_turn_deg >= 0 && min_gain >= 0 && min_gain < 1,
              "self-calibration: expected positive sample counts, a turn >= 0 and 0 <= gain < 1");
  matching.Check();
  refinement.Check();
}

OnlineRigRefinement::OnlineRigRefinement(const OnlineRigOptions& options) : options_(options) {
  options_.Check();
}

void OnlineRigRefinement::Reset() {
  pairs_ = samples_ = since_refit_ = 0;
  settled_ = false;
  kept_.clear();
}

std::optional<RigUpdate> OnlineRigRefinement::Observe(const cv::Mat& left,
                                                      const cv::Mat& right,
                                                      const BinaryFeatures& left_corners,
                                                      const BinaryFeatures& right_corners,
                                                      const StereoRig& rig) {
  if (pairs_++ % options_.every != 0) return std::nullopt;
  const std::vector<RigMatch> matches =
      MatchForRig(left, right, left_corners, right_corners, rig, samples_++, options_.matching);
  // Every k-th, so that the kept ones spread over the image as the corners do.
  std::vector<RigMatch> spread;
  const size_t step = (matches.size() + options_.per_sample - 1) / options_.per_sample;
  for (size_t i = 0; i < matches.size(); i += std::max<size_t>(step, 1)) {
    spread.push_back(matches[i]);
  }
  return AddSample(std::move(spread), {}, rig);
}

std::optional<RigUpdate> OnlineRigRefinement::AddSample(std::vector<RigMatch> matches,
                                                        std::vector<RigDistance> distances,
                                                        const StereoRig& rig) {
  kept_.push_back({std::move(matches), std::move(distances)});
  while (static_cast<int>(kept_.size()) > options_.window) kept_.pop_front();
  if (static_cast<int>(kept_.size()) < options_.refinement.min_views) return std::nullopt;
  if (settled_ && ++since_refit_ < options_.settled_every) return std::nullopt;
  since_refit_ = 0;
  std::vector<RigMatch> all;
  std::vector<RigDistance> known;
  for (const Sample& kept : kept_) {
    const int offset = static_cast<int>(all.size());
    for (RigDistance d : kept.distances) {
      d.first += offset;
      d.second += offset;
      known.push_back(d);
    }
    all.insert(all.end(), kept.matches.begin(), kept.matches.end());
  }
  const RigRefinement fit = RefineRig(rig, all, options_.refinement, known);
  const double turn = RightRotationDifferenceDeg(fit.rig, rig);
  const bool change =
      fit.refused.empty() && turn >= options_.min_turn_deg &&
      fit.epipolar_rms_after_px <= (1 - options_.min_gain) * fit.epipolar_rms_before_px;
  // A refused fit (too few matches yet) is tried again at the next sample.
  settled_ = fit.refused.empty() && !change;
  if (!change) return std::nullopt;
  return RigUpdate{
      fit.rig, turn, fit.epipolar_rms_before_px, fit.epipolar_rms_after_px, fit.inliers};
}

}  // namespace stereotrack
