#include "stereotrack/viz/overlay_video.h"

#include <filesystem>

#include "stereotrack/util/error.h"

namespace stereotrack {

void OverlayVideo::Write(const cv::Mat& canvas) {
  if (!writer_.isOpened()) {
    const bool mp4 = std::filesystem::path(path_).extension() == ".mp4";
    const int fourcc = mp4 ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                           : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    writer_.open(path_, fourcc, fps_, canvas.size());
    THROW_CHECK(writer_.isOpened(), "--overlay {}: cannot be written (.avi or .mp4)", path_);
  }
  writer_.write(canvas);
  ++frames_;
}

}  // namespace stereotrack
