#pragma once

// What each simulated scene contributes to `stereotrack simulate`: its frames, the scene at
// any instant of a frame's exposure, its truth row, and its own files (pen.yaml, ...). The
// rendering loop, the folder layout and the noise seeds are shared (simulate_command.cc).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stereotrack/ball/ball_scene.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/pen/hershey_font.h"
#include "stereotrack/pen/pen_scene.h"
#include "stereotrack/pen/text_handwriting.h"
#include "stereotrack/planes/planes_scene.h"
#include "stereotrack/sim/calibration_scene.h"
#include "stereotrack/sim/scene.h"

namespace stereotrack::apps {

struct SceneRecipe {
  /// The cameras that film it (a mono scene uses the left one only).
  StereoRig rig;
  /// One camera (cam/, camera.yaml) instead of the rig (left/, right/, rig.yaml).
  bool mono = false;
  int frames = 0;
  double fps = 30;
  std::vector<std::string> truth_columns;
  /// The scene at time t (s) within frame `frame`'s exposure.
  std::function<sim::Scene(int frame, double time_s)> scene_at;
  /// The truth rows of a frame (one per object; a cell per truth column).
  std::function<std::vector<std::vector<std::string>>(int frame, double time_s)> truth_rows;
  /// Writes the scene's own files into the output folder, and its parameters into scene.yaml.
  std::function<void(const std::string& folder, cv::FileStorage& scene_yaml)> write_files;
  /// One line for the user.
  std::string description;
};

struct CalibrationSceneArgs {
  sim::CalibrationSceneOptions options;
};

struct PenSceneArgs {
  sim::PenSceneOptions options;
  /// A tablet recording (SVC); empty: the built-in loops.
  std::string trajectory;
  /// The ruler test's two 50 mm lines instead of a recording.
  bool ruler = false;
  /// A pivot about the tip (for tip calibration) instead of a recording.
  bool pivot = false;
  /// A pen of its own per seed (sim::RandomPen) in place of options.pen.
  bool random_pen = false;
  /// Text written in a single-stroke font (a Hershey .jhf file) instead of a recording.
  std::string text;
  std::string font = kDefaultHersheyFont;
  sim::TextHandwritingOptions writing;
};

struct BallSceneArgs {
  sim::BallSceneOptions options;
  /// The rig this far behind the goal line and this high (m), on the goal's centre line and
  /// pitched down at the middle of the kick zone, a metre above the grass; absent: the
  /// options' own placement.
  std::optional<double> rig_behind_m;
  std::optional<double> rig_height_m;
};

struct MarkerPenSceneArgs {
  sim::MarkerPenSceneOptions options;
  /// A second camera this far to the right of the first (mm), turned in towards the pen; 0:
  /// one camera.
  double stereo_baseline_mm = 0;
};

struct PlanesSceneArgs {
  sim::PlanesSceneOptions options;
};

// `frames` 0 means the scene's natural length (the recording for the pen, the shots for the
// ball); `fps` 0 the scene's own rate (30, or 60 for the ball's ZED-like rig).
SceneRecipe CalibrationRecipe(const CalibrationSceneArgs& args,
                              int frames,
                              double fps,
                              uint64_t seed);
SceneRecipe PenRecipe(const PenSceneArgs& args, int frames, double fps, uint64_t seed);
SceneRecipe BallRecipe(const BallSceneArgs& args, int frames, double fps, uint64_t seed);
SceneRecipe PlanesRecipe(const PlanesSceneArgs& args, int frames, double fps, uint64_t seed);
SceneRecipe MarkerPenRecipe(const MarkerPenSceneArgs& args, int frames, double fps, uint64_t seed);

}  // namespace stereotrack::apps
