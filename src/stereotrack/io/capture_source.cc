#include "stereotrack/io/capture_source.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereotrack/io/live_clock.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/parse.h"

namespace stereotrack {

CaptureSpec ParseV4l2Spec(const std::string& spec) {
  CaptureSpec capture;
  capture.kind = CaptureSpec::Kind::kV4l2;
  std::string rest = spec.substr(spec.find(':') + 1);
  const size_t query = rest.find('?');
  capture.target = rest.substr(0, query);
  THROW_CHECK(!capture.target.empty(), "{}: expected v4l2:/dev/videoN", spec);
  if (query == std::string::npos) return capture;
  for (const std::string& option : Split(rest.substr(query + 1), '&')) {
    const std::vector<std::string> kv = Split(option, '=');
    THROW_CHECK(kv.size() == 2, "{}: option '{}' should be NAME=VALUE", spec, option);
    const std::string what = spec + " option " + kv[0];
    if (kv[0] == "width" || kv[0] == "height") {
      const int pixels = ParseInt(kv[1], what);
      THROW_CHECK(pixels > 0, "{}: expected a positive number of pixels, got {}", what, pixels);
      (kv[0] == "width" ? capture.width : capture.height) = pixels;
    } else if (kv[0] == "fps") {
      capture.fps = ParseDouble(kv[1], what);
      THROW_CHECK(std::isfinite(capture.fps) && capture.fps > 0,
                  "{}: expected a positive frame rate, got {}",
                  what,
                  kv[1]);
    } else {
      ThrowError("{}: unknown option '{}'; expected width, height or fps", spec, kv[0]);
    }
  }
  return capture;
}

CaptureSource::CaptureSource(const CaptureSpec& spec, const FrameSourceOptions& options)
    : spec_(spec), options_(options) {
  options_.Check();
  bool opened = false;
  try {
    switch (spec.kind) {
      case CaptureSpec::Kind::kVideoFile:
        description_ = "video " + spec.target;
        opened = capture_.open(spec.target, cv::CAP_ANY);
        break;
      case CaptureSpec::Kind::kV4l2: {
        description_ = "V4L2 camera " + spec.target;
        const bool is_index = !spec.target.empty() &&
                              spec.target.find_first_not_of("0123456789") == std::string::npos;
        opened = is_index ? capture_.open(std::stoi(spec.target), cv::CAP_V4L2)
                          : capture_.open(spec.target, cv::CAP_V4L2);
        if (opened && spec.width > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, spec.width);
        if (opened && spec.height > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, spec.height);
        if (opened && spec.fps > 0) capture_.set(cv::CAP_PROP_FPS, spec.fps);
        break;
      }
      case CaptureSpec::Kind::kGstreamer:
        description_ = "GStreamer " + spec.target;
        opened = capture_.open(spec.target, cv::CAP_GSTREAMER);
        break;
    }
  } catch (const cv::Exception& e) {
    ThrowError("{}: cannot be opened: {}", description_, e.err);
  }
  THROW_CHECK(opened && capture_.isOpened(),
              "{}: cannot be opened (missing, not a video, or no "
              "such device)",
              description_);
  if (spec.kind == CaptureSpec::Kind::kVideoFile) file_fps_ = capture_.get(cv::CAP_PROP_FPS);
}

bool CaptureSource::Read(Frame* frame) {
  cv::Mat image;
  if (!capture_.read(image) || image.empty()) return false;
  const auto arrival = std::chrono::steady_clock::now();
  frame->index = next_;
  if (spec_.kind == CaptureSpec::Kind::kVideoFile) {
    frame->time_s = next_ / (file_fps_ > 0 ? file_fps_ : options_.fps);
  } else {
    const std::optional<double> captured =
        spec_.kind == CaptureSpec::Kind::kV4l2
            ? LiveClockFromMonotonicMs(capture_.get(cv::CAP_PROP_POS_MSEC), arrival)
            : std::nullopt;
    frame->time_s = captured.value_or(LiveClockSeconds(arrival));
  }
  frame->name = description_ + " #" + std::to_string(next_);
  if (options_.grayscale && image.channels() == 3) {
    cv::cvtColor(image, frame->image, cv::COLOR_BGR2GRAY);
  } else {
    frame->image = image;
  }
  ++next_;
  return true;
}

std::optional<int> CaptureSource::NumFrames() const {
  if (spec_.kind != CaptureSpec::Kind::kVideoFile) return std::nullopt;
  const double count = capture_.get(cv::CAP_PROP_FRAME_COUNT);
  if (count <= 0) return std::nullopt;
  return static_cast<int>(count);
}

}  // namespace stereotrack
