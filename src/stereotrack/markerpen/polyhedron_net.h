#pragma once

// A polyhedron's net: its faces laid flat in the plane, joined along edges, so it can be printed
// at true size, cut out and folded. Faces are unfolded along a breadth-first spanning tree of
// their edge adjacency; roots are tried in turn until no two faces overlap. Where every tree
// tried overlaps, the faces are laid out apart on a grid instead (cut out one by one).

#include <Eigen/Core>
#include <map>
#include <utility>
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

// The pieces an unfolding is built from, for other layouts of the same faces (net_pages.h).
//
// The face's own isometry onto the sheet as seen from outside the body, the sheet's y running
// down (as in SVG, PDF and images): x along its first edge.
PolyhedronNet::Placement FlattenFace(const Polyhedron& body, int face);
// `p` moved rigidly in the plane so that body points a, b land where `target` puts them.
PolyhedronNet::Placement AttachFace(const PolyhedronNet::Placement& p,
                                    const PolyhedronNet::Placement& target,
                                    const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b);
// The face's vertices on the sheet, in order.
std::vector<Eigen::Vector2d> FaceOutline(const Polyhedron& body,
                                         int face,
                                         const PolyhedronNet::Placement& p);
// Per edge (its two vertex ids, smaller first) the faces that meet there (two on a closed body).
std::map<std::pair<int, int>, std::vector<int>> FacesByEdge(const Polyhedron& body);
// Whether two convex polygons overlap by more than a touch (shared edges do not count).
bool ConvexPolygonsOverlap(const std::vector<Eigen::Vector2d>& a,
                           const std::vector<Eigen::Vector2d>& b);

}  // namespace stereotrack::sim
