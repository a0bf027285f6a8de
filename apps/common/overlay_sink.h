#pragma once

// Where a streaming command's overlay goes: a window (--view) and/or a video (--overlay FILE);
// the viewer's keys come back as actions for the command to apply to its pipeline.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "stereotrack/viz/overlay_video.h"
#include "stereotrack/viz/viewer.h"

namespace stereotrack::apps {

class OverlaySink {
 public:
  // Opens the window now (throws Error without a display); the video opens at the first frame.
  OverlaySink(const std::string& title, bool view, const std::string& video, double fps);

  // True if any picture is wanted (draw nothing otherwise).
  bool active() const { return viewer_ != nullptr || video_ != nullptr; }
  // Shows and/or writes the canvas; the viewer's quit key asks the run to stop.
  ViewerAction Show(const cv::Mat& canvas, const std::atomic<bool>* stop);
  void Close();
  // For the summary: the video written, if any.
  void AddTo(nlohmann::json* summary) const;

 private:
  std::unique_ptr<Viewer> viewer_;
  std::unique_ptr<OverlayVideo> video_;
};

// The status line's rate and latency part ("123 fps  1.2 ms").
class RateMeter {
 public:
  std::string Text(double latency_ms);

 private:
  double first_s_ = -1;
  int frames_ = 0;
};

}  // namespace stereotrack::apps
