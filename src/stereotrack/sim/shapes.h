#pragma once

// The primitives the renderer intersects, each in its own local frame: a rectangle (z = 0),
// a sphere, a frustum (cylinder and cone alike, along local z) and a convex polyhedron. An
// intersection reports the distance along the ray, the outward normal in the local frame and
// texture coordinates in mm (or radians where a surface wraps around).

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace stereotrack::sim {

struct Ray {
  Eigen::Vector3d origin;
  /// Unit direction.
  Eigen::Vector3d direction;
};

struct LocalHit {
  /// Distance along the ray (> 0).
  double t = 0;
  /// Outward unit normal, local frame.
  Eigen::Vector3d normal;
  /// Texture coordinates (see each shape).
  Eigen::Vector2d uv;
  /// Face index for polyhedra (0 otherwise).
  int face = 0;
};

// A rectangle in the local z = 0 plane from (0, 0) to size; uv = (x, y) in mm. Seen from both
// sides (the normal faces the ray).
struct Rectangle {
  Eigen::Vector2d size_mm{100, 100};
  std::optional<LocalHit> Intersect(const Ray& ray) const;
  double BoundingRadius() const { return 0.5 * size_mm.norm(); }
  Eigen::Vector3d BoundingCentre() const { return {0.5 * size_mm.x(), 0.5 * size_mm.y(), 0}; }
};

// A sphere at the local origin; uv = (longitude, latitude) in radians.
struct Sphere {
  double radius_mm = 110;
  std::optional<LocalHit> Intersect(const Ray& ray) const;
  double BoundingRadius() const { return radius_mm; }
  Eigen::Vector3d BoundingCentre() const { return Eigen::Vector3d::Zero(); }
};

// A solid frustum along local z from z = 0 (radius r0) to z = length (radius r1), closed by
// flat caps; r0 = r1 is a cylinder, r1 = 0 a cone. uv = (angle around z in radians, z in mm);
// caps report face 1 (z = 0) and 2 (z = length), the side face 0.
struct Frustum {
  double radius0_mm = 5;
  double radius1_mm = 5;
  double length_mm = 100;
  std::optional<LocalHit> Intersect(const Ray& ray) const;
  double BoundingRadius() const;
  Eigen::Vector3d BoundingCentre() const { return {0, 0, 0.5 * length_mm}; }
};

// A convex polyhedron as the intersection of half-spaces n·x <= d (n unit, outward); uv are
// the hit point's coordinates in each face's own 2D frame (see FaceFrame).
struct ConvexPolyhedron {
  struct Face {
    Eigen::Vector3d normal;  ///< Outward unit normal.
    double offset = 0;       ///< n·x = offset on the face.
    Eigen::Vector3d origin;  ///< A point of the face: uv = 0 there.
    Eigen::Vector3d u_axis;  ///< Unit in-plane axes: uv = ((x - origin)·u, (x - origin)·v).
    Eigen::Vector3d v_axis;
  };
  std::vector<Face> faces;
  double bounding_radius_mm = 0;
  std::optional<LocalHit> Intersect(const Ray& ray) const;
  double BoundingRadius() const { return bounding_radius_mm; }
  Eigen::Vector3d BoundingCentre() const { return Eigen::Vector3d::Zero(); }
};

}  // namespace stereotrack::sim
