#include "stereotrack/calib/readout_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stereotrack/calib/board.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

const Camera kCamera(1280, 720, {1000, 1000, 639.5, 359.5, -0.1, 0.02, 0, 0, 0, 0, 0, 0});

// A 9x6 chessboard waved 400 mm in front of the camera (sideways, up and down, nearer and
// further at up to 130 mm/s, turning by up to 20 degrees at up to 26 degrees/s; `speed` scales
// it), filmed at 30 fps for `seconds` by a camera whose rows expose `readout_s` apart from top
// to bottom, its corners found with `noise_px` noise.
std::vector<StampedBoardView> Film(double readout_s,
                                   double speed,
                                   double seconds,
                                   double noise_px) {
  const std::vector<cv::Point3f> corners = ParseBoardSpec("chessboard:9x6:25").CornerPositions();
  auto pose = [speed](double t) {
    const Eigen::Matrix3d rotation =
        (Eigen::AngleAxisd(speed * 0.35 * std::sin(1.3 * t), Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(speed * 0.3 * std::sin(0.9 * t + 1), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(speed * 0.2 * std::sin(1.7 * t), Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    const Eigen::Vector3d translation(-100 + speed * 60 * std::sin(2.1 * t),
                                      -60 + speed * 40 * std::sin(2.9 * t + 0.3),
                                      400 + speed * 50 * std::sin(1.1 * t));
    return Rigid3d(rotation, translation);
  };
  Random random(3);
  std::vector<StampedBoardView> views;
  for (int frame = 0; frame < seconds * 30; ++frame) {
    StampedBoardView view;
    view.stamp_s = frame / 30.0;
    for (size_t id = 0; id < corners.size(); ++id) {
      const Eigen::Vector3d corner(corners[id].x, corners[id].y, corners[id].z);
      // The row the corner is seen in sets its time: iterate time and row together.
      double t = view.stamp_s;
      Eigen::Vector2d pixel;
      for (int pass = 0; pass < 4; ++pass) {
        pixel = kCamera.Project(pose(t) * corner);
        t = view.stamp_s + pixel.y() * readout_s / kCamera.height();
      }
      view.ids.push_back(static_cast<int>(id));
      view.pixels.push_back(pixel +
                            noise_px * Eigen::Vector2d(random.Gaussian(), random.Gaussian()));
    }
    views.push_back(view);
  }
  return views;
}

TEST(ReadoutCalibration, FindsTheReadoutOfAWavedBoard) {
  const std::vector<cv::Point3f> corners = ParseBoardSpec("chessboard:9x6:25").CornerPositions();
  for (const double readout : {0.0, 0.011, 0.025}) {
    const ReadoutCalibrationResult r =
        CalibrateReadout(kCamera, corners, Film(readout, 1.0, 3.0, 0.1));
    ASSERT_TRUE(r.success || readout == 0) << r.message;
    // The target is 10 %; held to 3 % (or 0.5 ms of a global shutter).
    EXPECT_NEAR(r.readout_s, readout, std::max(0.03 * readout, 0.0005)) << readout;
    EXPECT_EQ(r.views, 88);
    if (readout > 0) {
      EXPECT_LT(r.sigma_s, 0.1 * readout);
      // The fit explains the moved corners to the noise (0.1 px); the global-shutter fit
      // explains the corners as seen much less well (0.18 and 0.36 px).
      EXPECT_LT(r.rms_px, 0.11);
      EXPECT_GT(r.rms_global_px, 1.5 * r.rms_px);
    }
  }
}

TEST(ReadoutCalibration, ABoardHeldStillIsRefused) {
  const std::vector<cv::Point3f> corners = ParseBoardSpec("chessboard:9x6:25").CornerPositions();
  const ReadoutCalibrationResult r = CalibrateReadout(kCamera, corners, Film(0.02, 0.01, 3.0, 0.1));
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("not determined"), std::string::npos) << r.message;
  // Views alone in time cannot be moved along their tracks.
  std::vector<StampedBoardView> sparse = Film(0.02, 1.0, 3.0, 0.1);
  for (size_t k = 0; k < sparse.size(); ++k) sparse[k].stamp_s = k * 0.5;
  const ReadoutCalibrationResult alone = CalibrateReadout(kCamera, corners, sparse);
  EXPECT_FALSE(alone.success);
  EXPECT_EQ(alone.views, 0);
  EXPECT_NE(alone.message.find("view before and after"), std::string::npos) << alone.message;
}

}  // namespace
}  // namespace stereotrack
