#include "stereotrack/calib/board_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "stereotrack/detect/aruco.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

void BoardDetectorOptions::Check() const {
  THROW_CHECK(subpix_window >= 1,
              "board detector: the subpixel window must be >= 1, got {}",
              subpix_window);
}

BoardDetector::BoardDetector(const BoardSpec& spec, const BoardDetectorOptions& options)
    : spec_(spec), options_(options) {
  options_.Check();
  if (spec.type == BoardSpec::Type::kCharuco) {
    charuco_ = std::make_unique<CharucoBoard>(
        spec.cols, spec.rows, spec.square_mm, spec.marker_mm, spec.dictionary);
    corners_ = charuco_->CornerPositions();
  } else {
    corners_ = spec.CornerPositions();
  }
}

BoardDetector::~BoardDetector() = default;

BoardObservation BoardDetector::Detect(const cv::Mat& image) const {
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = image;
  }
  BoardObservation observation;
  if (charuco_) {
    charuco_->DetectCorners(gray, &observation.ids, &observation.pixels);
    observation.found = static_cast<int>(observation.ids.size()) >= kMinCharucoCorners;
    return observation;
  }
  const cv::Size pattern = spec_.InnerCorners();
  observation.found =
      cv::findChessboardCorners(gray,
                                pattern,
                                observation.pixels,
                                cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
                                    (options_.fast_check ? cv::CALIB_CB_FAST_CHECK : 0));
  if (!observation.found) {
    observation.pixels.clear();
    return observation;
  }
  cv::cornerSubPix(gray,
                   observation.pixels,
                   cv::Size(options_.subpix_window, options_.subpix_window),
                   cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
  observation.ids.resize(observation.pixels.size());
  std::iota(observation.ids.begin(), observation.ids.end(), 0);
  return observation;
}

int SubpixWindowFor(const BoardObservation& observation, const BoardSpec& board, int largest) {
  const int cols = board.InnerCorners().width;
  std::map<int, cv::Point2f> by_id;
  for (size_t i = 0; i < observation.ids.size(); ++i) {
    by_id[observation.ids[i]] = observation.pixels[i];
  }
  double spacing = std::numeric_limits<double>::infinity();
  for (const auto& [id, pixel] : by_id) {
    // The next corner along the row (not past its end) and the one below it.
    for (const int next : {id % cols + 1 < cols ? id + 1 : -1, id + cols}) {
      const auto neighbour = by_id.find(next);
      if (next >= 0 && neighbour != by_id.end()) {
        spacing = std::min(spacing, static_cast<double>(cv::norm(neighbour->second - pixel)));
      }
    }
  }
  if (!std::isfinite(spacing)) return largest;
  return std::clamp(static_cast<int>((spacing - 1) / 2), 1, largest);
}

std::optional<cv::Size> FindChessboardSizeNear(const cv::Mat& image, cv::Size given) {
  cv::Mat gray = image;
  if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  std::vector<cv::Size> sizes;
  for (int dc = -2; dc <= 2; ++dc) {
    for (int dr = -2; dr <= 2; ++dr) {
      const cv::Size size(given.width + dc, given.height + dr);
      // A count and its transpose are the same board to the detector.
      if ((dc != 0 || dr != 0) && size.width >= 3 && size.height >= 3 &&
          size.width != size.height) {
        sizes.push_back(size);
      }
    }
  }
  // The largest first: the detector also finds a count smaller than the board's within it.
  std::stable_sort(sizes.begin(), sizes.end(), [](const cv::Size& a, const cv::Size& b) {
    return a.area() > b.area();
  });
  // The count only, so at most 640 pixels wide (the time grows with the image).
  if (gray.cols > 640)
    cv::resize(gray, gray, cv::Size(), 640.0 / gray.cols, 640.0 / gray.cols, cv::INTER_AREA);
  std::vector<cv::Point2f> corners;
  for (const cv::Size& size : sizes) {
    if (cv::findChessboardCorners(gray,
                                  size,
                                  corners,
                                  cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
                                      cv::CALIB_CB_FAST_CHECK)) {
      return size;
    }
  }
  return std::nullopt;
}

}  // namespace stereotrack
