#pragma once

// How well what a pipeline matches fits the rig's epipolar geometry, over a run: each match's
// signed distance from its epipolar line in the right image (ideal pixels; positive below the
// line), overall and per region of the left image. A rig that fits has residuals at the
// matching noise (a tenth of a pixel), centred on zero everywhere; a rig knocked since its
// calibration has them off centre (a turn about the x axis: the same everywhere; about z: of
// opposite signs left and right), which is what Warning() says.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stereotrack/core/stereo_rig.h"

namespace stereotrack {

struct EpipolarHealthReport {
  int matches = 0;
  double rms_px = 0;
  double median_px = 0;
  /// Per region of a cols x rows grid over the left image (row by row): the median residual
  /// (px; 0 where empty) and how many.
  int cols = 0, rows = 0;
  std::vector<double> region_median_px;
  std::vector<int> region_matches;
};

// A match's signed distance (px in the right image; positive below the line) from its
// epipolar line, from both points' undistorted normalised coordinates: what a pipeline that
// has them computes cheaply.
double SignedEpipolarResidualPx(const StereoRig& rig,
                                const Eigen::Matrix3d& essential,
                                const Eigen::Vector2d& left_undistorted,
                                const Eigen::Vector2d& right_undistorted);

class EpipolarHealth {
 public:
  // Each region keeps its last `per_region` residuals (a run of hours stays bounded).
  explicit EpipolarHealth(const StereoRig& rig, int cols = 3, int rows = 3, int per_region = 2000);

  // One match (raw pixels); returns its signed residual (px).
  double Add(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px);
  // One match's residual as its pipeline measured it (SignedEpipolarResidualPx), at its raw
  // left pixel.
  void AddResidual(const Eigen::Vector2d& left_px, double residual_px);
  EpipolarHealthReport Report() const;
  // Empty while the residuals say the rig fits; else what they say: where the median residual,
  // overall (of 5 matches or more) or of a region with 20 or more, lies more than `limit_px`
  // off the line.
  std::string Warning(double limit_px = 0.5) const;

 private:
  StereoRig rig_;
  Eigen::Matrix3d essential_;
  int cols_, rows_, per_region_;
  std::vector<std::vector<double>> regions_;
  std::vector<size_t> next_;
  long total_ = 0;
  double sum2_ = 0;
};

}  // namespace stereotrack
