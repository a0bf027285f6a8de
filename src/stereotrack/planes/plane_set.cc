#include "stereotrack/planes/plane_set.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "stereotrack/planes/coherent_plane_search.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

// The RMS distance of `plane`'s inliers to it.
void SetRms(const std::vector<UncertainPoint>& points, ExtractedPlane* plane) {
  double sum = 0;
  for (int i : plane->inliers) sum += std::pow(plane->plane.SignedDistance(points[i].x), 2);
  plane->rms_mm = std::sqrt(sum / plane->inliers.size());
}

// Refits `plane` on its inliers and sets its RMS; false when the fit fails.
bool Refit(const std::vector<UncertainPoint>& points,
           const PlaneSetOptions& options,
           ExtractedPlane* plane) {
  const std::optional<Plane> fitted =
      options.refit_tukey_c > 0 ? FitPlaneTukey(points, plane->inliers, options.refit_tukey_c)
                                : FitPlane(points, plane->inliers);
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

}  // namespace

void PlaneSetOptions::Check() const {
  THROW_CHECK(
      max_sigmas > 0 && min_inliers >= 3 && min_inlier_fraction >= 0 && min_inlier_fraction < 1 &&
          max_planes >= 1 && merge_angle_deg >= 0 && max_trials >= 1 && link_spacings >= 0 &&
          tested_link_spacings > 0 && link_neighbours >= 1 && hypotheses >= 1 &&
          local_fraction >= 0 && local_fraction <= 1 && local_neighbours >= 2 && candidates >= 1 &&
          refinements >= 0 && piece_points >= 3 && piece_angle_deg >= 0 && refit_tukey_c >= 0,
      "planes: expected max_sigmas > 0, min_inliers >= 3, 0 <= min_inlier_fraction < 1, "
      "max_planes >= 1, merge_angle_deg >= 0, max_trials >= 1, link spacings >= 0 (the "
      "tested ones > 0), link_neighbours >= 1, hypotheses >= 1, 0 <= local_fraction <= "
      "1, local_neighbours >= 2, candidates >= 1, refinements >= 0, piece_points >= 3, "
      "piece_angle_deg >= 0, refit_tukey_c >= 0");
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
    if (!Refit(points, options, &plane)) break;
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
      if (Refit(points, options, &merged)) planes[a] = std::move(merged);
      planes.erase(planes.begin() + b);
    }
  }
  std::stable_sort(planes.begin(), planes.end(), [](const auto& x, const auto& y) {
    return x.inliers.size() > y.inliers.size();
  });
  return planes;
}

}  // namespace stereotrack
