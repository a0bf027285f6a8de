#pragma once

// A rig corrected from what it sees: the right camera's rotation and the baseline's direction
// (its length kept: scale cannot come from the images) re-estimated from natural features
// matched between the two images over many frames, so that a rig knocked or flexed since its
// calibration fits its images again. Optionally the right camera's focal length too (one
// scale for fx and fy: the rows' tilt says it; the principal point and distortion stay).
//
// The fit minimises each match's Sampson distance to the rig's epipolar geometry (in the right
// image's pixels), first under a Cauchy loss, then by least squares over the matches within 3
// robust sigmas; each parameter's standard deviation comes from that fit's Jacobian. Footage
// that cannot determine the parameters (too few views or matches, everything at one depth or
// far away, so a rotation and a move of the baseline look alike) is refused, with the reason;
// or, where asked, the parameters it leaves undetermined are held and the rest refined (the
// pen's band edges, in a small part of the image, say the turn about x and z well, the turn
// about y hardly).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stereotrack/core/stereo_rig.h"

namespace stereotrack {

// One match: raw pixels (distortion not removed) in the left and right image of view `view`.
struct RigMatch {
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_px = Eigen::Vector2d::Zero();
  int view = 0;
};

// Two matches (indices) whose points are known to lie `mm` apart: the pen's band edges. The
// epipolar lines hardly show a turn that moves the points in depth (about the y axis of a
// side-by-side rig); a known length does, the baseline's length giving the scale.
struct RigDistance {
  int first = 0;
  int second = 0;
  double mm = 0;
};

struct RigRefinementOptions {
  /// Also the right camera's focal length (one scale for fx and fy).
  bool focal = false;
  /// The baseline's direction too; false: the right camera's rotation alone (a knock turns a
  /// camera far more than it moves one, and the band edges of a pen over a desk, all in a
  /// small part of the view, tell a turn from a move only roughly).
  bool direction = true;
  /// Scale of the first fit's Cauchy loss (px), and of a known distance's (mm).
  double loss_px = 1;
  double distance_loss_mm = 0.5;
  int min_views = 3;
  int min_matches = 200;
  /// Refused where a parameter's standard deviation exceeds these.
  double max_rotation_stddev_deg = 0.01;
  double max_direction_stddev_deg = 0.2;
  double max_focal_stddev = 0.001;
  /// Where a parameter's standard deviation exceeds its limit: hold it at the input rig's and
  /// fit the rest (the one furthest over first, until the rest are within), rather than
  /// refuse. Refused only where nothing is left.
  bool only_determined = false;

  void Check() const;
};

struct RigRefinement {
  /// Empty where refined; else why the footage cannot determine the parameters (`rig` is then
  /// the input rig).
  std::string refused;
  StereoRig rig;
  /// The parameters held at the input rig's (only_determined), e.g. "the rotation about y";
  /// their standard deviations below are those that the matches left them.
  std::vector<std::string> held;
  /// The right camera's turn about its own x, y, z axes (deg) and its standard deviations.
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_stddev_deg = Eigen::Vector3d::Zero();
  /// The baseline's turn (deg), the right camera's centre moved on the sphere about the left
  /// one: towards the left camera's y axis (down), then towards the direction across both (its
  /// z axis, forward, for a side-by-side rig); for a vertical rig towards z, then x.
  Eigen::Vector2d direction_deg = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction_stddev_deg = Eigen::Vector2d::Zero();
  /// The right focal length's factor (1 unless asked for).
  double focal_scale = 1;
  double focal_scale_stddev = 0;
  /// RMS of the matches' epipolar distances (StereoRig::EpipolarDistancePx) under the input
  /// rig and under the refined one, over the matches the fit kept.
  double epipolar_rms_before_px = 0;
  double epipolar_rms_after_px = 0;
  int views = 0;
  int matches = 0;
  int inliers = 0;
  /// The known distances used (between inliers, their misfit within 3 robust sigmas) and the
  /// RMS of their misfits (mm) under the input rig and the refined one.
  int distances = 0;
  double distance_rms_before_mm = 0;
  double distance_rms_after_mm = 0;
};

// Throws Error for a distance that names a match not given.
RigRefinement RefineRig(const StereoRig& rig,
                        const std::vector<RigMatch>& matches,
                        const RigRefinementOptions& options = {},
                        const std::vector<RigDistance>& distances = {});

// The rig with its right camera turned about its own centre by `turn_deg` (a rotation vector
// in the right camera's frame, deg) and its focal length scaled by `focal_scale`: a knocked
// rig, for trying RefineRig.
StereoRig TurnRightCamera(const StereoRig& rig,
                          const Eigen::Vector3d& turn_deg,
                          double focal_scale = 1);

// The rotation (deg) between two rigs' right cameras (relative to their left ones).
double RightRotationDifferenceDeg(const StereoRig& a, const StereoRig& b);

}  // namespace stereotrack
