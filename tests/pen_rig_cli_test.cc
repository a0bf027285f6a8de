// A knocked rig corrected from the pen's own band edges end to end: `pen --self-calibrate` turns
// a rig knocked 0.3 degrees about x back as it runs (the pen, lost in every frame before, found
// from then on, no tip over 1 mm off) and leaves the true rig where it is; `rig refine --pen`
// undoes a turn about y, which the epipolar lines hardly show and which puts every tip
// millimetres off (the band spacing in `pen`'s summary says so).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "run_binary.h"
#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

// `stereotrack pen` of `scene` with `rig` (and `flags`): the summary, and the trace scored
// against the truth in `scored`.
nlohmann::json Pen(const std::string& scene,
                   const std::string& rig,
                   const std::string& out,
                   const std::string& flags,
                   nlohmann::json* scored) {
  const RunResult run = RunStereotrack("pen --input " + scene + " --rig " + rig + " --out " + out +
                                       " --json " + flags);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  if (run.exit_code != 0) return nlohmann::json::object();
  const RunResult eval =
      RunStereotrack("eval --truth " + scene + "/truth.csv --estimate " + out + " --json");
  EXPECT_EQ(eval.exit_code, 0) << eval.err;
  *scored = nlohmann::json::parse(eval.out);
  return nlohmann::json::parse(run.out);
}

// A pen scene rendered in `folder` (its true rig `truth`) and its rig with the right camera
// turned by `turn_deg` written to `knocked`; `out` for traces.
struct KnockedScene {
  std::string scene, knocked, out;
  StereoRig truth;

  KnockedScene(const TestFolder& folder, int seed, int frames, const Eigen::Vector3d& turn_deg)
      : scene(folder / "pen"), knocked(folder / "knocked.yaml"), out(folder / "trace.csv") {
    EXPECT_EQ(RunStereotrack("simulate pen --seed " + std::to_string(seed) + " --frames " +
                             std::to_string(frames) + " --out " + scene)
                  .exit_code,
              0);
    truth = ReadRig(scene + "/rig.yaml");
    WriteRig(knocked, TurnRightCamera(truth, turn_deg));
  }
};

TEST(PenRigCli, SelfCalibratesARigKnockedAboutX) {
  TestFolder folder;
  const KnockedScene s(folder, 5, 150, Eigen::Vector3d(0.3, 0, 0));
  const std::string &scene = s.scene, &knocked = s.knocked, &out = s.out;
  const StereoRig& truth = s.truth;
  nlohmann::json scored;
  // Without: the images disagree along the axis in every frame, and the summary says why.
  nlohmann::json summary = Pen(scene, knocked, out, "", &scored);
  EXPECT_EQ(summary["found"], 0);
  EXPECT_TRUE(summary["epipolar"].contains("warning")) << summary["epipolar"];
  // With: turned back once enough band edges determine the turn (frame 59 here), found from
  // then on.
  const std::string saved = folder / "refined.yaml";
  summary = Pen(scene, knocked, out, "--self-calibrate --save-rig " + saved, &scored);
  const double error = RightRotationDifferenceDeg(ReadRig(saved), truth);
  std::cout << "knocked 0.3 deg about x: " << summary["self_calibration"] << ", " << error
            << " deg from the truth, found in " << summary["found"] << " of 150 frames, tip RMS "
            << scored["position_mm"]["rms"] << " mm\n";
  EXPECT_GE(summary["self_calibration"]["updates"].get<int>(), 1);
  EXPECT_LT(error, 0.02);
  EXPECT_GE(summary["found"].get<int>(), 60);
  EXPECT_EQ(scored["position_over_1mm"], 0);
  EXPECT_LT(scored["position_mm"]["rms"].get<double>(), 0.3);
  // The true rig is not moved.
  summary = Pen(scene, scene + "/rig.yaml", out, "--self-calibrate --save-rig " + saved, &scored);
  EXPECT_EQ(summary["self_calibration"]["updates"], 0);
  EXPECT_EQ(summary["found"], 150);
  EXPECT_LT(RightRotationDifferenceDeg(ReadRig(saved), truth), 1e-9);
}

TEST(PenRigCli, RefinesARigTurnedAboutYFromTheBandSpacing) {
  TestFolder folder;
  const KnockedScene s(folder, 6, 90, Eigen::Vector3d(0, 0.3, 0));
  const std::string &scene = s.scene, &knocked = s.knocked, &out = s.out;
  const StereoRig& truth = s.truth;
  nlohmann::json on_truth, unrefined, refined_scored;
  const nlohmann::json true_summary = Pen(scene, scene + "/rig.yaml", out, "", &on_truth);
  const nlohmann::json knocked_summary = Pen(scene, knocked, out, "", &unrefined);
  // The epipolar lines hardly show the turn; the bands' spacing does, and says how much.
  EXPECT_FALSE(true_summary["band_spacing"].contains("warning")) << true_summary["band_spacing"];
  const std::string warning = knocked_summary["band_spacing"].value("warning", "");
  std::cout << "the knocked rig's band spacing: " << knocked_summary["band_spacing"] << "\n";
  EXPECT_NE(warning.find("closer together"), std::string::npos) << warning;
  const double said_deg =
      std::abs(knocked_summary["band_spacing"]["median_scale_error"].get<double>() /
               knocked_summary["band_spacing"]["scale_error_per_deg"].get<double>());
  EXPECT_NEAR(said_deg, 0.3, 0.06);
  const std::string refined = folder / "refined.yaml";
  const RunResult run =
      RunStereotrack("rig refine --input " + scene + " --rig " + knocked + " --pen " + scene +
                     "/pen.yaml --rotation-only --out " + refined + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  const nlohmann::json refined_summary = Pen(scene, refined, out, "", &refined_scored);
  EXPECT_FALSE(refined_summary["band_spacing"].contains("warning"))
      << refined_summary["band_spacing"];
  const double error = RightRotationDifferenceDeg(ReadRig(refined), truth);
  const double true_rms = on_truth["position_mm"]["rms"].get<double>();
  const double refined_rms = refined_scored["position_mm"]["rms"].get<double>();
  std::cout << "turned 0.3 deg about y: tip RMS " << unrefined["position_mm"]["rms"]
            << " mm unrefined, " << refined_rms << " mm refined (" << error
            << " deg from the truth), " << true_rms << " mm on the true rig; band spacing misfit "
            << r["distance_rms_before_mm"] << " -> " << r["distance_rms_after_mm"] << " mm\n";
  // Unrefined, every tip is millimetres off though the pen is found.
  EXPECT_GT(unrefined["position_mm"]["rms"].get<double>(), 2);
  EXPECT_LT(error, 0.02);
  EXPECT_LE(refined_rms, 1.1 * true_rms);
  EXPECT_GT(r["distance_rms_before_mm"].get<double>(),
            3 * r["distance_rms_after_mm"].get<double>());
}

}  // namespace
}  // namespace stereotrack
