#include "bench/bench_common.h"

#include <fmt/format.h>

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

std::string TrackerBenchHead(const nlohmann::json& r) {
  return fmt::format(
      "{}: {} stereo pairs of {}x{}, {} thread(s), median of {} runs\n"
      "  baseline      {:10.1f} pairs/s\n"
      "  default       {:10.1f} pairs/s  ({:.1f}x the baseline)\n"
      "    tracking    {:10.1f} pairs/s\n",
      r["pipeline"].get<std::string>(),
      r["frames"].get<size_t>(),
      r["width"].get<int>(),
      r["height"].get<int>(),
      r["threads"].get<int>(),
      r["repeats"].get<int>(),
      r["baseline_fps"].get<double>(),
      r["default_fps"].get<double>(),
      r["ratio"].get<double>(),
      r["tracking_fps"].get<double>());
}

std::string MemoryFloorLine(const nlohmann::json& r) {
  return fmt::format("  memory floor  {:10.1f} pairs/s  (reading both frames once)\n",
                     r["memory_floor_fps"].get<double>());
}

}  // namespace stereotrack::apps
