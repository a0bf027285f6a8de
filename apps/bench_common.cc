#include "bench_common.h"

#include <iostream>

#include "stereotrack/util/timing.h"

namespace stereotrack::apps {

// Reading both frames of every pair once: the rate no method can beat.
double MemoryFloorFps(const std::vector<StereoFrame>& frames) {
  const auto start = Clock::now();
  uint64_t sum = 0;
  for (const StereoFrame& f : frames) sum += ReadEveryByte(f);
  const double seconds = SecondsSince(start);
  if (sum == 42) std::cerr << "";  // keeps the loop from being optimised away
  return frames.size() / seconds;
}

}  // namespace stereotrack::apps
