#include "stereotrack/detect/hamming_matcher.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr int kNone = std::numeric_limits<int>::max();

struct Best {
  int distance = kNone;
  int index = -1;
  int second = kNone;
};

}  // namespace

std::vector<HammingMatch> MatchHamming(const cv::Mat& query,
                                       const cv::Mat& train,
                                       const std::vector<std::vector<int>>* candidates,
                                       const HammingMatchOptions& options) {
  std::vector<HammingMatch> matches;
  if (query.empty() || train.empty()) return matches;
  THROW_CHECK(query.type() == CV_8U && train.type() == CV_8U && query.cols == train.cols &&
                  query.cols % 32 == 0 && query.isContinuous() && train.isContinuous(),
              "binary descriptors must be continuous CV_8U rows of one width, a multiple of 32 "
              "bytes (got {} and {} bytes)",
              query.cols,
              train.cols);
  THROW_CHECK(candidates == nullptr || static_cast<int>(candidates->size()) == query.rows,
              "{} candidate lists for {} query descriptors",
              candidates == nullptr ? 0 : candidates->size(),
              query.rows);
  const int bytes = query.cols;
  std::vector<int> all;
  if (candidates == nullptr) {
    all.resize(train.rows);
    std::iota(all.begin(), all.end(), 0);
  }
  std::vector<Best> best_of_query(query.rows);
  std::vector<Best> best_of_train(train.rows);
  std::vector<int> distances;
  for (int i = 0; i < query.rows; ++i) {
    const std::vector<int>& tried = candidates == nullptr ? all : (*candidates)[i];
    distances.resize(tried.size());
    HammingDistances(options.kernel,
                     query.ptr<uint8_t>(i),
                     train.ptr<uint8_t>(),
                     bytes,
                     tried.data(),
                     static_cast<int>(tried.size()),
                     distances.data());
    Best& q = best_of_query[i];
    for (size_t k = 0; k < tried.size(); ++k) {
      const int d = distances[k];
      const int j = tried[k];
      if (d < q.distance) {
        q.second = q.distance;
        q.distance = d;
        q.index = j;
      } else if (d < q.second) {
        q.second = d;
      }
      if (d < best_of_train[j].distance) best_of_train[j] = {d, i, kNone};
    }
  }
  for (int i = 0; i < query.rows; ++i) {
    const Best& q = best_of_query[i];
    if (q.index < 0 || q.distance > options.max_distance) continue;
    if (options.ratio < 1 && q.second != kNone && q.distance >= options.ratio * q.second) continue;
    if (options.cross_check && best_of_train[q.index].index != i) continue;
    matches.push_back({i, q.index, q.distance});
  }
  return matches;
}

std::vector<std::vector<int>> RowBandCandidates(const std::vector<cv::Point2f>& left,
                                                const std::vector<cv::Point2f>& right,
                                                double max_dy,
                                                double min_disparity,
                                                double max_disparity) {
  // Right points sorted by row, so each left point finds its band by binary search.
  std::vector<int> by_row(right.size());
  std::iota(by_row.begin(), by_row.end(), 0);
  std::sort(by_row.begin(), by_row.end(), [&](int a, int b) { return right[a].y < right[b].y; });
  std::vector<float> rows(by_row.size());
  for (size_t k = 0; k < by_row.size(); ++k) rows[k] = right[by_row[k]].y;
  std::vector<std::vector<int>> candidates(left.size());
  for (size_t i = 0; i < left.size(); ++i) {
    const cv::Point2f& p = left[i];
    auto k = std::lower_bound(rows.begin(), rows.end(), static_cast<float>(p.y - max_dy));
    for (; k != rows.end() && *k <= p.y + max_dy; ++k) {
      const int j = by_row[k - rows.begin()];
      const double disparity = p.x - right[j].x;
      if (disparity >= min_disparity && disparity <= max_disparity) candidates[i].push_back(j);
    }
  }
  return candidates;
}

}  // namespace stereotrack
