#pragma once

// A sequence of image files read one per frame.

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

 private:
  std::vector<std::string> paths_;
  std::string description_;
  FrameSourceOptions options_;
  size_t next_ = 0;
};

}  // namespace stereotrack
