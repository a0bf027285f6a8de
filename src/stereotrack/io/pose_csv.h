#pragma once

// Pose trajectories as CSV (DESIGN.md trajectory files): `frame,time_s,x_mm,y_mm,z_mm,
// qw,qx,qy,qz,found` with the pose's translation and rotation. The calibration scene's truth
// and `calibrate --poses` write it, so `eval` compares them directly.

#include <string>
#include <vector>

#include "stereotrack/core/rigid3.h"
#include "stereotrack/io/csv.h"

namespace stereotrack {

const std::vector<std::string>& PoseCsvColumns();
std::vector<double> PoseCsvRow(int frame, double time_s, const Rigid3d& pose, bool found);

// The pose of one row of a table with the columns above, each name after `prefix` (e.g.
// "robot_" for robot_x_mm ... robot_qz): the quaternion normalised. Throws Error (naming the
// file, line and column) for a missing or non-numeric cell.
Rigid3d PoseFromCsvRow(const CsvTable& table, int row, const std::string& prefix = "");

}  // namespace stereotrack
