#include "stereotrack/calib/board.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "stereotrack/calib/board_detector.h"
#include "stereotrack/calib/board_render.h"
#include "stereotrack/detect/aruco.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

TEST(BoardSpec, ParsesBothForms) {
  const BoardSpec chess = ParseBoardSpec("chessboard:9x6:25");
  EXPECT_EQ(chess.type, BoardSpec::Type::kChessboard);
  EXPECT_EQ(chess.InnerCorners(), cv::Size(9, 6));
  EXPECT_EQ(chess.Squares(), cv::Size(10, 7));
  EXPECT_EQ(chess.CornerPositions().size(), 54u);
  EXPECT_FLOAT_EQ(chess.CornerPositions()[10].x, 25.0f);  // second row, second column
  EXPECT_FLOAT_EQ(chess.CornerPositions()[10].y, 25.0f);
  EXPECT_EQ(chess.ToString(), "chessboard:9x6:25");

  const BoardSpec charuco = ParseBoardSpec("charuco:5x7:40:20:DICT_6X6_250");
  EXPECT_EQ(charuco.type, BoardSpec::Type::kCharuco);
  EXPECT_EQ(charuco.InnerCorners(), cv::Size(4, 6));
  EXPECT_EQ(charuco.CornerPositions().size(), 24u);
  EXPECT_EQ(charuco.ToString(), "charuco:5x7:40:20:DICT_6X6_250");
}

TEST(BoardSpec, RejectsMalformedStringsWithAMessage) {
  for (const char* bad : {"chessbord:9x6:25",
                          "chessboard:9x6",
                          "chessboard:9*6:25",
                          "chessboard:9x6:-25",
                          "chessboard:9x6:0",
                          "chessboard:1x6:25",
                          "charuco:5x7:40:50:DICT_6X6_250",
                          "charuco:5x7:40:20:DICT_6X6_25",
                          "charuco:5x7:40:20",
                          "charuco:30x30:40:20:DICT_4X4_50",
                          // Found by fuzz/: 10^12 corners were allocated.
                          "chessboard:7428453x126530:25",
                          "chessboard:9x6:inf",
                          "charuco:3x3:1000000000089603:1000000000000066:DICT_4X4_50",
                          ""}) {
    try {
      ParseBoardSpec(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("board"), std::string::npos) << e.what();
    }
  }
}

TEST(BoardRender, PrintsAtTheRequestedSize) {
  const BoardSpec spec = ParseBoardSpec("chessboard:9x6:25");
  BoardRenderOptions options;
  options.dpi = 254;  // 10 px per mm
  options.margin_mm = 5;
  const cv::Mat image = RenderBoardImage(spec, options);
  EXPECT_EQ(image.cols, (250 + 10) * 10);
  EXPECT_EQ(image.rows, (175 + 10) * 10);
  const std::string svg = RenderBoardSvg(spec, options);
  EXPECT_NE(svg.find("width=\"260mm\" height=\"185mm\""), std::string::npos) << svg.substr(0, 300);
  // 35 black squares of 10x7.
  EXPECT_EQ(BoardBlackAreasMm(spec).size(), 35u);
}

TEST(BoardRender, RenderedBoardsAreDetectedWithEveryCorner) {
  for (const char* text : {"chessboard:9x6:25", "charuco:5x7:40:20:DICT_6X6_250"}) {
    const BoardSpec spec = ParseBoardSpec(text);
    BoardRenderOptions options;
    options.dpi = 25.4 * 2;  // 2 px per mm: every edge on a pixel boundary, so truth is exact
    cv::Mat image = RenderBoardImage(spec, options);
    cv::GaussianBlur(image, image, cv::Size(3, 3), 0.8);
    BoardDetectorOptions detector_options;
    detector_options.subpix_window = 5;
    const BoardObservation found = BoardDetector(spec, detector_options).Detect(image);
    ASSERT_TRUE(found.found) << text;
    ASSERT_EQ(found.ids.size(), spec.CornerPositions().size()) << text;
    // Corners land where the geometry puts them: (corner + one square + margin) * px/mm.
    const double px_per_mm = options.dpi / 25.4;
    const std::vector<cv::Point3f> corners = spec.CornerPositions();
    for (size_t i = 0; i < found.ids.size(); ++i) {
      const cv::Point3f& c = corners[found.ids[i]];
      const cv::Point2d offset = spec.OriginInPatternMm();
      const cv::Point2d expected((c.x + offset.x + options.margin_mm) * px_per_mm - 0.5,
                                 (c.y + offset.y + options.margin_mm) * px_per_mm - 0.5);
      EXPECT_LT(cv::norm(cv::Point2d(found.pixels[i]) - expected), 0.05)
          << text << " corner " << i << " at " << found.pixels[i] << " expected " << expected;
    }
  }
}

TEST(BoardRender, RenderedMarkersAreDetectedAtTheirCorners) {
  const BoardSpec spec = ParseBoardSpec("charuco:5x7:40:20:DICT_6X6_250");
  BoardRenderOptions options;
  options.dpi = 25.4 * 3;  // 3 px per mm: every edge on a pixel boundary
  options.margin_mm = 10;
  const cv::Mat image = RenderBoardImage(spec, options);
  const CharucoBoard board(5, 7, 40, 20, "DICT_6X6_250");
  const MarkerDetections found = board.detector().Detect(image);
  ASSERT_EQ(found.ids.size(), board.MarkerIds().size());
  double worst = 0;
  for (size_t m = 0; m < found.ids.size(); ++m) {
    const auto id = std::find(board.MarkerIds().begin(), board.MarkerIds().end(), found.ids[m]);
    const std::vector<cv::Point3f>& truth = board.MarkerCorners()[id - board.MarkerIds().begin()];
    for (int c = 0; c < 4; ++c) {
      const cv::Point2d expected((truth[c].x + options.margin_mm) * 3 - 0.5,
                                 (truth[c].y + options.margin_mm) * 3 - 0.5);
      worst = std::max(worst, cv::norm(cv::Point2d(found.corners[m][c]) - expected));
    }
  }
  // Marker corners are not refined (no corner refinement by default), so they sit at the
  // corner pixel of the contour: within about a pixel.
  EXPECT_LT(worst, 1.5);
}

TEST(BoardRender, CharucoMatchesOpenCvsOwnDrawing) {
  const BoardSpec spec = ParseBoardSpec("charuco:5x7:40:20:DICT_6X6_250");
  BoardRenderOptions options;
  options.dpi = 25.4 * 2;  // 80 px per square, 5 px per marker bit
  options.margin_mm = 0;
  const cv::Mat ours = RenderBoardImage(spec, options);
  const CharucoBoard board(5, 7, 40, 20, "DICT_6X6_250");
  const cv::Mat opencv = board.DrawWithOpenCv(ours.size(), 0);
  ASSERT_EQ(ours.size(), opencv.size());
  cv::Mat difference;
  cv::absdiff(ours, opencv, difference);
  EXPECT_EQ(cv::countNonZero(difference > 128), 0);
}

}  // namespace
}  // namespace stereotrack
