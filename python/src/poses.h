#pragma once

// Poses between Python and the library: a Rigid3d is a 4x4 homogeneous matrix in Python
// ([R t; 0 0 0 1], mm), as OpenCV and Open3D users hold them.

#include <Eigen/Core>
#include <string>

#include "stereotrack/core/rigid3.h"

namespace stereotrack::python {

Eigen::Matrix4d MatrixFromPose(const Rigid3d& pose);
// Throws UsageError (naming `what`) unless the top-left 3x3 is a rotation (within 1e-6) and
// the last row 0 0 0 1.
Rigid3d PoseFromMatrix(const Eigen::Matrix4d& matrix, const std::string& what);

}  // namespace stereotrack::python
