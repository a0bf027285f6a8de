#pragma once

// A pen carrying ArUco markers (issue "marker pen"): each marker's id and its 4 corners in the
// pen frame (origin at the body's centre), in the order OpenCV's detector returns them
// (top-left, top-right, bottom-right, bottom-left of the marker image), and the tip. What
// markerpen.yaml holds.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace stereotrack {

struct MarkerPenModel {
  std::string dictionary = "DICT_4X4_50";
  double marker_length_mm = 0;
  std::vector<int> ids;
  std::vector<std::array<Eigen::Vector3d, 4>> corners;
  Eigen::Vector3d tip_mm = Eigen::Vector3d::Zero();

  // The index of marker `id`, if the pen carries it.
  std::optional<int> IndexOf(int id) const;
  // Throws Error (naming `source`) for no markers, duplicate or negative ids, a count of
  // corners that differs from the ids, a non-positive marker length, or two markers that
  // overlap in one plane.
  void Check(const std::string& source) const;
};

}  // namespace stereotrack
