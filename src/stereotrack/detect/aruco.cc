#include "stereotrack/detect/aruco.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

const std::map<std::string, int>& DictionaryNames() {
  static const std::map<std::string, int> kNames = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
      {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
      {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
      {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
      {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
      {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
      {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
      {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
      {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
      {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
      {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
  };
  return kNames;
}

}  // namespace

int ArucoDictionaryId(const std::string& name) {
  const auto it = DictionaryNames().find(name);
  if (it != DictionaryNames().end()) return it->second;
  std::string names;
  for (const auto& [known, id] : DictionaryNames()) names += (names.empty() ? "" : ", ") + known;
  ThrowError("unknown ArUco dictionary '{}'; expected one of {}", name, names);
}

struct ArucoDetector::Impl {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::DetectorParameters> parameters;
};

ArucoDetector::ArucoDetector(const std::string& dictionary_name, bool refine_corners)
    : impl_(new Impl) {
  impl_->dictionary = cv::aruco::getPredefinedDictionary(ArucoDictionaryId(dictionary_name));
  impl_->parameters = cv::aruco::DetectorParameters::create();
  if (refine_corners) impl_->parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
}

ArucoDetector::~ArucoDetector() = default;

MarkerDetections ArucoDetector::Detect(const cv::Mat& gray, int threshold_window_px) const {
  THROW_CHECK(threshold_window_px == 0 || (threshold_window_px >= 3 && threshold_window_px % 2),
              "ArUco threshold window: 0 or an odd size from 3 px, got {}",
              threshold_window_px);
  cv::Ptr<cv::aruco::DetectorParameters> parameters = impl_->parameters;
  if (threshold_window_px > 0) {
    parameters = cv::makePtr<cv::aruco::DetectorParameters>(*impl_->parameters);
    parameters->adaptiveThreshWinSizeMin = threshold_window_px;
    parameters->adaptiveThreshWinSizeMax = threshold_window_px;
  }
  std::vector<std::vector<cv::Point2f>> corners;
  MarkerDetections detections;
  cv::aruco::detectMarkers(gray, impl_->dictionary, corners, detections.ids, parameters);
  for (const std::vector<cv::Point2f>& c : corners) {
    detections.corners.push_back({c[0], c[1], c[2], c[3]});
  }
  return detections;
}

cv::Mat ArucoDetector::MarkerBits(int id) const {
  const cv::aruco::Dictionary& dictionary = *impl_->dictionary;
  THROW_CHECK(id >= 0 && id < dictionary.bytesList.rows,
              "ArUco marker id {} is outside the dictionary (0..{})",
              id,
              dictionary.bytesList.rows - 1);
  const int n = dictionary.markerSize;
  const cv::Mat inner =
      cv::aruco::Dictionary::getBitsFromByteList(dictionary.bytesList.rowRange(id, id + 1), n);
  cv::Mat bits = cv::Mat::zeros(n + 2, n + 2, CV_8UC1);
  inner.copyTo(bits(cv::Rect(1, 1, n, n)));
  return bits;
}

int ArucoDetector::marker_bits() const { return impl_->dictionary->markerSize; }

struct CharucoBoard::Impl {
  explicit Impl(const std::string& dictionary_name) : detector(dictionary_name) {}
  ArucoDetector detector;
  cv::Ptr<cv::aruco::CharucoBoard> board;
  std::vector<cv::Point3f> corners;
  std::vector<std::vector<cv::Point3f>> marker_corners;
};

CharucoBoard::CharucoBoard(int squares_x,
                           int squares_y,
                           double square_length,
                           double marker_length,
                           const std::string& dictionary_name)
    : impl_(new Impl(dictionary_name)) {
  // In float, as OpenCV checks them (fuzz/: 1e15 and 1e15 + 23 are one float).
  THROW_CHECK(squares_x >= 2 && squares_y >= 2 && marker_length > 0 &&
                  static_cast<float>(marker_length) < static_cast<float>(square_length) &&
                  std::isfinite(static_cast<float>(square_length)),
              "ChArUco board {}x{} squares of {} with markers of {}: expected at least 2x2 "
              "squares and 0 < marker < square",
              squares_x,
              squares_y,
              square_length,
              marker_length);
  impl_->board = cv::aruco::CharucoBoard::create(
      squares_x,
      squares_y,
      static_cast<float>(square_length),
      static_cast<float>(marker_length),
      cv::aruco::getPredefinedDictionary(ArucoDictionaryId(dictionary_name)));
  impl_->corners = impl_->board->chessboardCorners;
  impl_->marker_corners = impl_->board->objPoints;
  THROW_CHECK(impl_->board->ids.back() < impl_->board->dictionary->bytesList.rows,
              "ChArUco board {}x{} needs {} markers but {} holds {}",
              squares_x,
              squares_y,
              impl_->board->ids.size(),
              dictionary_name,
              impl_->board->dictionary->bytesList.rows);
}

CharucoBoard::~CharucoBoard() = default;

const std::vector<cv::Point3f>& CharucoBoard::CornerPositions() const { return impl_->corners; }
const std::vector<int>& CharucoBoard::MarkerIds() const { return impl_->board->ids; }
const std::vector<std::vector<cv::Point3f>>& CharucoBoard::MarkerCorners() const {
  return impl_->marker_corners;
}
const ArucoDetector& CharucoBoard::detector() const { return impl_->detector; }

void CharucoBoard::DetectCorners(const cv::Mat& gray,
                                 std::vector<int>* ids,
                                 std::vector<cv::Point2f>* corners) const {
  ids->clear();
  corners->clear();
  const MarkerDetections markers = impl_->detector.Detect(gray);
  if (markers.ids.empty()) return;
  std::vector<std::vector<cv::Point2f>> marker_corners;
  for (const auto& c : markers.corners) marker_corners.emplace_back(c.begin(), c.end());
  cv::aruco::interpolateCornersCharuco(
      marker_corners, markers.ids, gray, impl_->board, *corners, *ids);
  // OpenCV 4.6 adds half a pixel to the refined ChArUco corners (upstream removed the offset
  // in a later release); measured here on rendered boards with exact corner positions.
  for (cv::Point2f& corner : *corners) corner -= cv::Point2f(0.5f, 0.5f);
}

cv::Mat CharucoBoard::DrawWithOpenCv(cv::Size size, int margin_px) const {
  cv::Mat image;
  impl_->board->draw(size, image, margin_px, 1);
  return image;
}

}  // namespace stereotrack
