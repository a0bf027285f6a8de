#include "stereotrack/ball/ball_pipeline.h"

#include <cmath>

#include "stereotrack/ball/ball_baseline.h"
#include "stereotrack/ball/ball_tracker.h"
#include "stereotrack/ball/goal_crossing.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

std::unique_ptr<BallPipeline> CreateBallPipeline(const std::string& method,
                                                 const StereoRig& rig,
                                                 const GoalDescription& goal,
                                                 const BallTrackerOptions& options) {
  if (method == "default") return std::make_unique<BallTracker>(rig, goal, options);
  if (method == "baseline") return std::make_unique<BallBaseline>(rig, goal);
  throw UsageError(fmt::format("ball: --method must be default or baseline, got '{}'", method));
}

void PredictForGoal(const GoalDescription& goal,
                    const BallisticModel& model,
                    const BallState& state,
                    const Eigen::Matrix<double, 6, 6>& covariance,
                    bool trusted,
                    BallResult* result) {
  result->position_mm = state.head<3>();
  result->velocity_mm_s = state.tail<3>();
  result->position_sigma_mm = covariance.diagonal().head<3>().cwiseSqrt();
  const std::optional<GoalCrossing> crossing = PredictGoalCrossing(model, state, covariance);
  result->crossing = crossing.has_value();
  if (!crossing) return;
  result->cross_y_mm = crossing->y_mm;
  result->cross_z_mm = crossing->z_mm;
  result->cross_time_s = result->time_s + crossing->time_left_s;
  result->cross_sigma = crossing->covariance.diagonal().cwiseSqrt();
  result->inside_goal = std::abs(crossing->y_mm) <= 0.5 * goal.goal_width_mm &&
                        crossing->z_mm >= 0 && crossing->z_mm <= goal.goal_height_mm;
  const ArmModel arm(goal);
  ArmCommand& command = result->arm;
  command.valid = trusted;
  command.target_deg = arm.AngleTo(crossing->y_mm, crossing->z_mm);
  command.time_left_s = crossing->time_left_s;
  command.reachable = arm.InReach(crossing->y_mm, crossing->z_mm) &&
                      arm.TurnTime(arm.home_deg(), command.target_deg) <= crossing->time_left_s;
}

std::string CheckBallFrame(const StereoFrame& frame, const StereoRig& rig) {
  const cv::Size size = rig.image_size();
  for (const cv::Mat* image : {&frame.left, &frame.right}) {
    if (image->empty()) return "an image is missing";
    if (image->type() != CV_8UC3) return "the images must be 8-bit BGR";
    if (image->size() != size) {
      return fmt::format("the images are {}x{}, the rig was calibrated for {}x{}",
                         image->cols,
                         image->rows,
                         size.width,
                         size.height);
    }
  }
  return "";
}

}  // namespace stereotrack
