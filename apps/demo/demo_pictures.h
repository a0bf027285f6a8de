#pragma once

// The demo's pictures from a scene's truth.csv and a pipeline's CSV (rows matched by frame):
// the handwriting as captured over the truth, and the ball's shots with their crossings.

#include <opencv2/core.hpp>

#include "stereotrack/ball/goal_description.h"
#include "stereotrack/io/csv.h"

namespace stereotrack::apps {

cv::Mat HandwritingPicture(const CsvTable& truth, const CsvTable& trace);

// Each shot's true flight, the tracked positions, and the prediction 100 ms before crossing.
cv::Mat BallShotsPicture(const CsvTable& truth, const CsvTable& balls, const GoalDescription& goal);

}  // namespace stereotrack::apps
