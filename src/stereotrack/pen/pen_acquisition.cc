#include "stereotrack/pen/pen_acquisition.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace stereotrack {
namespace {

struct Blob {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // image pixels
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  int cells = 0;
};

int Root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// 8-connected blobs of the grid cells whose class has `bit`. The band colours cover a tiny
// share of a frame, so the cells are gathered first and joined by union-find over the few of
// them: on this machine cv::connectedComponentsWithStats over the whole grid, twice per image,
// took most of the acquisition time.
std::vector<Blob> Blobs(const cv::Mat& grid, uint8_t bit, int step, int min_cells) {
  std::vector<cv::Point> cells;
  for (int y = 0; y < grid.rows; ++y) {
    const uint8_t* row = grid.ptr<uint8_t>(y);
    for (int x = 0; x < grid.cols; ++x) {
      if (row[x] & bit) cells.emplace_back(x, y);
    }
  }
  // Cells are in raster order: a cell's earlier neighbours (left, and the three above) are
  // found by binary search in the previous row's run and by looking one back.
  std::vector<int> parent(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) parent[i] = static_cast<int>(i);
  auto unite = [&](int a, int b) {
    a = Root(parent, a), b = Root(parent, b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  size_t row_start = 0, previous_start = 0, previous_end = 0;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i > 0 && cells[i].y != cells[i - 1].y) {
      const bool adjacent_row = cells[i].y == cells[i - 1].y + 1;
      previous_start = adjacent_row ? row_start : i;
      previous_end = adjacent_row ? i : i;
      row_start = i;
    }
    if (i > row_start && cells[i - 1].x == cells[i].x - 1) unite(static_cast<int>(i - 1), i);
    const auto first = std::lower_bound(cells.begin() + previous_start,
                                        cells.begin() + previous_end,
                                        cells[i].x - 1,
                                        [](const cv::Point& c, int x) { return c.x < x; });
    for (auto it = first; it != cells.begin() + previous_end && it->x <= cells[i].x + 1; ++it) {
      unite(static_cast<int>(it - cells.begin()), static_cast<int>(i));
    }
  }
  std::vector<int> index(cells.size(), -1);
  std::vector<Blob> blobs;
  for (size_t i = 0; i < cells.size(); ++i) {
    const int root = Root(parent, static_cast<int>(i));
    if (index[root] < 0) index[root] = static_cast<int>(blobs.size()), blobs.emplace_back();
    Blob& b = blobs[index[root]];
    const Eigen::Vector2d p(cells[i].x * step, cells[i].y * step);
    ++b.cells;
    b.centroid += p;
    b.covariance += p * p.transpose();
  }
  std::vector<Blob> kept;
  for (Blob b : blobs) {
    if (b.cells < min_cells) continue;
    b.centroid /= b.cells;
    b.covariance = b.covariance / b.cells - b.centroid * b.centroid.transpose();
    // A cell stands for a step x step square.
    b.covariance += Eigen::Matrix2d::Identity() * (step * step / 12.0);
    kept.push_back(b);
  }
  return kept;
}

// The narrower band's blob may be this share of the wider one's width (a band partly under a
// finger; two unhidden bands are within a few per cent of each other).
constexpr double kMinWidthShare = 0.3;

}  // namespace

std::vector<PenImageSeed> FindPenSeeds(const cv::Mat& bgr,
                                       const ColourLut& lut,
                                       const PenDescription& pen,
                                       const PenAcquisitionOptions& options) {
  const cv::Mat grid = lut.ClassifyGrid(bgr, options.grid_step);
  const std::vector<Blob> greens = Blobs(grid, 1, options.grid_step, options.min_cells);
  const std::vector<Blob> yellows = Blobs(grid, 2, options.grid_step, options.min_cells);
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
      // A finger over a band narrows its blob, never widens it: the wider band gives the
      // pen's width, and the narrower may be down to kMinWidthShare of it.
      const double width = std::max(green_width, yellow_width);
      const double scale = width / pen.diameter_mm;
      if (std::min(green_width, yellow_width) < kMinWidthShare * width) continue;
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
