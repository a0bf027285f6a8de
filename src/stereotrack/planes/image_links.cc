#include "stereotrack/planes/image_links.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/utility.hpp>

namespace stereotrack {
namespace {

// Union-find over positions.
int Root(std::vector<int>* parent, int i) {
  while ((*parent)[i] != i) i = (*parent)[i] = (*parent)[(*parent)[i]];
  return i;
}

}  // namespace

ImageNeighbours::ImageNeighbours(const std::vector<Eigen::Vector2d>& pixels,
                                 const std::vector<int>& members,
                                 double radius,
                                 double cell_px)
    : pixels_(pixels),
      members_(members),
      radius_(radius),
      cell_px_(cell_px > 0 ? std::min(cell_px, radius) : radius) {
  if (members.empty()) return;
  Eigen::Vector2d low = pixels[members[0]], high = low;
  for (int i : members) {
    low = low.cwiseMin(pixels[i]);
    high = high.cwiseMax(pixels[i]);
  }
  origin_ = low;
  cols_ = static_cast<int>((high.x() - low.x()) / cell_px_) + 1;
  rows_ = static_cast<int>((high.y() - low.y()) / cell_px_) + 1;
  // Counting sort of the members by cell.
  std::vector<int> cell_of(members.size());
  cell_start_.assign(static_cast<size_t>(cols_) * rows_ + 1, 0);
  for (size_t k = 0; k < members.size(); ++k) {
    const auto [cx, cy] = Cell(pixels[members[k]]);
    cell_of[k] = cy * cols_ + cx;
    ++cell_start_[cell_of[k] + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  by_cell_.resize(members.size());
  cell_pixels_.resize(members.size());
  std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t k = 0; k < members.size(); ++k) {
    const int at = next[cell_of[k]]++;
    by_cell_[at] = static_cast<int>(k);
    cell_pixels_[at] = pixels[members[k]];
  }
}

std::pair<int, int> ImageNeighbours::Cell(const Eigen::Vector2d& pixel) const {
  return {static_cast<int>((pixel.x() - origin_.x()) / cell_px_),
          static_cast<int>((pixel.y() - origin_.y()) / cell_px_)};
}

std::vector<int> ImageNeighbours::Near(int k, int count) const {
  const Eigen::Vector2d& p = pixels_[members_[k]];
  const auto [cx, cy] = Cell(p);
  const double limit = radius_ * radius_;
  // The squared distances and positions found within the radius; with a count, the nearest so
  // far in order (ties: the lower position first), kept by insertion (count is small).
  std::vector<std::pair<double, int>> found;
  if (count > 0) found.reserve(count + 1);
  // Rings of cells outwards: ring r holds the cells at Chebyshev distance r, whose points lie
  // at least (r - 1) cells away; once `count` are found nearer than that, no ring beyond can
  // hold a nearer one.
  const int rings = static_cast<int>(std::ceil(radius_ / cell_px_));
  for (int r = 0; r <= rings; ++r) {
    const double reach = (r - 1) * cell_px_;
    if (count > 0 && static_cast<int>(found.size()) == count && r > 1 &&
        found.back().first <= reach * reach) {
      break;
    }
    for (int y = cy - r; y <= cy + r; ++y) {
      if (y < 0 || y >= rows_) continue;
      const bool edge_row = y == cy - r || y == cy + r;
      for (int x = cx - r; x <= cx + r; x += edge_row ? 1 : 2 * r) {
        if (x < 0 || x >= cols_) continue;
        const int cell = y * cols_ + x;
        for (int i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) {
          const int j = by_cell_[i];
          if (j == k) continue;
          const std::pair<double, int> entry((cell_pixels_[i] - p).squaredNorm(), j);
          if (entry.first > limit) continue;
          if (count <= 0) {
            found.push_back(entry);
            continue;
          }
          const bool full = static_cast<int>(found.size()) == count;
          if (full && !(entry < found.back())) continue;
          if (full) found.pop_back();
          found.insert(std::upper_bound(found.begin(), found.end(), entry), entry);
        }
      }
    }
  }
  std::vector<int> near;
  near.reserve(found.size());
  for (const auto& [distance, j] : found) near.push_back(j);
  return near;
}

std::vector<std::vector<int>> NeighbourGraph(const std::vector<Eigen::Vector2d>& pixels,
                                             double radius,
                                             int count) {
  std::vector<int> all(pixels.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  // Cells of about six points each when only the nearest few are wanted.
  const ImageNeighbours near(pixels, all, radius, count > 0 ? 2.5 * MeanSpacing(pixels) : 0);
  std::vector<std::vector<int>> graph(pixels.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(all.size())), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) graph[i] = near.Near(i, count);
  });
  return graph;
}

std::vector<std::vector<int>> LinkedGroups(const std::vector<int>& members,
                                           const std::vector<std::vector<int>>& graph,
                                           int links,
                                           const LinkTest& accept,
                                           int min_others) {
  const int n = static_cast<int>(members.size());
  if (n == 0) return {};
  // Position of each point among the members (-1: not one).
  std::vector<int> position(graph.size(), -1);
  for (int k = 0; k < n; ++k) position[members[k]] = k;
  std::vector<int> parent(n);
  for (int k = 0; k < n; ++k) parent[k] = k;
  for (int k = 0; k < n; ++k) {
    int used = 0;
    for (int j : graph[members[k]]) {
      const int other = position[j];
      if (other < 0) continue;
      if (links > 0 && used++ == links) break;
      const int a = Root(&parent, k), b = Root(&parent, other);
      if (a == b) continue;
      if (accept && !accept(members[k], j)) continue;
      parent[b] = a;
    }
  }
  // The roots in the order of their first members, then by size (stable); only the groups
  // returned are gathered.
  std::vector<int> size(n, 0), roots;
  for (int k = 0; k < n; ++k) {
    const int r = Root(&parent, k);
    if (size[r]++ == 0) roots.push_back(r);
  }
  std::stable_sort(roots.begin(), roots.end(), [&](int a, int b) { return size[a] > size[b]; });
  std::vector<int> group_of_root(n, -1);
  std::vector<std::vector<int>> groups;
  for (size_t g = 0; g < roots.size() && (g == 0 || size[roots[g]] >= min_others); ++g) {
    group_of_root[roots[g]] = static_cast<int>(g);
    groups.emplace_back().reserve(size[roots[g]]);
  }
  for (int k = 0; k < n; ++k) {
    const int g = group_of_root[Root(&parent, k)];
    if (g >= 0) groups[g].push_back(members[k]);
  }
  return groups;
}

std::vector<int> LargestLinkedGroup(const std::vector<int>& members,
                                    const std::vector<std::vector<int>>& graph,
                                    int links,
                                    const LinkTest& accept) {
  std::vector<std::vector<int>> groups =
      LinkedGroups(members, graph, links, accept, std::numeric_limits<int>::max());
  return groups.empty() ? std::vector<int>() : std::move(groups[0]);
}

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

}  // namespace stereotrack
