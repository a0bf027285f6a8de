#pragma once

// The `ball` scene: shots at a football goal (7.32 x 2.44 m) from a zone 6..11 m in front of
// it, seen by the goalkeeper's ZED-like rig behind the goal line. Each shot: the ball rests on
// its spot, is kicked at 15..30 m/s towards a point in or near the goal, flies with gravity and
// quadratic air drag (bouncing on the grass), crosses the goal plane, and is gone before the
// next shot.
//
// Goal frame (the pipeline's issue): origin at the middle of the goal line on the ground, x
// into the field, y along the goal line to the left as seen from the goal, z up.

#include <cstdint>
#include <string>
#include <vector>

#include "stereotrack/calib/board.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/sim/scene.h"

namespace stereotrack::sim {

// In a bounce on the grass the ball keeps this share of its vertical speed, and this share of
// its horizontal speed.
constexpr double kBallRestitution = 0.6;
constexpr double kBallBounceFriction = 0.8;
/// Meeting the grass slower than this (mm/s), the ball rolls on instead of bouncing.
constexpr double kBallRollingSpeed = 300;

struct BallSceneOptions {
  /// Number of shots.
  int shots = 3;
  /// Seed of the kick spots, targets, speeds and spins.
  uint64_t seed = 1;
  /// Ball (size 5) and goal.
  double ball_diameter_mm = 220;
  double ball_mass_kg = 0.43;
  double drag_coefficient = 0.25;
  /// Each shot spins at a rate drawn from 0..max_spin_rad_s about a random axis (the texture
  /// turns with it). With `magnus` the spin also bends the flight: a = c (omega x v), c = rho A
  /// r / (2 m), the lift of a lift coefficient equal to the spin parameter r |omega| / |v| (the
  /// usual low-spin approximation for a football; 60 rad/s at 20 m/s bends by about 7 m/s^2).
  double max_spin_rad_s = 60;
  bool magnus = false;
  double goal_width_mm = 7320;
  double goal_height_mm = 2440;
  /// Kick speed range (m/s) and distance range of the kick spot from the goal line (mm).
  double min_speed_m_s = 15;
  double max_speed_m_s = 30;
  double min_distance_mm = 6000;
  double max_distance_mm = 11000;
  /// The ball rests on its spot this long before the kick, and the scene waits this long after
  /// it crossed (s).
  double rest_s = 0.3;
  double gap_s = 0.2;
  /// The rig: its centre in the goal frame (mm) and how far it looks down (degrees).
  Eigen::Vector3d rig_position_mm = Eigen::Vector3d(-500, 0, 1300);
  double rig_pitch_deg = 8;
  /// Distractors: a second ball lying still on the grass, and a person walking across the
  /// field behind the kick zone.
  bool second_ball = false;
  bool walker = false;
  /// Objects of random shape and colour (half of them white, like the ball) far out on the field.
  int clutter = 0;
  /// A calibration board (board.h's string, e.g. chessboard:9x6:100; empty: none) lying flat on
  /// the grass for `stereotrack goal`, as GoalFromBoard expects it: its first corner row along
  /// the goal line towards the goal's left (+y), its columns into the field (+x), its first
  /// inner corner at ground_board_origin_mm in the goal frame.
  std::string ground_board;
  Eigen::Vector3d ground_board_origin_mm = Eigen::Vector3d(2500, -400, 0);

  void Check() const;
};

// One simulated instant of the ball, in the goal frame.
struct BallState {
  int shot = -1;             ///< -1 between shots (no ball).
  bool in_flight = false;    ///< Kicked and not yet past the goal line.
  Eigen::Vector3d position;  ///< Centre (mm).
  Eigen::Vector3d velocity;  ///< mm/s.
  Eigen::Quaterniond spin_rotation = Eigen::Quaterniond::Identity();  ///< Texture orientation.
};

// The Magnus coefficient c of BallSceneOptions::magnus (dimensionless: omega in rad/s times
// v in mm/s gives mm/s^2).
double MagnusCoefficient(const BallSceneOptions& options);

// A shot's flight, integrated once with a fine step.
struct Shot {
  double kick_time_s = 0;  ///< When the ball leaves its spot.
  double end_time_s = 0;   ///< When the shot ends (the ball is removed).
  Eigen::Vector3d spot;    ///< Resting centre before the kick.
  Eigen::Vector3d cross;   ///< Where the centre crosses the goal plane x = 0.
  double cross_time_s = 0;
  Eigen::Vector3d spin_axis;  ///< Unit, goal frame; constant through the flight.
  double spin_rad_s = 0;
  std::vector<double> times;  ///< Flight samples (s from the kick) with their states.
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> velocities;
};

class BallScene {
 public:
  explicit BallScene(const BallSceneOptions& options, const StereoRig& rig);

  double Duration() const { return shots_.back().end_time_s; }
  const std::vector<Shot>& shots() const { return shots_; }
  const Rigid3d& GoalFromRig() const { return goal_from_rig_; }
  BallState StateAt(double time_s) const;
  Scene SceneAt(double time_s) const;
  // True if the whole ball is inside both images.
  bool BallInView(const BallState& state) const;
  // True if, at `time_s`, something stands between a camera and the ball: more than one of five
  // rays from that camera to points across the ball's disc (its centre, and 0.7 radii out
  // along the image axes) hits the goal frame, the walker or clutter first. From a rig behind
  // and above the goal, a shot can fly along the crossbar's image for much of its flight.
  bool BallHidden(double time_s) const;

 private:
  BallSceneOptions options_;
  StereoRig rig_;
  Rigid3d goal_from_rig_;
  std::vector<Shot> shots_;
  Texture grass_;
  BoardSpec ground_board_spec_;
  Texture ground_board_;
  Texture stand_;
  Texture ball_;
};

}  // namespace stereotrack::sim
