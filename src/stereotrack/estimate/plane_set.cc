#include "stereotrack/estimate/plane_set.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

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

// Union-find over point indices.
int Root(std::vector<int>* parent, int i) {
  while ((*parent)[i] != i) i = (*parent)[i] = (*parent)[(*parent)[i]];
  return i;
}

// The largest subset of `members` whose pixels link up by steps of at most `radius` (grid
// hashing: only neighbouring cells are compared). Ascending.
std::vector<int> LargestLinkedGroup(const std::vector<int>& members,
                                    const std::vector<Eigen::Vector2d>& pixels,
                                    double radius) {
  const int n = static_cast<int>(members.size());
  std::vector<int> parent(n);
  for (int k = 0; k < n; ++k) parent[k] = k;
  std::map<std::pair<int, int>, std::vector<int>> cells;
  auto cell = [&](int k) {
    const Eigen::Vector2d& p = pixels[members[k]];
    return std::pair<int, int>(static_cast<int>(std::floor(p.x() / radius)),
                               static_cast<int>(std::floor(p.y() / radius)));
  };
  for (int k = 0; k < n; ++k) cells[cell(k)].push_back(k);
  for (int k = 0; k < n; ++k) {
    const auto [cx, cy] = cell(k);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const auto found = cells.find({cx + dx, cy + dy});
        if (found == cells.end()) continue;
        for (int j : found->second) {
          if (j <= k || (pixels[members[j]] - pixels[members[k]]).norm() > radius) continue;
          parent[Root(&parent, j)] = Root(&parent, k);
        }
      }
    }
  }
  std::vector<int> size(n, 0);
  int best = 0;
  for (int k = 0; k < n; ++k) {
    const int r = Root(&parent, k);
    if (++size[r] > size[best]) best = r;
  }
  std::vector<int> group;
  for (int k = 0; k < n; ++k) {
    if (Root(&parent, k) == best) group.push_back(members[k]);
  }
  return group;
}

// The mean spacing of the points in the image: sqrt(bounding box area / count).
double MeanSpacing(const std::vector<Eigen::Vector2d>& pixels) {
  if (pixels.empty()) return 0;
  Eigen::Vector2d low = pixels[0], high = pixels[0];
  for (const Eigen::Vector2d& p : pixels) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Eigen::Vector2d extent = (high - low).cwiseMax(Eigen::Vector2d(1, 1));
  return std::sqrt(extent.x() * extent.y() / pixels.size());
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
                                          const PlaneSetOptions& options,
                                          const std::vector<Eigen::Vector2d>* pixels) {
  options.Check();
  THROW_CHECK(!pixels || pixels->size() == points.size(),
              "planes: {} pixels for {} points",
              pixels ? pixels->size() : 0,
              points.size());
  const double link_radius =
      pixels && options.link_spacings > 0 ? options.link_spacings * MeanSpacing(*pixels) : 0;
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
  // A plane whose largest linked group is too small is drawn again (another seed), up to 3
  // times in a row.
  int attempt = 0, failures = 0;
  while (static_cast<int>(planes.size()) < options.max_planes &&
         static_cast<int>(remaining.size()) >= needed && failures < 3) {
    std::vector<UncertainPoint> samples;
    samples.reserve(remaining.size());
    for (int i : remaining) samples.push_back(points[i]);
    ransac.seed = options.seed + attempt++;
    const RansacReport<Plane> report = Ransac(UncertainPlaneEstimator(), samples, ransac);
    if (!report.success || report.num_inliers < needed) break;
    ExtractedPlane plane;
    std::vector<int> rest;
    for (size_t k = 0; k < remaining.size(); ++k) {
      (report.inlier_mask[k] ? plane.inliers : rest).push_back(remaining[k]);
    }
    if (link_radius > 0) {
      const std::vector<int> group = LargestLinkedGroup(plane.inliers, *pixels, link_radius);
      if (static_cast<int>(group.size()) < needed) {
        ++failures;
        continue;
      }
      std::vector<int> left_out;
      std::set_difference(plane.inliers.begin(),
                          plane.inliers.end(),
                          group.begin(),
                          group.end(),
                          std::back_inserter(left_out));
      rest.insert(rest.end(), left_out.begin(), left_out.end());
      std::sort(rest.begin(), rest.end());
      plane.inliers = group;
    }
    if (!Refit(points, &plane)) break;
    failures = 0;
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
