#pragma once

// A sequence of image files read one per frame, each numbered as its file is and timed by the
// timestamps.csv beside them or by its number over the frame rate (frame_timestamps.h).

#include <string>
#include <vector>

#include "stereotrack/io/frame_source.h"

namespace stereotrack {

// Decodes one image; throws Error naming the file if it is missing or not an image.
cv::Mat ReadImage(const std::string& path, bool grayscale);

class ImageFilesSource : public FrameSource {
 public:
  ImageFilesSource(std::vector<std::string> paths,
                   std::string description,
                   const FrameSourceOptions& options);

  bool Read(Frame* frame) override;
  std::string Describe() const override { return description_; }
  std::optional<int> NumFrames() const override { return static_cast<int>(paths_.size()); }
  // Frames left out for their timestamps, each with why (also logged when the source opens).
  const std::vector<std::string>& dropped() const { return dropped_; }

 private:
  std::vector<std::string> paths_;
  std::vector<int> indices_;
  std::vector<double> times_s_;
  std::vector<std::string> dropped_;
  std::string description_;
  FrameSourceOptions options_;
  size_t next_ = 0;
};

}  // namespace stereotrack
