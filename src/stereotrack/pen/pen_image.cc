#include "stereotrack/pen/pen_image.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>

#include "stereotrack/imgproc/bilinear.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

// Class bits of the lookup table: 1 green, 2 yellow (the order PenTracker builds it in).
constexpr uint8_t kGreenBit = 1;
constexpr uint8_t kYellowBit = 2;

// The sub-sample offset of a peak from three samples (a parabola through them).
double ParabolaPeak(double before, double at, double after) {
  const double denominator = before - 2 * at + after;
  if (std::abs(denominator) < 1e-12) return 0;
  return std::clamp(0.5 * (before - after) / denominator, -0.5, 0.5);
}

struct Frame2 {
  Eigen::Vector2d origin;
  Eigen::Vector2d along;
  Eigen::Vector2d across;
  Eigen::Vector2d At(double t, double s) const { return origin + t * along + s * across; }
};

// Both silhouette edges on one image row (or column) that crosses the pen: the centre line
// crosses it at `centre` (px along the row), and the edges lie within `search` of
// centre ± half_chord. Pixels are read where they are, one cache line after another; an edge is
// the peak of the summed B+G+R gradient, refined by a parabola. Returns the two edge positions
// along the row.
std::optional<std::pair<double, double>> ChordEdges(const cv::Mat& image,
                                                    bool along_rows,
                                                    int line,
                                                    double centre,
                                                    double half_chord,
                                                    double search,
                                                    double min_gradient) {
  const int length = along_rows ? image.cols : image.rows;
  const int lines = along_rows ? image.rows : image.cols;
  if (line < 0 || line >= lines) return std::nullopt;
  const uint8_t* base = along_rows ? image.ptr<uint8_t>(line) : image.data + 3 * line;
  const ptrdiff_t stride = along_rows ? 3 : static_cast<ptrdiff_t>(image.step[0]);
  auto sum = [&](int u) {
    const uint8_t* p = base + u * stride;
    return static_cast<float>(p[0] + p[1] + p[2]);
  };
  // Dark pen on a brighter surface: falling into the pen on the left, rising out on the right.
  auto find = [&](double expected, double sign, double* edge) {
    const int first = static_cast<int>(std::floor(expected - search));
    const int last = static_cast<int>(std::ceil(expected + search));
    if (first < 2 || last > length - 3) return false;
    float g[64];
    const int n = last - first + 3;
    if (n > 64) return false;
    for (int i = 0; i < n; ++i) {
      const int u = first - 1 + i;
      g[i] = static_cast<float>(sign) * 0.5f * (sum(u + 1) - sum(u - 1));
    }
    int best = -1;
    float best_g = static_cast<float>(min_gradient);
    for (int i = 1; i + 1 < n; ++i) {
      if (g[i] > best_g) best_g = g[i], best = i;
    }
    // A peak on the window's border is not a peak.
    if (best < 0 || best == 1 || best == n - 2) return false;
    *edge = first - 1 + best + ParabolaPeak(g[best - 1], g[best], g[best + 1]);
    return true;
  };
  double left, right;
  if (!find(centre - half_chord, -1.0, &left) || !find(centre + half_chord, 1.0, &right)) {
    return std::nullopt;
  }
  return std::make_pair(left, right);
}

// Total least squares line through points: (centroid, unit direction, rms distance).
struct LineFit {
  Eigen::Vector2d centroid;
  Eigen::Vector2d direction;
  double rms = 0;
};
LineFit FitLine(const std::vector<Eigen::Vector2d>& points) {
  LineFit fit;
  fit.centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) fit.centroid += p;
  fit.centroid /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) {
    scatter += (p - fit.centroid) * (p - fit.centroid).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  fit.direction = solver.eigenvectors().col(1);
  fit.rms = std::sqrt(std::max(0.0, solver.eigenvalues()(0)) / points.size());
  return fit;
}

double Distance(const LineFit& line, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - line.centroid;
  return std::abs(d.x() * line.direction.y() - d.y() * line.direction.x());
}

// Which chords keep their width: the widths of an unhidden pen lie on a straight line along
// its axis (perspective narrows a slanted pen smoothly), and anything in front of the pen (a
// finger) narrows the chords it covers. A line is fitted to the widths against their places
// `t` along the axis, first over the chords within `first_tolerance` of the median width and
// then, twice, over those within `tolerance` of the last line, so that a stretch of narrowed
// chords, which pulls the first line down, is left out of the last.
std::vector<bool> WidthsOnTheirLine(const std::vector<double>& t,
                                    const std::vector<double>& widths,
                                    double first_tolerance,
                                    double tolerance) {
  const double median = Median(widths);
  std::vector<bool> kept(widths.size());
  for (size_t i = 0; i < widths.size(); ++i) {
    kept[i] = std::abs(widths[i] - median) <= first_tolerance;
  }
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Matrix2d normal_matrix = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    int count = 0;
    for (size_t i = 0; i < widths.size(); ++i) {
      if (!kept[i]) continue;
      const Eigen::Vector2d basis(1, t[i]);
      normal_matrix += basis * basis.transpose();
      rhs += basis * widths[i];
      ++count;
    }
    if (count < 3) break;
    normal_matrix(1, 1) += 1e-9;
    const Eigen::Vector2d line = normal_matrix.ldlt().solve(rhs);
    for (size_t i = 0; i < widths.size(); ++i) {
      kept[i] = std::abs(widths[i] - line(0) - line(1) * t[i]) <= tolerance;
    }
  }
  return kept;
}

bool SampleAt(const cv::Mat& image, const Eigen::Vector2d& p, Eigen::Vector3f* bgr) {
  return SampleBgr(image, p.x(), p.y(), bgr->data());
}

}  // namespace

PenImageMeasurement MeasurePen(const cv::Mat& bgr,
                               const Camera& camera,
                               const ColourLut& lut,
                               const PenImageSeed& seed,
                               const PenMeasureOptions& options) {
  PenImageMeasurement result;
  result.seed = seed;
  const Frame2 frame{
      seed.origin, seed.direction, Eigen::Vector2d(-seed.direction.y(), seed.direction.x())};
  const std::array<double, 4>& e = seed.edges_t;
  const double green_len = e[1] - e[0], yellow_len = e[3] - e[2];
  if (!(green_len > 1 && yellow_len > 1 && e[2] >= e[1] && seed.half_width_px > 1.5)) {
    result.message = "degenerate seed";
    return result;
  }

  // --- Silhouette midpoints, over the bands and the body around them, from the image rows
  // that cross the pen (its columns when it lies nearer horizontal). The midpoint of a chord of
  // a straight strip lies on its centre line; widths are made perpendicular to the axis.
  std::vector<Eigen::Vector2d> midpoints_px, lefts_px, rights_px;
  std::vector<double> widths;
  const double t0 = e[0] - 0.4 * green_len, t1 = e[3] + 0.8 * yellow_len;
  const bool along_rows = std::abs(seed.direction.y()) >= std::abs(seed.direction.x());
  const double du = along_rows ? seed.direction.x() : seed.direction.y();
  const double dv = along_rows ? seed.direction.y() : seed.direction.x();
  const double slope = du / dv;  // change along the row per line
  const double chord_scale = 1.0 / std::abs(dv);
  const Eigen::Vector2d p0 = frame.At(t0, 0), p1 = frame.At(t1, 0);
  const double v0 = along_rows ? p0.y() : p0.x(), v1 = along_rows ? p1.y() : p1.x();
  const double u_at_v0 = along_rows ? p0.x() : p0.y();
  const int line_step =
      std::max(1, static_cast<int>(std::lround(options.profile_spacing_px * std::abs(dv))));
  const int first_line = static_cast<int>(std::ceil(std::min(v0, v1)));
  const int last_line = static_cast<int>(std::floor(std::max(v0, v1)));
  for (int line = first_line; line <= last_line; line += line_step) {
    const double centre = u_at_v0 + (line - v0) * slope;
    const auto edges = ChordEdges(bgr,
                                  along_rows,
                                  line,
                                  centre,
                                  seed.half_width_px * chord_scale,
                                  seed.search_px * chord_scale,
                                  options.min_edge_gradient);
    if (!edges) continue;
    auto at = [&](double u) {
      return along_rows ? Eigen::Vector2d(u, line) : Eigen::Vector2d(line, u);
    };
    midpoints_px.push_back(at(0.5 * (edges->first + edges->second)));
    lefts_px.push_back(at(edges->first));
    rights_px.push_back(at(edges->second));
    widths.push_back((edges->second - edges->first) / chord_scale);
  }
  if (static_cast<int>(midpoints_px.size()) < options.min_axis_points) {
    result.message = "too few silhouette edges";
    return result;
  }
  // Reject profiles whose width is off (one edge taken from something else: the paper's
  // border, a hand) or whose midpoint is far from a first fit, then refit.
  LineFit raw_fit = FitLine(midpoints_px);
  {
    std::vector<double> residuals;
    for (const Eigen::Vector2d& p : midpoints_px) residuals.push_back(Distance(raw_fit, p));
    const double limit = std::max(0.5, 4 * Median(residuals));
    std::vector<double> along_t;
    for (const Eigen::Vector2d& p : midpoints_px) {
      along_t.push_back((p - raw_fit.centroid).dot(raw_fit.direction));
    }
    const std::vector<bool> width_kept = WidthsOnTheirLine(
        along_t, widths, std::max(1.0, 0.08 * Median(widths)), options.max_width_deviation_px);
    std::vector<Eigen::Vector2d> kept, kept_lefts, kept_rights;
    std::vector<double> kept_widths;
    for (size_t i = 0; i < midpoints_px.size(); ++i) {
      if (residuals[i] <= limit && width_kept[i]) {
        kept.push_back(midpoints_px[i]), kept_widths.push_back(widths[i]);
        kept_lefts.push_back(lefts_px[i]), kept_rights.push_back(rights_px[i]);
      }
    }
    if (static_cast<int>(kept.size()) < options.min_axis_points) {
      result.message = "silhouette is not straight";
      return result;
    }
    midpoints_px = std::move(kept);
    lefts_px = std::move(kept_lefts);
    rights_px = std::move(kept_rights);
    widths = std::move(kept_widths);
    raw_fit = FitLine(midpoints_px);
  }
  // Each silhouette edge as a parabola across the fitted line (the lens bends straight lines),
  // and the axis half way between them at each point along it: a row crosses the two edges at
  // different places along a pen whose image narrows with depth, so the chords' own midpoints
  // are off the axis by a fraction of a pixel.
  const Eigen::Vector2d along = raw_fit.direction;
  const Eigen::Vector2d across(-along.y(), along.x());
  double t_min = 1e300, t_max = -1e300;
  for (const Eigen::Vector2d& p : midpoints_px) {
    t_min = std::min(t_min, (p - raw_fit.centroid).dot(along));
    t_max = std::max(t_max, (p - raw_fit.centroid).dot(along));
  }
  // Over a short (foreshortened) stretch the bend is nil and a parabola only adds noise.
  const bool bend = t_max - t_min > options.min_bend_length_px;
  auto fit_parabola = [&](const std::vector<Eigen::Vector2d>& points) {
    Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const Eigen::Vector2d& p : points) {
      const double t = (p - raw_fit.centroid).dot(along);
      const Eigen::Vector3d basis(1, t, bend ? t * t : 0.0);
      normal_matrix += basis * basis.transpose();
      rhs += basis * (p - raw_fit.centroid).dot(across);
    }
    if (!bend) normal_matrix(2, 2) = 1;
    return Eigen::Vector3d(normal_matrix.ldlt().solve(rhs));
  };
  const Eigen::Vector3d parabola = 0.5 * (fit_parabola(lefts_px) + fit_parabola(rights_px));
  std::vector<Eigen::Vector2d> normalised;
  const int samples = std::max(2, options.axis_samples);
  for (int i = 0; i < samples; ++i) {
    const double t = t_min + (t_max - t_min) * i / (samples - 1);
    const double s = parabola(0) + parabola(1) * t + parabola(2) * t * t;
    normalised.push_back(camera.UndistortPoint(raw_fit.centroid + t * along + s * across));
  }
  const LineFit fit = FitLine(normalised);
  result.axis_line = Eigen::Vector3d(-fit.direction.y(), fit.direction.x(), 0);
  result.axis_line.z() = -result.axis_line.head<2>().dot(fit.centroid);
  result.axis_points = static_cast<int>(midpoints_px.size());
  result.axis_rms_px = raw_fit.rms;
  // The refined frame in raw pixels: the fitted line, oriented as the seed, with the origin
  // at the seed origin's foot on it.
  Frame2 refined = frame;
  refined.along = raw_fit.direction.dot(seed.direction) >= 0 ? raw_fit.direction
                                                             : Eigen::Vector2d(-raw_fit.direction);
  refined.across = Eigen::Vector2d(-refined.along.y(), refined.along.x());
  refined.origin =
      raw_fit.centroid + (seed.origin - raw_fit.centroid).dot(refined.along) * refined.along;
  const double half_width = 0.5 * Median(widths);

  // --- Band edges on profiles along the pen.
  const double gaps[5] = {e[0] - t0, green_len, e[2] - e[1], yellow_len, t1 - e[3]};
  const uint8_t band_bits[2] = {kGreenBit, kYellowBit};
  std::array<std::vector<double>, 4> edge_t;
  const double step = 0.5;
  for (int k = 0; k < options.edge_profiles; ++k) {
    const double s =
        options.edge_profiles == 1
            ? 0.0
            : half_width * (-0.5 + static_cast<double>(k) / (options.edge_profiles - 1));
    for (int band = 0; band < 2; ++band) {
      const double start = e[2 * band], end = e[2 * band + 1];
      const double middle = 0.5 * (start + end);
      Eigen::Vector3f inside;
      if (!SampleAt(bgr, refined.At(middle, s), &inside)) continue;
      const cv::Vec3b inside8(static_cast<uint8_t>(inside[0]),
                              static_cast<uint8_t>(inside[1]),
                              static_cast<uint8_t>(inside[2]));
      if (!(lut.Classes(&inside8[0]) & band_bits[band])) continue;
      for (int side = 0; side < 2; ++side) {
        const int edge = 2 * band + side;
        const double edge_at = side == 0 ? start : end;
        // The neighbour's colour half way across the gap beyond this edge.
        const double gap = gaps[edge + side];
        const double sign = side == 0 ? -1.0 : 1.0;
        Eigen::Vector3f outside;
        if (!SampleAt(bgr, refined.At(edge_at + sign * 0.5 * gap, s), &outside)) continue;
        const Eigen::Vector3f contrast = inside - outside;
        if (contrast.norm() < options.min_colour_contrast) continue;
        const float inverse = 1.0f / contrast.squaredNorm();
        // Walk outwards, from just inside the predicted edge (or from the band's middle if
        // that is not inside the band); the first sample below 1/2 ends the band.
        const double reach = 0.5 * (end - start) + 0.45 * gap;
        auto score_at = [&](double d, double* score) {
          Eigen::Vector3f p;
          if (!SampleAt(bgr, refined.At(middle + sign * d, s), &p)) return false;
          *score = (p - outside).dot(contrast) * inverse;
          return true;
        };
        double d = std::max(0.0, 0.5 * (end - start) - seed.search_px);
        double previous_score = 1.0;
        if (d > 0 && (!score_at(d, &previous_score) || previous_score < 0.5)) {
          d = 0, previous_score = 1.0;
        }
        for (d += step; d <= reach; d += step) {
          double score;
          if (!score_at(d, &score)) break;
          if (score < 0.5) {
            const double t = middle + sign * (d - step * (0.5 - score) / (previous_score - score));
            edge_t[edge].push_back(t);
            result.edge_pixels[edge].push_back(refined.At(t, s));
            break;
          }
          previous_score = score;
        }
      }
    }
  }
  int edges_seen = 0;
  for (int k = 0; k < 4; ++k) edges_seen += !edge_t[k].empty();
  if (edges_seen < 2) {
    result.message = "band edges not seen";
    return result;
  }
  // The next seed: the refined line, the edges where seen (else shifted with the others).
  result.seed.origin = refined.origin;
  result.seed.direction = refined.along;
  result.seed.half_width_px = half_width;
  result.seed.search_px = std::max(3.0, 0.3 * half_width);
  double shift = 0;
  int shifts = 0;
  for (int k = 0; k < 4; ++k) {
    if (edge_t[k].empty()) continue;
    shift += Median(edge_t[k]) - e[k];
    ++shifts;
  }
  shift /= shifts;
  for (int k = 0; k < 4; ++k) {
    result.seed.edges_t[k] = edge_t[k].empty() ? e[k] + shift : Median(edge_t[k]);
  }
  result.found = true;
  return result;
}

}  // namespace stereotrack
