#pragma once

// The live window (`--view`, OpenCV highgui) that shows the running pipeline's overlay, with the
// keys a user needs: space pauses and resumes, n steps one frame while paused, r resets the
// track, b relearns the background, q or Esc quits.

#include <atomic>
#include <opencv2/core.hpp>
#include <string>

namespace stereotrack {

enum class ViewerAction { kNone, kResetTrack, kRelearnBackground, kQuit };

class Viewer {
 public:
  // Opens the window; throws Error if there is no display to open it on.
  explicit Viewer(std::string title);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Shows `canvas` and reads the keys; while paused, waits here until resumed, stepped, another
  // action, or `stop` is set.
  ViewerAction Show(const cv::Mat& canvas, const std::atomic<bool>* stop = nullptr);

  // True where a window can open (an X11 or Wayland display is named in the environment).
  static bool HasDisplay();

 private:
  std::string title_;
  bool paused_ = false;
};

}  // namespace stereotrack
