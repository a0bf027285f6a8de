#pragma once

// The overlay written as a video when there is no display (`--overlay FILE`): opened at the
// first frame's size, MPEG-4 for .mp4, MJPEG otherwise (.avi).

#include <opencv2/videoio.hpp>
#include <string>

namespace stereotrack {

class OverlayVideo {
 public:
  OverlayVideo(std::string path, double fps) : path_(std::move(path)), fps_(fps) {}

  // Throws Error naming the file if it cannot be written.
  void Write(const cv::Mat& canvas);
  void Close() { writer_.release(); }
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  double fps_;
  cv::VideoWriter writer_;
  int frames_ = 0;
};

}  // namespace stereotrack
