#include "stereotrack/planes/plane_labeller.h"

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The hull of the inliers on the plane (corners in the rig frame) and its area.
void Extent(const std::vector<StereoMatch>& matches,
            const std::vector<int>& match_of_point,
            const ExtractedPlane& extracted,
            FoundPlane* plane) {
  const Eigen::Vector3d n = plane->plane.normal;
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  const Eigen::Vector3d origin = -plane->plane.d * n;
  std::vector<cv::Point2f> on_plane;
  on_plane.reserve(extracted.inliers.size());
  for (int i : extracted.inliers) {
    const Eigen::Vector3d r = matches[match_of_point[i]].point_mm - origin;
    on_plane.emplace_back(static_cast<float>(r.dot(u)), static_cast<float>(r.dot(v)));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(on_plane, hull);
  plane->area_mm2 = hull.size() >= 3 ? cv::contourArea(hull) : 0.0;
  for (const cv::Point2f& p : hull) plane->hull_mm.push_back(origin + p.x * u + p.y * v);
}

}  // namespace

void PlaneLabellerOptions::Check() const {
  THROW_CHECK(up.norm() > 0 && horizontal_deg > 0 && horizontal_deg < 45 && same_angle_deg > 0 &&
                  same_offset_fraction > 0,
              "plane labels: expected a non-zero up, 0 < horizontal_deg < 45 and positive "
              "same-plane limits");
}

PlaneLabeller::PlaneLabeller(const PlaneLabellerOptions& options) : options_(options) {
  options_.Check();
  options_.up.normalize();
}

void PlaneLabeller::Reset() {
  previous_.clear();
  next_id_ = 0;
}

void PlaneLabeller::Label(const std::vector<ExtractedPlane>& planes,
                          const std::vector<int>& match_of_point,
                          PlanesResult* result) {
  result->planes.clear();
  for (size_t k = 0; k < planes.size(); ++k) {
    FoundPlane plane;
    plane.plane = planes[k].plane;
    plane.inliers = static_cast<int>(planes[k].inliers.size());
    plane.rms_mm = planes[k].rms_mm;
    Extent(result->matches, match_of_point, planes[k], &plane);
    for (int i : planes[k].inliers) result->matches[match_of_point[i]].plane = static_cast<int>(k);
    result->planes.push_back(std::move(plane));
  }
  // Up: the largest plane near the given up direction (facing either way), or that direction.
  Eigen::Vector3d up = options_.up;
  for (const FoundPlane& plane : result->planes) {
    if (std::abs(plane.plane.normal.dot(options_.up)) >= std::cos(45 * kDeg)) {
      up = plane.plane.normal.dot(options_.up) > 0 ? plane.plane.normal : -plane.plane.normal;
      break;
    }
  }
  // The lowest plane facing up is the farthest below the rig: the largest d.
  int floor = -1;
  const double cos_h = std::cos(options_.horizontal_deg * kDeg);
  for (size_t k = 0; k < result->planes.size(); ++k) {
    FoundPlane& plane = result->planes[k];
    const double c = plane.plane.normal.dot(up);
    if (c >= cos_h) {
      plane.kind = "table";
      if (floor < 0 || plane.plane.d > result->planes[floor].plane.d) floor = static_cast<int>(k);
    } else if (c <= -cos_h) {
      plane.kind = "ceiling";
    } else if (std::abs(c) <= std::sin(options_.horizontal_deg * kDeg)) {
      plane.kind = "wall";
    } else {
      plane.kind = "other";
    }
  }
  if (floor >= 0) result->planes[floor].kind = "floor";
  // Ids: the previous frame's plane that is the same surface, else a new one.
  std::vector<char> taken(previous_.size(), 0);
  for (FoundPlane& plane : result->planes) {
    int same = -1;
    for (size_t p = 0; p < previous_.size(); ++p) {
      const double limit = options_.same_offset_fraction * std::max(plane.plane.d, 1.0);
      if (!taken[p] && PlaneAngleDeg(plane.plane, previous_[p].plane) <= options_.same_angle_deg &&
          plane.plane.normal.dot(previous_[p].plane.normal) > 0 &&
          std::abs(plane.plane.d - previous_[p].plane.d) <= limit) {
        same = static_cast<int>(p);
        break;
      }
    }
    if (same >= 0) {
      taken[same] = 1;
      plane.id = previous_[same].id;
    } else {
      plane.id = next_id_++;
    }
  }
  result->found = !result->planes.empty();
  previous_ = result->planes;
}

}  // namespace stereotrack
