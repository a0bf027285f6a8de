#pragma once

// stereotrack ball: runs the ball pipeline over a stereo stream through the runner, writes the
// CSV (flushed row by row, so an interrupted run leaves a valid file) and sends the arm commands
// as JSON lines to the outputs asked for (file, TCP, UDP, serial), none of which may stall the
// loop.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stereotrack/ball/ball_result.h"
#include "stereotrack/ball/ball_tracker_options.h"
#include "stereotrack/io/line_outputs.h"
#include "common/stream_flags.h"
#include "stereotrack/runner/runner.h"

namespace stereotrack::apps {

struct BallJob {
  /// A simulated (or recorded) folder: rig.yaml, goal.yaml, left/, right/.
  std::string input;
  std::string rig;
  std::string goal;
  std::string left;
  std::string right;
  std::string method = "default";
  /// The default method's settings (--lift sets options.filter.lift_prior_mm_s2).
  BallTrackerOptions options;
  double fps = 60;
  std::string out;
  /// A window with the overlay (--view), and/or the overlay as a video (.mp4 or .avi).
  bool view = false;
  std::string overlay;
  /// Where the arm commands go (JSON lines).
  LineOutputOptions outputs;
  RunnerOptions runner;
  ReplayOptions replay;
  /// Report the latency and per-stage percentiles.
  bool stats = false;
};

// The CSV's columns (the first 13 are those of a ball scene's truth.csv).
const std::vector<std::string>& BallColumns();

// The JSON line an arm command is sent as (README shows an example).
std::string BallCommandLine(const BallResult& result);

// Throws Error for bad files (naming them); frames the pipeline cannot use are rows with
// found = 0. Returns the summary that --json prints.
nlohmann::json RunBall(const BallJob& job);

}  // namespace stereotrack::apps
