#pragma once

// Several planes in one point cloud: RANSAC for the plane with the most inliers, its points
// removed, again for the next, until a plane has too few; then near-duplicates (the same
// surface found twice, e.g. split by noise) are merged and refitted. Points carry their own
// uncertainty (stereo depth error grows with depth squared), so one threshold in sigmas serves
// near and far surfaces.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "stereotrack/estimate/plane.h"
#include "stereotrack/estimate/ransac.h"

namespace stereotrack {

struct PlaneSetOptions {
  /// A point belongs to a plane within this many of its sigmas.
  double max_sigmas = 3;
  /// A plane needs at least this many inliers, and this share of all the points.
  int min_inliers = 30;
  double min_inlier_fraction = 0.04;
  /// At most this many planes.
  int max_planes = 5;
  /// Planes closer than this in angle (deg) and whose inliers lie within max_sigmas of the
  /// other plane on median are one surface.
  double merge_angle_deg = 4;
  /// With the points' image positions given: a plane keeps only the largest group of its
  /// inliers linked in the image by steps of at most this many times the points' mean
  /// spacing (the square root of their bounding box's area per point); the others go back to
  /// the pool. So one plane does not join, say, the toys on a table with the far end of the
  /// floor. 0: off.
  double link_spacings = 2.5;
  /// Trials per plane and the seed of the first (the next planes use the following seeds).
  int max_trials = 2000;
  uint64_t seed = 1;

  void Check() const;
};

struct ExtractedPlane {
  /// n·x + d = 0 with the normal towards the origin (the camera): d > 0 is its distance.
  Plane plane;
  /// Indices into the points, ascending.
  std::vector<int> inliers;
  /// RMS distance of the inliers to the plane (mm).
  double rms_mm = 0;
};

// Planes by inlier count, largest first. Fewer points than a plane needs: none.
// `pixels`: where each point was seen (the left image), for the linking above; nullptr: none.
std::vector<ExtractedPlane> ExtractPlanes(const std::vector<UncertainPoint>& points,
                                          const PlaneSetOptions& options = {},
                                          const std::vector<Eigen::Vector2d>* pixels = nullptr);

// The angle between two planes' normals (deg), 0..90 (orientation ignored).
double PlaneAngleDeg(const Plane& a, const Plane& b);

}  // namespace stereotrack
