#include "stereotrack/estimate/plane_set.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/core/utility.hpp>
#include <optional>

#include "stereotrack/estimate/image_links.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// Orients the normal towards the origin (d >= 0).
Plane FacingOrigin(Plane plane) {
  if (plane.d < 0) {
    plane.normal = -plane.normal;
    plane.d = -plane.d;
  }
  return plane;
}

// The RMS distance of `plane`'s inliers to it.
void SetRms(const std::vector<UncertainPoint>& points, ExtractedPlane* plane) {
  double sum = 0;
  for (int i : plane->inliers) sum += std::pow(plane->plane.SignedDistance(points[i].x), 2);
  plane->rms_mm = std::sqrt(sum / plane->inliers.size());
}

// The weighted least-squares plane of points[indices]; nullopt as FitPlane.
std::optional<Plane> FitTo(const std::vector<UncertainPoint>& points,
                           const std::vector<int>& indices) {
  std::vector<UncertainPoint> chosen;
  chosen.reserve(indices.size());
  for (int i : indices) chosen.push_back(points[i]);
  return FitPlane(chosen);
}

// Refits `plane` on its inliers and sets its RMS; false when the fit fails.
bool Refit(const std::vector<UncertainPoint>& points, ExtractedPlane* plane) {
  const std::optional<Plane> fitted = FitTo(points, plane->inliers);
  if (!fitted) return false;
  plane->plane = FacingOrigin(*fitted);
  SetRms(points, plane);
  return true;
}

// Median over `a`'s inliers of their distance to `b` in sigmas.
double MedianSigmasTo(const std::vector<UncertainPoint>& points,
                      const ExtractedPlane& a,
                      const Plane& b) {
  std::vector<double> sigmas;
  sigmas.reserve(a.inliers.size());
  for (int i : a.inliers)
    sigmas.push_back(std::abs(b.SignedDistance(points[i].x)) / points[i].sigma_mm);
  return Median(sigmas);
}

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

// The next plane by plain RANSAC over the remaining points (no image positions); its inliers.
std::optional<std::vector<int>> RansacPlane(const std::vector<UncertainPoint>& points,
                                            const std::vector<int>& remaining,
                                            const PlaneSetOptions& options,
                                            uint64_t seed) {
  std::vector<UncertainPoint> samples;
  samples.reserve(remaining.size());
  for (int i : remaining) samples.push_back(points[i]);
  RansacOptions ransac;
  ransac.max_residual = options.max_sigmas;
  ransac.max_trials = options.max_trials;
  ransac.min_trials = std::min(options.max_trials, 20);
  ransac.seed = seed;
  const RansacReport<Plane> report = Ransac(UncertainPlaneEstimator(), samples, ransac);
  if (!report.success) return std::nullopt;
  std::vector<int> inliers;
  for (size_t k = 0; k < remaining.size(); ++k) {
    if (report.inlier_mask[k]) inliers.push_back(remaining[k]);
  }
  return inliers;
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

// Planes that are one piece of surface in the image (see the header): hypotheses, the best
// candidates among them, each refined on its linked group.
class CoherentPlaneSearch {
 public:
  CoherentPlaneSearch(const std::vector<UncertainPoint>& points,
                      const std::vector<Eigen::Vector2d>& pixels,
                      const PlaneSetOptions& options,
                      const PlaneLinkTest& link_test)
      : points_(points), pixels_(pixels), options_(options), link_test_(link_test) {
    const double spacing = MeanSpacing(pixels);
    const double radius =
        (link_test ? options.tested_link_spacings : options.link_spacings) * spacing;
    links_ = options.link_neighbours;
    // A plane's inliers link to their nearest inliers among each one's nearest points (three
    // times as many: the others lie on other surfaces); samples within a small neighbourhood
    // take a point and two of its local_neighbours nearest.
    const int wanted = std::max(2 * links_, options.local_neighbours);
    const std::vector<std::vector<int>> nearest =
        NeighbourGraph(pixels, std::max(radius, 4 * spacing), wanted);
    near_.resize(nearest.size());
    if (radius > 0) graph_.resize(nearest.size());
    for (size_t i = 0; i < nearest.size(); ++i) {
      for (int j : nearest[i]) {
        const double distance = (pixels[j] - pixels[i]).norm();
        if (static_cast<int>(near_[i].size()) < options.local_neighbours &&
            distance <= 4 * spacing) {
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
  std::optional<std::vector<int>> Next(const std::vector<int>& remaining,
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
          group = Group(plane, remaining, false);
          if (round == options_.refinements || group.size() < 3) break;
          const std::optional<Plane> refitted = FitTo(points_, group);
          if (!refitted) break;
          plane = FacingOrigin(*refitted);
        }
        refined[k] = {static_cast<int>(group.size()), plane};
      }
    });
    std::stable_sort(refined.begin(), refined.end(), [](const auto& a, const auto& b) {
      return a.first > b.first;
    });
    std::optional<std::vector<int>> best;
    std::vector<Plane> tested;
    for (const auto& [size, plane] : refined) {
      if (best && size <= static_cast<int>(best->size())) break;
      // Candidates that refined into the same plane are tested once.
      if (std::any_of(tested.begin(), tested.end(), [&](const Plane& other) {
            return SamePlane(plane, other);
          })) {
        continue;
      }
      tested.push_back(plane);
      std::vector<int> group = Group(plane, remaining, true);
      if (!best || group.size() > best->size()) best = std::move(group);
    }
    return best;
  }

 private:
  // The largest group of `plane`'s inliers among `remaining` linked in the image (`tested`:
  // through the link test under `plane`, where there is one).
  std::vector<int> Group(const Plane& plane, const std::vector<int>& remaining, bool tested) const {
    std::vector<int> inliers = InliersOf(points_, remaining, plane, options_.max_sigmas);
    if (graph_.empty() || inliers.empty()) return inliers;
    LinkTest accept;
    if (link_test_ && tested) {
      accept = [&](int i, int j) { return link_test_(plane, i, j); };
    }
    return LargestLinkedGroup(inliers, graph_, links_, accept);
  }

  // The best distinct hypotheses by MSAC score (truncated quadratic in sigmas) over the pool.
  std::vector<Plane> Candidates(const std::vector<int>& remaining,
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
  void Keep(float score, const Plane& plane, std::vector<std::pair<float, Plane>>* best) const {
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

  const std::vector<UncertainPoint>& points_;
  const std::vector<Eigen::Vector2d>& pixels_;
  const PlaneSetOptions& options_;
  const PlaneLinkTest& link_test_;
  int links_ = 0;
  std::vector<std::vector<int>> graph_, near_;
};
}  // namespace

void PlaneSetOptions::Check() const {
  THROW_CHECK(max_sigmas > 0 && min_inliers >= 3 && min_inlier_fraction >= 0 &&
                  min_inlier_fraction < 1 && max_planes >= 1 && merge_angle_deg >= 0 &&
                  max_trials >= 1 && link_spacings >= 0 && tested_link_spacings > 0 &&
                  link_neighbours >= 1 && hypotheses >= 1 && local_fraction >= 0 &&
                  local_fraction <= 1 && local_neighbours >= 2 && candidates >= 1 &&
                  refinements >= 0,
              "planes: expected max_sigmas > 0, min_inliers >= 3, 0 <= min_inlier_fraction < 1, "
              "max_planes >= 1, merge_angle_deg >= 0, max_trials >= 1, link spacings >= 0 (the "
              "tested ones > 0), link_neighbours >= 1, hypotheses >= 1, 0 <= local_fraction <= "
              "1, local_neighbours >= 2, candidates >= 1, refinements >= 0");
}

double PlaneAngleDeg(const Plane& a, const Plane& b) {
  const double c = std::min(1.0, std::abs(a.normal.dot(b.normal)));
  return std::acos(c) * 180.0 / M_PI;
}

std::vector<ExtractedPlane> ExtractPlanes(const std::vector<UncertainPoint>& points,
                                          const PlaneSetOptions& options,
                                          const std::vector<Eigen::Vector2d>* pixels,
                                          const PlaneLinkTest& link_test) {
  options.Check();
  THROW_CHECK(!pixels || pixels->size() == points.size(),
              "planes: {} pixels for {} points",
              pixels ? pixels->size() : 0,
              points.size());
  const int needed =
      std::max(options.min_inliers,
               static_cast<int>(std::ceil(options.min_inlier_fraction * points.size())));
  std::vector<int> remaining(points.size());
  for (size_t i = 0; i < points.size(); ++i) remaining[i] = static_cast<int>(i);
  std::vector<char> in_pool(points.size(), 1);
  std::optional<CoherentPlaneSearch> coherent;
  if (pixels && static_cast<int>(points.size()) >= needed) {
    coherent.emplace(points, *pixels, options, link_test);
  }
  std::vector<ExtractedPlane> planes;
  // A plane whose largest linked group is too small is drawn again (another seed), up to 3
  // times in a row.
  int attempt = 0, failures = 0;
  while (static_cast<int>(planes.size()) < options.max_planes &&
         static_cast<int>(remaining.size()) >= needed && failures < 3) {
    const uint64_t seed = options.seed + attempt++;
    std::optional<std::vector<int>> inliers = coherent
                                                  ? coherent->Next(remaining, in_pool, seed)
                                                  : RansacPlane(points, remaining, options, seed);
    if (!inliers) break;
    if (static_cast<int>(inliers->size()) < needed) {
      if (!coherent) break;
      ++failures;
      continue;
    }
    ExtractedPlane plane;
    plane.inliers = std::move(*inliers);
    if (!Refit(points, &plane)) break;
    failures = 0;
    for (int i : plane.inliers) in_pool[i] = 0;
    std::vector<int> rest;
    for (int i : remaining) {
      if (in_pool[i]) rest.push_back(i);
    }
    remaining = std::move(rest);
    planes.push_back(std::move(plane));
  }
  // Merge near-duplicates into the larger of the two, then refit.
  for (size_t a = 0; a < planes.size(); ++a) {
    for (size_t b = a + 1; b < planes.size();) {
      const bool same =
          PlaneAngleDeg(planes[a].plane, planes[b].plane) <= options.merge_angle_deg &&
          MedianSigmasTo(points, planes[b], planes[a].plane) <= options.max_sigmas;
      if (!same) {
        ++b;
        continue;
      }
      ExtractedPlane merged = planes[a];
      merged.inliers.insert(
          merged.inliers.end(), planes[b].inliers.begin(), planes[b].inliers.end());
      std::sort(merged.inliers.begin(), merged.inliers.end());
      if (Refit(points, &merged)) planes[a] = std::move(merged);
      planes.erase(planes.begin() + b);
    }
  }
  std::stable_sort(planes.begin(), planes.end(), [](const auto& x, const auto& y) {
    return x.inliers.size() > y.inliers.size();
  });
  return planes;
}

}  // namespace stereotrack
