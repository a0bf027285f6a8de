#pragma once

// Pairs held in memory, served in order: for replays and benchmarks that must not be limited by
// decoding images, and for tests of what consumes a stream. Served `loops` times over, the
// frames run on: each pass's numbers and times follow the last pass's (a period after its last
// frame), so that the stream looks like one long recording.

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "stereotrack/io/stereo_source.h"

namespace stereotrack {

class MemoryStereoSource : public StereoSource {
 public:
  explicit MemoryStereoSource(std::vector<StereoFrame> frames, int loops = 1)
      : frames_(std::move(frames)), loops_(loops) {
    if (frames_.size() >= 2) {
      const double span_s = frames_.back().time_s - frames_.front().time_s;
      const int numbers = frames_.back().index - frames_.front().index;
      pass_s_ = span_s + span_s / static_cast<double>(frames_.size() - 1);
      pass_frames_ = numbers + std::max(1, numbers / static_cast<int>(frames_.size() - 1));
    } else {
      pass_s_ = 1;
      pass_frames_ = 1;
    }
  }

  bool ReadPair(StereoFrame* frame, const BothSides&) override {
    if (next_ >= Total()) return false;
    const size_t pass = next_ / frames_.size();
    *frame = frames_[next_++ % frames_.size()];
    if (pass > 0) {
      frame->index += static_cast<int>(pass) * pass_frames_;
      frame->Restamp(frame->time_s + static_cast<double>(pass) * pass_s_);
    }
    return true;
  }
  bool Skip() override { return next_ < Total() && ++next_ > 0; }
  std::string Describe() const override {
    return std::to_string(frames_.size()) + " pairs in memory" +
           (loops_ > 1 ? ", " + std::to_string(loops_) + " times over" : "");
  }
  std::optional<int> NumFrames() const override { return static_cast<int>(Total()); }

 private:
  size_t Total() const { return frames_.size() * static_cast<size_t>(loops_); }

  std::vector<StereoFrame> frames_;
  int loops_;
  double pass_s_;
  int pass_frames_;
  size_t next_ = 0;
};

}  // namespace stereotrack
