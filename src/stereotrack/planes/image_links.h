#pragma once

// Points seen in an image, linked to their neighbours there: a grid of cells over their pixels
// finds those within a radius without comparing every pair, and union-find joins the links
// into groups. The plane search uses it so that a plane's points form one piece of surface in
// the image rather than scattered points that happen to lie on one plane.

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace stereotrack {

class ImageNeighbours {
 public:
  // `members`: indices into `pixels`, the only points searched. `cell_px`: the grid's cells
  // (0 or more than the radius: the radius), small where only the nearest few are wanted.
  ImageNeighbours(const std::vector<Eigen::Vector2d>& pixels,
                  const std::vector<int>& members,
                  double radius,
                  double cell_px = 0);

  // Positions k (into `members`) of the other members within the radius of member `k`'s pixel,
  // the `count` nearest, nearest first, of equally near ones the lower position first (count 0:
  // all of them, in no order).
  std::vector<int> Near(int k, int count) const;

 private:
  std::pair<int, int> Cell(const Eigen::Vector2d& pixel) const;

  const std::vector<Eigen::Vector2d>& pixels_;
  const std::vector<int>& members_;
  double radius_;
  double cell_px_;
  // A grid over the members' bounding box from `origin_`: the positions of the members in
  // cell c are by_cell_[cell_start_[c] .. cell_start_[c + 1]), their pixels cell_pixels_[...].
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int cols_ = 0, rows_ = 0;
  std::vector<int> by_cell_;
  std::vector<Eigen::Vector2d> cell_pixels_;
  std::vector<int> cell_start_;
};

// Each point's neighbours in the image: the other points within `radius` of its pixel, the
// `count` nearest of them, nearest first, of equally near ones the lower index first (count 0:
// all, in no order). On all threads.
std::vector<std::vector<int>> NeighbourGraph(const std::vector<Eigen::Vector2d>& pixels,
                                             double radius,
                                             int count);

// Whether points i and j may be joined.
using LinkTest = std::function<bool(int i, int j)>;

// The subsets of `members` (ascending indices) linked by steps along `graph`: each member to
// its first `links` neighbours there that are members too (0: all of them), each step accepted
// by `accept` (empty: all); a step between members already joined is not tested again. The
// largest first, then the others of at least `min_others` members, larger first (of equal
// ones, the one with the first member first); each ascending. None without members.
std::vector<std::vector<int>> LinkedGroups(const std::vector<int>& members,
                                           const std::vector<std::vector<int>>& graph,
                                           int links = 0,
                                           const LinkTest& accept = {},
                                           int min_others = 1);

// The first of LinkedGroups; empty without members.
std::vector<int> LargestLinkedGroup(const std::vector<int>& members,
                                    const std::vector<std::vector<int>>& graph,
                                    int links = 0,
                                    const LinkTest& accept = {});

// The mean spacing of the points in the image: sqrt(bounding box area / count).
double MeanSpacing(const std::vector<Eigen::Vector2d>& pixels);

}  // namespace stereotrack
