#pragma once

// Frames through cv::VideoCapture: a video file (stamped index / rate), a V4L2 camera (stamped
// with its driver's capture time where it gives one, else on arrival) or a GStreamer pipeline
// (stamped on arrival), cameras on the process's live clock (io/live_clock.h).

#include <chrono>
#include <opencv2/videoio.hpp>

#include "stereotrack/io/frame_source.h"

namespace stereotrack {

struct CaptureSpec {
  enum class Kind { kVideoFile, kV4l2, kGstreamer };
  Kind kind = Kind::kVideoFile;
  /// File path, device path (or index) or GStreamer pipeline.
  std::string target;
  /// Requested capture size and rate for cameras (0: the device's default).
  int width = 0;
  int height = 0;
  double fps = 0;
};

// Parses "v4l2:/dev/video0?width=1280&height=720&fps=30"; throws Error on unknown options.
CaptureSpec ParseV4l2Spec(const std::string& spec);

class CaptureSource : public FrameSource {
 public:
  // Opens the capture; throws Error naming the spec if OpenCV cannot open it.
  CaptureSource(const CaptureSpec& spec, const FrameSourceOptions& options);

  bool Read(Frame* frame) override;
  std::string Describe() const override { return description_; }
  std::optional<int> NumFrames() const override;
  bool OnLiveClock() const override { return spec_.kind != CaptureSpec::Kind::kVideoFile; }

 private:
  CaptureSpec spec_;
  FrameSourceOptions options_;
  std::string description_;
  cv::VideoCapture capture_;
  /// Frame rate the file declares (files are timestamped by index / rate).
  double file_fps_ = 0;
  int next_ = 0;
};

}  // namespace stereotrack
