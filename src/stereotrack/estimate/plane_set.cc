#include "stereotrack/estimate/plane_set.h"

#include <algorithm>
#include <cmath>

#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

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

// Refits `plane` on its inliers and sets its RMS; false when the fit fails.
bool Refit(const std::vector<UncertainPoint>& points, ExtractedPlane* plane) {
  std::vector<UncertainPoint> inliers;
  inliers.reserve(plane->inliers.size());
  for (int i : plane->inliers) inliers.push_back(points[i]);
  const std::optional<Plane> fitted = FitPlane(inliers);
  if (!fitted) return false;
  plane->plane = FacingOrigin(*fitted);
  double sum = 0;
  for (const UncertainPoint& p : inliers) sum += std::pow(plane->plane.SignedDistance(p.x), 2);
  plane->rms_mm = std::sqrt(sum / inliers.size());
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

}  // namespace

void PlaneSetOptions::Check() const {
  THROW_CHECK(max_sigmas > 0 && min_inliers >= 3 && min_inlier_fraction >= 0 &&
                  min_inlier_fraction < 1 && max_planes >= 1 && merge_angle_deg >= 0 &&
                  max_trials >= 1,
              "planes: expected max_sigmas > 0, min_inliers >= 3, 0 <= min_inlier_fraction < 1, "
              "max_planes >= 1, merge_angle_deg >= 0, max_trials >= 1");
}

double PlaneAngleDeg(const Plane& a, const Plane& b) {
  const double c = std::min(1.0, std::abs(a.normal.dot(b.normal)));
  return std::acos(c) * 180.0 / M_PI;
}

std::vector<ExtractedPlane> ExtractPlanes(const std::vector<UncertainPoint>& points,
                                          const PlaneSetOptions& options) {
  options.Check();
  const int needed =
      std::max(options.min_inliers,
               static_cast<int>(std::ceil(options.min_inlier_fraction * points.size())));
  std::vector<int> remaining(points.size());
  for (size_t i = 0; i < points.size(); ++i) remaining[i] = static_cast<int>(i);
  std::vector<ExtractedPlane> planes;
  RansacOptions ransac;
  ransac.max_residual = options.max_sigmas;
  ransac.max_trials = options.max_trials;
  ransac.min_trials = std::min(options.max_trials, 20);
  while (static_cast<int>(planes.size()) < options.max_planes &&
         static_cast<int>(remaining.size()) >= needed) {
    std::vector<UncertainPoint> samples;
    samples.reserve(remaining.size());
    for (int i : remaining) samples.push_back(points[i]);
    ransac.seed = options.seed + planes.size();
    const RansacReport<Plane> report = Ransac(UncertainPlaneEstimator(), samples, ransac);
    if (!report.success || report.num_inliers < needed) break;
    ExtractedPlane plane;
    std::vector<int> rest;
    for (size_t k = 0; k < remaining.size(); ++k) {
      (report.inlier_mask[k] ? plane.inliers : rest).push_back(remaining[k]);
    }
    if (!Refit(points, &plane)) break;
    planes.push_back(std::move(plane));
    remaining = std::move(rest);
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
