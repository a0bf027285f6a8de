#pragma once

// Lines in 3D for the pen's axis: the line where two planes through two camera centres meet
// (each plane is what one image's axis line back-projects to), the closest points of a ray to
// a line, and where a ray first meets a cylinder around a line.

#include <Eigen/Core>
#include <optional>

namespace stereotrack {

struct Line3 {
  /// A point on the line.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// Unit direction.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

// The planes through `centre_a` with normal `normal_a` and through `centre_b` with normal
// `normal_b` meet in a line; the returned point is the one closest to `near`. nullopt when the
// planes are within `min_angle_rad` of parallel.
std::optional<Line3> IntersectPlanes(const Eigen::Vector3d& centre_a,
                                     const Eigen::Vector3d& normal_a,
                                     const Eigen::Vector3d& centre_b,
                                     const Eigen::Vector3d& normal_b,
                                     const Eigen::Vector3d& near,
                                     double min_angle_rad);

// Parameter s along `line` of the point closest to the ray origin + t·direction (t >= 0);
// nullopt when the ray is parallel to the line.
std::optional<double> ClosestOnLine(const Line3& line,
                                    const Eigen::Vector3d& ray_origin,
                                    const Eigen::Vector3d& ray_direction);

// Parameter s along `line` (the cylinder's axis) of the first point where the ray enters the
// cylinder of `radius` around it; nullopt if the ray misses it or starts inside.
std::optional<double> RayEntersCylinder(const Line3& line,
                                        double radius,
                                        const Eigen::Vector3d& ray_origin,
                                        const Eigen::Vector3d& ray_direction);

}  // namespace stereotrack
