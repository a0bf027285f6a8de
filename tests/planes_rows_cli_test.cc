// stereotrack planes on rectified pairs whose rows do not quite agree: the vertical disparity
// it measures from its matches against what Middlebury's calib.txt says (dyavg), and a pair
// moved by one row on purpose, whose floor the correction recovers.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "middlebury_planes.h"
#include "run_binary.h"
#include "stereotrack/estimate/row_offset.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/middlebury_calib.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

// calib.txt's dyavg (the mean vertical disparity left by its rectification; the reader keeps
// only what the pipelines need).
double Dyavg(const std::string& scene) {
  std::ifstream file(kMiddlebury + scene + "/calib.txt");
  std::string line;
  while (std::getline(file, line)) {
    const size_t at = line.find("dyavg=");
    if (at != std::string::npos) return std::stod(line.substr(at + 6));
  }
  ADD_FAILURE() << scene << ": no dyavg";
  return NAN;
}

RowOffset RowsOf(const nlohmann::json& rows, int width, int height) {
  return {rows["offset_px"].get<double>(),
          rows["rotation_px"].get<double>(),
          rows["tilt_px"].get<double>(),
          rows["per_disparity"].get<double>(),
          {0.5 * width, 0.5 * height}};
}

// Each scene's rows as measured, averaged over its matches, within 0.08 px of dyavg (measured:
// Playtable 0.175 against 0.24, PlaytableP 0.013 against 0, Piano 0.075 against 0.102,
// Motorcycle 0.229 against 0.23, Shelves 0.078 against 0.112).
TEST(PlanesRowsCli, MeasuresEachMiddleburyPairsVerticalDisparityAsItsCalibrationSays) {
  if (!fs::exists(kMiddlebury)) GTEST_SKIP() << "no data at " << kMiddlebury;
  TestFolder folder;
  for (const std::string scene : {"Piano", "Playtable", "PlaytableP", "Shelves", "Motorcycle"}) {
    const std::string matches = folder / (scene + "_matches.csv");
    const RunResult run =
        RunStereotrack("planes --middlebury " + kMiddlebury + scene + " --json --out " +
                       folder / "planes.csv" + " --matches " + matches);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json summary = nlohmann::json::parse(run.out);
    ASSERT_TRUE(summary.contains("rows")) << scene;
    const MiddleburyCalib calib = ReadMiddleburyCalib(kMiddlebury + scene + "/calib.txt");
    const RowOffset rows = RowsOf(summary["rows"], calib.width, calib.height);
    const CsvTable table = CsvTable::Read(matches);
    double sum = 0;
    for (int r = 0; r < table.NumRows(); ++r) {
      const Eigen::Vector2d left(table.Number(r, "xl"), table.Number(r, "yl"));
      sum += std::abs(rows.At(left, left.x() - table.Number(r, "xr")));
    }
    const double mean = sum / table.NumRows(), dyavg = Dyavg(scene);
    std::cout << scene << ": rows off by " << mean << " px on average (calib.txt's dyavg " << dyavg
              << "), up to " << summary["rows"]["max_px"] << " px\n";
    EXPECT_NEAR(mean, dyavg, 0.08) << scene;
    // The warning where the rows disagree by 0.3 px somewhere.
    const bool warned = run.err.find("rows disagree") != std::string::npos;
    EXPECT_EQ(warned, summary["rows"]["max_px"].get<double>() > 0.3) << scene << run.err;
  }
}

// PlaytableP (perfectly rectified) with its right image moved down one whole row, no
// resampling: the rows' offset is measured at 1 px, and with the correction the floor is found
// as on the pair itself (1.0 deg, 1.3 %); without it the links across the carpet's fine weave
// fail (3.4 deg, 38 %).
TEST(PlanesRowsCli, APairMovedByOneRowKeepsItsFloorWithTheCorrection) {
  if (!fs::exists(kMiddlebury)) GTEST_SKIP() << "no data at " << kMiddlebury;
  TestFolder folder;
  const std::string pair = folder / "moved";
  fs::create_directories(pair);
  fs::copy_file(kMiddlebury + "PlaytableP/calib.txt", pair + "/calib.txt");
  fs::copy_file(kMiddlebury + "PlaytableP/im0.png", pair + "/im0.png");
  const cv::Mat right = cv::imread(kMiddlebury + "PlaytableP/im1.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(right.empty());
  cv::Mat moved = right.clone();
  right.rowRange(0, right.rows - 1).copyTo(moved.rowRange(1, right.rows));
  ASSERT_TRUE(cv::imwrite(pair + "/im1.png", moved));
  const ReferencePlane floor = MiddleburyPlane("PlaytableP", 0);
  PlaneError error[2];
  for (const bool correct : {false, true}) {
    const std::string csv = folder / "planes.csv";
    const RunResult run = RunStereotrack("planes --middlebury " + pair + " --json --out " + csv +
                                         " --correct-rows " + (correct ? "true" : "false"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json rows = nlohmann::json::parse(run.out)["rows"];
    EXPECT_NEAR(rows["offset_px"].get<double>(), 1.0, 0.1);
    EXPECT_EQ(rows["corrected"].get<bool>(), correct);
    EXPECT_NE(run.err.find("rows disagree"), std::string::npos) << run.err;
    error[correct] = Nearest(CsvTable::Read(csv), floor);
    std::cout << (correct ? "corrected" : "uncorrected") << ": floor " << error[correct].angle_deg
              << " deg, " << 100 * error[correct].offset_fraction << " %\n";
  }
  EXPECT_LE(error[true].angle_deg, 2.0);
  EXPECT_LE(error[true].offset_fraction, 0.02);
  EXPECT_GT(error[false].angle_deg + 100 * error[false].offset_fraction,
            error[true].angle_deg + 100 * error[true].offset_fraction);
}

}  // namespace
}  // namespace stereotrack
