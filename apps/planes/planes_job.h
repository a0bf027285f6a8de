#pragma once

// stereotrack planes: runs the planes pipeline over a stereo stream (or one Middlebury pair)
// through the runner and writes the planes CSV (flushed row by row), and optionally the
// matches, the points (CSV and PLY), the overlay with an AR picture, and JSON lines per frame.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stereotrack/io/line_outputs.h"
#include "stereotrack/planes/planes_pipeline.h"
#include "common/stream_flags.h"
#include "stereotrack/runner/runner.h"

namespace stereotrack::apps {

struct PlanesJob {
  /// A simulated (or recorded) folder: rig.yaml, left/, right/.
  std::string input;
  /// A Middlebury 2014 folder: calib.txt, im0.png, im1.png (rectified).
  std::string middlebury;
  std::string rig;
  std::string left;
  std::string right;
  /// Rows are epipolar lines; without a rig, focal_px and baseline_mm make one.
  bool rectified = false;
  double focal_px = 0;
  double baseline_mm = 0;
  std::string method = "default";
  std::string triangulation = "optimal";
  PlanesOptions options;
  double fps = 30;
  std::string out;
  std::string matches;
  std::string points;
  /// With options.self_calibrate: the rig as refined at the end, written here.
  std::string save_rig;
  std::string ply;
  /// The overlay: a window and/or a video; the AR picture from an image or a video.
  bool view = false;
  std::string overlay;
  std::string overlay_image;
  std::string overlay_video;
  LineOutputOptions outputs;
  RunnerOptions runner;
  ReplayOptions replay;
  bool stats = false;
};

// The planes CSV's columns: frame,time_s,plane_id,nx,ny,nz,d_mm,inliers,area_mm2,class,rms_mm.
const std::vector<std::string>& PlanesColumns();

// The JSON line a frame is sent as (README shows an example).
std::string PlanesLine(const PlanesResult& result);

// `pattern` for frame `frame` of a run of `frames`: itself for one frame, else with the frame
// number before the extension (points.ply -> points_000012.ply).
std::string PerFramePath(const std::string& pattern, int frame, std::optional<int> frames);

// Throws UsageError for contradictory flags, Error for bad files (naming them) and where the
// images do not fit the rig in any frame; the files written so far stay. Returns the summary
// that --json prints.
nlohmann::json RunPlanes(const PlanesJob& job);

}  // namespace stereotrack::apps
