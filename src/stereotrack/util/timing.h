#pragma once

// Wall-clock timing for reports and benchmarks (never for assertions in tests).

#include <chrono>

namespace stereotrack {

// Seconds elapsed on the steady clock since `since`.
inline double SecondsSince(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Seconds on the steady clock from its (arbitrary) epoch, for retry timers.
inline double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace stereotrack
