#include "stereotrack/io/image_files_source.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {

cv::Mat ReadImage(const std::string& path, bool grayscale) {
  THROW_CHECK(std::filesystem::exists(path), "{}: no such image file", path);
  cv::Mat image;
  try {
    image = cv::imread(path, grayscale ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    ThrowError("{}: cannot be decoded as an image: {}", path, e.err);
  }
  THROW_CHECK(!image.empty(), "{}: not an image OpenCV can read (corrupt or another format)", path);
  return image;
}

ImageFilesSource::ImageFilesSource(std::vector<std::string> paths,
                                   std::string description,
                                   const FrameSourceOptions& options)
    : paths_(std::move(paths)), description_(std::move(description)), options_(options) {
  options_.Check();
}

bool ImageFilesSource::Read(Frame* frame) {
  if (next_ >= paths_.size()) return false;
  frame->index = static_cast<int>(next_);
  frame->time_s = static_cast<double>(next_) / options_.fps;
  frame->name = paths_[next_];
  frame->image = ReadImage(paths_[next_], options_.grayscale);
  ++next_;
  return true;
}

}  // namespace stereotrack
