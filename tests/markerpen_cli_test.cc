// stereotrack markerpen end to end: a simulated pen in free motion tracked and scored with
// eval's pose and tip metrics, the calibrations (readout, tip, layout, robot), and bad input.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "run_binary.h"
#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/core/rigid3.h"
#include "stereotrack/detect/aruco.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

TEST(MarkerPenCli, TracksAFreelyMovingPenAndEvalScoresIt) {
  TestFolder folder;
  const std::string scene = folder / "pen";
  const RunResult simulated =
      RunStereotrack("simulate markerpen --motion free --frames 8 --out " + scene);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const std::string out = folder / "pose.csv";
  const std::string video = folder / "overlay.avi";
  const RunResult tracked = RunStereotrack("markerpen track --input " + scene + " --out " + out +
                                           " --overlay " + video + " --json");
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const nlohmann::json summary = nlohmann::json::parse(tracked.out);
  EXPECT_EQ(summary["found"].get<int>(), 8);
  EXPECT_EQ(summary["overlay_frames"].get<int>(), 8);
  const RunResult scored =
      RunStereotrack("eval --truth " + scene + "/truth.csv --estimate " + out + " --json");
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json e = nlohmann::json::parse(scored.out);
  EXPECT_EQ(e["detected"].get<int>(), 8);
  EXPECT_LE(e["tip_mm"]["rms"].get<double>(), 0.5);
  EXPECT_LE(e["rotation_deg"]["rms"].get<double>(), 0.1);
  // The track as a taught path: waypoints in CSV and as URScript movel lines (metres).
  const std::string path = folder / "path.csv", script = folder / "path.script";
  const RunResult taught =
      RunStereotrack("markerpen teach --poses " + out + " --model " + scene +
                     "/markerpen.yaml --out " + path + " --urscript " + script + " --step-mm 1");
  ASSERT_EQ(taught.exit_code, 0) << taught.err;
  const CsvTable waypoints = CsvTable::Read(path);
  EXPECT_GE(waypoints.NumRows(), 2);
  std::ifstream in(script);
  std::string line;
  int moves = 0;
  while (std::getline(in, line)) moves += line.rfind("  movel(p[", 0) == 0;
  EXPECT_EQ(moves, waypoints.NumRows());
  // The first waypoint is the tip of the first tracked frame, in metres in the script.
  const CsvTable poses = CsvTable::Read(out);
  EXPECT_NEAR(waypoints.Number(0, "x_mm"), poses.Number(0, "tip_x_mm"), 1.0);
}

// A camera reading its rows out in 25 ms (1920x1200, the pen moving freely at 0.6 m): the
// readout found from the footage itself within the 10 %, and the pen tracked with it
// within the 0.5 mm and 0.1 degrees (the figures: README "Camera timing"); a pen held
// still cannot say and is refused.
TEST(MarkerPenCli, CalibratesTheReadoutFromTheFootageItTracks) {
  TestFolder folder;
  const std::string scene = folder / "pen";
  ASSERT_EQ(
      RunStereotrack("simulate markerpen --readout-s 0.025 --frames 30 --seed 3 --out " + scene)
          .exit_code,
      0);
  const RunResult r = RunStereotrack("markerpen calibrate-readout --input " + scene + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double readout = nlohmann::json::parse(r.out)["readout_s"].get<double>();
  EXPECT_NEAR(readout, 0.025, 0.0025) << r.out;
  const std::string out = folder / "pose.csv";
  ASSERT_EQ(RunStereotrack("markerpen track --input " + scene + " --readout-s " +
                           std::to_string(readout) + " --out " + out)
                .exit_code,
            0);
  const RunResult scored =
      RunStereotrack("eval --truth " + scene + "/truth.csv --estimate " + out + " --json");
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json e = nlohmann::json::parse(scored.out);
  EXPECT_GE(e["detected"].get<int>(), 29);  // the first frame of a track is withheld
  EXPECT_LE(e["tip_mm"]["rms"].get<double>(), 0.5);
  EXPECT_LE(e["rotation_deg"]["rms"].get<double>(), 0.1);

  const std::string still = folder / "still";
  ASSERT_EQ(RunStereotrack("simulate markerpen --motion static --readout-s 0.025 --frames 15 "
                           "--out " +
                           still)
                .exit_code,
            0);
  const RunResult refused = RunStereotrack("markerpen calibrate-readout --input " + still);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("not determined"), std::string::npos) << refused.err;
}

TEST(MarkerPenCli, TracksWithTwoCamerasFromARigFolder) {
  TestFolder folder;
  const std::string scene = folder / "rig";
  const RunResult simulated = RunStereotrack(
      "simulate markerpen --motion free --frames 4 --stereo-baseline-mm 250 --out " + scene);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  ASSERT_TRUE(std::filesystem::exists(scene + "/rig.yaml"));
  ASSERT_TRUE(std::filesystem::exists(scene + "/right/000003.png"));
  const std::string out = folder / "pose.csv";
  const RunResult tracked =
      RunStereotrack("markerpen track --input " + scene + " --out " + out + " --json");
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const nlohmann::json summary = nlohmann::json::parse(tracked.out);
  EXPECT_EQ(summary["cameras"].get<int>(), 2);
  EXPECT_EQ(summary["found"].get<int>(), 4);
  EXPECT_EQ(summary["frames_seen_by_both"].get<int>(), 4);
  EXPECT_FALSE(summary.contains("warning")) << summary;
  // The corners both cameras saw fit the true rig's epipolar geometry (measured: 112 corners
  // a median 0.002 px off, RMS 0.06 px) ...
  const nlohmann::json& epipolar = summary["epipolar"];
  EXPECT_GE(epipolar["matches"].get<int>(), 40);
  EXPECT_LT(std::abs(epipolar["median_px"].get<double>()), 0.1);
  EXPECT_FALSE(epipolar.contains("warning")) << epipolar;
  // ... and not the right camera's, turned 0.3 degrees about x: said, with how far (+7.13 px,
  // "as if the right camera had turned about 0.30 deg").
  WriteRig(folder / "knocked.yaml",
           TurnRightCamera(ReadRig(scene + "/rig.yaml"), Eigen::Vector3d(0.3, 0, 0)));
  const RunResult knocked = RunStereotrack(
      "markerpen track --rig " + folder / "knocked.yaml" + " --left " + scene + "/left --right " +
      scene + "/right --model " + scene + "/markerpen.yaml --out " + folder / "knocked.csv --json");
  ASSERT_EQ(knocked.exit_code, 0) << knocked.err;
  const nlohmann::json knocked_epipolar = nlohmann::json::parse(knocked.out)["epipolar"];
  std::cout << "true rig: " << epipolar << "\nknocked: " << knocked_epipolar << "\n";
  EXPECT_GT(std::abs(knocked_epipolar["median_px"].get<double>()), 3);
  EXPECT_NE(knocked.err.find("off their epipolar lines"), std::string::npos) << knocked.err;
  const RunResult scored =
      RunStereotrack("eval --truth " + scene + "/truth.csv --estimate " + out + " --json");
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json e = nlohmann::json::parse(scored.out);
  EXPECT_EQ(e["detected"].get<int>(), 4);
  EXPECT_LE(e["tip_mm"]["rms"].get<double>(), 0.5);
  EXPECT_LE(e["rotation_deg"]["rms"].get<double>(), 0.1);
  // The same frames with explicit flags; the baseline is the one-camera reference only.
  const RunResult flags = RunStereotrack("markerpen track --rig " + scene + "/rig.yaml --left " +
                                         scene + "/left --right " + scene + "/right --model " +
                                         scene + "/markerpen.yaml --out " + folder / "flags.csv");
  ASSERT_EQ(flags.exit_code, 0) << flags.err;
  EXPECT_EQ(CsvTable::Read(folder / "flags.csv").NumRows(), 4);
  const RunResult baseline = RunStereotrack("markerpen track --input " + scene +
                                            " --method baseline --out " + folder / "b.csv");
  EXPECT_EQ(baseline.exit_code, 2);
  EXPECT_NE(baseline.err.find("only the default method uses two cameras"), std::string::npos)
      << baseline.err;
  // A right camera that never sees the pen (its frames a blank wall): the left's poses, and a
  // warning that says so, from track and calibrate-geometry alike.
  const std::string blank = folder / "blank";
  std::filesystem::create_directories(blank);
  for (int k = 0; k < 4; ++k) {
    const std::string name = "/00000" + std::to_string(k) + ".png";
    const cv::Mat image = cv::imread(scene + "/right" + name);
    ASSERT_FALSE(image.empty());
    cv::imwrite(blank + name, cv::Mat(image.size(), image.type(), cv::Scalar::all(90)));
  }
  std::filesystem::copy_file(scene + "/right/timestamps.csv", blank + "/timestamps.csv");
  const std::string apart = " --rig " + scene + "/rig.yaml --left " + scene + "/left --right " +
                            blank + " --model " + scene + "/markerpen.yaml --json --out ";
  const RunResult alone = RunStereotrack("markerpen track" + apart + folder / "alone.csv");
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  const nlohmann::json alone_summary = nlohmann::json::parse(alone.out);
  EXPECT_EQ(alone_summary["found"].get<int>(), 4);
  EXPECT_EQ(alone_summary["frames_seen_by_both"].get<int>(), 0);
  EXPECT_NE(alone.err.find("never saw the pen together"), std::string::npos) << alone.err;
  const RunResult layout =
      RunStereotrack("markerpen calibrate-geometry" + apart + folder / "layout.yaml");
  ASSERT_EQ(layout.exit_code, 0) << layout.err;
  EXPECT_EQ(nlohmann::json::parse(layout.out)["frames_seen_by_both"].get<int>(), 0);
  EXPECT_NE(layout.err.find("never saw the pen together"), std::string::npos) << layout.err;
}

// The tip by pivoting: 24 frames over 6 s of the pen turning about its tip, seen by one camera
// and by a rig (its poses in the left camera's frame).
TEST(MarkerPenCli, CalibratesTheTipByPivoting) {
  TestFolder folder;
  for (const std::string rig : {"", " --stereo-baseline-mm 250"}) {
    const std::string scene = folder / (rig.empty() ? "pivot" : "pivot_rig");
    ASSERT_EQ(RunStereotrack("simulate markerpen --motion pivot --frames 24 --fps 4" + rig +
                             " --out " + scene)
                  .exit_code,
              0);
    const std::string poses = scene + "_pose.csv";
    ASSERT_EQ(RunStereotrack("markerpen track --input " + scene + " --out " + poses).exit_code, 0);
    const std::string calibrated = scene + "_calibrated.yaml";
    const RunResult run = RunStereotrack("markerpen calibrate-tip --poses " + poses + " --model " +
                                         scene + "/markerpen.yaml --out " + calibrated + " --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    cv::FileStorage truth(scene + "/markerpen.yaml", cv::FileStorage::READ);
    cv::FileStorage found(calibrated, cv::FileStorage::READ);
    cv::Mat a, b;
    truth["tip_mm"] >> a;
    found["tip_mm"] >> b;
    ASSERT_EQ(b.total(), 3u);
    std::cout << (rig.empty() ? "one camera" : "two cameras") << ": tip " << cv::norm(a - b)
              << " mm off\n";
    EXPECT_LE(cv::norm(a - b), 0.2);  // the target
    // Asked for more rotation than the poses have: no number, a message.
    const RunResult degenerate =
        RunStereotrack("markerpen calibrate-tip --poses " + poses + " --min-rotation-deg 60");
    EXPECT_EQ(degenerate.exit_code, 1);
    EXPECT_NE(degenerate.err.find("not determined"), std::string::npos) << degenerate.err;
  }
}

// Corners (31 x 4) of a markerpen.yaml.
std::vector<Eigen::Vector3d> Corners(const std::string& path) {
  cv::FileStorage fs(path, cv::FileStorage::READ);
  cv::Mat m;
  fs["marker_corners_mm"] >> m;
  std::vector<Eigen::Vector3d> corners;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < 4; ++c) {
      corners.emplace_back(
          m.at<double>(r, 3 * c), m.at<double>(r, 3 * c + 1), m.at<double>(r, 3 * c + 2));
    }
  }
  return corners;
}

// The worst corner of the markers a calibrate-geometry summary says were seen in 10 frames or
// more, against the scene's true layout (the two aligned as wholes), for `layout` (a
// markerpen.yaml); and how many such markers there are.
struct LayoutError {
  double worst_mm = 0;
  size_t markers = 0;
};

LayoutError WellSeenLayoutError(const nlohmann::json& summary,
                                const std::string& truth_path,
                                const std::string& layout_path) {
  const std::vector<Eigen::Vector3d> truth = Corners(truth_path), layout = Corners(layout_path);
  std::vector<int> well_seen;
  for (int m = 0; m < 31; ++m) {
    if (summary["frames_per_marker"][m].get<int>() >= 10) well_seen.push_back(m);
  }
  Eigen::Matrix3Xd a(3, 4 * well_seen.size()), b(3, 4 * well_seen.size());
  for (size_t k = 0; k < well_seen.size(); ++k) {
    for (int c = 0; c < 4; ++c) {
      a.col(4 * k + c) = layout[4 * well_seen[k] + c];
      b.col(4 * k + c) = truth[4 * well_seen[k] + c];
    }
  }
  const Eigen::Matrix4d t = Eigen::umeyama(a, b, false);
  LayoutError error;
  error.markers = well_seen.size();
  for (int i = 0; i < a.cols(); ++i) {
    error.worst_mm =
        std::max(error.worst_mm,
                 (t.topLeftCorner<3, 3>() * a.col(i) + t.topRightCorner<3, 1>() - b.col(i)).norm());
  }
  return error;
}

// The glued layout from 30 frames of free motion, starting from the design.
TEST(MarkerPenCli, CalibratesTheMarkerLayout) {
  TestFolder folder;
  const std::string scene = folder / "free";
  ASSERT_EQ(RunStereotrack("simulate markerpen --motion free --frames 30 --fps 3 --out " + scene)
                .exit_code,
            0);
  const std::string refined = folder / "refined.yaml";
  const RunResult run = RunStereotrack("markerpen calibrate-geometry --input " + scene +
                                       "/cam --camera " + scene + "/camera.yaml --model " + scene +
                                       "/markerpen_nominal.yaml --out " + refined + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json s = nlohmann::json::parse(run.out);
  EXPECT_LT(s["rms_px_after"].get<double>(), 0.5 * s["rms_px_before"].get<double>());
  EXPECT_GT(s["oblique_views"].get<int>(), 0);  // views beyond 75 degrees left out
  const LayoutError before =
      WellSeenLayoutError(s, scene + "/markerpen.yaml", scene + "/markerpen_nominal.yaml");
  const LayoutError after = WellSeenLayoutError(s, scene + "/markerpen.yaml", refined);
  std::cout << "layout: worst corner of " << after.markers << " well-seen markers "
            << before.worst_mm << " mm as designed, " << after.worst_mm << " mm calibrated\n";
  ASSERT_GE(after.markers, 8u);
  EXPECT_LT(after.worst_mm, 0.1);
  EXPECT_LT(after.worst_mm, 0.3 * before.worst_mm);
}

// The same with two cameras 250 mm apart, both views of each frame in one adjustment: more
// markers seen well, each within the 0.03 mm.
TEST(MarkerPenCli, CalibratesTheMarkerLayoutWithTwoCameras) {
  TestFolder folder;
  const std::string scene = folder / "rig";
  ASSERT_EQ(RunStereotrack("simulate markerpen --motion free --frames 30 --fps 3 "
                           "--stereo-baseline-mm 250 --out " +
                           scene)
                .exit_code,
            0);
  const std::string refined = folder / "refined.yaml";
  const RunResult run =
      RunStereotrack("markerpen calibrate-geometry --input " + scene + " --model " + scene +
                     "/markerpen_nominal.yaml --out " + refined + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json s = nlohmann::json::parse(run.out);
  EXPECT_EQ(s["cameras"].get<int>(), 2);
  const LayoutError after = WellSeenLayoutError(s, scene + "/markerpen.yaml", refined);
  std::cout << "layout, two cameras: worst corner of " << after.markers << " well-seen markers "
            << after.worst_mm << " mm\n";
  EXPECT_GE(after.markers, 12u);
  EXPECT_LT(after.worst_mm, 0.03);
  // A rig without its right frames: the flag named.
  const RunResult missing =
      RunStereotrack("markerpen calibrate-geometry --rig " + scene + "/rig.yaml --left " + scene +
                     "/left --model " + scene + "/markerpen_nominal.yaml --out " + refined);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--right"), std::string::npos) << missing.err;
}

// Camera-to-robot from 7 tip points with 0.1 mm noise, one pair mistyped by 20 mm.
TEST(MarkerPenCli, CalibratesTheCameraToTheRobot) {
  TestFolder folder;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t(300, -200, 500);
  const std::vector<Eigen::Vector3d> camera = {{-150, -100, 550},
                                               {120, -80, 600},
                                               {180, 120, 700},
                                               {-60, 140, 780},
                                               {0, 0, 650},
                                               {-190, 30, 720},
                                               {90, -140, 520},
                                               {40, 60, 600}};
  const double noise[8][3] = {{0.1, -0.05, 0.02},
                              {-0.08, 0.1, 0.0},
                              {0.03, 0.07, -0.1},
                              {-0.1, -0.02, 0.05},
                              {0.06, -0.09, 0.1},
                              {0.0, 0.1, -0.06},
                              {0.09, 0.0, 0.08},
                              {-0.04, 0.05, 0.0}};
  {
    std::ofstream pairs(folder / "pairs.csv");
    pairs << "camera_x_mm,camera_y_mm,camera_z_mm,robot_x_mm,robot_y_mm,robot_z_mm\n";
    for (size_t i = 0; i < camera.size(); ++i) {
      Eigen::Vector3d robot = r * camera[i] + t;
      if (i == 7) robot.z() += 20;
      pairs << camera[i].x() + noise[i][0] << "," << camera[i].y() + noise[i][1] << ","
            << camera[i].z() + noise[i][2] << "," << robot.x() << "," << robot.y() << ","
            << robot.z() << "\n";
    }
  }
  const RunResult run =
      RunStereotrack("markerpen calibrate-robot --pairs " + (folder / "pairs.csv") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  const Eigen::Vector3d found(j["translation_mm"][0].get<double>(),
                              j["translation_mm"][1].get<double>(),
                              j["translation_mm"][2].get<double>());
  const Eigen::Quaterniond q(j["quaternion"][0].get<double>(),
                             j["quaternion"][1].get<double>(),
                             j["quaternion"][2].get<double>(),
                             j["quaternion"][3].get<double>());
  // The workspace centre maps within 0.5 mm of where the true motion takes it.
  const Eigen::Vector3d centre(0, 0, 650);
  EXPECT_LT((q * centre + found - (r * centre + t)).norm(), 0.5);
  EXPECT_FALSE(j["pairs"][7]["inlier"].get<bool>());
  // Two pairs: refused.
  std::ofstream(folder / "two.csv")
      << "camera_x_mm,camera_y_mm,camera_z_mm,robot_x_mm,robot_y_mm,robot_z_mm\n"
         "0,0,500,1,2,3\n10,0,500,11,2,3\n";
  const RunResult two = RunStereotrack("markerpen calibrate-robot --pairs " + (folder / "two.csv"));
  EXPECT_EQ(two.exit_code, 1);
  EXPECT_NE(two.err.find("at least 3"), std::string::npos) << two.err;
}

// The hand-eye alternative from 10 stations of full poses (the pen in the gripper).
TEST(MarkerPenCli, CalibratesTheCameraToTheRobotFromFullPoses) {
  TestFolder folder;
  const Rigid3d cam_from_base(
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.1, 0.9, -0.4).normalized())),
      Eigen::Vector3d(100, -250, 1100));
  const Rigid3d gripper_from_pen(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 90));
  {
    std::ofstream csv(folder / "stations.csv");
    csv << "x_mm,y_mm,z_mm,qw,qx,qy,qz,robot_x_mm,robot_y_mm,robot_z_mm,robot_qw,robot_qx,"
           "robot_qy,robot_qz\n";
    csv.precision(12);
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector3d axis(std::cos(1.3 * i), std::sin(1.3 * i), 0.5 * (i % 3) - 0.5);
      const Rigid3d base_from_gripper(
          Eigen::Quaterniond(Eigen::AngleAxisd(0.3 + 0.08 * i, axis.normalized())),
          Eigen::Vector3d(400 + 20 * i, -100 + 25 * i, 200 + 10 * (i % 4)));
      const Rigid3d pen = cam_from_base * base_from_gripper * gripper_from_pen;
      const Rigid3d& g = base_from_gripper;
      csv << pen.translation.x() << "," << pen.translation.y() << "," << pen.translation.z() << ","
          << pen.rotation.w() << "," << pen.rotation.x() << "," << pen.rotation.y() << ","
          << pen.rotation.z() << "," << g.translation.x() << "," << g.translation.y() << ","
          << g.translation.z() << "," << g.rotation.w() << "," << g.rotation.x() << ","
          << g.rotation.y() << "," << g.rotation.z() << "\n";
    }
  }
  const RunResult run = RunStereotrack("markerpen calibrate-robot --stations " +
                                       (folder / "stations.csv") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  const Eigen::Vector3d truth = cam_from_base.Inverse().translation;
  EXPECT_NEAR(j["translation_mm"][0].get<double>(), truth.x(), 0.5);
  EXPECT_NEAR(j["translation_mm"][1].get<double>(), truth.y(), 0.5);
  EXPECT_NEAR(j["translation_mm"][2].get<double>(), truth.z(), 0.5);
  EXPECT_NEAR(j["pen_in_gripper_mm"][2].get<double>(), 90, 0.5);
}

TEST(MarkerPenCli, BadInput) {
  TestFolder folder;
  const std::string scene = folder / "pen";
  ASSERT_EQ(
      RunStereotrack("simulate markerpen --motion static --frames 1 --out " + scene).exit_code, 0);
  const std::string out = folder / "pose.csv";
  // A model with marker 1 twice.
  {
    std::ifstream in(scene + "/markerpen.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const size_t ids = yaml.find("marker_ids");
    ASSERT_NE(ids, std::string::npos);
    const size_t data = yaml.find("data: [", ids);
    const size_t first_comma = yaml.find(',', data);
    // "data: [ 1, 2, ..." -> "data: [ 1, 1, ...".
    const size_t second = yaml.find_first_not_of(' ', first_comma + 1);
    yaml.replace(second, yaml.find(',', second) - second, "1");
    std::ofstream(folder / "duplicate.yaml") << yaml;
  }
  RunResult run =
      RunStereotrack("markerpen track --input " + scene + "/cam --camera " + scene +
                     "/camera.yaml --model " + (folder / "duplicate.yaml") + " --out " + out);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("twice"), std::string::npos) << run.err;
  // Frames of another size than the camera file says.
  const std::string small = folder / "small";
  std::filesystem::create_directories(small);
  cv::imwrite(small + "/000000.png", cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128)));
  run = RunStereotrack("markerpen track --input " + small + " --camera " + scene +
                       "/camera.yaml --model " + scene + "/markerpen.yaml --out " + out);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("1920x1200"), std::string::npos) << run.err;
  // Frames without markers: rows with found = 0, a warning, exit 0.
  const std::string blank = folder / "blank";
  std::filesystem::create_directories(blank);
  cv::imwrite(blank + "/000000.png", cv::Mat(1200, 1920, CV_8UC3, cv::Scalar(200, 200, 200)));
  run = RunStereotrack("markerpen track --input " + blank + " --camera " + scene +
                       "/camera.yaml --model " + scene + "/markerpen.yaml --out " + out);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("not found"), std::string::npos) << run.err;
  const CsvTable rows = CsvTable::Read(out);
  ASSERT_EQ(rows.NumRows(), 1);
  EXPECT_EQ(rows.Number(0, "found"), 0);
  // No --model for a plain frame folder: a usage error.
  EXPECT_EQ(RunStereotrack("markerpen track --input " + blank + " --out " + out).exit_code, 2);
}

// bench markerpen --rig: beside the one-camera methods, the rig tracker on the same instants
// seen by a second camera 250 mm to the right; the two views give a better rotation.
TEST(MarkerPenCli, BenchesTwoCamerasBesideOne) {
  const RunResult run =
      RunStereotrack("bench markerpen --rig --frames 4 --repeats 1 --min-seconds 0 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["cameras"].get<int>(), 2);
  EXPECT_GT(r["rig_fps"].get<double>(), 0);
  EXPECT_GT(r["rig_ratio"].get<double>(), 0);
  EXPECT_LT(r["rig_rotation_rms_deg"].get<double>(), r["default_rotation_rms_deg"].get<double>());
  EXPECT_LT(r["rig_tip_rms_mm"].get<double>(), r["default_tip_rms_mm"].get<double>());
}

}  // namespace
}  // namespace stereotrack
