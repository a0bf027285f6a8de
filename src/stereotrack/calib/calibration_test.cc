// Calibration against real data that no one here made (../shared/data, see each SOURCE.md).

#include "stereotrack/calib/calibration.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "stereotrack/calib/board_detector.h"
#include "stereotrack/calib/stereo_calibration.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

const std::string kData = STEREOTRACK_DATA_DIR;

#define REQUIRE_DATA(folder)                          \
  if (!std::filesystem::exists(kData + "/" + folder)) \
  GTEST_SKIP() << "reference data not found at " << kData << "/" << folder

std::vector<std::string> SampleNumbers() {
  return {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"};
}

std::vector<CalibrationView> DetectViews(const std::string& prefix,
                                         const BoardSpec& board,
                                         int subpix_window) {
  BoardDetectorOptions options;
  options.subpix_window = subpix_window;
  const BoardDetector detector(board, options);
  std::vector<CalibrationView> views;
  for (const std::string& n : SampleNumbers()) {
    const std::string path = kData + "/opencv_stereo_chessboard/" + prefix + n + ".jpg";
    const BoardObservation found = detector.Detect(cv::imread(path, cv::IMREAD_GRAYSCALE));
    if (found.found) views.push_back(MakeView(path, detector.CornerPositions(), found));
  }
  return views;
}

TEST(CalibrateMono, ReproducesOpenCvsTestOnTheStereoSampleLeftImages) {
  REQUIRE_DATA("opencv_stereo_chessboard");
  // OpenCV's test_calibration.py: 13 left images, cornerSubPix window (5, 5), unit squares.
  const BoardSpec board = ParseBoardSpec("chessboard:9x6:1");
  const std::vector<CalibrationView> views = DetectViews("left", board, 5);
  ASSERT_EQ(views.size(), 13u);
  const MonoCalibration result = CalibrateMono(views, {640, 480});
  EXPECT_EQ(result.NumKeptViews(), 13);
  EXPECT_NEAR(result.rms_px, 0.196334638034, 0.01);
  EXPECT_NEAR(result.camera.fx(), 532.80992189, 1.0);
  EXPECT_NEAR(result.camera.fy(), 532.93346422, 1.0);
  EXPECT_NEAR(result.camera.cx(), 342.4952186, 1.0);
  EXPECT_NEAR(result.camera.cy(), 233.8879292, 1.0);
  // The standard deviations are small but present for the estimated parameters.
  EXPECT_GT(result.std_dev[0], 0.0);
  EXPECT_LT(result.std_dev[0], 5.0);
}

TEST(CalibrateMono, RejectsAnOutlierViewByName) {
  REQUIRE_DATA("opencv_stereo_chessboard");
  const BoardSpec board = ParseBoardSpec("chessboard:9x6:1");
  std::vector<CalibrationView> views = DetectViews("left", board, 5);
  ASSERT_GE(views.size(), 5u);
  // Corrupt one view: its corners shifted by a growing amount, as a mis-detection would.
  for (size_t i = 0; i < views[3].image_points.size(); ++i) views[3].image_points[i].x += 0.2f * i;
  MonoCalibrationOptions options;
  options.max_view_error_px = 1.0;
  const MonoCalibration result = CalibrateMono(views, {640, 480}, options);
  EXPECT_TRUE(result.views[3].rejected);
  EXPECT_EQ(result.NumKeptViews(), static_cast<int>(views.size()) - 1);
  EXPECT_LT(result.rms_px, 0.3);
  EXPECT_GT(result.views[3].rms_px, 1.0);
}

TEST(CalibrateMono, NeedsEnoughViews) {
  REQUIRE_DATA("opencv_stereo_chessboard");
  const BoardSpec board = ParseBoardSpec("chessboard:9x6:1");
  std::vector<CalibrationView> views = DetectViews("left", board, 5);
  views.resize(2);
  EXPECT_THROW(CalibrateMono(views, {640, 480}), Error);
}

TEST(CalibrateMono, CharucoTutorialImages) {
  REQUIRE_DATA("opencv_aruco_charuco");
  const BoardSpec board = ParseBoardSpec("charuco:5x7:40:20:DICT_6X6_250");
  const BoardDetector detector(board);
  std::vector<CalibrationView> views;
  for (int i = 0; i < 4; ++i) {
    const std::string path = kData + "/opencv_aruco_charuco/img_0" + std::to_string(i) + ".jpg";
    const BoardObservation found = detector.Detect(cv::imread(path, cv::IMREAD_GRAYSCALE));
    ASSERT_TRUE(found.found) << path;
    views.push_back(MakeView(path, detector.CornerPositions(), found));
  }
  const MonoCalibration result = CalibrateMono(views, {640, 480});
  // tutorial_camera_charuco.yml, made from these four images: fx 452.51, fy 456.77.
  EXPECT_NEAR(result.camera.fx(), 452.5107, 0.01 * 452.5107);
  EXPECT_NEAR(result.camera.fy(), 456.7671, 0.01 * 456.7671);
  EXPECT_LT(result.rms_px, 0.3);
}

TEST(CalibrateMono, BouguetCaseFromOpenCvExtra) {
  REQUIRE_DATA("opencv_extra_calib1");
  std::ifstream file(kData + "/opencv_extra_calib1/calib1.dat");
  int width, height, board_w, board_h, num_images, flags;
  file >> width >> height >> board_w >> board_h >> num_images >> flags;
  ASSERT_EQ(flags, 14464);  // CALIB_FIX_K3 | K4 | K5 | K6
  const int n = board_w * board_h;
  std::vector<CalibrationView> views(num_images);
  for (CalibrationView& view : views) {
    view.object_points.resize(n);
    for (cv::Point3f& p : view.object_points) file >> p.x >> p.y >> p.z;
  }
  for (CalibrationView& view : views) {
    view.image_points.resize(n);
    for (cv::Point2f& p : view.image_points) file >> p.x >> p.y;
  }
  double fc[2], cc[2], kc[4];
  file >> fc[0] >> fc[1] >> cc[0] >> cc[1] >> kc[0] >> kc[1] >> kc[2] >> kc[3];
  ASSERT_TRUE(file.good());
  MonoCalibrationOptions options;
  options.fix_k3 = true;
  options.max_view_error_px = 0;
  // The upstream test's initial guess: f = 807, c = ((w - 1) / 2, (h - 1) / 2).
  options.initial_guess = Camera(
      width, height, {807, 807, (width - 1) / 2.0, (height - 1) / 2.0, 0, 0, 0, 0, 0, 0, 0, 0});
  const MonoCalibration result = CalibrateMono(views, {width, height}, options);
  EXPECT_NEAR(result.camera.fx(), fc[0], 0.1);
  EXPECT_NEAR(result.camera.fy(), fc[1], 0.1);
  EXPECT_NEAR(result.camera.cx(), cc[0], 0.1);
  EXPECT_NEAR(result.camera.cy(), cc[1], 0.1);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(result.camera.params()[4 + i], kc[i], 0.1);
  EXPECT_DOUBLE_EQ(result.camera.params()[8], 0.0);  // k3 fixed
  // Bouguet's pixel error (residual std) is 0.10179 / 0.09492.
  EXPECT_NEAR(result.residual_std_x_px, 0.10179, 0.005);
  EXPECT_NEAR(result.residual_std_y_px, 0.09492, 0.005);
}

TEST(CalibrateStereo, OpenCvStereoSample) {
  REQUIRE_DATA("opencv_stereo_chessboard");
  const BoardSpec board = ParseBoardSpec("chessboard:9x6:1");
  const std::vector<CalibrationView> left = DetectViews("left", board, 11);
  const std::vector<CalibrationView> right = DetectViews("right", board, 11);
  ASSERT_EQ(left.size(), 13u);
  ASSERT_EQ(right.size(), 13u);
  std::vector<StereoCalibrationView> stereo;
  for (size_t i = 0; i < left.size(); ++i) {
    StereoCalibrationView view;
    view.name = left[i].name;
    view.object_points = left[i].object_points;
    view.left_points = left[i].image_points;
    view.right_points = right[i].image_points;
    stereo.push_back(view);
  }
  StereoCalibrationOptions options;
  options.mono.max_view_error_px = 0;
  options.max_view_error_px = 0;
  const StereoCalibration result = CalibrateStereo(left, right, stereo, {640, 480}, options);
  // computed here with OpenCV 4.6 (SOURCE.md (d)): CALIB_FIX_INTRINSIC after mono calibrations
  // with an 11x11 window gives RMS 0.4469, |T| = 3.3449 squares, epipolar 0.2903 (sample formula,
  // both images summed).
  EXPECT_NEAR(result.rms_px, 0.4469, 0.03);
  EXPECT_NEAR(result.rig.BaselineMm(), 3.3449, 0.02);
  EXPECT_NEAR(2 * result.epipolar_px, 0.2903, 0.03);
}

}  // namespace
}  // namespace stereotrack
