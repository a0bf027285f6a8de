#include "stereotrack/detect/subpixel_match.h"

#include <cmath>
#include <cstdint>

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

}  // namespace stereotrack
