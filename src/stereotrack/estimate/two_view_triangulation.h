#pragma once

// Triangulation of a point matched in two calibrated views, by a method chosen per use (the
// planes issue compares them): the midpoint of the two rays; DLT, the linear least-squares
// solution of the four projection equations; iterative DLT (Hartley and Sturm 1997: the
// equations reweighted by the point's depth until it settles); and the optimal method
// (Lindstrom 2010, "niter2": the two image points moved the least, in the normalised image
// planes, onto an exactly epipolar pair, whose rays then meet). Inputs are undistorted
// normalised coordinates (x / z, y / z), so a caller removes the lens distortion of the matched
// points only.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "stereotrack/core/rigid3.h"

namespace stereotrack {

enum class TriangulationMethod { kMidpoint, kDlt, kIterativeDlt, kOptimal };

// "midpoint", "dlt", "iterative-dlt", "optimal".
const char* Name(TriangulationMethod method);
// Throws UsageError naming the choices for another name.
TriangulationMethod ParseTriangulationMethod(const std::string& name);

// The point in the left camera's frame (mm, the units of right_from_left); nothing where the
// rays are (nearly) parallel or the point lies behind either camera.
std::optional<Eigen::Vector3d> Triangulate(TriangulationMethod method,
                                           const Eigen::Vector2d& left,
                                           const Eigen::Vector2d& right,
                                           const Rigid3d& right_from_left);

}  // namespace stereotrack
