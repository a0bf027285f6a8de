#pragma once

// A colour class as an inclusive box in OpenCV's 8-bit HSV space (H 0..180, S and V 0..255):
// what a colour lookup classifies by, and what a description file names a tape's colour with.

#include <array>

namespace stereotrack {

// An inclusive box in OpenCV's 8-bit HSV space.
struct HsvBox {
  std::array<int, 3> min{0, 0, 0};
  std::array<int, 3> max{180, 255, 255};

  bool Contains(int h, int s, int v) const {
    return h >= min[0] && h <= max[0] && s >= min[1] && s <= max[1] && v >= min[2] && v <= max[2];
  }
};

}  // namespace stereotrack
