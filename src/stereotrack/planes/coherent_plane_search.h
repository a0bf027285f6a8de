#pragma once

// The plane search that ExtractPlanes runs when the points' pixels are given (see
// plane_set.h): each plane the best of several candidates, MSAC's top hypotheses from samples
// drawn across the image and within small neighbourhoods, each refined on its inliers linked
// in the image; the candidate with the largest group whose links pass the link test wins.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "stereotrack/estimate/plane.h"
#include "stereotrack/planes/plane_set.h"

namespace stereotrack {

class CoherentPlaneSearch {
 public:
  // All are kept by reference and must outlive the search.
  CoherentPlaneSearch(const std::vector<UncertainPoint>& points,
                      const std::vector<Eigen::Vector2d>& pixels,
                      const PlaneSetOptions& options,
                      const PlaneLinkTest& link_test);

  // The next plane's largest linked group among `remaining` (ascending; in_pool[i]: point i
  // is among them); nothing where no hypothesis holds three points.
  std::optional<std::vector<int>> Next(const std::vector<int>& remaining,
                                       const std::vector<char>& in_pool,
                                       uint64_t seed) const;

 private:
  std::vector<std::vector<int>> Groups(const Plane& plane,
                                       const std::vector<int>& remaining,
                                       bool tested) const;
  std::vector<int> Surface(const std::vector<std::vector<int>>& groups) const;
  std::vector<Plane> Candidates(const std::vector<int>& remaining,
                                const std::vector<char>& in_pool,
                                uint64_t seed) const;
  void Keep(float score, const Plane& plane, std::vector<std::pair<float, Plane>>* best) const;

  const std::vector<UncertainPoint>& points_;
  const PlaneSetOptions& options_;
  const PlaneLinkTest& link_test_;
  int links_ = 0;
  // Each point's nearest others: for links (within reach) and for local samples.
  std::vector<std::vector<int>> graph_, near_;
};

}  // namespace stereotrack
