#pragma once

// Stereo frame sources: two sources read in step, two image sets paired by the number in the
// file names (or by their stamps, where both have a timestamps.csv: pair_by_time.h), one image
// list alternating left/right, or one side-by-side stream split in halves (`sbs:SRC`, as a ZED
// camera delivers it). Every pair is checked to be of one size.

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "stereotrack/io/frame_source.h"

namespace stereotrack {

// Runs the two cameras' parts of reading a pair, left and right, and returns once both are
// done, rethrowing an Error either raised. The runner's runs them on a thread per camera;
// Sequentially() one after the other.
using BothSides =
    std::function<void(const std::function<void()>& left, const std::function<void()>& right)>;
void Sequentially(const std::function<void()>& left, const std::function<void()>& right);

class StereoSource {
 public:
  virtual ~StereoSource() = default;
  // Reads the next pair; false at the end. Throws Error if the two sides differ in size.
  bool Read(StereoFrame* frame) { return ReadPair(frame, Sequentially); }
  // The same, with each camera's part (decoding its image, waiting for its camera) handed to
  // `both`, so the two can run at once; sources whose sides are one stream (side by side, an
  // alternating list) read them together.
  virtual bool ReadPair(StereoFrame* frame, const BothSides& both) = 0;
  virtual std::string Describe() const = 0;
  virtual std::optional<int> NumFrames() const = 0;
  // Passes over the next pair, without decoding it where the source can (image files), else by
  // reading and dropping it; false at the end. A replay that falls behind its schedule skips
  // as a camera's driver drops the frames nobody fetched.
  virtual bool Skip();
  // Frames that have no partner on the other side: files known at opening, or the tail of a
  // stream whose other side ended first (known once reading gets there).
  const std::vector<std::string>& unpaired() const { return unpaired_; }
  // Frames left out for their timestamps (one going backwards or repeating, or none in a
  // timestamps.csv; a live camera's frame with no partner within half a period, said as
  // "left NAME: ..." or "right NAME: ..."), each with why.
  const std::vector<std::string>& dropped() const { return dropped_; }

 protected:
  // The unpaired and dropped frames of a source this one wraps, as this one's.
  void CopyListsFrom(const StereoSource& wrapped) {
    unpaired_ = wrapped.unpaired_;
    dropped_ = wrapped.dropped_;
  }

  std::vector<std::string> unpaired_;
  std::vector<std::string> dropped_;
};

// Opens a stereo source. With `right` empty, `left` must be `sbs:SRC` or an image list holding
// left/right alternately (OpenCV's stereo_calib.xml). With both, two image sets are paired by
// their timestamps.csv where both have one (PairByTime), else by the number in their names
// (left07.jpg with right07.jpg), and anything else is read in step.
std::unique_ptr<StereoSource> OpenStereoSource(const std::string& left,
                                               const std::string& right,
                                               const FrameSourceOptions& options = {});

// The source's pairs with each left image taken with the next pair's right image (and its
// stamp): a right camera that exposes before the left (a negative time offset) then exposes
// after it, so that a tracker moves its image back between two it has seen rather than on past
// the last. The last left image comes without a right one.
std::unique_ptr<StereoSource> PairWithNextRight(std::unique_ptr<StereoSource> source);

struct FilePairing {
  std::vector<std::pair<std::string, std::string>> pairs;
  /// Each pair's frame number: the number both names carry, or the position (the left
  /// frame's number when paired by time).
  std::vector<long long> numbers;
  /// Paired by time (pair_by_time.h): each pair's right frame's own number; empty when the
  /// right's numbers are the pairs'.
  std::vector<long long> right_numbers;
  /// Files with no partner on the other side, their numbers and their sides.
  std::vector<std::string> unpaired;
  std::vector<long long> unpaired_numbers;
  std::vector<RigSide> unpaired_sides;
};

// Pairs files by the last number in their names; where a side has names without numbers, or
// a number twice, pairs by position instead (then both sides must be of one length). One file
// a side is one pair (frame 0).
FilePairing PairByNumber(const std::vector<std::string>& left,
                         const std::vector<std::string>& right);

// Throws Error unless both images of the pair have one size (naming the frames).
void CheckSameSize(const StereoFrame& frame);

}  // namespace stereotrack
