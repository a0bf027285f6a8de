#include "stereotrack/planes/image_links.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

std::vector<Eigen::Vector2d> RandomPixels(int count, uint64_t seed) {
  Random random(seed);
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i < count; ++i) {
    // Denser on the left, as corners crowd on textured objects.
    const double x = 640 * std::pow(random.Uniform(), 2);
    pixels.push_back({x, random.Uniform(0, 480)});
  }
  return pixels;
}

// The graph against all pairs compared: on random pixels, and on whole pixels of a grid with
// gaps (corners at full resolution), where many lie at equal distances (the lower index first).
void ExpectTheGraphOfAllPairs(const std::vector<Eigen::Vector2d>& pixels) {
  for (const auto& [radius, count] : {std::pair{40.0, 0}, {60.0, 8}, {150.0, 24}, {500.0, 3}}) {
    const std::vector<std::vector<int>> graph = NeighbourGraph(pixels, radius, count);
    ASSERT_EQ(graph.size(), pixels.size());
    for (size_t i = 0; i < pixels.size(); ++i) {
      std::vector<std::pair<double, int>> all;
      for (size_t j = 0; j < pixels.size(); ++j) {
        const double distance = (pixels[j] - pixels[i]).norm();
        if (j != i && distance <= radius) all.push_back({distance, static_cast<int>(j)});
      }
      std::sort(all.begin(), all.end());
      if (count > 0 && static_cast<int>(all.size()) > count) all.resize(count);
      std::vector<int> expected;
      for (const auto& [distance, j] : all) expected.push_back(j);
      std::vector<int> found = graph[i];
      if (count == 0) {
        std::sort(found.begin(), found.end());
        std::sort(expected.begin(), expected.end());
      }
      ASSERT_EQ(found, expected) << "point " << i << ", radius " << radius << ", count " << count;
    }
  }
}

TEST(ImageLinks, TheGraphHoldsTheNearestWithinTheRadiusNearestFirst) {
  ExpectTheGraphOfAllPairs(RandomPixels(600, 3));
  std::vector<Eigen::Vector2d> grid;
  for (int y = 0; y < 480; y += 16) {
    for (int x = 0; x < 640; x += 12) {
      if ((x * 7 + y * 3) % 5 != 0) grid.push_back({x, y});
    }
  }
  ExpectTheGraphOfAllPairs(grid);
}

TEST(ImageLinks, GroupsFollowTheLinksTheTestAccepts) {
  // Two rows of points 10 px apart, the rows 100 px apart, and a loner.
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i < 20; ++i) pixels.push_back({10.0 * i, 0});
  for (int i = 0; i < 12; ++i) pixels.push_back({10.0 * i, 100});
  pixels.push_back({400, 400});
  const std::vector<std::vector<int>> graph = NeighbourGraph(pixels, 150, 6);
  std::vector<int> members(pixels.size());
  for (size_t i = 0; i < members.size(); ++i) members[i] = static_cast<int>(i);
  // The six nearest of each point lie on its own row: the rows stay apart.
  const std::vector<int> rows = LargestLinkedGroup(members, graph, 6);
  EXPECT_EQ(rows, std::vector<int>(members.begin(), members.begin() + 20));
  std::vector<int> second_row_and_loner(members.begin() + 20, members.end());
  EXPECT_EQ(LargestLinkedGroup(second_row_and_loner, graph, 6).size(), 12u);
  // A test that refuses links across x = 95 splits the first row in halves: the first wins.
  const std::vector<int> first_row(members.begin(), members.begin() + 20);
  const std::vector<int> half = LargestLinkedGroup(first_row, graph, 2, [&](int i, int j) {
    return (pixels[i].x() < 95) == (pixels[j].x() < 95);
  });
  EXPECT_EQ(half, std::vector<int>(members.begin(), members.begin() + 10));
  // Without the test the same links join the row.
  EXPECT_EQ(LargestLinkedGroup(first_row, graph, 2), first_row);
  EXPECT_TRUE(LargestLinkedGroup({}, graph).empty());
  // All the groups: the rows, larger first, then the loner; with min_others 2 it is left out;
  // with a huge one only the largest. Equal halves: the one with the first member first.
  const std::vector<std::vector<int>> all = LinkedGroups(members, graph, 6);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0], rows);
  EXPECT_EQ(all[1], std::vector<int>(members.begin() + 20, members.begin() + 32));
  EXPECT_EQ(all[2], std::vector<int>{32});
  EXPECT_EQ(LinkedGroups(members, graph, 6, {}, 2).size(), 2u);
  EXPECT_EQ(LinkedGroups(members, graph, 6, {}, 1000).size(), 1u);
  const std::vector<std::vector<int>> halves = LinkedGroups(first_row, graph, 2, [&](int i, int j) {
    return (pixels[i].x() < 95) == (pixels[j].x() < 95);
  });
  ASSERT_EQ(halves.size(), 2u);
  EXPECT_EQ(halves[1], std::vector<int>(members.begin() + 10, members.begin() + 20));
  EXPECT_TRUE(LinkedGroups({}, graph).empty());
}

TEST(ImageLinks, MeanSpacing) {
  std::vector<Eigen::Vector2d> grid;
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) grid.push_back({20.0 * x, 20.0 * y});
  }
  // A 180 x 180 box over 100 points.
  EXPECT_NEAR(MeanSpacing(grid), 18, 1e-9);
  EXPECT_EQ(MeanSpacing({}), 0);
}

}  // namespace
}  // namespace stereotrack
