#pragma once

// Frames as sources deliver them: the image with its index and timestamp.

#include <cstdint>
#include <cstring>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "stereotrack/core/rig_timing.h"

namespace stereotrack {

struct Frame {
  /// Position in the stream, from 0.
  int index = 0;
  /// Seconds from the start of the stream (live cameras: on the process's live clock,
  /// io/live_clock.h, so that two cameras' stamps compare).
  double time_s = 0.0;
  /// The image (BGR or grey, as the source delivers it).
  cv::Mat image;
  /// Where it came from (a file path, or the source's description), for messages and reports.
  std::string name;
};

struct StereoFrame {
  /// Position in the stream, from 0: the frame's own number (a missing frame leaves a gap).
  int index = 0;
  /// The pair's time, seconds from the start of the stream: the left camera's own timestamp.
  double time_s = 0.0;
  /// The right camera's own timestamp, where the source has one per camera (two streams, two
  /// image folders with timestamps.csv); absent: the pair has the one time `time_s`.
  std::optional<double> right_time_s;
  /// The images; one side is empty for a frame whose partner is missing (sources deliver such
  /// frames only when asked to, FrameSourceOptions::deliver_unpaired).
  cv::Mat left;
  cv::Mat right;
  std::string left_name;
  std::string right_name;

  // The timestamp `side` gave its image (RigTiming turns it into a row's exposure time).
  double Stamp(RigSide side) const {
    return side == RigSide::kLeft ? time_s : right_time_s.value_or(time_s);
  }
  // True when both images, every row, were exposed at the frame's one time.
  bool SeenTogether(const RigTiming& timing) const {
    return timing.Synchronised() && Stamp(RigSide::kRight) == time_s;
  }
  // The pair of this frame's left image and `next`'s right image (with its stamp, or next's
  // time where it has none): for a right camera that exposes before the left, the pair in which
  // it exposes after it.
  StereoFrame WithRightOf(const StereoFrame& next) const {
    StereoFrame pair = *this;
    pair.right = next.right;
    pair.right_name = next.right_name;
    pair.right_time_s = next.Stamp(RigSide::kRight);
    return pair;
  }
  // Restamps the frame at `time` (a replay running on), the right camera's stamp with it.
  void Restamp(double time) {
    if (right_time_s) *right_time_s += time - time_s;
    time_s = time;
  }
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
