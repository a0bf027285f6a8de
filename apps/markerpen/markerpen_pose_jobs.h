#pragma once

// The offline subcommands of `stereotrack markerpen` that work from recorded poses (a
// `markerpen track` CSV): calibrate-tip (the tip by pivot calibration), calibrate-robot
// (robot_from_camera from point pairs or from hand-eye stations) and teach (a robot path and its
// URScript). Each reads its files, calls the library and prints a summary (or JSON).

#include <string>

#include "stereotrack/markerpen/teach_path.h"
#include "stereotrack/markerpen/ur_script.h"

namespace stereotrack::apps {

// markerpen calibrate-tip.
struct TipArgs {
  /// The poses recorded while the tip rests in a dimple (a `markerpen track` CSV).
  std::string poses;
  /// markerpen.yaml to start from (needed with `out`).
  std::string model;
  /// markerpen.yaml to write with the calibrated tip; empty: print only.
  std::string out;
  /// Poses whose tip lies farther than this from the pivot are outliers (mm).
  double max_residual_mm = 1.0;
  /// The fewest degrees the pen must turn about the tip.
  double min_rotation_deg = 15;
  /// Print the summary as JSON.
  bool json = false;
};

// markerpen calibrate-robot: exactly one of `pairs` and `stations`.
struct RobotArgs {
  /// Tip positions in the camera and the robot (camera_x_mm ... robot_z_mm), one row a pair.
  std::string pairs;
  /// Full poses: the pen in the camera (x_mm ... qz) and the gripper in the base (robot_...).
  std::string stations;
  /// robot_from_camera.yaml to write; empty: print only.
  std::string out;
  /// Pairs farther off than this after the fit are outliers (mm).
  double max_residual_mm = 2.0;
  /// Print the summary as JSON.
  bool json = false;
};

// markerpen teach: at least one of `out` and `urscript`.
struct TeachArgs {
  /// The recorded poses (a `markerpen track` CSV).
  std::string poses;
  /// markerpen.yaml, for the tip.
  std::string model;
  /// robot_from_camera.yaml of calibrate-robot; empty: the path stays in the camera frame.
  std::string robot;
  /// The path as CSV; empty: not written.
  std::string out;
  /// The path as URScript; empty: not written.
  std::string urscript;
  /// How the path is smoothed and thinned.
  TeachPathOptions path;
  /// The URScript's speeds and blends.
  UrScriptOptions ur;
};

void RunCalibrateTip(const TipArgs& args);
void RunCalibrateRobot(const RobotArgs& args);
void RunTeach(const TeachArgs& args);

}  // namespace stereotrack::apps
