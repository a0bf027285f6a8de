#pragma once

// The ball pipeline's own metrics (issue "ball"), from a ball scene's truth.csv (its shots,
// each with the true crossing point and time) and the pipeline's CSV, rows matched by frame:
// per shot, the error of the latest crossing prediction available at given times before the
// crossing; the share of shots with a usable prediction soon after the kick; and the save
// rate of the arm of goal.yaml driven by the CSV's commands, simulated against the truth.

#include <vector>

#include "stereotrack/ball/goal_description.h"
#include "stereotrack/eval/evaluation.h"
#include "stereotrack/io/csv.h"

namespace stereotrack {

struct BallEvaluationOptions {
  /// Times before the crossing at which the predictions are scored (s).
  std::vector<double> horizons_s = {0.3, 0.2, 0.15, 0.1, 0.05};
  /// A shot counts at a horizon if it was kicked at least this long before it (s): time to be
  /// seen in three frames.
  double min_flight_before_s = 0.05;
  /// "Usable" first prediction: within this of the true crossing point (mm), this soon after
  /// the kick (s).
  double usable_mm = 100;
  double usable_after_kick_s = 0.15;
  /// A command reaches the arm this long after its frame (s).
  double command_latency_s = 0.002;
};

struct BallShotScore {
  int shot = 0;
  double kick_time_s = 0;
  double cross_time_s = 0;
  double cross_y_mm = 0;
  double cross_z_mm = 0;
  bool inside_goal = false;
  /// Per horizon: crossing point (mm) and time (s) error of the latest prediction, NaN where
  /// there was none or the shot does not count there.
  std::vector<double> point_error_mm;
  std::vector<double> time_error_s;
  /// The latest prediction at kick + usable_after_kick_s is within usable_mm.
  bool usable_in_time = false;
  /// The arm could block it: into the goal, in reach, and a turn from home in the flight time.
  bool arm_allowed = false;
  /// The simulated arm blocked it.
  bool saved = false;
};

struct BallHorizon {
  double horizon_s = 0;
  /// Shots kicked long enough before this time, and of those with a prediction then.
  int shots = 0;
  int predicted = 0;
  /// Shares of the counted shots (a missing prediction is a miss).
  double within_20mm = 0;
  double within_50mm = 0;
  double time_within_5ms = 0;
  /// 95th percentile over the counted shots, infinite when more than 5 % lack a prediction.
  double point_p95_mm = 0;
  double time_p95_s = 0;
  /// Over the shots with a prediction.
  ErrorStats point_mm;
};

struct BallEvaluation {
  std::vector<BallShotScore> shots;
  std::vector<BallHorizon> horizons;
  int usable_in_time = 0;
  int arm_allowed = 0;
  int saved_allowed = 0;
  int saved = 0;

  double UsableShare() const { return shots.empty() ? 0.0 : double(usable_in_time) / shots.size(); }
  double SaveRate() const { return arm_allowed ? double(saved_allowed) / arm_allowed : 0.0; }
};

// True if the tables look like a ball scene and a ball CSV (truth: shot, cross_time_s;
// estimate: cross_time_s, arm_valid).
bool IsBallEvaluation(const CsvTable& truth, const CsvTable& estimate);

// Throws Error if a needed column is missing or a cell is not a number.
BallEvaluation EvaluateBall(const CsvTable& truth,
                            const CsvTable& estimate,
                            const GoalDescription& goal,
                            const BallEvaluationOptions& options = {});

}  // namespace stereotrack
