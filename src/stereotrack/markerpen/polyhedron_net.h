#pragma once

// A polyhedron's net: its faces laid flat in the plane, joined along edges, so it can be printed
// at true size, cut out and folded. Faces are unfolded along a breadth-first spanning tree of
// their edge adjacency; roots are tried in turn until no two faces overlap. Where every tree
// tried overlaps, the faces are laid out apart on a grid instead (cut out one by one).

#include <Eigen/Core>
#include <vector>

#include "stereotrack/sim/polyhedra.h"

namespace stereotrack::sim {

struct PolyhedronNet {
  /// Per face: the affine map from the body frame to the sheet (mm), valid on the face's plane:
  /// sheet = linear * x + offset.
  struct Placement {
    Eigen::Matrix<double, 2, 3> linear = Eigen::Matrix<double, 2, 3>::Zero();
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();
    Eigen::Vector2d Map(const Eigen::Vector3d& x) const { return linear * x + offset; }
  };
  std::vector<Placement> faces;
  /// Per face its outline on the sheet (its vertices in order).
  std::vector<std::vector<Eigen::Vector2d>> outlines;
  /// True if the faces are joined (an unfolding), false if laid out apart.
  bool joined = false;
  /// The sheet's size (mm), the outlines starting at (0, 0).
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
};

// `margin_mm` around everything.
PolyhedronNet UnfoldPolyhedron(const Polyhedron& body, double margin_mm = 10);

}  // namespace stereotrack::sim
