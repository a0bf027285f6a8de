#pragma once

// What both planes methods do after RANSAC: each plane's extent (the convex hull of its inliers
// on the plane), its class, and an id that stays while the plane is seen frame after frame.
//
// Class: the up direction is the normal of the largest plane within 45° of `up` (a level rig
// looking ahead has up = -y), or `up` itself where there is none. A plane within
// `horizontal_deg` of it facing up is the floor if it is the lowest such plane and a table
// otherwise; facing down, a ceiling; within `horizontal_deg` of perpendicular, a wall;
// anything else, other.

#include <Eigen/Core>
#include <vector>

#include "stereotrack/planes/plane_set.h"
#include "stereotrack/planes/planes_result.h"

namespace stereotrack {

struct PlaneLabellerOptions {
  /// Up in the rig frame (any length).
  Eigen::Vector3d up = -Eigen::Vector3d::UnitY();
  double horizontal_deg = 15;
  /// A plane keeps its id when within these of one in the previous frame.
  double same_angle_deg = 5;
  double same_offset_fraction = 0.05;

  void Check() const;
};

class PlaneLabeller {
 public:
  explicit PlaneLabeller(const PlaneLabellerOptions& options = {});

  // Fills result->planes from `planes` (largest first) and marks each match's plane:
  // match_of_point[i] is the index into result->matches of point i, which the planes' inliers
  // index.
  void Label(const std::vector<ExtractedPlane>& planes,
             const std::vector<int>& match_of_point,
             PlanesResult* result);
  void Reset();

 private:
  PlaneLabellerOptions options_;
  std::vector<FoundPlane> previous_;
  int next_id_ = 0;
};

}  // namespace stereotrack
