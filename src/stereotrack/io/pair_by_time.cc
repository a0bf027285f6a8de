#include "stereotrack/io/pair_by_time.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

struct Stamp {
  double time_s;
  /// Index into the side's files.
  size_t file;
};

// A side's timed files in time order.
std::vector<Stamp> InTimeOrder(const TimedFiles& side) {
  std::vector<Stamp> stamps;
  for (size_t i = 0; i < side.files.size(); ++i) {
    const auto time = side.time_s.find(side.numbers[i]);
    if (time != side.time_s.end()) stamps.push_back({time->second, i});
  }
  std::sort(stamps.begin(), stamps.end(), [](const Stamp& a, const Stamp& b) {
    return a.time_s < b.time_s;
  });
  return stamps;
}

double MedianStep(const std::vector<Stamp>& stamps) {
  std::vector<double> steps;
  for (size_t i = 1; i < stamps.size(); ++i)
    steps.push_back(stamps[i].time_s - stamps[i - 1].time_s);
  return steps.empty() ? std::numeric_limits<double>::infinity() : Median(steps);
}

// The index of the stamp in `stamps` (time order, not empty) nearest to `time_s`.
size_t Nearest(const std::vector<Stamp>& stamps, double time_s) {
  const auto after = std::lower_bound(
      stamps.begin(), stamps.end(), time_s, [](const Stamp& s, double t) { return s.time_s < t; });
  if (after == stamps.begin()) return 0;
  if (after == stamps.end()) return stamps.size() - 1;
  const size_t i = after - stamps.begin();
  return time_s - stamps[i - 1].time_s <= stamps[i].time_s - time_s ? i - 1 : i;
}

}  // namespace

FilePairing PairByTime(const TimedFiles& left, const TimedFiles& right) {
  const std::vector<Stamp> l = InTimeOrder(left);
  const std::vector<Stamp> r = InTimeOrder(right);
  const double period = l.size() >= 2 ? MedianStep(l) : MedianStep(r);
  std::vector<bool> left_paired(left.files.size(), false), right_paired(right.files.size(), false);
  FilePairing pairing;
  if (!l.empty() && !r.empty()) {
    for (size_t i = 0; i < l.size(); ++i) {
      const size_t j = Nearest(r, l[i].time_s);
      if (Nearest(l, r[j].time_s) != i) continue;
      if (!(std::abs(r[j].time_s - l[i].time_s) < 0.5 * period)) continue;
      pairing.pairs.emplace_back(left.files[l[i].file], right.files[r[j].file]);
      pairing.numbers.push_back(left.numbers[l[i].file]);
      pairing.right_numbers.push_back(right.numbers[r[j].file]);
      left_paired[l[i].file] = right_paired[r[j].file] = true;
    }
  }
  THROW_CHECK(!pairing.pairs.empty(),
              "stereo images: no left and right frames lie within half a frame period ({:.1f} "
              "ms) of each other by their timestamps.csv (first stamps: left {}, right {} s); "
              "the two cameras' stamps must be taken on one clock",
              0.5e3 * period,
              l.empty() ? NAN : l.front().time_s,
              r.empty() ? NAN : r.front().time_s);
  for (size_t i = 0; i < left.files.size(); ++i) {
    if (left_paired[i]) continue;
    pairing.unpaired.push_back(left.files[i]);
    pairing.unpaired_numbers.push_back(left.numbers[i]);
    pairing.unpaired_sides.push_back(RigSide::kLeft);
  }
  for (size_t j = 0; j < right.files.size(); ++j) {
    if (right_paired[j]) continue;
    pairing.unpaired.push_back(right.files[j]);
    pairing.unpaired_numbers.push_back(right.numbers[j]);
    pairing.unpaired_sides.push_back(RigSide::kRight);
  }
  return pairing;
}

}  // namespace stereotrack
