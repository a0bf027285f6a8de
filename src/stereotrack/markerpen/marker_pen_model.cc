#include "stereotrack/markerpen/marker_pen_model.h"

#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <vector>

#include "stereotrack/markerpen/polyhedron_net.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

std::optional<int> MarkerPenModel::IndexOf(int id) const {
  for (size_t k = 0; k < ids.size(); ++k) {
    if (ids[k] == id) return static_cast<int>(k);
  }
  return std::nullopt;
}

void MarkerPenModel::Check(const std::string& source) const {
  THROW_CHECK(!ids.empty(), "{}: the pen carries no markers (marker_ids is empty)", source);
  THROW_CHECK(ids.size() == corners.size(),
              "{}: {} marker ids but {} rows of marker_corners_mm",
              source,
              ids.size(),
              corners.size());
  THROW_CHECK(marker_length_mm > 0, "{}: marker_length_mm must be positive", source);
  std::set<int> seen;
  for (int id : ids) {
    THROW_CHECK(id >= 0, "{}: marker id {} is negative", source, id);
    THROW_CHECK(seen.insert(id).second,
                "{}: marker id {} appears twice in marker_ids; each marker must be unique",
                source,
                id);
  }
  // Two markers overlap where they lie in one plane (normals within 5 degrees, centres within
  // 0.5 mm of one plane) and their squares intersect there: two glued on one face, or a row of
  // corners copied.
  const auto centre = [&](size_t k) {
    return 0.25 * (corners[k][0] + corners[k][1] + corners[k][2] + corners[k][3]);
  };
  std::vector<Eigen::Vector3d> normals;
  for (size_t k = 0; k < ids.size(); ++k) {
    normals.push_back(
        (corners[k][1] - corners[k][0]).cross(corners[k][3] - corners[k][0]).normalized());
    THROW_CHECK(normals.back().allFinite() && normals.back().norm() > 0.5 && centre(k).allFinite(),
                "{}: the corners of marker {} do not make a square (not finite, or on one line)",
                source,
                ids[k]);
  }
  for (size_t a = 0; a < ids.size(); ++a) {
    const Eigen::Vector3d& normal = normals[a];
    const Eigen::Vector3d u = (corners[a][1] - corners[a][0]).normalized();
    const Eigen::Vector3d v = normal.cross(u);
    const auto in_plane = [&](size_t k) {
      std::vector<Eigen::Vector2d> square;
      for (const Eigen::Vector3d& x : corners[k]) {
        square.emplace_back(u.dot(x - corners[a][0]), v.dot(x - corners[a][0]));
      }
      return square;
    };
    for (size_t b = a + 1; b < ids.size(); ++b) {
      if (std::abs(normal.dot(normals[b])) < std::cos(5 * M_PI / 180) ||
          std::abs(normal.dot(centre(b) - centre(a))) > 0.5) {
        continue;
      }
      THROW_CHECK(!sim::ConvexPolygonsOverlap(in_plane(a), in_plane(b)),
                  "{}: markers {} and {} overlap (their corners lie in one plane, their squares "
                  "intersect); each marker needs its own place on the body",
                  source,
                  ids[a],
                  ids[b]);
    }
  }
}

}  // namespace stereotrack
