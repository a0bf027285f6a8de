#include "stereotrack/io/image_files_source.h"

#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "stereotrack/io/frame_timestamps.h"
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
    : description_(std::move(description)), options_(options) {
  options_.Check();
  const std::vector<long long> numbers = FrameNumbers(paths);
  std::optional<FrameTimestamps> times = TimestampsBeside(paths);
  if (times && options_.steady_times) times->time_s = SteadyTimes(times->time_s);
  for (size_t i = 0; i < paths.size(); ++i) {
    const int index = static_cast<int>(numbers[i]);
    std::string why;
    const std::optional<double> time_s =
        times ? times->TimeOf(numbers[i], &why) : std::optional(index / options_.fps);
    if (!time_s) {
      dropped_.push_back(why);
      continue;
    }
    paths_.push_back(std::move(paths[i]));
    indices_.push_back(index);
    times_s_.push_back(*time_s);
  }
  if (!dropped_.empty()) {
    spdlog::warn("{}: {} frame(s) left out for their timestamps: {}",
                 description_,
                 dropped_.size(),
                 fmt::join(dropped_, "; "));
  }
}

bool ImageFilesSource::Read(Frame* frame) {
  if (next_ >= paths_.size()) return false;
  frame->index = indices_[next_];
  frame->time_s = times_s_[next_];
  frame->name = paths_[next_];
  frame->image = ReadImage(paths_[next_], options_.grayscale);
  ++next_;
  return true;
}

}  // namespace stereotrack
