#pragma once

// Frames as sources deliver them: the image with its index and timestamp.

#include <cstdint>
#include <cstring>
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

// Reads every byte of both images once and returns their sum: what merely reading a pair
// costs, the memory floor that benchmarks set the pipelines against.
inline uint64_t ReadEveryByte(const StereoFrame& frame) {
  uint64_t sum = 0;
  for (const cv::Mat* image : {&frame.left, &frame.right}) {
    const size_t row_bytes = image->cols * image->elemSize();
    for (int y = 0; y < image->rows; ++y) {
      const uint8_t* row = image->ptr<uint8_t>(y);
      size_t k = 0;
      for (; k + 8 <= row_bytes; k += 8) {
        uint64_t word;
        std::memcpy(&word, row + k, 8);
        sum += word;
      }
      for (; k < row_bytes; ++k) sum += row[k];
    }
  }
  return sum;
}

}  // namespace stereotrack
