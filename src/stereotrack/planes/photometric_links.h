#pragma once

// Whether two points of a candidate plane lie on one piece of it, asked of the images: along
// the segment between their left pixels, each sample's patch is compared with the right image
// where the plane puts that pixel. A plane through two surfaces that happen to be coplanar
// (the near carpet and the far chair seats) puts the pixels between them at the wrong depth,
// where textured patches disagree. Untextured samples say nothing either way, so a plain
// wall links across its bare paint.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/estimate/plane.h"
#include "stereotrack/estimate/row_offset.h"

namespace stereotrack {

struct PhotometricLinkOptions {
  /// Samples every step_px along the segment (the ends excluded: they are the matched points).
  double step_px = 5;
  /// Patches of (2 half_size + 1)^2 pixels.
  int half_size = 3;
  /// A left patch whose grey levels spread less than this (standard deviation) is untextured.
  double min_texture = 4;
  /// A textured sample agrees where the patches correlate at least this much (normalised).
  double min_ncc = 0.5;
  /// The link holds where this share of the textured samples agree (all, or none textured).
  double min_agreeing = 0.7;

  void Check() const;
};

class PhotometricLinkTest {
 public:
  // 8-bit grey images of the rig's cameras; the points' raw left pixels and their undistorted
  // coordinates (all kept by reference: they must outlive the test); `rows`: a rectified
  // pair's vertical disparity, added in whole rows to every right pixel the plane predicts.
  PhotometricLinkTest(const cv::Mat& left,
                      const cv::Mat& right,
                      const StereoRig& rig,
                      const std::vector<Eigen::Vector2d>& pixels,
                      const std::vector<Eigen::Vector2d>& undistorted,
                      const PhotometricLinkOptions& options = {},
                      std::optional<RowOffset> rows = std::nullopt);

  // Points i and j (a PlaneLinkTest).
  bool operator()(const Plane& plane, int i, int j) const;

 private:
  // +1: the sample at left pixel (x, y), whose undistorted coordinates are given, agrees
  // under the plane, -1: it disagrees (or the plane does not face the pixel), 0: untextured or
  // too near a border to tell.
  int Sample(const Plane& plane, int x, int y, const Eigen::Vector2d& undistorted) const;

  const cv::Mat& left_;
  const cv::Mat& right_;
  const StereoRig& rig_;
  const std::vector<Eigen::Vector2d>& pixels_;
  const std::vector<Eigen::Vector2d>& undistorted_;
  Rigid3d right_from_left_;
  PhotometricLinkOptions options_;
  std::optional<RowOffset> rows_;
};

}  // namespace stereotrack
