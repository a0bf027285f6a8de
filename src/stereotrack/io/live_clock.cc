#include "stereotrack/io/live_clock.h"

namespace stereotrack {
namespace {

std::chrono::steady_clock::time_point Epoch() {
  static const std::chrono::steady_clock::time_point epoch = std::chrono::steady_clock::now();
  return epoch;
}

}  // namespace

double LiveClockSeconds(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(t - Epoch()).count();
}

std::optional<double> LiveClockFromMonotonicMs(double driver_ms,
                                               std::chrono::steady_clock::time_point arrival,
                                               double max_age_s) {
  if (!(driver_ms > 0)) return std::nullopt;
  const double driver_s = 1e-3 * driver_ms;
  const double arrival_s = std::chrono::duration<double>(arrival.time_since_epoch()).count();
  const double age_s = arrival_s - driver_s;
  if (age_s < -1e-3 || age_s > max_age_s) return std::nullopt;
  return LiveClockSeconds(arrival) - age_s;
}

}  // namespace stereotrack
