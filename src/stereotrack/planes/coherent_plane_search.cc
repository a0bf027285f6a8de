#include "stereotrack/planes/coherent_plane_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/core/utility.hpp>

#include "stereotrack/planes/image_links.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// The remaining points within max_sigmas of `plane`, ascending as `remaining` is.
std::vector<int> InliersOf(const std::vector<UncertainPoint>& points,
                           const std::vector<int>& remaining,
                           const Plane& plane,
                           double max_sigmas) {
  std::vector<int> inliers;
  for (int i : remaining) {
    if (std::abs(plane.SignedDistance(points[i].x)) <= max_sigmas * points[i].sigma_mm) {
      inliers.push_back(i);
    }
  }
  return inliers;
}

// Two planes facing the origin within 2 degrees and 2 % of offset: one for the search.
bool SamePlane(const Plane& a, const Plane& b) {
  return a.normal.dot(b.normal) > std::cos(2 * M_PI / 180) &&
         std::abs(a.d - b.d) <= 0.02 * std::max(a.d, b.d);
}

// Points as x / sigma and 1 / sigma (float, one array each), so that a residual in sigmas is
// one dot product, and MSAC's score of a plane four points at a time.
class MsacPool {
 public:
  MsacPool(const std::vector<UncertainPoint>& points,
           const std::vector<int>& members,
           double max_sigmas)
      : inverse_t2_(static_cast<float>(1 / (max_sigmas * max_sigmas))) {
    for (int i : members) {
      const UncertainPoint& p = points[i];
      ws_.push_back(static_cast<float>(1 / p.sigma_mm));
      xs_.push_back(static_cast<float>(p.x.x() / p.sigma_mm));
      ys_.push_back(static_cast<float>(p.x.y() / p.sigma_mm));
      zs_.push_back(static_cast<float>(p.x.z() / p.sigma_mm));
    }
  }

  // The sum over the points of max(0, 1 - (residual / max_sigmas)^2).
  float Score(const Plane& plane) const {
    const float a = static_cast<float>(plane.normal.x());
    const float b = static_cast<float>(plane.normal.y());
    const float c = static_cast<float>(plane.normal.z());
    const float d = static_cast<float>(plane.d);
    const int n = static_cast<int>(ws_.size());
    int k = 0;
    float sum = 0;
#if CV_SIMD128
    const cv::v_float32x4 va = cv::v_setall_f32(a), vb = cv::v_setall_f32(b),
                          vc = cv::v_setall_f32(c), vd = cv::v_setall_f32(d),
                          vt = cv::v_setall_f32(inverse_t2_), one = cv::v_setall_f32(1),
                          zero = cv::v_setzero_f32();
    cv::v_float32x4 total = zero;
    for (; k + 4 <= n; k += 4) {
      const cv::v_float32x4 r = va * cv::v_load(&xs_[k]) + vb * cv::v_load(&ys_[k]) +
                                vc * cv::v_load(&zs_[k]) + vd * cv::v_load(&ws_[k]);
      total += cv::v_max(zero, one - r * r * vt);
    }
    sum = cv::v_reduce_sum(total);
#endif
    for (; k < n; ++k) {
      const float r = a * xs_[k] + b * ys_[k] + c * zs_[k] + d * ws_[k];
      sum += std::max(0.0f, 1 - r * r * inverse_t2_);
    }
    return sum;
  }

 private:
  float inverse_t2_;
  std::vector<float> xs_, ys_, zs_, ws_;
};

}  // namespace

CoherentPlaneSearch::CoherentPlaneSearch(const std::vector<UncertainPoint>& points,
                                         const std::vector<Eigen::Vector2d>& pixels,
                                         const PlaneSetOptions& options,
                                         const PlaneLinkTest& link_test)
    : points_(points), options_(options), link_test_(link_test) {
  const double spacing = MeanSpacing(pixels);
  const double radius =
      (link_test ? options.tested_link_spacings : options.link_spacings) * spacing;
  links_ = options.link_neighbours;
  // A plane's inliers link to their nearest inliers among each one's nearest points (twice
  // as many: the others lie on other surfaces); samples within a small neighbourhood
  // take a point and two of its local_neighbours nearest.
  const int wanted = std::max(2 * links_, options.local_neighbours);
  const std::vector<std::vector<int>> nearest =
      NeighbourGraph(pixels, std::max(radius, 4 * spacing), wanted);
  near_.resize(nearest.size());
  if (radius > 0) graph_.resize(nearest.size());
  for (size_t i = 0; i < nearest.size(); ++i) {
    for (int j : nearest[i]) {
      const double distance = (pixels[j] - pixels[i]).norm();
      if (static_cast<int>(near_[i].size()) < options.local_neighbours && distance <= 4 * spacing) {
        near_[i].push_back(j);
      }
      if (radius > 0 && static_cast<int>(graph_[i].size()) < 2 * links_ && distance <= radius) {
        graph_[i].push_back(j);
      }
    }
  }
}

// The next plane's largest linked group among `remaining` (in_pool[i]: point i is in it);
// nothing where no hypothesis holds three points.
std::optional<std::vector<int>> CoherentPlaneSearch::Next(const std::vector<int>& remaining,
                                                          const std::vector<char>& in_pool,
                                                          uint64_t seed) const {
  // Each candidate refined on its group linked by distance alone; the tested links make a
  // subset of those, so a candidate whose group is no larger than the best tested one so far
  // cannot win (the most promising are tested first).
  const std::vector<Plane> candidates = Candidates(remaining, in_pool, seed);
  std::vector<std::pair<int, Plane>> refined(candidates.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(candidates.size())), [&](const cv::Range& r) {
    for (int k = r.start; k < r.end; ++k) {
      Plane plane = candidates[k];
      std::vector<int> group;
      for (int round = 0;; ++round) {
        std::vector<std::vector<int>> groups = Groups(plane, remaining, false);
        std::vector<int> next = groups.empty() ? std::vector<int>() : std::move(groups.front());
        // The same group again would refit to the same plane: refined.
        const bool settled = next == group;
        group = std::move(next);
        if (settled || round == options_.refinements || group.size() < 3) break;
        const std::optional<Plane> refitted = FitPlane(points_, group);
        if (!refitted) break;
        plane = FacingOrigin(*refitted);
      }
      refined[k] = {static_cast<int>(group.size()), plane};
    }
  });
  std::stable_sort(refined.begin(), refined.end(), [](const auto& a, const auto& b) {
    return a.first > b.first;
  });
  std::optional<std::vector<std::vector<int>>> best;  // the winner's groups
  std::vector<Plane> tested;
  for (const auto& [size, plane] : refined) {
    if (best && size <= static_cast<int>(best->front().size())) break;
    // Candidates that refined into the same plane are tested once.
    if (std::any_of(tested.begin(), tested.end(), [&candidate = plane](const Plane& other) {
          return SamePlane(candidate, other);
        })) {
      continue;
    }
    tested.push_back(plane);
    std::vector<std::vector<int>> groups = Groups(plane, remaining, true);
    if (!groups.empty() && (!best || groups.front().size() > best->front().size())) {
      best = std::move(groups);
    }
  }
  if (!best) return std::nullopt;
  return Surface(*best);
}

// The winner's largest group, and its other groups of piece_points or more whose own plane
// lies within piece_angle_deg of the largest one's: the same surface seen on both sides of
// something in front of it (a table leg before the floor), which the images do not link.
std::vector<int> CoherentPlaneSearch::Surface(const std::vector<std::vector<int>>& groups) const {
  std::vector<int> surface = groups.front();
  const std::optional<Plane> largest = FitPlane(points_, surface);
  for (size_t k = 1; largest && k < groups.size(); ++k) {
    const std::optional<Plane> own = FitPlane(points_, groups[k]);
    if (own && PlaneAngleDeg(*own, *largest) <= options_.piece_angle_deg) {
      surface.insert(surface.end(), groups[k].begin(), groups[k].end());
    }
  }
  std::sort(surface.begin(), surface.end());
  return surface;
}

// The groups of `plane`'s inliers among `remaining` linked in the image, the largest first;
// `tested`: through the link test under `plane` (where there is one), then also the others of
// piece_points or more. None without inliers.
std::vector<std::vector<int>> CoherentPlaneSearch::Groups(const Plane& plane,
                                                          const std::vector<int>& remaining,
                                                          bool tested) const {
  std::vector<int> inliers = InliersOf(points_, remaining, plane, options_.max_sigmas);
  if (inliers.empty()) return {};
  if (graph_.empty()) return {inliers};
  LinkTest accept;
  if (link_test_ && tested) {
    accept = [&](int i, int j) { return link_test_(plane, i, j); };
  }
  return LinkedGroups(inliers,
                      graph_,
                      links_,
                      accept,
                      tested ? options_.piece_points : std::numeric_limits<int>::max());
}

// The best distinct hypotheses by MSAC score (truncated quadratic in sigmas) over the pool.
std::vector<Plane> CoherentPlaneSearch::Candidates(const std::vector<int>& remaining,
                                                   const std::vector<char>& in_pool,
                                                   uint64_t seed) const {
  const int n = static_cast<int>(remaining.size());
  const MsacPool pool(points_, remaining, options_.max_sigmas);
  Random random(seed);
  std::vector<Plane> hypotheses;
  // A small pool needs fewer: four draws per point at most.
  const int draws = std::min(options_.hypotheses, 4 * n);
  hypotheses.reserve(draws);
  std::vector<int> near;
  for (int h = 0; h < draws; ++h) {
    int chosen[3];
    chosen[0] = remaining[random.UniformInt(0, n - 1)];
    near.clear();
    if (random.Uniform() < options_.local_fraction) {
      for (int j : near_[chosen[0]]) {
        if (in_pool[j]) near.push_back(j);
      }
    }
    if (near.size() >= 2) {
      const int a = random.UniformInt(0, static_cast<int>(near.size()) - 1);
      int b = random.UniformInt(0, static_cast<int>(near.size()) - 2);
      if (b >= a) ++b;
      chosen[1] = near[a];
      chosen[2] = near[b];
    } else {
      for (int j = 1; j < 3; ++j) {
        do {
          chosen[j] = remaining[random.UniformInt(0, n - 1)];
        } while (std::find(chosen, chosen + j, chosen[j]) != chosen + j);
      }
    }
    const std::optional<Plane> plane =
        PlaneThrough(points_[chosen[0]].x, points_[chosen[1]].x, points_[chosen[2]].x);
    if (plane) hypotheses.push_back(FacingOrigin(*plane));
  }
  // Scored on all threads, kept in the order drawn (the same result on any number).
  std::vector<float> scores(hypotheses.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(hypotheses.size())), [&](const cv::Range& r) {
    for (int h = r.start; h < r.end; ++h) scores[h] = pool.Score(hypotheses[h]);
  });
  std::vector<std::pair<float, Plane>> best;  // highest score first
  for (size_t h = 0; h < hypotheses.size(); ++h) Keep(scores[h], hypotheses[h], &best);
  std::vector<Plane> planes;
  for (const auto& [s, plane] : best) planes.push_back(plane);
  return planes;
}

// Keeps `plane` among the `candidates` best distinct ones (a plane the SamePlane as a better
// one is that one again).
void CoherentPlaneSearch::Keep(float score,
                               const Plane& plane,
                               std::vector<std::pair<float, Plane>>* best) const {
  const int size = static_cast<int>(best->size());
  if (size == options_.candidates && score <= best->back().first) return;
  for (int k = 0; k < size; ++k) {
    if (!SamePlane(plane, (*best)[k].second)) continue;
    if ((*best)[k].first >= score) return;
    best->erase(best->begin() + k);
    break;
  }
  const auto at = std::find_if(
      best->begin(), best->end(), [&](const auto& entry) { return entry.first < score; });
  best->insert(at, {score, plane});
  if (static_cast<int>(best->size()) > options_.candidates) best->pop_back();
}

}  // namespace stereotrack
