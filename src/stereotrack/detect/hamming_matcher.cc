#include "stereotrack/detect/hamming_matcher.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <opencv2/core/utility.hpp>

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

std::vector<std::vector<int>> EpipolarBandCandidates(const std::vector<cv::Point2f>& left,
                                                     const std::vector<cv::Point2f>& right,
                                                     const StereoRig& rig,
                                                     double band_px,
                                                     double min_depth_mm,
                                                     double max_depth_mm) {
  return EpipolarBandCandidates(UndistortAll(rig.left(), left),
                                UndistortAll(rig.right(), right),
                                rig,
                                band_px,
                                min_depth_mm,
                                max_depth_mm);
}

std::vector<Eigen::Vector2d> UndistortAll(const Camera& camera,
                                          const std::vector<cv::Point2f>& pixels) {
  std::vector<Eigen::Vector2d> normalised(pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) {
    normalised[i] = camera.UndistortPoint({pixels[i].x, pixels[i].y});
  }
  return normalised;
}

std::vector<std::vector<int>> EpipolarBandCandidates(const std::vector<Eigen::Vector2d>& left,
                                                     const std::vector<Eigen::Vector2d>& r,
                                                     const StereoRig& rig,
                                                     double band_px,
                                                     double min_depth_mm,
                                                     double max_depth_mm) {
  THROW_CHECK(band_px > 0 && min_depth_mm > 0 && max_depth_mm > min_depth_mm,
              "epipolar band: expected band > 0 and 0 < min depth < max depth");
  const Rigid3d right_from_left = rig.right_from_left();
  const double focal = rig.right().fx();
  const double band = band_px / focal;  // in the right camera's normalised plane
  // Right points sorted by their normalised y for a search by row range.
  std::vector<int> by_y(r.size());
  std::iota(by_y.begin(), by_y.end(), 0);
  std::sort(by_y.begin(), by_y.end(), [&](int a, int b) { return r[a].y() < r[b].y(); });
  std::vector<double> ys(by_y.size());
  for (size_t k = 0; k < by_y.size(); ++k) ys[k] = r[by_y[k]].y();

  std::vector<std::vector<int>> candidates(left.size());
  auto band_of = [&](int i) {
    const Eigen::Vector3d ray = left[i].homogeneous();
    // The segment of the epipolar line between the two depths, in the right normalised plane;
    // its near end no closer than 1 mm in front of the right camera.
    const Eigen::Vector3d rotated = right_from_left.rotation * ray;
    const double tz = right_from_left.translation.z();
    double near_depth = min_depth_mm;
    if (rotated.z() * near_depth + tz < 1) {
      if (rotated.z() <= 0) return;  // never in front of the right camera
      near_depth = (1 - tz) / rotated.z();
      if (near_depth >= max_depth_mm) return;
    }
    const Eigen::Vector2d a = (right_from_left * (near_depth * ray)).hnormalized();
    const Eigen::Vector2d b = (right_from_left * (max_depth_mm * ray)).hnormalized();
    const Eigen::Vector2d direction = b - a;
    const double length = direction.norm();
    if (length < 1e-12) return;
    const Eigen::Vector2d unit = direction / length;
    const double y_low = std::min(a.y(), b.y()) - band, y_high = std::max(a.y(), b.y()) + band;
    for (auto k = std::lower_bound(ys.begin(), ys.end(), y_low); k != ys.end() && *k <= y_high;
         ++k) {
      const int j = by_y[k - ys.begin()];
      const Eigen::Vector2d offset = r[j] - a;
      const double along = offset.dot(unit);
      const double across = std::abs(offset.x() * unit.y() - offset.y() * unit.x());
      if (across <= band && along >= -band && along <= length + band) candidates[i].push_back(j);
    }
    std::sort(candidates[i].begin(), candidates[i].end());
  };
  // Each left point's band on all threads (each writes its own list).
  cv::parallel_for_(cv::Range(0, static_cast<int>(left.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) band_of(i);
  });
  return candidates;
}

}  // namespace stereotrack
