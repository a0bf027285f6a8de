#include "stereotrack/calib/readout_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stereotrack/calib/board.h"
#include "stereotrack/calib/waved_board_for_tests.h"

namespace stereotrack {
namespace {

const Camera kCamera(1280, 720, {1000, 1000, 639.5, 359.5, -0.1, 0.02, 0, 0, 0, 0, 0, 0});

// The board waved in front of kCamera (calib/waved_board_for_tests.h).
std::vector<StampedBoardView> Film(double readout_s,
                                   double speed,
                                   double seconds,
                                   double noise_px) {
  return FilmWavedBoard(kCamera, Rigid3d(), 0, readout_s, speed, seconds, noise_px, 3);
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
