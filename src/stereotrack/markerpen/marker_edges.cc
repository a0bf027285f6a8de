#include "stereotrack/markerpen/marker_edges.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "stereotrack/imgproc/bilinear.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A line a x + b y + c = 0 with (a, b) unit, through points (total least squares).
std::optional<Eigen::Vector3d> FitLine(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 4) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p / static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  const Eigen::Vector2d normal = solver.eigenvectors().col(0);
  return Eigen::Vector3d(normal.x(), normal.y(), -normal.dot(mean));
}

// The line through `points`, once more without those more than 0.5 px off the first; nothing
// where fewer than half of them stay.
std::optional<Eigen::Vector3d> RobustLine(const std::vector<Eigen::Vector2d>& points) {
  const std::optional<Eigen::Vector3d> line = FitLine(points);
  if (!line) return std::nullopt;
  std::vector<Eigen::Vector2d> close;
  for (const Eigen::Vector2d& p : points) {
    if (std::abs(line->head<2>().dot(p) + line->z()) <= 0.5) close.push_back(p);
  }
  if (close.size() < 0.5 * points.size()) return std::nullopt;
  return FitLine(close);
}

// The edge point nearest the strongest step of the profile across the side at `at` (raw
// pixels), along `across` (unit); nothing where the step is faint or at the search's end.
std::optional<Eigen::Vector2d> EdgePoint(const cv::Mat& grey,
                                         const Eigen::Vector2d& at,
                                         const Eigen::Vector2d& across,
                                         double search_px) {
  constexpr double kStep = 0.5;
  const int n = static_cast<int>(std::round(search_px / kStep));
  std::vector<float> values(2 * n + 3);
  for (int k = -n - 1; k <= n + 1; ++k) {
    const Eigen::Vector2d p = at + k * kStep * across;
    if (!SampleGrey(grey, p.x(), p.y(), &values[k + n + 1])) return std::nullopt;
  }
  int best = -1;
  float strongest = 0;
  std::vector<float> step(2 * n + 1);
  for (int k = 0; k < 2 * n + 1; ++k) {
    step[k] = std::abs(values[k + 2] - values[k]);
    if (step[k] > strongest) strongest = step[k], best = k;
  }
  if (best <= 0 || best >= 2 * n || strongest < 20) return std::nullopt;
  const double a = step[best - 1], b = step[best], c = step[best + 1];
  const double curvature = a - 2 * b + c;
  const double offset = curvature < 0 ? 0.5 * (a - c) / curvature : 0.0;
  return at + ((best - n) + offset) * kStep * across;
}

// The pixels of `grey` (raw) within `half_band_px` of `line` (a x + b y + c = 0, (a, b) unit)
// and between the feet of `from` and `to` on it, as offsets from their middle, with their values.
struct Band {
  Eigen::Vector2d centre;
  std::vector<Eigen::Vector2d> offsets;
  std::vector<double> values;
};
Band BandPixels(const cv::Mat& grey,
                const Eigen::Vector3d& line,
                const Eigen::Vector2d& from,
                const Eigen::Vector2d& to,
                double half_band_px) {
  Band band;
  band.centre = 0.5 * (from + to);
  const Eigen::Vector2d along = (to - from).normalized();
  const double half_length = 0.5 * (to - from).norm();
  // Row by row, the columns inside both slabs: |along . (p - centre)| <= half_length and
  // |line . p| <= half_band_px.
  const double reach = half_length + half_band_px;
  const int y0 = std::max(0, static_cast<int>(std::floor(band.centre.y() - reach)));
  const int y1 = std::min(grey.rows - 1, static_cast<int>(std::ceil(band.centre.y() + reach)));
  const double c_along = -along.dot(band.centre);
  band.offsets.reserve(static_cast<size_t>(4 * (half_length + 1) * (half_band_px + 1)));
  band.values.reserve(band.offsets.capacity());
  for (int y = y0; y <= y1; ++y) {
    double lo = 0, hi = grey.cols - 1;
    // a x + b y + c within [-h, h], for x.
    auto clip = [&](double a, double b, double c, double h) {
      if (std::abs(a) < 1e-12) {
        if (std::abs(b * y + c) > h) lo = 1, hi = 0;
        return;
      }
      const double u = (-h - b * y - c) / a, v = (h - b * y - c) / a;
      lo = std::max(lo, std::min(u, v)), hi = std::min(hi, std::max(u, v));
    };
    clip(along.x(), along.y(), c_along, half_length);
    clip(line.x(), line.y(), line.z(), half_band_px);
    const uint8_t* row = grey.ptr<uint8_t>(y);
    for (int x = static_cast<int>(std::ceil(lo)); x <= hi; ++x) {
      band.offsets.push_back(Eigen::Vector2d(x, y) - band.centre);
      band.values.push_back(row[x]);
    }
  }
  return band;
}

// The standard normal distribution at z from its density there (Abramowitz and Stegun 26.2.17,
// absolute error under 7.5e-8): the fit needs both, and in place of std::erfc this took the
// step fit's share of the tracking time from 18 % to 13 % (markerpen_bench, interleaved).
double NormalCdf(double z, double density) {
  const double t = 1 / (1 + 0.2316419 * std::abs(z));
  const double tail =
      density * t *
      (0.319381530 + t * (-0.356563782 + t * (1.781477937 + t * (-1.821255978 + t * 1.330274429))));
  return z >= 0 ? 1 - tail : tail;
}

// `line` (raw pixels, as above) refined on the band's pixels: each is fitted by a blurred step,
// level + contrast * Phi(distance / blur) (Gauss-Newton over the line's angle and offset, the
// two levels and the blur). Nothing where the band is too small, the contrast faint, or the
// fitted line ran more than a pixel from the first at either end of the band.
std::optional<Eigen::Vector3d> FitStepEdge(const cv::Mat& grey,
                                           const Eigen::Vector3d& line,
                                           const Eigen::Vector2d& from,
                                           const Eigen::Vector2d& to,
                                           double half_band_px) {
  const Band band = BandPixels(grey, line, from, to, half_band_px);
  if (band.offsets.size() < 12) return std::nullopt;
  double angle = std::atan2(line.y(), line.x());
  double offset = line.head<2>().dot(band.centre) + line.z();
  // The levels from the pixels a pixel or more from the line on either side (the contrast's
  // sign says which side is dark).
  double sums[2] = {0, 0};
  int counts[2] = {0, 0};
  for (size_t i = 0; i < band.offsets.size(); ++i) {
    const double u = line.head<2>().dot(band.offsets[i]) + offset;
    if (std::abs(u) > 1) sums[u > 0] += band.values[i], ++counts[u > 0];
  }
  if (counts[0] == 0 || counts[1] == 0) return std::nullopt;
  double level = sums[0] / counts[0], contrast = sums[1] / counts[1] - level;
  // A pixel's own area blurs a sharp edge to about 0.3-0.4 px; lenses add to it.
  constexpr double kMinBlurPx = 0.3, kMaxBlurPx = 2.5;
  double blur = 0.45;
  if (std::abs(contrast) < 20) return std::nullopt;
  // Beyond this many blurs from the edge a pixel's density is below 1e-6 (of the contrast).
  constexpr double kFlatZ = 5.5;
  const double kInvSqrt2Pi = 1 / std::sqrt(2 * M_PI);
  for (int iteration = 0; iteration < 6; ++iteration) {
    const Eigen::Vector2d normal(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d tangent(-normal.y(), normal.x());
    Eigen::Matrix<double, 5, 5> jtj = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> jtr = Eigen::Matrix<double, 5, 1>::Zero();
    for (size_t i = 0; i < band.offsets.size(); ++i) {
      const double z = (normal.dot(band.offsets[i]) + offset) / blur;
      if (std::abs(z) > kFlatZ) {
        // On a level: only the level and the contrast move it (cdf 0 or 1, so cdf^2 = cdf).
        const double cdf = z > 0;
        const double r = band.values[i] - (level + contrast * cdf);
        jtj(2, 2) += 1, jtj(2, 3) += cdf, jtj(3, 3) += cdf;
        jtr(2) += r, jtr(3) += cdf * r;
        continue;
      }
      const double density = std::exp(-0.5 * z * z) * kInvSqrt2Pi;
      const double cdf = NormalCdf(z, density);
      const double slope = contrast * density / blur;
      const double r = band.values[i] - (level + contrast * cdf);
      const double j[5] = {slope * tangent.dot(band.offsets[i]), slope, 1.0, cdf, -slope * z};
      for (int a = 0; a < 5; ++a) {
        for (int b = a; b < 5; ++b) jtj(a, b) += j[a] * j[b];
        jtr(a) += j[a] * r;
      }
    }
    const Eigen::Matrix<double, 5, 1> step = jtj.selfadjointView<Eigen::Upper>().ldlt().solve(jtr);
    if (!step.allFinite()) return std::nullopt;
    angle += step(0), offset += step(1), level += step(2), contrast += step(3);
    blur = std::clamp(blur + step(4), kMinBlurPx, kMaxBlurPx);
    if (std::abs(contrast) < 10) return std::nullopt;
    if (std::abs(step(1)) < 2e-3 && std::abs(step(0)) < 1e-4) break;
  }
  const Eigen::Vector2d normal(std::cos(angle), std::sin(angle));
  const Eigen::Vector3d fitted(normal.x(), normal.y(), offset - normal.dot(band.centre));
  for (const Eigen::Vector2d& end : {from, to}) {
    if (!fitted.allFinite() || std::abs(fitted.head<2>().dot(end) + fitted.z()) > 1.0) {
      return std::nullopt;
    }
  }
  return fitted;
}

// The foot of p on the line (a, b unit).
Eigen::Vector2d Foot(const Eigen::Vector3d& line, const Eigen::Vector2d& p) {
  return p - (line.head<2>().dot(p) + line.z()) * line.head<2>();
}

}  // namespace

void MarkerEdgeOptions::Check() const {
  THROW_CHECK(search_px >= 1 && min_side_px > 0,
              "marker edges: expected search_px >= 1 and min_side_px > 0");
  THROW_CHECK(cells_per_side >= 3 && step_band_cells > 0,
              "marker edges: expected cells_per_side >= 3 and step_band_cells > 0");
}

std::optional<std::array<cv::Point2f, 4>> RefineMarkerCorners(
    const cv::Mat& grey,
    const Camera& camera,
    const std::array<cv::Point2f, 4>& corners,
    const MarkerEdgeOptions& options) {
  CHECK(grey.type() == CV_8UC1, "RefineMarkerCorners needs 8-bit grey");
  std::array<Eigen::Vector3d, 4> lines;  // in ideal (undistorted) pixels
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector2d a(corners[side].x, corners[side].y);
    const Eigen::Vector2d b(corners[(side + 1) % 4].x, corners[(side + 1) % 4].y);
    const double length = (b - a).norm();
    if (length < options.min_side_px) return std::nullopt;
    const Eigen::Vector2d along = (b - a) / length;
    const Eigen::Vector2d across(-along.y(), along.x());
    std::vector<Eigen::Vector2d> raw;
    for (double t = 0.15 * length; t <= 0.85 * length; t += 1.0) {
      const std::optional<Eigen::Vector2d> edge =
          EdgePoint(grey, a + t * along, across, options.search_px);
      if (edge) raw.push_back(*edge);
    }
    // The step fitted in raw pixels from the peaks' line there (the lens bends a side little:
    // a straight 30 px line in the marker pen camera's image corners by 0.004 px), its line
    // undistorted through five of its points.
    if (options.step_fit) {
      if (const std::optional<Eigen::Vector3d> start = RobustLine(raw)) {
        const Eigen::Vector2d from = Foot(*start, a + 0.15 * length * along);
        const Eigen::Vector2d to = Foot(*start, a + 0.85 * length * along);
        // A cell across this side: the marker's depth from it (the nearer of the opposite
        // corners) over its cells; on a marker seen obliquely far less than along it.
        double depth = INFINITY;
        for (int k : {(side + 2) % 4, (side + 3) % 4}) {
          const Eigen::Vector2d c(corners[k].x, corners[k].y);
          depth = std::min(depth, std::abs(across.dot(c - a)));
        }
        const double half_band_px =
            std::min(options.search_px, options.step_band_cells * depth / options.cells_per_side);
        if (const std::optional<Eigen::Vector3d> step =
                FitStepEdge(grey, *start, from, to, half_band_px)) {
          std::vector<Eigen::Vector2d> ideal;
          for (int q = 0; q <= 4; ++q) {
            ideal.push_back(camera.UndistortPixel(Foot(*step, from + 0.25 * q * (to - from))));
          }
          if (const std::optional<Eigen::Vector3d> undistorted = FitLine(ideal)) {
            lines[side] = *undistorted;
            continue;
          }
        }
      }
    }
    // Else the line through the peaks, each undistorted.
    std::vector<Eigen::Vector2d> points;
    for (const Eigen::Vector2d& p : raw) points.push_back(camera.UndistortPixel(p));
    const std::optional<Eigen::Vector3d> line = RobustLine(points);
    if (!line) return std::nullopt;
    lines[side] = *line;
  }
  std::array<cv::Point2f, 4> refined;
  for (int k = 0; k < 4; ++k) {
    // Corner k lies on side k - 1 (ending there) and side k (starting there).
    const Eigen::Vector3d meet = lines[(k + 3) % 4].cross(lines[k]);
    if (std::abs(meet.z()) < 1e-12) return std::nullopt;
    const Eigen::Vector2d ideal = meet.hnormalized();
    // Back to raw pixels: the ideal pixel's ray, projected with the distortion.
    const Eigen::Vector3d ray(
        (ideal.x() - camera.cx()) / camera.fx(), (ideal.y() - camera.cy()) / camera.fy(), 1.0);
    const Eigen::Vector2d raw = camera.Project(ray);
    if (!raw.allFinite() ||
        (raw - Eigen::Vector2d(corners[k].x, corners[k].y)).norm() > 3 * options.search_px) {
      return std::nullopt;
    }
    refined[k] = cv::Point2f(static_cast<float>(raw.x()), static_cast<float>(raw.y()));
  }
  return refined;
}

}  // namespace stereotrack
