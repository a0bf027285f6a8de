#include "stereotrack/ball/ball_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "stereotrack/ball/arm.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// One estimate row, as far as the metrics need it.
struct EstimateRow {
  double time_s = 0;
  bool crossing = false;
  double cross_y_mm = 0;
  double cross_z_mm = 0;
  double cross_time_s = 0;
  bool command = false;
  double target_deg = 0;
};

bool Filled(const CsvTable& table, int row, const std::string& column) {
  return !table.Text(row, column).empty();
}

}  // namespace

bool IsBallEvaluation(const CsvTable& truth, const CsvTable& estimate) {
  return truth.Has("shot") && truth.Has("cross_time_s") && estimate.Has("cross_time_s") &&
         estimate.Has("arm_valid");
}

BallEvaluation EvaluateBall(const CsvTable& truth,
                            const CsvTable& estimate,
                            const GoalDescription& goal,
                            const BallEvaluationOptions& options) {
  for (const char* column :
       {"frame", "time_s", "shot", "vx_mm_s", "cross_y_mm", "cross_z_mm", "cross_time_s"}) {
    THROW_CHECK(
        truth.Has(column), "eval: the truth has no column '{}' (a ball scene's truth.csv)", column);
  }
  for (const char* column :
       {"frame", "cross_y_mm", "cross_z_mm", "cross_time_s", "arm_valid", "arm_target_deg"}) {
    THROW_CHECK(estimate.Has(column),
                "eval: the estimate has no column '{}' (stereotrack ball's CSV)",
                column);
  }
  std::map<int, EstimateRow> by_frame;
  for (int r = 0; r < estimate.NumRows(); ++r) {
    EstimateRow row;
    row.time_s = estimate.Number(r, "time_s");
    row.crossing = Filled(estimate, r, "cross_time_s");
    if (row.crossing) {
      row.cross_y_mm = estimate.Number(r, "cross_y_mm");
      row.cross_z_mm = estimate.Number(r, "cross_z_mm");
      row.cross_time_s = estimate.Number(r, "cross_time_s");
    }
    row.command = estimate.Number(r, "arm_valid") != 0;
    if (row.command) row.target_deg = estimate.Number(r, "arm_target_deg");
    by_frame[estimate.Integer(r, "frame")] = row;
  }
  // The truth's shots: their frames, kick (first frame with a velocity) and crossing.
  std::map<int, std::vector<int>> frames_of_shot;
  std::map<int, double> kick_of_shot;
  for (int r = 0; r < truth.NumRows(); ++r) {
    const int shot = truth.Integer(r, "shot");
    if (shot < 0) continue;
    frames_of_shot[shot].push_back(r);
    if (!kick_of_shot.count(shot) && truth.Number(r, "vx_mm_s") != 0) {
      kick_of_shot[shot] = truth.Number(r, "time_s");
    }
  }
  const ArmModel arm(goal);
  BallEvaluation evaluation;
  const size_t n_horizons = options.horizons_s.size();
  for (const auto& [shot, rows] : frames_of_shot) {
    if (!kick_of_shot.count(shot)) continue;  // cut off before its kick
    BallShotScore score;
    score.shot = shot;
    score.kick_time_s = kick_of_shot[shot];
    score.cross_time_s = truth.Number(rows.front(), "cross_time_s");
    score.cross_y_mm = truth.Number(rows.front(), "cross_y_mm");
    score.cross_z_mm = truth.Number(rows.front(), "cross_z_mm");
    score.inside_goal = std::abs(score.cross_y_mm) <= 0.5 * goal.goal_width_mm &&
                        score.cross_z_mm >= 0 && score.cross_z_mm <= goal.goal_height_mm;
    // The shot's estimate rows from the kick on, in time order.
    std::vector<EstimateRow> flight;
    for (int r : rows) {
      const auto it = by_frame.find(truth.Integer(r, "frame"));
      if (it != by_frame.end() && it->second.time_s >= score.kick_time_s - 1e-9) {
        flight.push_back(it->second);
      }
    }
    auto latest_at = [&](double time_s) -> const EstimateRow* {
      const EstimateRow* latest = nullptr;
      for (const EstimateRow& row : flight) {
        if (row.time_s > time_s + 1e-9) break;
        if (row.crossing) latest = &row;
      }
      return latest;
    };
    score.point_error_mm.assign(n_horizons, kNaN);
    score.time_error_s.assign(n_horizons, kNaN);
    for (size_t h = 0; h < n_horizons; ++h) {
      const EstimateRow* row = latest_at(score.cross_time_s - options.horizons_s[h]);
      if (!row) continue;
      score.point_error_mm[h] =
          std::hypot(row->cross_y_mm - score.cross_y_mm, row->cross_z_mm - score.cross_z_mm);
      score.time_error_s[h] = std::abs(row->cross_time_s - score.cross_time_s);
    }
    const EstimateRow* early = latest_at(score.kick_time_s + options.usable_after_kick_s);
    score.usable_in_time =
        early && std::hypot(early->cross_y_mm - score.cross_y_mm,
                            early->cross_z_mm - score.cross_z_mm) <= options.usable_mm;
    // The arm: at home at the kick, following the latest command that has reached it.
    const double flight_s = score.cross_time_s - score.kick_time_s;
    score.arm_allowed =
        score.inside_goal && arm.InReach(score.cross_y_mm, score.cross_z_mm) &&
        arm.TurnTime(arm.home_deg(), arm.AngleTo(score.cross_y_mm, score.cross_z_mm)) <= flight_s;
    ArmSimulator simulator(arm);
    double t = score.kick_time_s;
    double target = arm.home_deg();
    for (const EstimateRow& row : flight) {
      const double arrives = row.time_s + options.command_latency_s;
      if (arrives >= score.cross_time_s) break;
      if (!row.command) continue;
      simulator.Step(arrives - t, target);
      t = arrives;
      target = row.target_deg;
    }
    simulator.Step(score.cross_time_s - t, target);
    score.saved = arm.Blocks(simulator.angle_deg(), score.cross_y_mm, score.cross_z_mm);
    evaluation.usable_in_time += score.usable_in_time;
    evaluation.arm_allowed += score.arm_allowed;
    evaluation.saved_allowed += score.arm_allowed && score.saved;
    evaluation.saved += score.saved;
    evaluation.shots.push_back(score);
  }
  for (size_t h = 0; h < n_horizons; ++h) {
    BallHorizon horizon;
    horizon.horizon_s = options.horizons_s[h];
    std::vector<double> points, times, found_points;
    int within_20 = 0, within_50 = 0, time_5 = 0;
    for (const BallShotScore& s : evaluation.shots) {
      if (s.cross_time_s - horizon.horizon_s - s.kick_time_s < options.min_flight_before_s)
        continue;
      ++horizon.shots;
      const double e = s.point_error_mm[h];
      const bool predicted = !std::isnan(e);
      horizon.predicted += predicted;
      points.push_back(predicted ? e : kInf);
      times.push_back(predicted ? s.time_error_s[h] : kInf);
      if (predicted) found_points.push_back(e);
      within_20 += predicted && e <= 20;
      within_50 += predicted && e <= 50;
      time_5 += predicted && s.time_error_s[h] <= 0.005;
    }
    if (horizon.shots > 0) {
      horizon.within_20mm = double(within_20) / horizon.shots;
      horizon.within_50mm = double(within_50) / horizon.shots;
      horizon.time_within_5ms = double(time_5) / horizon.shots;
      horizon.point_p95_mm = Quantile(points, 0.95);
      horizon.time_p95_s = Quantile(times, 0.95);
    }
    horizon.point_mm = Summarise(found_points);
    evaluation.horizons.push_back(horizon);
  }
  return evaluation;
}

}  // namespace stereotrack
