#pragma once

// What the planes pipeline reports for one stereo pair: the matches it triangulated and the
// planes it found among their points.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "stereotrack/calib/online_rig_refinement.h"
#include "stereotrack/estimate/plane.h"
#include "stereotrack/estimate/row_offset.h"

namespace stereotrack {

struct StereoMatch {
  /// Raw pixels (distortion not removed) in the left and right image.
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_px = Eigen::Vector2d::Zero();
  /// Descriptor distance; -1 for a match found by correlation along the epipolar line.
  int hamming = 0;
  /// Triangulated in front of both cameras and within the depth range.
  bool triangulated = false;
  /// The point in the rig (left camera) frame (mm) and its sigma (mm).
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();
  double sigma_mm = 0;
  /// Index into PlanesResult::planes, -1 for none.
  int plane = -1;
  /// Signed distance of the right pixel from the left one's epipolar line under the rig in
  /// use (px, positive below it; SignedEpipolarResidualPx): what EpipolarHealth gathers.
  double epipolar_px = 0;
};

struct FoundPlane {
  /// Stable across frames: a plane keeps its id while it is seen in consecutive frames.
  int id = 0;
  /// n·x + d = 0 in the rig frame, n towards the rig, d its distance (mm).
  Plane plane;
  int inliers = 0;
  /// RMS distance of the inliers to the plane (mm).
  double rms_mm = 0;
  /// The convex hull of the inliers on the plane: its corners (rig frame, mm) and area.
  std::vector<Eigen::Vector3d> hull_mm;
  double area_mm2 = 0;
  /// floor, table, wall, ceiling or other (see PlaneLabeller).
  std::string kind;
};

struct PlanesResult {
  int frame = 0;
  double time_s = 0;
  /// At least one plane.
  bool found = false;
  /// Why no plane, or what looks wrong (e.g. the rig does not fit the images).
  std::string message;
  int keypoints_left = 0;
  int keypoints_right = 0;
  /// Matches found by correlation along epipolar lines (beside the descriptor matches).
  int searched_matches = 0;
  std::vector<StereoMatch> matches;
  /// A rectified pair's vertical disparity as its matches measured it (corrected with
  /// PlanesOptions::correct_rows); nothing for an unrectified pair or where the matches did
  /// not determine it.
  std::optional<RowOffsetFit> row_offset;
  /// With PlanesOptions::self_calibrate: the rig changed at this pair (used for it and after).
  std::optional<RigUpdate> rig_update;
  /// The matching error the points' sigmas were made with (px; measured per pair by default).
  double matching_sigma_px = 0;
  /// Largest first.
  std::vector<FoundPlane> planes;
};

}  // namespace stereotrack
