#pragma once

// Frames as sources deliver them: the image with its index and timestamp.

#include <opencv2/core.hpp>
#include <string>

namespace stereotrack {

struct Frame {
  /// Position in the stream, from 0.
  int index = 0;
  /// Seconds from the start of the stream.
  double time_s = 0.0;
  /// The image (BGR or grey, as the source delivers it).
  cv::Mat image;
  /// Where it came from (a file path, or the source's description), for messages and reports.
  std::string name;
};

struct StereoFrame {
  int index = 0;
  double time_s = 0.0;
  cv::Mat left;
  cv::Mat right;
  std::string left_name;
  std::string right_name;
};

}  // namespace stereotrack
