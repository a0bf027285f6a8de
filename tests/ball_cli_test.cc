// stereotrack ball end to end: simulate a scene with distractors, track it, score it with eval,
// send the commands down a real pseudo-terminal, and bad input.

#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "run_binary.h"
#include "stereotrack/ball/goal_file.h"
#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

std::string ReadAll(int fd) {
  std::string text;
  char buffer[4096];
  pollfd p{fd, POLLIN, 0};
  while (poll(&p, 1, 100) == 1) {
    const ssize_t n = read(fd, buffer, sizeof(buffer));
    if (n <= 0) break;
    text.append(buffer, n);
  }
  return text;
}

// Two shots with a person walking behind the kick zone and a second ball lying still: both
// predicted to 2 cm 100 ms before they cross, no command without a ball in flight, and the
// commands arrive on the serial port as JSON lines.
TEST(BallCli, TracksShotsPastDistractorsAndCommandsTheArm) {
  TestFolder folder;
  const std::string scene = folder / "scene";
  const RunResult simulated = RunStereotrack(
      "simulate ball --shots 2 --seed 5 --rest-s 0.15 "
      "--gap-s 0.1 --walker --second-ball --out " +
      scene);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string port = ptsname(master);
  const std::string csv = folder / "balls.csv";
  const RunResult tracked = RunStereotrack("ball --input " + scene + " --out " + csv +
                                           " --serial " + port + " --baud 921600 --stats --json");
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const nlohmann::json summary = nlohmann::json::parse(tracked.out);
  EXPECT_GT(summary["commands"].get<int>(), 10);
  EXPECT_GT(summary["command_latency_ms"]["count"].get<int>(), 10);
  // The measured centres fit the true rig's epipolar geometry (a synchronised rig).
  const nlohmann::json& epipolar = summary["epipolar"];
  EXPECT_GE(epipolar["matches"].get<int>(), 20);
  EXPECT_LT(std::abs(epipolar["median_px"].get<double>()), 0.1);
  EXPECT_FALSE(epipolar.contains("warning")) << epipolar;
  // The right camera turned 0.3 degrees about x: said, with how far.
  WriteRig(folder / "knocked.yaml",
           TurnRightCamera(ReadRig(scene + "/rig.yaml"), Eigen::Vector3d(0.3, 0, 0)));
  const RunResult knocked =
      RunStereotrack("ball --input " + scene + " --rig " + folder / "knocked.yaml" + " --out " +
                     folder / "knocked.csv" + " --json");
  ASSERT_EQ(knocked.exit_code, 0) << knocked.err;
  EXPECT_NE(knocked.err.find("off their epipolar lines"), std::string::npos) << knocked.err;

  const RunResult scored =
      RunStereotrack("eval --truth " + scene + "/truth.csv --estimate " + csv + " --json");
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json ball = nlohmann::json::parse(scored.out)["ball"];
  ASSERT_EQ(ball["shots"].get<int>(), 2);
  for (const nlohmann::json& h : ball["horizons"]) {
    if (h["before_crossing_s"].get<double>() != 0.1) continue;
    EXPECT_EQ(h["shots"].get<int>(), 2);
    EXPECT_DOUBLE_EQ(h["within_20mm"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(h["time_within_5ms"].get<double>(), 1.0);
  }
  EXPECT_EQ(ball["usable_in_time"].get<int>(), 2);

  const CsvTable truth = CsvTable::Read(scene + "/truth.csv");
  const CsvTable estimate = CsvTable::Read(csv);
  ASSERT_EQ(truth.NumRows(), estimate.NumRows());
  for (int r = 0; r < truth.NumRows(); ++r) {
    if (estimate.Number(r, "arm_valid") != 0) {
      EXPECT_EQ(truth.Number(r, "in_flight"), 1) << "command at frame " << r;
    }
  }
  // Whatever the pseudo-terminal holds is whole JSON lines.
  std::istringstream lines(ReadAll(master));
  close(master);
  int received = 0;
  for (std::string line; std::getline(lines, line);) {
    if (lines.eof()) break;  // a last, unterminated piece
    const nlohmann::json command = nlohmann::json::parse(line);
    EXPECT_TRUE(command.contains("target_deg"));
    EXPECT_TRUE(command.contains("time_left_s"));
    ++received;
  }
  EXPECT_GT(received, 0);
}

// A few frames are enough for the checks on bad input.
class BallBadInput : public testing::Test {
 protected:
  void SetUp() override {
    scene_ = folder_ / "scene";
    const RunResult r = RunStereotrack("simulate ball --frames 3 --out " + scene_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  TestFolder folder_;
  std::string scene_;
};

TEST_F(BallBadInput, AGoalBehindTheCamerasIsRefused) {
  // Turn the rig half round: the field is behind it.
  std::ofstream(folder_ / "goal.yaml")
      << "%YAML:1.0\n---\ngoal_from_rig: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
         "   data: [0, 0, -1, -500, 1, 0, 0, 0, 0, -1, 0, 1300, 0, 0, 0, 1]\n"
         "goal_width_mm: 7320.\ngoal_height_mm: 2440.\nball_diameter_mm: 220.\n"
         "arm_pivot_mm: [0., 0., 1000.]\narm_length_mm: 1300.\narm_max_speed_deg_s: 720.\n"
         "arm_max_accel_deg_s2: 7200.\n";
  const RunResult r = RunStereotrack("ball --input " + scene_ + " --goal " + folder_ / "goal.yaml" +
                                     " --out " + folder_ / "out.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("behind the cameras"), std::string::npos) << r.err;
}

// The README's goal.yaml, its rotation written to three digits: taken as the nearest rotation,
// with a warning saying how far off it was; a matrix that is no rotation is refused, saying so.
TEST_F(BallBadInput, ARotationRoundedToThreeDigitsIsTakenWithAWarning) {
  auto goal = [](const std::string& rotation) {
    return "%YAML:1.0\n---\ngoal_from_rig: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
           "   data: [" +
           rotation +
           ", 0., 0., 0., 1. ]\n"
           "goal_width_mm: 7320.\ngoal_height_mm: 2440.\nball_diameter_mm: 220.\n"
           "arm_pivot_mm: [0., 0., 1000.]\narm_length_mm: 1300.\narm_max_speed_deg_s: 720.\n"
           "arm_max_accel_deg_s2: 7200.\n";
  };
  std::ofstream(folder_ / "goal.yaml")
      << goal("0., -0.139, 0.990, -500., -1., 0., 0., 60., 0., -0.990, -0.139, 1300.");
  RunResult r = RunStereotrack("ball --input " + scene_ + " --goal " + folder_ / "goal.yaml" +
                               " --out " + folder_ / "out.csv");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("goal_from_rig's rotation is 0.00082 from orthonormal (rounded values?)"),
            std::string::npos)
      << r.err;
  std::ofstream(folder_ / "goal.yaml")
      << goal("0., -0.2, 0.990, -500., -1., 0., 0., 60., 0., -0.990, -0.139, 1300.");
  r = RunStereotrack("ball --input " + scene_ + " --goal " + folder_ / "goal.yaml" + " --out " +
                     folder_ / "out.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("its rotation is 0.0877 from orthonormal"), std::string::npos) << r.err;
}

TEST_F(BallBadInput, ARigForAnotherCameraSizeIsNamed) {
  std::ifstream in(scene_ + "/rig.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string rig = text.str();
  rig.replace(rig.find("image_width: 1280"), 17, "image_width: 640");
  rig.replace(rig.find("image_height: 720"), 17, "image_height: 360");
  std::ofstream(folder_ / "rig.yaml") << rig;
  const RunResult r = RunStereotrack("ball --input " + scene_ + " --rig " + folder_ / "rig.yaml" +
                                     " --out " + folder_ / "out.csv");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("the rig was calibrated for 640x360"), std::string::npos) << r.err;
  // Every frame still has its row.
  EXPECT_EQ(CsvTable::Read(folder_ / "out.csv").NumRows(), 3);
}

TEST_F(BallBadInput, BadOutputsAreUsageErrors) {
  RunResult r = RunStereotrack("ball --input " + scene_ + " --out " + folder_ / "out.csv" +
                               " --tcp-connect nowhere");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("HOST:PORT"), std::string::npos) << r.err;
  r = RunStereotrack("ball --input " + scene_ + " --out " + folder_ / "out.csv" +
                     " --serial /dev/stereotrack_no_such_port");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/dev/stereotrack_no_such_port"), std::string::npos) << r.err;
  r = RunStereotrack("ball --input " + scene_);
  EXPECT_EQ(r.exit_code, 2);
  // No display: the window cannot open, and the message says what to use instead.
  r = RunStereotrack("ball --input " + scene_ + " --out " + folder_ / "out.csv" + " --view",
                     "DISPLAY= WAYLAND_DISPLAY= ");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--overlay"), std::string::npos) << r.err;
}

// A few frames of a ball scene, for the outputs.
class BallOutputs : public BallBadInput {};

// The overlay video has a picture for every frame.
TEST_F(BallOutputs, OverlayVideoHasEveryFrame) {
  const std::string video = folder_ / "balls.mp4";
  const RunResult r = RunStereotrack("ball --input " + scene_ + " --out " + folder_ / "out.csv" +
                                     " --overlay " + video + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["overlay_frames"], summary["frames"]);
  cv::VideoCapture capture(video);
  ASSERT_TRUE(capture.isOpened());
  int frames = 0;
  for (cv::Mat frame; capture.read(frame);) ++frames;
  EXPECT_EQ(frames, summary["frames"].get<int>());
}

// A controller that listens, then never reads: the run finishes anyway.
TEST_F(BallBadInput, AServerClientThatNeverConnectsDoesNotStall) {
  const RunResult r = RunStereotrack("ball --input " + scene_ + " --out " + folder_ / "out.csv" +
                                     " --tcp-connect 127.0.0.1:9 --tcp 0 --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// `goal` from a rendered board whose pose the truth knows: the board's y axis must lean away
// from the cameras (it points into the field), so the view is chosen from the truth.
TEST(GoalCli, GoalFrameFromABoardOnTheGround) {
  TestFolder folder;
  const std::string scene = folder / "cal";
  const RunResult simulated =
      RunStereotrack("simulate calibration --frames 12 --seed 2 --out " + scene);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const CsvTable truth = CsvTable::Read(scene + "/truth.csv");
  int view = -1;
  Rigid3d rig_from_board;
  for (int r = 0; r < truth.NumRows() && view < 0; ++r) {
    const Eigen::Quaterniond q(
        truth.Number(r, "qw"), truth.Number(r, "qx"), truth.Number(r, "qy"), truth.Number(r, "qz"));
    if ((q.normalized() * Eigen::Vector3d::UnitY()).z() < 0.3) continue;
    view = r;
    rig_from_board = Rigid3d(
        q.normalized(),
        Eigen::Vector3d(truth.Number(r, "x_mm"), truth.Number(r, "y_mm"), truth.Number(r, "z_mm")));
  }
  ASSERT_GE(view, 0) << "no view with the board leaning away";
  const std::string image = scene + "/left/" + fmt::format("{:06d}.png", view);
  const RunResult made =
      RunStereotrack("goal --rig " + scene + "/rig.yaml --board chessboard:9x6:25 " + "--image " +
                     image + " --origin-mm 100,-200,0 --out " + folder / "goal.yaml --json");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  EXPECT_LT(nlohmann::json::parse(made.out)["reprojection_rms_px"].get<double>(), 0.3);
  Eigen::Matrix3d goal_from_board;
  goal_from_board << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Rigid3d expected =
      Rigid3d(goal_from_board, Eigen::Vector3d(100, -200, 0)) * rig_from_board.Inverse();
  const GoalDescription goal = ReadGoalFile(folder / "goal.yaml");
  EXPECT_LT((goal.goal_from_rig.translation - expected.translation).norm(), 3.0);
  EXPECT_LT(goal.goal_from_rig.rotation.angularDistance(expected.rotation) * 180 / M_PI, 0.2);
  // No board in view: a message naming the image.
  const RunResult none =
      RunStereotrack("goal --rig " + scene + "/rig.yaml --board chessboard:7x5:30 " + "--image " +
                     image + " --out " + folder / "g2.yaml");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find(image), std::string::npos) << none.err;
}

// The ball scene with a board on the grass: `goal` from its first frame gives the scene's own
// goal frame, and a board pose that puts the goal behind the rig is named as the cause.
TEST(GoalCli, GoalFrameFromTheBallScenesGroundBoard) {
  TestFolder folder;
  const std::string scene = folder / "ground";
  const RunResult simulated = RunStereotrack(
      "simulate ball --ground-board chessboard:9x6:100 --frames 1 --seed 4 --out " + scene);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  EXPECT_NE(simulated.out.find("--origin-mm 2500,-400,0"), std::string::npos) << simulated.out;
  const std::string goal_flags = "goal --rig " + scene + "/rig.yaml --board chessboard:9x6:100 " +
                                 "--image " + scene + "/left/000000.png --from " + scene +
                                 "/goal.yaml ";
  const RunResult made =
      RunStereotrack(goal_flags + "--origin-mm 2500,-400,0 --out " + folder / "goal.yaml");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const GoalDescription truth = ReadGoalFile(scene + "/goal.yaml");
  const GoalDescription goal = ReadGoalFile(folder / "goal.yaml");
  EXPECT_LT((goal.goal_from_rig.translation - truth.goal_from_rig.translation).norm(), 10.0);
  EXPECT_LT(goal.goal_from_rig.rotation.angularDistance(truth.goal_from_rig.rotation) * 180 / M_PI,
            0.3);
  // The board's first corner said to lie 22.5 m out: the goal would be behind the rig.
  const RunResult behind =
      RunStereotrack(goal_flags + "--origin-mm 22500,-400,0 --out " + folder / "g2.yaml");
  EXPECT_EQ(behind.exit_code, 1);
  EXPECT_NE(behind.err.find("the board's pose in --image"), std::string::npos) << behind.err;
  EXPECT_NE(behind.err.find("--origin-mm must say"), std::string::npos) << behind.err;
  EXPECT_EQ(behind.err.find("g2.yaml"), std::string::npos) << behind.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "g2.yaml"));
}

}  // namespace
}  // namespace stereotrack
