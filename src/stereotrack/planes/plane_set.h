#pragma once

// Several planes in one point cloud: the plane with the most support is found, its points
// removed, again for the next, until a plane has too few; then near-duplicates (the same
// surface found twice, e.g. split by noise) are merged and refitted. Points carry their own
// uncertainty (stereo depth error grows with depth squared), so one threshold in sigmas serves
// near and far surfaces.
//
// Without image positions each plane is plain RANSAC's (the reference method). With them, a
// plane must also be one piece of surface in the image: its inliers are linked to their
// neighbours there and only the largest linked group counts. A link test (the images agree
// along the link under the plane, say) keeps a plane from joining surfaces that happen to be
// coplanar: on Middlebury's Playtable a plane through the near carpet and the far chair seats
// holds more points than the carpet's own plane, and only the images between them tell.
// Then each plane is the best of several candidates (MSAC's top hypotheses from samples drawn
// across the image and within small neighbourhoods), each refined on its linked group.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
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
  /// With a link test as well, the links reach this many spacings, and each must pass it.
  double tested_link_spacings = 6;
  /// Each inlier links to its link_neighbours nearest inliers within reach (among its twice
  /// as many nearest points).
  int link_neighbours = 8;
  /// With image positions: hypotheses drawn per plane (at most four per point left; the
  /// share local_fraction of them from a point and two of its local_neighbours nearest in the
  /// image), the best `candidates` of them by MSAC score refined `refinements` times on their
  /// groups linked by distance; the largest group through the link test wins.
  int hypotheses = 500;
  double local_fraction = 0.5;
  int local_neighbours = 10;
  int candidates = 6;
  int refinements = 2;
  /// The winner's other linked groups of at least piece_points points whose own plane lies
  /// within piece_angle_deg of its largest group's join it: one surface seen on both sides of
  /// something in front of it (a table leg before the floor).
  int piece_points = 10;
  double piece_angle_deg = 1;
  /// Each plane's final fit to its inliers: Tukey's biweight with this constant (sigmas), so
  /// that the few inliers a few sigmas off do not tilt it; 0: weighted least squares.
  double refit_tukey_c = 4.685;
  /// Plain RANSAC's trials per plane (no image positions) and the seed of the first plane
  /// (the next planes use the following seeds).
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

// Whether points i and j can lie on one piece of `plane` (their pixels are the ones given).
using PlaneLinkTest = std::function<bool(const Plane& plane, int i, int j)>;

// Planes by inlier count, largest first. Fewer points than a plane needs: none.
// `pixels`: where each point was seen (the left image), for the linking above; nullptr: none.
// `link_test`: with pixels, what a link must pass; empty: distance alone.
std::vector<ExtractedPlane> ExtractPlanes(const std::vector<UncertainPoint>& points,
                                          const PlaneSetOptions& options = {},
                                          const std::vector<Eigen::Vector2d>* pixels = nullptr,
                                          const PlaneLinkTest& link_test = {});

// The angle between two planes' normals (deg), 0..90 (orientation ignored).
double PlaneAngleDeg(const Plane& a, const Plane& b);

}  // namespace stereotrack
