#include "stereotrack/calib/rig_matches.h"

#include "stereotrack/detect/subpixel_match.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

void RigMatchOptions::Check() const {
  THROW_CHECK(band_px > 0 && min_depth_mm > 0 && max_depth_mm > min_depth_mm,
              "rig refine: expected a positive band and 0 < min depth < max depth");
}

std::vector<RigMatch> MatchForRig(const cv::Mat& left,
                                  const cv::Mat& right,
                                  const StereoRig& rig,
                                  int view,
                                  const RigMatchOptions& options) {
  options.Check();
  THROW_CHECK(left.size() == rig.image_size() && right.size() == rig.image_size(),
              "rig refine: images of {}x{} and {}x{}, but the rig is for {}x{}",
              left.cols,
              left.rows,
              right.cols,
              right.rows,
              rig.image_size().width,
              rig.image_size().height);
  const cv::Mat l = GreyImage(left), r = GreyImage(right);
  return MatchForRig(
      l, r, DetectOrb(l, options.features), DetectOrb(r, options.features), rig, view, options);
}

std::vector<RigMatch> MatchForRig(const cv::Mat& l,
                                  const cv::Mat& r,
                                  const BinaryFeatures& lf,
                                  const BinaryFeatures& rf,
                                  const StereoRig& rig,
                                  int view,
                                  const RigMatchOptions& options) {
  options.Check();
  THROW_CHECK(l.type() == CV_8UC1 && r.type() == CV_8UC1, "rig refine: expected 8-bit grey images");
  const std::vector<cv::Point2f> lp = lf.Points(), rp = rf.Points();
  const std::vector<std::vector<int>> candidates =
      EpipolarBandCandidates(UndistortAll(rig.left(), lp),
                             UndistortAll(rig.right(), rp),
                             rig,
                             options.band_px,
                             options.min_depth_mm,
                             options.max_depth_mm);
  std::vector<RigMatch> matches;
  for (const HammingMatch& m :
       MatchHamming(lf.descriptors, rf.descriptors, &candidates, options.matching)) {
    const Eigen::Vector2d at(lp[m.query].x, lp[m.query].y);
    const std::optional<Eigen::Vector2d> refined =
        RefineMatch(l, r, at, {rp[m.train].x, rp[m.train].y});
    if (refined) matches.push_back({at, *refined, view});
  }
  return matches;
}

}  // namespace stereotrack
