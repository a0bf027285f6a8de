#pragma once

// What the benchmarks of `stereotrack bench` share: the arguments, and the memory floor.

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stereotrack/core/frame.h"

namespace stereotrack::apps {

struct BenchArgs {
  std::string pipeline;
  std::string input;
  /// Frames to use; 0: the pipeline's default.
  int frames = 0;
  int threads = 1;
  int repeats = 5;
  /// Shortest timed run of the default method (s).
  double min_seconds = 0.3;
  /// markerpen: also two cameras (a second one 250 mm to the right).
  bool rig = false;
  bool json = false;
};

using Clock = std::chrono::steady_clock;

// Reading both frames of every pair once: the rate no method can beat.
double MemoryFloorFps(const std::vector<StereoFrame>& frames);

// The lines the pen's and the ball's bench texts start with (what ran; the baseline's, the
// default method's and its tracking rate; the ratio), and the memory floor's closing line.
std::string TrackerBenchHead(const nlohmann::json& result);
std::string MemoryFloorLine(const nlohmann::json& result);

// bench pen: the baseline and the default method on the same pairs (rendered handwriting, or
// the pairs of --input DIR, played forwards and back), with the default method's tracking and
// acquisition rates.
nlohmann::json BenchPen(const BenchArgs& args);
std::string PenBenchText(const nlohmann::json& result);

// bench ball: the baseline and the default method on the same shots (the frames of --input DIR,
// or one shot rendered in memory), with the default method's tracking rate and per-frame
// latency percentiles.
nlohmann::json BenchBall(const BenchArgs& args);
std::string BallBenchText(const nlohmann::json& result);

// bench planes: both methods on the same pairs (rendered room frames at 1280x720 and their
// 640x480 centre crops, or the pairs of --input DIR).
nlohmann::json BenchPlanes(const BenchArgs& args);
std::string PlanesBenchText(const nlohmann::json& result);

// bench markerpen: baseline, default (tracking), default acquiring every frame and default
// without the border-line corners, on the same rendered frames, with their tip errors.
nlohmann::json BenchMarkerPen(const BenchArgs& args);
std::string MarkerPenBenchText(const nlohmann::json& result);

}  // namespace stereotrack::apps
