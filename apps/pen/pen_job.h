#pragma once

// stereotrack pen: runs the pen pipeline over a stereo stream through the runner and writes the
// trace CSV (flushed row by row, so an interrupted run leaves a valid file), the strokes as SVG and
// InkML, and a summary.

#include <nlohmann/json.hpp>
#include <string>

#include "common/stream_flags.h"
#include "stereotrack/io/line_outputs.h"
#include "stereotrack/pen/writing_surface.h"
#include "stereotrack/runner/runner.h"

namespace stereotrack::apps {

struct PenJob {
  /// A simulated (or recorded) folder: rig.yaml, pen.yaml, left/, right/.
  std::string input;
  std::string rig;
  std::string pen;
  std::string left;
  std::string right;
  std::string method = "default";
  double fps = 30;
  std::string out;
  std::string svg;
  std::string inkml;
  /// A pose CSV (frame,time_s,x_mm,...,qw..qz,found, as `calibrate --poses` writes) whose first
  /// found row is a board lying on the writing surface; empty: fit the surface to the tips.
  std::string surface;
  /// A video of the left camera with the overlay (.mp4, or MJPEG .avi), and/or a window.
  std::string overlay;
  bool view = false;
  /// Where each row goes as a JSON line.
  LineOutputOptions outputs;
  RunnerOptions runner;
  ReplayOptions replay;
  /// Report frame counts, latency and per-stage percentiles.
  bool stats = false;
  /// Refine the right camera's rotation from the pen's band edges as the frames come
  /// (pen/pen_self_calibration.h); the rig as refined written to `save_rig` at the end.
  bool self_calibrate = false;
  std::string save_rig;
};

// The JSON line a row is streamed as (README shows an example).
std::string PenJsonLine(const HandwritingRow& row);

// `pen tune`: the colour boxes learned from the first `frames` pairs, written with the rest of
// the pen description (from job.pen, or the defaults) to job.out. Returns the summary.
nlohmann::json RunPenTune(const PenJob& job, int frames);

// `pen pivot`: the tip offset from frames where the tip rests on one point while the pen turns,
// added to job.pen's tip_offset_mm and written with the rest of it to job.out.
nlohmann::json RunPenPivot(const PenJob& job);

// The trace CSV's columns (the first nine are those of a pen scene's truth.csv).
const std::vector<std::string>& PenTraceColumns();

// Throws Error for bad files (naming them); frames the pipeline cannot use are rows with
// found = 0. Returns the summary that --json prints.
nlohmann::json RunPen(const PenJob& job);

}  // namespace stereotrack::apps
