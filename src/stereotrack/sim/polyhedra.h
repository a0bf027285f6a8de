#pragma once

// Convex polyhedra for marker bodies: the truncated icosahedron of the marker pen (12
// pentagons + 20 hexagons, 60 vertices), the dodecahedron and the cube, built from their
// exact geometry by one construction: face normals from a symmetry set, each face's plane
// through its farthest vertices.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace stereotrack::sim {

struct Polyhedron {
  std::vector<Eigen::Vector3d> vertices;
  struct Face {
    Eigen::Vector3d normal;       ///< Outward unit normal.
    double offset = 0;            ///< normal · x on the face.
    Eigen::Vector3d centre;       ///< Centroid of the face's vertices.
    std::vector<int> vertex_ids;  ///< The face's vertices, counter-clockwise seen from outside.
  };
  std::vector<Face> faces;
  double edge_mm = 0;

  // The largest distance of a vertex from the centre.
  double Circumradius() const;
  // Radius of the face's inscribed circle (distance from its centre to its nearest edge).
  double Inradius(int face) const;
};

// Truncated icosahedron with the given edge length, centred at the origin. Faces 0..11 are
// the pentagons, 12..31 the hexagons.
Polyhedron TruncatedIcosahedron(double edge_mm);
// Regular dodecahedron (12 pentagons) and cube (6 squares) with the given edge length.
Polyhedron Dodecahedron(double edge_mm);
Polyhedron Cube(double edge_mm);

}  // namespace stereotrack::sim
