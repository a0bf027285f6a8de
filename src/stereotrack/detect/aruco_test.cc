#include "stereotrack/detect/aruco.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

const std::string kData = std::string(STEREOTRACK_DATA_DIR) + "/opencv_aruco_charuco/";

cv::Mat LoadGray(const std::string& name) { return cv::imread(kData + name, cv::IMREAD_GRAYSCALE); }

TEST(ArucoDetector, FindsOpenCvsGoldMarkers) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP() << "no data at " << kData;
  const ArucoDetector detector("DICT_6X6_250");
  const MarkerDetections found = detector.Detect(LoadGray("singlemarkersoriginal.jpg"));
  EXPECT_EQ(std::set<int>(found.ids.begin(), found.ids.end()),
            (std::set<int>{40, 98, 62, 23, 124, 203}));
  // OpenCV's test gold for marker 40, each corner within 1 px.
  const cv::Point2f gold[4] = {{359, 310}, {404, 310}, {410, 350}, {362, 350}};
  for (size_t m = 0; m < found.ids.size(); ++m) {
    if (found.ids[m] != 40) continue;
    // The upstream test allows 1 px in each coordinate.
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(found.corners[m][c].x, gold[c].x, 1.0);
      EXPECT_NEAR(found.corners[m][c].y, gold[c].y, 1.0);
    }
  }
}

// The real photograph with one threshold window of 13 px instead of OpenCV's three: the same
// six markers, the same corners to a tenth of a pixel; an even window is refused.
TEST(ArucoDetector, FindsTheSameMarkersWithOneThresholdWindow) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP() << "no data at " << kData;
  const ArucoDetector detector("DICT_6X6_250", true);
  const cv::Mat image = LoadGray("singlemarkersoriginal.jpg");
  const MarkerDetections all = detector.Detect(image);
  const MarkerDetections one = detector.Detect(image, 13);
  ASSERT_EQ(std::set<int>(one.ids.begin(), one.ids.end()),
            std::set<int>(all.ids.begin(), all.ids.end()));
  for (size_t a = 0; a < all.ids.size(); ++a) {
    for (size_t b = 0; b < one.ids.size(); ++b) {
      if (one.ids[b] != all.ids[a]) continue;
      for (int c = 0; c < 4; ++c) {
        EXPECT_LT(cv::norm(one.corners[b][c] - all.corners[a][c]), 0.1) << all.ids[a] << " " << c;
      }
    }
  }
  EXPECT_THROW(detector.Detect(image, 12), Error);
}

TEST(CharucoBoard, InterpolatesTheCornersOfARealBoard) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP() << "no data at " << kData;
  const CharucoBoard board(5, 7, 40, 20, "DICT_6X6_250");
  EXPECT_EQ(board.CornerPositions().size(), 24u);
  EXPECT_EQ(board.MarkerIds().size(), 17u);
  std::vector<int> ids;
  std::vector<cv::Point2f> corners;
  board.DetectCorners(LoadGray("choriginal.jpg"), &ids, &corners);
  // OpenCV 4.6 with default parameters finds 24 corners in img_01 (= choriginal).
  EXPECT_EQ(ids.size(), 24u);
}

TEST(Aruco, UnknownDictionaryNamesTheChoices) {
  try {
    ArucoDictionaryId("DICT_6x6_250");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("DICT_6X6_250"), std::string::npos);
  }
}

TEST(Aruco, MarkerBitsHaveABlackBorder) {
  const ArucoDetector detector("DICT_4X4_50");
  const cv::Mat bits = detector.MarkerBits(7);
  ASSERT_EQ(bits.rows, 6);
  EXPECT_EQ(cv::countNonZero(bits.row(0)), 0);
  EXPECT_EQ(cv::countNonZero(bits.col(5)), 0);
  EXPECT_GT(cv::countNonZero(bits), 0);
  EXPECT_THROW(detector.MarkerBits(50), Error);
}

}  // namespace
}  // namespace stereotrack
