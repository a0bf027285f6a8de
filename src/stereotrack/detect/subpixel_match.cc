#include "stereotrack/detect/subpixel_match.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// SSD between the patches centred at (lx, ly) in `left` and (rx, ry) in `right` (all inside).
int64_t Ssd(const cv::Mat& left, const cv::Mat& right, int lx, int ly, int rx, int ry, int h) {
  int64_t sum = 0;
  for (int dy = -h; dy <= h; ++dy) {
    const uint8_t* a = left.ptr<uint8_t>(ly + dy) + lx - h;
    const uint8_t* b = right.ptr<uint8_t>(ry + dy) + rx - h;
    for (int k = 0; k <= 2 * h; ++k) {
      const int diff = static_cast<int>(a[k]) - static_cast<int>(b[k]);
      sum += diff * diff;
    }
  }
  return sum;
}

// Normalised cross-correlation of the same two patches; 0 where either is flat.
double Ncc(const cv::Mat& left, const cv::Mat& right, int lx, int ly, int rx, int ry, int h) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (int dy = -h; dy <= h; ++dy) {
    const uint8_t* a = left.ptr<uint8_t>(ly + dy) + lx - h;
    const uint8_t* b = right.ptr<uint8_t>(ry + dy) + rx - h;
    for (int k = 0; k <= 2 * h; ++k) {
      sa += a[k];
      sb += b[k];
      saa += a[k] * a[k];
      sbb += b[k] * b[k];
      sab += a[k] * b[k];
    }
  }
  const double n = (2 * h + 1) * (2 * h + 1);
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  if (va <= 0 || vb <= 0) return 0;
  return (sab - sa * sb / n) / std::sqrt(va * vb);
}

bool Inside(const cv::Mat& image, int x, int y, int margin) {
  return x >= margin && y >= margin && x < image.cols - margin && y < image.rows - margin;
}

// The minimum of the quadratic through the 3x3 SSD values s (index [dy + 1][dx + 1]) relative
// to the centre; nothing where the quadratic has no minimum or it lies beyond a pixel (the
// cross term matters: a slanted texture tilts the bowl).
std::optional<Eigen::Vector2d> QuadraticMinimum(const int64_t s[3][3]) {
  const double gx = 0.5 * (s[1][2] - s[1][0]);
  const double gy = 0.5 * (s[2][1] - s[0][1]);
  const double hxx = s[1][2] + s[1][0] - 2.0 * s[1][1];
  const double hyy = s[2][1] + s[0][1] - 2.0 * s[1][1];
  const double hxy = 0.25 * (s[2][2] - s[2][0] - s[0][2] + s[0][0]);
  const double det = hxx * hyy - hxy * hxy;
  if (!(hxx > 0 && det > 0)) return std::nullopt;
  const Eigen::Vector2d offset(-(hyy * gx - hxy * gy) / det, -(hxx * gy - hxy * gx) / det);
  if (offset.cwiseAbs().maxCoeff() > 1) return std::nullopt;
  return offset;
}

}  // namespace

void SubpixelMatchOptions::Check() const {
  THROW_CHECK(half_size >= 1 && max_steps >= 0 && min_ncc >= -1 && min_ncc <= 1,
              "subpixel matching: expected half_size >= 1, max_steps >= 0 and -1 <= min_ncc <= 1");
}

std::optional<Eigen::Vector2d> RefineMatch(const cv::Mat& left,
                                           const cv::Mat& right,
                                           const Eigen::Vector2d& left_px,
                                           const Eigen::Vector2d& right_px,
                                           const SubpixelMatchOptions& options) {
  CHECK(left.type() == CV_8UC1 && right.type() == CV_8UC1, "RefineMatch needs 8-bit grey");
  const int h = options.half_size;
  const int lx = static_cast<int>(std::lround(left_px.x()));
  const int ly = static_cast<int>(std::lround(left_px.y()));
  int rx = static_cast<int>(std::lround(right_px.x()));
  int ry = static_cast<int>(std::lround(right_px.y()));
  if (!Inside(left, lx, ly, h)) return std::nullopt;
  // SSD at the 3x3 offsets around (rx, ry); index [dy + 1][dx + 1].
  int64_t s[3][3];
  for (int step = 0;; ++step) {
    if (!Inside(right, rx, ry, h + 1)) return std::nullopt;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx)
        s[dy + 1][dx + 1] = Ssd(left, right, lx, ly, rx + dx, ry + dy, h);
    }
    int best_x = 0, best_y = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (s[dy + 1][dx + 1] < s[best_y + 1][best_x + 1]) {
          best_x = dx;
          best_y = dy;
        }
      }
    }
    if (best_x == 0 && best_y == 0) break;
    if (step == options.max_steps) return std::nullopt;
    rx += best_x;
    ry += best_y;
  }
  if (Ncc(left, right, lx, ly, rx, ry, h) < options.min_ncc) return std::nullopt;
  const std::optional<Eigen::Vector2d> offset = QuadraticMinimum(s);
  if (!offset) return std::nullopt;
  return Eigen::Vector2d(rx, ry) + *offset;
}

void EpipolarSearchOptions::Check() const {
  THROW_CHECK(half_size >= 1 && half_size <= 10,
              "epipolar search: half_size must be 1..10, got {}",
              half_size);
  THROW_CHECK(min_ncc > 0 && min_ncc <= 1 && min_margin >= 0 && exclusion_px >= 1,
              "epipolar search: expected 0 < min_ncc <= 1, min_margin >= 0, exclusion_px >= 1");
}

std::optional<Eigen::Vector2d> SearchEpipolarLine(const cv::Mat& left,
                                                  const cv::Mat& right,
                                                  const StereoRig& rig,
                                                  const Eigen::Vector2d& left_px,
                                                  double min_depth_mm,
                                                  double max_depth_mm,
                                                  const EpipolarSearchOptions& options) {
  const int h = options.half_size;
  const int lx = static_cast<int>(std::lround(left_px.x()));
  const int ly = static_cast<int>(std::lround(left_px.y()));
  if (!Inside(left, lx, ly, h)) return std::nullopt;
  const Eigen::Vector3d ray = rig.left().Unproject(left_px);
  if (ray.z() <= 0) return std::nullopt;
  const Rigid3d right_from_left = rig.right_from_left();
  auto project = [&](double inverse_depth) {
    const Eigen::Vector3d in_right = right_from_left * (ray / (ray.z() * inverse_depth));
    return in_right.z() > 0 ? rig.right().Project(in_right)
                            : Eigen::Vector2d(-1e9, -1e9);  // behind the right camera
  };
  // One sample per pixel of the curve's length, even in inverse depth (as disparity is).
  const double near = 1 / min_depth_mm, far = 1 / max_depth_mm;
  const int samples =
      std::clamp(static_cast<int>(std::ceil((project(near) - project(far)).norm())) + 1, 2, 4000);
  // The left patch's sums once; per sample only the right patch's and the products, in
  // integers (the search runs for every unmatched corner).
  const int side = 2 * h + 1;
  const int64_t n = side * side;
  int64_t sa = 0, saa = 0;
  for (int dy = -h; dy <= h; ++dy) {
    const uint8_t* a = left.ptr<uint8_t>(ly + dy) + lx - h;
    for (int k = 0; k < side; ++k) sa += a[k], saa += a[k] * a[k];
  }
  const int64_t va = n * saa - sa * sa;
  if (va <= 0) return std::nullopt;
  auto ncc_at = [&](int rx, int ry) {
    int64_t sb = 0, sbb = 0, sab = 0;
    for (int dy = -h; dy <= h; ++dy) {
      const uint8_t* a = left.ptr<uint8_t>(ly + dy) + lx - h;
      const uint8_t* b = right.ptr<uint8_t>(ry + dy) + rx - h;
      for (int k = 0; k < side; ++k) sb += b[k], sbb += b[k] * b[k], sab += a[k] * b[k];
    }
    const int64_t vb = n * sbb - sb * sb;
    if (vb <= 0) return 0.0;
    return static_cast<double>(n * sab - sa * sb) /
           std::sqrt(static_cast<double>(va) * static_cast<double>(vb));
  };
  double best = -1, runner_up = -1;
  cv::Point best_px(-1, -1);
  std::vector<std::pair<cv::Point, double>> scored;
  cv::Point last(-1, -1);
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d p = project(far + (near - far) * i / (samples - 1));
    const cv::Point px(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
    if (px == last || !Inside(right, px.x, px.y, h)) continue;
    last = px;
    const double ncc = ncc_at(px.x, px.y);
    scored.emplace_back(px, ncc);
    if (ncc > best) best = ncc, best_px = px;
  }
  if (best < options.min_ncc) return std::nullopt;
  for (const auto& [px, ncc] : scored) {
    const cv::Point d = px - best_px;
    if (d.x * d.x + d.y * d.y > options.exclusion_px * options.exclusion_px) {
      runner_up = std::max(runner_up, ncc);
    }
  }
  if (best - runner_up < options.min_margin) return std::nullopt;
  return Eigen::Vector2d(best_px.x, best_px.y);
}

}  // namespace stereotrack
