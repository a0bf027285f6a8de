// stereotrack rig refine end to end: a rendered room's rig knocked on purpose (the right camera
// turned 0.3 degrees about each axis in turn, its focal length 0.5 % off) refined from 20 of
// its frames, then the planes found with it; and footage or files it must refuse.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_binary.h"
#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

// `rig refine --json` of `scene`'s footage from `rig`; the refined rig in `out`.
nlohmann::json Refine(const std::string& scene,
                      const std::string& rig,
                      const std::string& out,
                      const std::string& flags = "") {
  const RunResult run = RunStereotrack("rig refine --input " + scene + " --rig " + rig + " --out " +
                                       out + " --json " + flags);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return run.exit_code == 0 ? nlohmann::json::parse(run.out) : nlohmann::json::object();
}

// The planes of `scene` found with `rig`, scored against its truth: normal RMS (deg).
double PlanesNormalRms(const TestFolder& folder, const std::string& scene, const std::string& rig) {
  const std::string out = folder / "planes.csv", points = folder / "points.csv";
  const RunResult run = RunStereotrack("planes --input " + scene + " --rig " + rig + " --out " +
                                       out + " --points " + points);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const RunResult scored = RunStereotrack("eval --truth " + scene + "/truth.csv --estimate " + out +
                                          " --points " + points + " --json");
  EXPECT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json e = nlohmann::json::parse(scored.out);
  EXPECT_EQ(e["matched"], e["truth_planes"]) << rig;
  return e["normal_deg"]["rms"].get<double>();
}

std::string Contents(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(RigRefineCli, TurnsAKnockedRigBackFromTwentyFramesOfTheRoom) {
  TestFolder folder;
  const std::string scene = folder / "room";
  ASSERT_EQ(RunStereotrack("simulate planes --frames 20 --out " + scene).exit_code, 0);
  const StereoRig truth = ReadRig(scene + "/rig.yaml");
  // The true rig is left where it is, and says what epipolar RMS its matches have.
  const nlohmann::json kept = Refine(scene, scene + "/rig.yaml", folder / "kept.yaml");
  const double true_rms = kept["epipolar_rms_before_px"].get<double>();
  const double moved = RightRotationDifferenceDeg(ReadRig(folder / "kept.yaml"), truth);
  EXPECT_LT(moved, 0.01);
  const double true_normal_rms = PlanesNormalRms(folder, scene, scene + "/rig.yaml");
  std::cout << "true rig: epipolar RMS " << true_rms << " px, turned by " << moved
            << " deg, planes' normal RMS " << true_normal_rms << " deg\n";
  for (int axis = 0; axis < 4; ++axis) {
    // Turned about x, y, z; then the focal length 0.5 % long.
    const StereoRig knocked = axis < 3 ? TurnRightCamera(truth, 0.3 * Eigen::Vector3d::Unit(axis))
                                       : TurnRightCamera(truth, Eigen::Vector3d::Zero(), 1.005);
    const std::string knocked_path = folder / "knocked.yaml", out = folder / "refined.yaml";
    WriteRig(knocked_path, knocked);
    const nlohmann::json r = Refine(scene, knocked_path, out, axis < 3 ? "" : "--focal");
    const StereoRig refined = ReadRig(out);
    const double error = RightRotationDifferenceDeg(refined, truth);
    const double after = r["epipolar_rms_after_px"].get<double>();
    std::cout << (axis < 3 ? std::string("turned about ") + "xyz"[axis] : "focal 0.5 % off")
              << ": epipolar RMS " << r["epipolar_rms_before_px"] << " -> " << after
              << " px, rotation off by " << error << " deg";
    EXPECT_LT(error, 0.02) << axis;
    EXPECT_LE(after, 1.1 * true_rms) << axis;
    if (axis == 3) {
      const double focal = refined.right().fx() / truth.right().fx();
      std::cout << ", focal length x " << focal;
      EXPECT_NEAR(focal, 1, 1e-3);
    }
    if (axis == 0 || axis == 3) {
      const double normal_rms = PlanesNormalRms(folder, scene, out);
      std::cout << ", planes' normal RMS " << normal_rms << " deg";
      EXPECT_LE(normal_rms, 1.1 * true_normal_rms) << axis;
    }
    std::cout << "\n";
  }
}

// planes --self-calibrate on 60 frames of a room: a rig knocked 0.3 degrees about x is turned
// back at frame 40 (the third sample, one every 20 pairs) and the planes found from there on;
// the true rig is not moved at all.
TEST(RigRefineCli, PlanesSelfCalibratesAKnockedRigWithinFortyFrames) {
  TestFolder folder;
  const std::string scene = folder / "room";
  ASSERT_EQ(RunStereotrack("simulate planes --frames 60 --seed 4 --out " + scene).exit_code, 0);
  const StereoRig truth = ReadRig(scene + "/rig.yaml");
  WriteRig(folder / "knocked.yaml", TurnRightCamera(truth, Eigen::Vector3d(0.3, 0, 0)));
  for (const std::string rig : {folder / "knocked.yaml", scene + "/rig.yaml"}) {
    const std::string saved = folder / "refined.yaml", out = folder / "planes.csv";
    const RunResult run = RunStereotrack("planes --input " + scene + " --rig " + rig + " --out " +
                                         out + " --self-calibrate --save-rig " + saved + " --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json summary = nlohmann::json::parse(run.out);
    const double error = RightRotationDifferenceDeg(ReadRig(saved), truth);
    std::cout << rig << ": " << summary["self_calibration"] << ", " << error
              << " deg from the truth, planes in " << summary["frames_with_planes"]
              << " of 60 frames\n";
    EXPECT_LT(error, 0.02);
    // Every frame from the one where it turned back (40) on has its planes.
    EXPECT_GE(summary["frames_with_planes"].get<int>(), 20);
    if (rig == scene + "/rig.yaml") {
      EXPECT_EQ(summary["self_calibration"]["updates"].get<int>(), 0);
      EXPECT_EQ(summary["frames_with_planes"].get<int>(), 60);
    } else {
      EXPECT_NE(run.err.find("frame 40: the rig refined"), std::string::npos) << run.err;
    }
  }
}

TEST(RigRefineCli, BadInput) {
  TestFolder folder;
  const std::string scene = folder / "room";
  ASSERT_EQ(RunStereotrack("simulate planes --frames 2 --out " + scene).exit_code, 0);
  // A static scene: one pair, five times.
  const std::string still = folder / "still";
  for (const std::string side : {"left", "right"}) {
    fs::create_directories(still + "/" + side);
    for (int k = 0; k < 5; ++k) {
      fs::copy_file(scene + "/" + side + "/000000.png",
                    still + "/" + side + "/00000" + std::to_string(k) + ".png");
    }
  }
  fs::copy_file(scene + "/rig.yaml", still + "/rig.yaml");
  const std::string out = folder / "refined.yaml";
  RunResult run = RunStereotrack("rig refine --input " + still + " --out " + out);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("1 distinct view"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("not written"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
  // The input rig as --out: refused, the file untouched.
  const std::string rig = scene + "/rig.yaml", before = Contents(rig);
  run = RunStereotrack("rig refine --input " + scene + " --out " + rig);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("is the input rig"), std::string::npos) << run.err;
  EXPECT_EQ(Contents(rig), before);
  // A rig file whose R is not a rotation: its first entry 2.
  std::string text = before;
  const size_t data = text.find("data: [", text.find("R: !!opencv-matrix"));
  ASSERT_NE(data, std::string::npos);
  const size_t first = data + std::string("data: [").size();
  text.replace(first, text.find(',', first) - first, " 2.");
  std::ofstream(folder / "bad.yaml") << text;
  run = RunStereotrack("rig refine --input " + scene + " --rig " + folder / "bad.yaml" + " --out " +
                       out);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("not a rotation"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace stereotrack
