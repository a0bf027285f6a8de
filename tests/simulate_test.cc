// `stereotrack simulate calibration` then calibration on its images recovers the simulated
// rig: through `stereotrack calibrate`, and through OpenCV's own functions alone, so the
// images are right independently of our calibration code.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "run_binary.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/sim/default_rig.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

class SimulatedCalibration : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ =
        (fs::temp_directory_path() / ("stereotrack_simcal_" + std::to_string(::getpid()))).string();
    fs::remove_all(folder_);
    const RunResult r =
        RunStereotrack("simulate calibration --frames 30 --seed 3 --out " + folder_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }

  static void ExpectCamera(
      double fx, double fy, double cx, double cy, double k1, const Camera& truth) {
    EXPECT_NEAR(fx, truth.fx(), 0.002 * truth.fx());
    EXPECT_NEAR(fy, truth.fy(), 0.002 * truth.fy());
    EXPECT_NEAR(cx, truth.cx(), 1.0);
    EXPECT_NEAR(cy, truth.cy(), 1.0);
    EXPECT_NEAR(k1, truth.params()[4], 0.01);
  }

  static std::string folder_;
};

std::string SimulatedCalibration::folder_;

TEST_F(SimulatedCalibration, FolderHoldsEverythingAPipelineNeeds) {
  for (const char* name :
       {"rig.yaml", "truth.csv", "scene.yaml", "left/000000.png", "right/000029.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(folder_) / name)) << name;
  }
  const CsvTable truth = CsvTable::Read(folder_ + "/truth.csv");
  EXPECT_EQ(truth.NumRows(), 30);
  EXPECT_DOUBLE_EQ(truth.Number(3, "time_s"), 3.0 / 30);
  const StereoRig rig = ReadRig(folder_ + "/rig.yaml");
  EXPECT_NEAR(rig.BaselineMm(), sim::DefaultStereoRig().BaselineMm(), 1e-9);
}

TEST_F(SimulatedCalibration, OurCalibratorRecoversTheRig) {
  const RunResult r =
      RunStereotrack("calibrate --left " + folder_ + "/left --right " + folder_ + "/right --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(r.out);
  const StereoRig truth = sim::DefaultStereoRig();
  for (const auto& [side, camera] : {std::pair{"left", truth.left()}, {"right", truth.right()}}) {
    SCOPED_TRACE(side);
    const nlohmann::json& c = s[side];
    ExpectCamera(c["fx"], c["fy"], c["cx"], c["cy"], c["distortion"][0], camera);
  }
  EXPECT_NEAR(s["baseline_mm"].get<double>(), truth.BaselineMm(), 0.005 * truth.BaselineMm());
  EXPECT_LT(s["epipolar_px"].get<double>(), 0.1);
}

TEST_F(SimulatedCalibration, EvalScoresTheCalibratedBoardPosesAgainstTheTruth) {
  const std::string poses = folder_ + "/poses.csv";
  ASSERT_EQ(RunStereotrack("calibrate --images " + folder_ + "/left --poses " + poses).exit_code,
            0);
  const RunResult r = RunStereotrack("eval --json --truth " + folder_ + "/truth.csv --estimate " +
                                     poses + " --plot " + folder_ + "/eval.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(r.out);
  EXPECT_EQ(s["truth_frames"].get<int>(), 30);
  EXPECT_GE(s["detection_rate"].get<double>(), 28.0 / 30);  // a view or two may be rejected
  EXPECT_EQ(s["false_detections"].get<int>(), 0);
  // The board origin follows the calibrated intrinsics: about half a pixel of principal
  // point error at 250..600 mm is a few tenths of a millimetre.
  EXPECT_LT(s["position_mm"]["rms"].get<double>(), 1.5);
  EXPECT_LT(s["rotation_deg"]["rms"].get<double>(), 0.2);
  EXPECT_TRUE(fs::exists(folder_ + "/eval.png"));
}

TEST_F(SimulatedCalibration, OpenCvAloneRecoversTheLeftCamera) {
  const cv::Size pattern(9, 6);
  std::vector<cv::Point3f> board;
  for (int r = 0; r < pattern.height; ++r) {
    for (int c = 0; c < pattern.width; ++c) board.emplace_back(c * 25.0f, r * 25.0f, 0.0f);
  }
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  for (int frame = 0; frame < 30; ++frame) {
    const cv::Mat gray =
        cv::imread(folder_ + "/left/" + cv::format("%06d.png", frame), cv::IMREAD_GRAYSCALE);
    std::vector<cv::Point2f> corners;
    ASSERT_TRUE(cv::findChessboardCorners(gray, pattern, corners)) << frame;
    cv::cornerSubPix(gray,
                     corners,
                     {11, 11},
                     {-1, -1},
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
    object_points.push_back(board);
    image_points.push_back(corners);
  }
  cv::Mat k;
  cv::Mat d;
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  const double rms =
      cv::calibrateCamera(object_points, image_points, {1280, 720}, k, d, rvecs, tvecs);
  EXPECT_LT(rms, 0.15);
  ExpectCamera(k.at<double>(0, 0),
               k.at<double>(1, 1),
               k.at<double>(0, 2),
               k.at<double>(1, 2),
               d.at<double>(0),
               sim::DefaultStereoRig().left());
}

TEST(Simulate, PenSceneFromTheRealTabletRecording) {
  const std::string svc = std::string(STEREOTRACK_DATA_DIR) + "/bdalab_handwriting_svc/signal.svc";
  if (!fs::exists(svc)) GTEST_SKIP() << "no data at " << svc;
  const std::string out =
      (fs::temp_directory_path() / ("stereotrack_pen_" + std::to_string(::getpid()))).string();
  const RunResult r = RunStereotrack("simulate pen --frames 4 --supersampling 1 --trajectory " +
                                     svc + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name :
       {"rig.yaml", "pen.yaml", "truth.csv", "scene.yaml", "left/000003.png", "right/000003.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / name)) << name;
  }
  const CsvTable truth = CsvTable::Read(out + "/truth.csv");
  ASSERT_EQ(truth.NumRows(), 4);
  for (const char* column : {"frame",
                             "time_s",
                             "found",
                             "x_mm",
                             "y_mm",
                             "z_mm",
                             "altitude_deg",
                             "azimuth_deg",
                             "pen_down"}) {
    EXPECT_TRUE(truth.Has(column)) << column;
  }
  // signal.svc starts with the pen down at altitude 52 degrees (whole degrees, smoothed over
  // 40 ms: it stays within a hundredth of a degree), 320 mm from the rig.
  EXPECT_EQ(truth.Number(0, "found"), 1.0);
  EXPECT_EQ(truth.Number(0, "pen_down"), 1.0);
  EXPECT_NEAR(truth.Number(0, "altitude_deg"), 52.0, 0.01);
  const Eigen::Vector3d tip(
      truth.Number(0, "x_mm"), truth.Number(0, "y_mm"), truth.Number(0, "z_mm"));
  EXPECT_GT(tip.norm(), 250);
  EXPECT_LT(tip.norm(), 400);
  cv::FileStorage pen(out + "/pen.yaml", cv::FileStorage::READ);
  EXPECT_DOUBLE_EQ(static_cast<double>(pen["green_start_mm"]), 25.0);
  cv::Mat box;
  pen["yellow_hsv_max"] >> box;
  EXPECT_EQ(box.total(), 3u);
  fs::remove_all(out);
}

TEST(Simulate, PenSceneWritesTextInAHersheyFont) {
  const std::string out =
      (fs::temp_directory_path() / ("stereotrack_text_" + std::to_string(::getpid()))).string();
  RunResult r =
      RunStereotrack("simulate pen --frames 3 --supersampling 1 --text 'Hi\\nyou' --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  cv::FileStorage scene(out + "/scene.yaml", cv::FileStorage::READ);
  const std::string trajectory = static_cast<std::string>(scene["trajectory"]);
  EXPECT_NE(trajectory.find("text \"Hi\\nyou\" in /usr/share/hershey-fonts/scripts.jhf"),
            std::string::npos)
      << trajectory;
  const CsvTable truth = CsvTable::Read(out + "/truth.csv");
  ASSERT_EQ(truth.NumRows(), 3);
  EXPECT_EQ(truth.Number(0, "pen_down"), 1.0);  // the first stroke starts the recording
  EXPECT_EQ(truth.Number(0, "found"), 1.0);
  fs::remove_all(out);
  // A character the font lacks, and two trajectories at once: clear messages, exit 1.
  r = RunStereotrack("simulate pen --frames 1 --text 'caf\xc3\xa9' --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no glyph for"), std::string::npos) << r.err;
  r = RunStereotrack("simulate pen --frames 1 --text hi --ruler --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("at most one of --ruler, --pivot, --trajectory and --text"),
            std::string::npos)
      << r.err;
  fs::remove_all(out);
}

TEST(Simulate, BallSceneWritesTheGoalAndTheFlightInTheGoalFrame) {
  const std::string out =
      (fs::temp_directory_path() / ("stereotrack_ball_" + std::to_string(::getpid()))).string();
  const RunResult r =
      RunStereotrack("simulate ball --shots 1 --frames 40 --supersampling 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable truth = CsvTable::Read(out + "/truth.csv");
  ASSERT_EQ(truth.NumRows(), 40);
  EXPECT_DOUBLE_EQ(truth.Number(1, "time_s"), 1.0 / 60);  // the ZED-like rig runs at 60 fps
  int flying = 0;
  for (int row = 0; row < truth.NumRows(); ++row) {
    if (truth.Number(row, "in_flight") == 0) continue;
    ++flying;
    EXPECT_GT(truth.Number(row, "x_mm"), 0.0);
    EXPECT_LT(truth.Number(row, "vx_mm_s"), 0.0);  // towards the goal
  }
  EXPECT_GT(flying, 10);
  cv::FileStorage goal(out + "/goal.yaml", cv::FileStorage::READ);
  cv::Mat goal_from_rig;
  goal["goal_from_rig"] >> goal_from_rig;
  EXPECT_EQ(goal_from_rig.size(), cv::Size(4, 4));
  EXPECT_DOUBLE_EQ(static_cast<double>(goal["goal_width_mm"]), 7320.0);
  EXPECT_NEAR(ReadRig(out + "/rig.yaml").BaselineMm(), 120.0, 1e-9);
  fs::remove_all(out);
}

// The rig on a pole behind the goal (the held-out placement of issue 21): where the flags put
// it, pitched down at the kick zone, and every camera effect of the timing written down.
TEST(Simulate, BallRigBehindTheGoalAndTheTimingTruth) {
  const std::string out =
      (fs::temp_directory_path() / ("stereotrack_pole_" + std::to_string(::getpid()))).string();
  const RunResult r = RunStereotrack(
      "simulate ball --shots 1 --frames 3 --supersampling 1 --rig-behind-m 3 --rig-height-m 3.2 "
      "--time-offset-s 0.004 --readout-s 0.011 --timestamp-jitter-s 0.0005 --out " +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  cv::FileStorage goal(out + "/goal.yaml", cv::FileStorage::READ);
  cv::Mat goal_from_rig;
  goal["goal_from_rig"] >> goal_from_rig;
  // The left camera, half the 120 mm baseline to the side of the rig's centre.
  EXPECT_NEAR(goal_from_rig.at<double>(0, 3), -3000, 1);
  EXPECT_NEAR(std::abs(goal_from_rig.at<double>(1, 3)), 60, 1);
  EXPECT_NEAR(goal_from_rig.at<double>(2, 3), 3200, 1);
  // The optical axis (the rig's z) points into the field and down at the zone's middle, 1 m up.
  const double pitch = std::atan2(3200 - 1000, 8500 + 3000);
  EXPECT_NEAR(goal_from_rig.at<double>(0, 2), std::cos(pitch), 1e-6);
  EXPECT_NEAR(goal_from_rig.at<double>(2, 2), -std::sin(pitch), 1e-6);
  // The truth of the timing is in scene.yaml, not in rig.yaml (no --timing-in-rig); each
  // camera's folder has the stamps a driver would report.
  cv::FileStorage scene(out + "/scene.yaml", cv::FileStorage::READ);
  EXPECT_DOUBLE_EQ(static_cast<double>(scene["right_time_offset_s"]), 0.004);
  EXPECT_DOUBLE_EQ(static_cast<double>(scene["readout_right_s"]), 0.011);
  EXPECT_TRUE(ReadRig(out + "/rig.yaml").timing().Synchronised());
  const CsvTable stamps = CsvTable::Read(out + "/right/timestamps.csv");
  ASSERT_EQ(stamps.NumRows(), 3);
  EXPECT_NEAR(stamps.Number(2, "time_s"), 2 / 60.0, 0.003);
  EXPECT_NE(stamps.Number(2, "time_s"), 2 / 60.0);
  fs::remove_all(out);
}

TEST(Simulate, MarkerPenSceneWritesTheTrueAndTheNominalLayouts) {
  const std::string out =
      (fs::temp_directory_path() / ("stereotrack_mp_" + std::to_string(::getpid()))).string();
  const RunResult r =
      RunStereotrack("simulate markerpen --motion pivot --frames 3 --supersampling 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"camera.yaml",
                           "markerpen.yaml",
                           "markerpen_nominal.yaml",
                           "truth.csv",
                           "scene.yaml",
                           "cam/000002.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / name)) << name;
  }
  const Camera camera = ReadCamera(out + "/camera.yaml");
  EXPECT_EQ(camera.size(), cv::Size(1920, 1200));
  const CsvTable truth = CsvTable::Read(out + "/truth.csv");
  ASSERT_EQ(truth.NumRows(), 3);
  // Pivoting: the tip stays where it is.
  for (const char* axis : {"tip_x_mm", "tip_y_mm", "tip_z_mm"}) {
    EXPECT_NEAR(truth.Number(2, axis), truth.Number(0, axis), 1e-6) << axis;
  }
  EXPECT_GT(truth.Number(0, "markers"), 3);
  cv::FileStorage model(out + "/markerpen.yaml", cv::FileStorage::READ);
  cv::Mat corners;
  model["marker_corners_mm"] >> corners;
  EXPECT_EQ(corners.size(), cv::Size(12, 31));
  EXPECT_EQ(static_cast<std::string>(model["dictionary"]), "DICT_4X4_50");
  fs::remove_all(out);
}

TEST(Simulate, PlanesSceneWritesEveryPlaneOfEveryFrame) {
  const std::string out =
      (fs::temp_directory_path() / ("stereotrack_planes_" + std::to_string(::getpid()))).string();
  const RunResult r = RunStereotrack("simulate planes --frames 2 --supersampling 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable truth = CsvTable::Read(out + "/truth.csv");
  ASSERT_EQ(truth.NumRows(), 8);  // 4 planes x 2 frames
  EXPECT_EQ(truth.Text(0, "class"), "floor");
  EXPECT_EQ(truth.Text(3, "class"), "table");
  // The rig stands 1.5 m above the floor and 0.75 m above the table top.
  EXPECT_NEAR(truth.Number(0, "d_mm"), 1500.0, 1e-6);
  EXPECT_NEAR(truth.Number(3, "d_mm"), 750.0, 1e-6);
  const Eigen::Vector3d n(truth.Number(0, "nx"), truth.Number(0, "ny"), truth.Number(0, "nz"));
  EXPECT_NEAR(n.norm(), 1.0, 1e-9);
  EXPECT_LT(n.y(), -0.5);  // the floor's normal points up, -y in the camera frame
  fs::remove_all(out);
}

TEST(Simulate, SameSeedSameBytes) {
  const std::string base =
      (fs::temp_directory_path() / ("stereotrack_seed_" + std::to_string(::getpid()))).string();
  for (const char* run : {"a", "b", "c"}) {
    const std::string seed = std::string(run) == "c" ? "4" : "3";
    const RunResult r = RunStereotrack("simulate calibration --frames 2 --supersampling 1 --seed " +
                                       seed + " --out " + base + run);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* name : {"left/000000.png", "right/000001.png"}) {
    const cv::Mat a = cv::imread(base + "a/" + name, cv::IMREAD_UNCHANGED);
    const cv::Mat b = cv::imread(base + "b/" + name, cv::IMREAD_UNCHANGED);
    const cv::Mat c = cv::imread(base + "c/" + name, cv::IMREAD_UNCHANGED);
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << name;
    EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0) << name;
  }
  for (const char* run : {"a", "b", "c"}) fs::remove_all(base + run);
}

// A newcomer picking a render length: the help says each scene's default and its time, and a
// missing --out is named.
TEST(Simulate, HelpSaysHowLongEachSceneTakesAndOutIsNamedWhenMissing) {
  const RunResult help = RunStereotrack("simulate --help");
  ASSERT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("about 5 s a shot"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("pen 181 frames, 20 s"), std::string::npos) << help.out;
  const RunResult no_out = RunStereotrack("simulate pen --frames 1");
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_NE(no_out.err.find("give --out DIR"), std::string::npos) << no_out.err;
}

}  // namespace
}  // namespace stereotrack
