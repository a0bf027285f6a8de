#include "stereotrack/calib/moving_board_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stereotrack/calib/board.h"
#include "stereotrack/calib/waved_board_for_tests.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

const Camera kLeft(1280, 720, {1000, 1000, 639.5, 359.5, -0.1, 0.02, 0, 0, 0, 0, 0, 0});
const Camera kRight(1280, 720, {1010, 1008, 645.0, 355.0, -0.12, 0.03, 0, 0, 0, 0, 0, 0});

// The right camera 100 mm to the right of the left one, turned 3 degrees towards it.
Rigid3d RightFromLeft() {
  return Rigid3d(Eigen::Matrix3d(Eigen::AngleAxisd(-3 * M_PI / 180, Eigen::Vector3d::UnitY())),
                 Eigen::Vector3d(-100, 0.5, 1.0));
}

double RotationErrorDeg(const StereoRig& rig) {
  return rig.right_from_left().rotation.angularDistance(RightFromLeft().rotation) * 180 / M_PI;
}

double TranslationErrorMm(const StereoRig& rig) {
  return (rig.right_from_left().translation - RightFromLeft().translation).norm();
}

struct Video {
  std::vector<StampedBoardView> left;
  std::vector<StampedBoardView> right;
};

// 8 s of the waved board (calib/waved_board_for_tests.h) seen by both cameras, 0.1 px noise.
Video Film(double offset_s, double readout_left_s, double readout_right_s, double speed = 1) {
  return {FilmWavedBoard(kLeft, Rigid3d(), 0, readout_left_s, speed, 8, 0.1, 1),
          FilmWavedBoard(kRight, RightFromLeft(), offset_s, readout_right_s, speed, 8, 0.1, 2)};
}

const std::vector<cv::Point3f>& Corners() {
  static const std::vector<cv::Point3f> corners =
      ParseBoardSpec("chessboard:9x6:25").CornerPositions();
  return corners;
}

TEST(MovingBoardCalibration, UnsynchronisedRollingCamerasCalibrateAsSynchronisedOnes) {
  MovingBoardCalibrationOptions options;
  options.rolling = true;
  const Video synchronised = Film(0, 0, 0);
  const MovingBoardCalibration reference =
      CalibrateMovingBoard(Corners(), synchronised.left, synchronised.right, {1280, 720}, options);
  for (const double offset : {0.012, -0.025}) {
    const Video video = Film(offset, 0.020, 0.015);
    const MovingBoardCalibration r =
        CalibrateMovingBoard(Corners(), video.left, video.right, {1280, 720}, options);
    const RigTiming& timing = r.stereo.rig.timing();
    // The targets are 0.3 ms and 10 %.
    EXPECT_NEAR(timing.time_offset_s, offset, 1e-4) << offset;
    EXPECT_NEAR(timing.readout_left_s, 0.020, 0.03 * 0.020) << offset;
    EXPECT_NEAR(timing.readout_right_s, 0.015, 0.03 * 0.015) << offset;
    // The pose between the cameras and the intrinsics as good as from synchronised global
    // shutters filming the same motion, within what the views' noise gives either way.
    EXPECT_LT(RotationErrorDeg(r.stereo.rig), RotationErrorDeg(reference.stereo.rig) + 0.01)
        << offset;
    EXPECT_LT(TranslationErrorMm(r.stereo.rig), TranslationErrorMm(reference.stereo.rig) + 0.1)
        << offset;
    EXPECT_LT(std::abs(r.stereo.rig.right().fx() - kRight.fx()),
              std::abs(reference.stereo.rig.right().fx() - kRight.fx()) + 0.5)
        << offset;
    // The raw stillest pairs were off by the board's motion over the offset (0.19 and 0.63
    // degrees here).
    EXPECT_GT(r.rotation_change_deg, 2 * RotationErrorDeg(r.stereo.rig)) << offset;
  }
  EXPECT_NEAR(reference.stereo.rig.timing().time_offset_s, 0, 1e-4);
  // What this motion's poses give (about 0.06 degrees, 0.3 mm): a board 400 mm away turning by
  // up to 20 degrees.
  EXPECT_LT(RotationErrorDeg(reference.stereo.rig), 0.1);
}

TEST(MovingBoardCalibration, ABoardHeldStillCannotGiveTheOffset) {
  const Video still = Film(0.012, 0, 0, 0.002);
  try {
    CalibrateMovingBoard(Corners(), still.left, still.right, {1280, 720});
    FAIL() << "a still board gave an offset";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the time offset"), std::string::npos) << e.what();
  }
}

TEST(MovingBoardCalibration, PhotographsAreNotAVideo) {
  Video photos = Film(0, 0, 0);  // the same views, taken 10 s apart
  for (std::vector<StampedBoardView>* side : {&photos.left, &photos.right}) {
    for (size_t k = 0; k < side->size(); ++k) (*side)[k].stamp_s = 10.0 * k;
  }
  try {
    CalibrateMovingBoard(Corners(), photos.left, photos.right, {1280, 720});
    FAIL() << "photographs calibrated as a video";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a video is needed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stereotrack
