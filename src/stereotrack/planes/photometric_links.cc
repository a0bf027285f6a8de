#include "stereotrack/planes/photometric_links.h"

#include <array>
#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr int kMaxHalfSize = 7;

}  // namespace

void PhotometricLinkOptions::Check() const {
  THROW_CHECK(step_px > 0 && half_size >= 1 && half_size <= kMaxHalfSize && min_texture >= 0 &&
                  min_ncc >= -1 && min_ncc <= 1 && min_agreeing >= 0 && min_agreeing <= 1,
              "planes: expected a photometric link step > 0, 1 <= half size <= {}, texture >= "
              "0, -1 <= min ncc <= 1 and 0 <= min agreeing <= 1",
              kMaxHalfSize);
}

PhotometricLinkTest::PhotometricLinkTest(const cv::Mat& left,
                                         const cv::Mat& right,
                                         const StereoRig& rig,
                                         const std::vector<Eigen::Vector2d>& pixels,
                                         const std::vector<Eigen::Vector2d>& undistorted,
                                         const PhotometricLinkOptions& options,
                                         std::optional<RowOffset> rows)
    : left_(left),
      right_(right),
      rig_(rig),
      pixels_(pixels),
      undistorted_(undistorted),
      right_from_left_(rig.right_from_left()),
      options_(options),
      rows_(rows) {
  options_.Check();
  CHECK(left.type() == CV_8UC1 && right.type() == CV_8UC1,
        "photometric links need 8-bit grey images");
  CHECK(pixels.size() == undistorted.size(), "photometric links: as many pixels as points");
}

bool PhotometricLinkTest::operator()(const Plane& plane, int i, int j) const {
  const Eigen::Vector2d &a = pixels_[i], &b = pixels_[j];
  const int pieces = static_cast<int>((b - a).norm() / options_.step_px);
  if (pieces < 2) return true;
  // The samples lie evenly between the ends' undistorted coordinates (the path bends with the
  // lens as a straight line in the scene does).
  const Eigen::Vector2d &from = undistorted_[i], &to = undistorted_[j];
  const Eigen::Vector2d focal(rig_.left().fx(), rig_.left().fy());
  int textured = 0, agreeing = 0;
  for (int k = 1; k < pieces; ++k) {
    const Eigen::Vector2d ray = from + (to - from) * (static_cast<double>(k) / pieces);
    const Eigen::Vector2d pixel = rig_.left().Project(ray.homogeneous());
    const Eigen::Vector2d whole(std::round(pixel.x()), std::round(pixel.y()));
    // The whole pixel's ray, to first order (within half a pixel of the sample).
    const int verdict = Sample(plane,
                               static_cast<int>(whole.x()),
                               static_cast<int>(whole.y()),
                               ray + (whole - pixel).cwiseQuotient(focal));
    textured += verdict != 0;
    agreeing += verdict > 0;
    // Decided whatever the samples left say?
    const int left = pieces - 1 - k, disagreeing = textured - agreeing;
    const double m = options_.min_agreeing;
    if ((agreeing + left) * (1 - m) < m * disagreeing) return false;
    if (agreeing * (1 - m) >= m * (disagreeing + left)) return true;
  }
  return agreeing >= options_.min_agreeing * textured;
}

int PhotometricLinkTest::Sample(const Plane& plane,
                                int x,
                                int y,
                                const Eigen::Vector2d& undistorted) const {
  const int h = options_.half_size, side = 2 * h + 1, n = side * side;
  if (x < h || y < h || x + h >= left_.cols || y + h >= left_.rows) return 0;
  std::array<float, (2 * kMaxHalfSize + 1) * (2 * kMaxHalfSize + 1)> l{};
  double sum = 0, sum2 = 0;
  for (int dy = -h, k = 0; dy <= h; ++dy) {
    const uint8_t* row = left_.ptr<uint8_t>(y + dy) + x - h;
    for (int dx = 0; dx < side; ++dx, ++k) {
      l[k] = row[dx];
      sum += row[dx];
      sum2 += row[dx] * row[dx];
    }
  }
  const double mean_l = sum / n, var_l = sum2 / n - mean_l * mean_l;
  if (var_l < options_.min_texture * options_.min_texture) return 0;
  // Where the plane meets this pixel's ray, and where the right camera sees that point.
  const Eigen::Vector3d ray = undistorted.homogeneous();
  const double depth = -plane.d / plane.normal.dot(ray);
  if (!(depth > 0 && std::isfinite(depth))) return -1;
  const Eigen::Vector3d in_right = right_from_left_ * (ray * depth);
  if (in_right.z() <= 0) return -1;
  Eigen::Vector2d q = rig_.right().Project(in_right);
  // In whole rows: a patch interpolated between rows is a blurred one, which on fine texture
  // costs more correlation than the fraction of a row gains (Motorcycle's wall, rows 0.23 px
  // off: found with 4 of 12 seeds uncorrected or corrected by whole rows, 1 of 12 by fractions).
  if (rows_) q.y() += std::round(rows_->At({x, y}, x - q.x()));
  // Checked before the conversion: a plane nearly along the ray puts q anywhere.
  if (!(q.x() >= h && q.y() >= h && q.x() < right_.cols - h - 1 && q.y() < right_.rows - h - 1)) {
    return 0;
  }
  const int x0 = static_cast<int>(std::floor(q.x())), y0 = static_cast<int>(std::floor(q.y()));
  const float fx = static_cast<float>(q.x() - x0), fy = static_cast<float>(q.y() - y0);
  sum = sum2 = 0;
  double cross = 0;
  for (int dy = -h, k = 0; dy <= h; ++dy) {
    const uint8_t* top = right_.ptr<uint8_t>(y0 + dy) + x0 - h;
    const uint8_t* bottom = top + right_.step[0];
    for (int dx = 0; dx < side; ++dx, ++k) {
      const float upper = top[dx] + fx * (top[dx + 1] - top[dx]);
      const float lower = bottom[dx] + fx * (bottom[dx + 1] - bottom[dx]);
      const float value = upper + fy * (lower - upper);
      sum += value;
      sum2 += value * value;
      cross += value * l[k];
    }
  }
  const double mean_r = sum / n, var_r = sum2 / n - mean_r * mean_r;
  if (var_r <= 0) return -1;
  const double ncc = (cross / n - mean_l * mean_r) / std::sqrt(var_l * var_r);
  return ncc >= options_.min_ncc ? 1 : -1;
}

}  // namespace stereotrack
