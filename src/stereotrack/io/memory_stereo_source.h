#pragma once

// Pairs held in memory, served in order: for replays and benchmarks that must not be limited by
// decoding images, and for tests of what consumes a stream.

#include <string>
#include <utility>
#include <vector>

#include "stereotrack/io/stereo_source.h"

namespace stereotrack {

class MemoryStereoSource : public StereoSource {
 public:
  explicit MemoryStereoSource(std::vector<StereoFrame> frames) : frames_(std::move(frames)) {}

  bool ReadPair(StereoFrame* frame, const BothSides&) override {
    if (next_ >= frames_.size()) return false;
    *frame = frames_[next_++];
    return true;
  }
  bool Skip() override { return next_ < frames_.size() && ++next_ > 0; }
  std::string Describe() const override {
    return std::to_string(frames_.size()) + " pairs in memory";
  }
  std::optional<int> NumFrames() const override { return static_cast<int>(frames_.size()); }

 private:
  std::vector<StereoFrame> frames_;
  size_t next_ = 0;
};

}  // namespace stereotrack
