#pragma once

// Seeded random numbers that give the same sequence on every platform and compiler: the
// 64-bit Mersenne Twister (fixed by the standard) with our own transforms, since the standard
// library's distributions are implementation-defined.

#include <cstdint>
#include <random>

namespace stereotrack {

class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}

  // Uniform in [low, high).
  double Uniform(double low = 0.0, double high = 1.0) {
    return low + (high - low) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  // Uniform integer in [low, high].
  int UniformInt(int low, int high) {
    return low + static_cast<int>(engine_() % static_cast<uint64_t>(high - low + 1));
  }
  // Standard normal (Box–Muller, one value per call).
  double Gaussian();
  // A seed for a sub-stream, so that e.g. each frame's noise depends only on (seed, frame).
  static uint64_t Mix(uint64_t seed, uint64_t stream);

 private:
  std::mt19937_64 engine_;
};

}  // namespace stereotrack
