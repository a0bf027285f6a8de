#include "stereotrack/viz/viewer.h"

#include <cstdlib>
#include <opencv2/highgui.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {

bool Viewer::HasDisplay() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* value = std::getenv(name);
    if (value != nullptr && *value != '\0') return true;
  }
  return false;
}

Viewer::Viewer(std::string title) : title_(std::move(title)) {
  THROW_CHECK(HasDisplay(),
              "--view: no display (DISPLAY is not set); write the picture to a video with "
              "--overlay FILE.mp4 instead");
  try {
    cv::namedWindow(title_, cv::WINDOW_AUTOSIZE);
  } catch (const cv::Exception& e) {
    throw Error(fmt::format("--view: cannot open a window: {}", e.what()));
  }
}

Viewer::~Viewer() {
  try {
    cv::destroyWindow(title_);
  } catch (const cv::Exception&) {
    // The window may be gone already (closed by the user).
  }
}

ViewerAction Viewer::Show(const cv::Mat& canvas, const std::atomic<bool>* stop) {
  cv::imshow(title_, canvas);
  while (true) {
    const int key = cv::waitKey(paused_ ? 50 : 1);
    if (stop != nullptr && stop->load()) return ViewerAction::kNone;
    if (key < 0) {
      if (!paused_) return ViewerAction::kNone;
      continue;
    }
    switch (key & 0xff) {
      case ' ':
        paused_ = !paused_;
        if (!paused_) return ViewerAction::kNone;
        break;
      case 'n':
        if (paused_) return ViewerAction::kNone;  // one frame, still paused
        break;
      case 'r':
        return ViewerAction::kResetTrack;
      case 'b':
        return ViewerAction::kRelearnBackground;
      case 'q':
      case 27:
        return ViewerAction::kQuit;
      default:
        if (!paused_) return ViewerAction::kNone;
    }
  }
}

}  // namespace stereotrack
