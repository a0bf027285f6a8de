#pragma once

// The ball pipeline behind one interface, so the command, the benchmark and the tests run the
// default method and the reference baseline the same way.

#include <memory>
#include <string>

#include "stereotrack/ball/arm.h"
#include "stereotrack/ball/ball_result.h"
#include "stereotrack/ball/ball_tracker_options.h"
#include "stereotrack/ball/ballistic_model.h"
#include "stereotrack/ball/goal_description.h"
#include "stereotrack/core/frame.h"
#include "stereotrack/core/stereo_rig.h"

namespace stereotrack {

class BallPipeline {
 public:
  virtual ~BallPipeline() = default;
  // One stereo frame (8-bit BGR, the rig's size); frames it cannot use give found = false and
  // a message.
  virtual BallResult Process(const StereoFrame& frame) = 0;
  // Learns the background again from the next frames (the scene changed).
  virtual void RelearnBackground() = 0;
  // Drops the track in hand; the next kick starts a new one.
  virtual void ResetTrack() = 0;
};

// `method`: "default" (BallTracker, with `options`) or "baseline" (BallBaseline). Throws
// Error for another name, and for a goal that the rig does not see.
std::unique_ptr<BallPipeline> CreateBallPipeline(const std::string& method,
                                                 const StereoRig& rig,
                                                 const GoalDescription& goal,
                                                 const BallTrackerOptions& options = {});

// Fills the crossing, the goal check and the arm command of `result` from a filter state (goal
// frame) at result->time_s; `trusted` gates the command.
void PredictForGoal(const GoalDescription& goal,
                    const BallisticModel& model,
                    const BallState& state,
                    const Eigen::Matrix<double, 6, 6>& covariance,
                    bool trusted,
                    BallResult* result);

// A frame of another size than the rig's: the message for it (empty if it fits).
std::string CheckBallFrame(const StereoFrame& frame, const StereoRig& rig);

}  // namespace stereotrack
