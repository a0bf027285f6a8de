#include "stereotrack/calib/board_detector.h"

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

}  // namespace stereotrack
