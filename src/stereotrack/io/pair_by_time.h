#pragma once

// Pairing two free-running cameras' frames by their timestamps. Two webcams that are not
// triggered together each number their own frames and run at their own rates (30.00 and
// 29.97 fps drift a whole frame apart in 33 s), so the same number in both folders need not be
// the same moment; the stamps, taken on one clock, say which frames belong together.

#include <map>
#include <string>
#include <vector>

#include "stereotrack/io/stereo_source.h"

namespace stereotrack {

// A camera's frames: file names with their frame numbers and their times (by number; files
// without a time are left unpaired).
struct TimedFiles {
  std::vector<std::string> files;
  std::vector<long long> numbers;
  std::map<long long, double> time_s;
};

// Pairs a left and a right frame when each is the other's nearest in time and their stamps are
// less than half a frame period apart (the period: the median step between the left's
// consecutive stamps, else the right's). Each pair is numbered as its left frame; the right
// frame's own number is in `right_numbers`. Frames without a partner are listed in `unpaired`
// with their own numbers (a source delivers them alone when asked, a right one only where
// every pair's numbers agree: a free-running camera's has no left frame to be numbered by).
// Throws Error when no frame finds a partner (the two clocks do not match: the message gives
// how far apart the first stamps are).
FilePairing PairByTime(const TimedFiles& left, const TimedFiles& right);

}  // namespace stereotrack
