#include "stereotrack/detect/pen_acquisition.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace stereotrack {
namespace {

struct Blob {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // image pixels
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  int cells = 0;
};

std::vector<Blob> Blobs(const cv::Mat& mask, int step, int min_cells) {
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<Blob> blobs(count);
  for (int y = 0; y < labels.rows; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (row[x] == 0) continue;
      Blob& b = blobs[row[x]];
      const Eigen::Vector2d p(x * step, y * step);
      ++b.cells;
      b.centroid += p;
      b.covariance += p * p.transpose();
    }
  }
  std::vector<Blob> kept;
  for (int i = 1; i < count; ++i) {
    Blob b = blobs[i];
    if (b.cells < min_cells) continue;
    b.centroid /= b.cells;
    b.covariance = b.covariance / b.cells - b.centroid * b.centroid.transpose();
    // A cell stands for a step x step square.
    b.covariance += Eigen::Matrix2d::Identity() * (step * step / 12.0);
    kept.push_back(b);
  }
  return kept;
}

}  // namespace

std::vector<PenImageSeed> FindPenSeeds(const cv::Mat& bgr,
                                       const ColourLut& lut,
                                       const PenDescription& pen,
                                       const PenAcquisitionOptions& options) {
  const cv::Mat grid = lut.ClassifyGrid(bgr, options.grid_step);
  cv::Mat green, yellow;
  cv::bitwise_and(grid, cv::Scalar(1), green);
  cv::bitwise_and(grid, cv::Scalar(2), yellow);
  const std::vector<Blob> greens = Blobs(green, options.grid_step, options.min_cells);
  const std::vector<Blob> yellows = Blobs(yellow, options.grid_step, options.min_cells);
  const double centre_gap_mm = 0.5 * (pen.yellow_start_mm + pen.yellow_end_mm) -
                               0.5 * (pen.green_start_mm + pen.green_end_mm);
  struct Scored {
    double score;
    PenImageSeed seed;
  };
  std::vector<Scored> scored;
  for (const Blob& g : greens) {
    for (const Blob& y : yellows) {
      const Eigen::Vector2d between = y.centroid - g.centroid;
      const double distance = between.norm();
      if (distance < 1) continue;
      const Eigen::Vector2d along = between / distance;
      const Eigen::Vector2d across(-along.y(), along.x());
      // Widths across the axis (a uniform strip of width w has variance w²/12) and the scale
      // they give (px per mm), which the centre distance must agree with.
      const double green_width = std::sqrt(12 * across.dot(g.covariance * across));
      const double yellow_width = std::sqrt(12 * across.dot(y.covariance * across));
      const double width = 0.5 * (green_width + yellow_width);
      const double scale = width / pen.diameter_mm;
      if (std::abs(green_width - yellow_width) > 0.5 * width) continue;
      // Foreshortening only shortens the axis; allow generous slack for blob shapes.
      if (distance > 1.6 * centre_gap_mm * scale || distance < 0.15 * centre_gap_mm * scale) {
        continue;
      }
      const double green_length = std::sqrt(12 * along.dot(g.covariance * along));
      const double yellow_length = std::sqrt(12 * along.dot(y.covariance * along));
      PenImageSeed seed;
      seed.origin = g.centroid;
      seed.direction = along;
      seed.half_width_px = 0.5 * width;
      seed.search_px = std::max(4.0, 0.6 * seed.half_width_px);
      seed.edges_t = {-0.5 * green_length,
                      0.5 * green_length,
                      distance - 0.5 * yellow_length,
                      distance + 0.5 * yellow_length};
      if (seed.edges_t[2] < seed.edges_t[1]) {
        const double middle = 0.5 * (seed.edges_t[1] + seed.edges_t[2]);
        seed.edges_t[1] = seed.edges_t[2] = middle;
      }
      scored.push_back({static_cast<double>(std::min(g.cells, y.cells)), seed});
    }
  }
  std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
    return a.score > b.score;
  });
  std::vector<PenImageSeed> seeds;
  for (const Scored& s : scored) {
    if (static_cast<int>(seeds.size()) >= options.max_seeds) break;
    seeds.push_back(s.seed);
  }
  return seeds;
}

}  // namespace stereotrack
