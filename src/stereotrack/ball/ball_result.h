#pragma once

// What the ball pipeline reports for one stereo frame: the ball (measured and filtered), where
// and when it will cross the goal plane, and the command for the arm. Everything in the goal
// frame of goal.yaml.

#include <Eigen/Core>
#include <array>
#include <string>

namespace stereotrack {

struct ArmCommand {
  /// Sent only from a trusted track (enough measurements, a crossing known well enough).
  bool valid = false;
  /// Where to point the arm (degrees, goal.yaml's convention), and the time to the crossing.
  double target_deg = 0;
  double time_left_s = 0;
  /// The rod reaches the crossing point, and can turn there from its home angle in time.
  bool reachable = false;
};

struct BallResult {
  int frame = 0;
  double time_s = 0;
  /// The ball was measured in both images in this frame and accepted by the filter.
  bool found = false;
  /// A track exists: position and velocity are the filter's (predicted through missed frames).
  bool tracking = false;
  /// Track number (from 0), -1 without a track.
  int track = -1;
  /// Frames in the track with a measurement, and missed in a row.
  int updates = 0;
  int missed = 0;
  /// Why nothing was found, or what happened (empty otherwise).
  std::string message;
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mm_s = Eigen::Vector3d::Zero();
  /// Standard deviations of the filtered position (mm).
  Eigen::Vector3d position_sigma_mm = Eigen::Vector3d::Zero();
  /// The measurement of this frame (when found).
  Eigen::Vector3d measured_mm = Eigen::Vector3d::Zero();
  /// The predicted crossing of the goal plane (when crossing).
  bool crossing = false;
  double cross_y_mm = 0;
  double cross_z_mm = 0;
  double cross_time_s = 0;                                ///< from the start of the stream
  Eigen::Vector3d cross_sigma = Eigen::Vector3d::Zero();  ///< y, z (mm), time (s)
  bool inside_goal = false;
  ArmCommand arm;
  /// The ball's centre in each raw image and its radius there (px), when measured.
  std::array<Eigen::Vector2d, 2> centre_px{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<bool, 2> seen{false, false};
  double radius_px = 0;
  /// The whole frame was searched (no track to predict a window from).
  bool acquiring = false;
};

}  // namespace stereotrack
