// stereotrack simulate markerpen --hand end to end: a hand holds the shaft below the body (its
// palm over part of the body's lower side, the grip sliding and turning round the shaft), and
// the pen is tracked through it to the targets; the truth says how much of each marker
// the camera sees.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>

#include "run_binary.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

Eigen::Quaterniond Rotation(const CsvTable& table, int row) {
  return Eigen::Quaterniond(table.Number(row, "qw"),
                            table.Number(row, "qx"),
                            table.Number(row, "qy"),
                            table.Number(row, "qz"));
}

Eigen::Vector3d Tip(const CsvTable& table, int row) {
  return {
      table.Number(row, "tip_x_mm"), table.Number(row, "tip_y_mm"), table.Number(row, "tip_z_mm")};
}

// 40 frames of free motion at 0.6 m over 8 s (the grip turns once round the shaft) with
// `flags`: found in at least 98 % of the frames that show two markers whole, tip RMS <= 0.5 mm,
// rotation RMS <= 0.1 degrees, and no frame reported found more than 1 mm or 0.5 degrees off.
void TrackThePenInAHand(const std::string& flags) {
  TestFolder folder;
  const std::string scene = folder / "hand";
  const RunResult simulated = RunStereotrack(
      "simulate markerpen --hand --motion free --frames 40 --fps 5 " + flags + " --out " + scene);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const std::string out = folder / "pose.csv";
  const RunResult tracked = RunStereotrack("markerpen track --input " + scene + " --out " + out);
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const CsvTable truth = CsvTable::Read(scene + "/truth.csv");
  const CsvTable poses = CsvTable::Read(out);
  ASSERT_EQ(poses.NumRows(), truth.NumRows());
  int eligible = 0, found_eligible = 0, partly_hidden = 0, found = 0, wrong = 0;
  double tip_sum = 0, rotation_sum = 0;
  for (int f = 0; f < truth.NumRows(); ++f) {
    partly_hidden += truth.Number(f, "markers_partial") > 0;
    const bool shows_two = truth.Number(f, "markers_whole") >= 2;
    eligible += shows_two;
    if (poses.Number(f, "found") == 0) continue;
    found_eligible += shows_two;
    ++found;
    const double tip_mm = (Tip(poses, f) - Tip(truth, f)).norm();
    const double rotation_deg = Rotation(poses, f).angularDistance(Rotation(truth, f)) * 180 / M_PI;
    tip_sum += tip_mm * tip_mm;
    rotation_sum += rotation_deg * rotation_deg;
    wrong += tip_mm > 1 || rotation_deg > 0.5;
  }
  ASSERT_GT(found, 0);
  const double tip_rms = std::sqrt(tip_sum / found), rotation_rms = std::sqrt(rotation_sum / found);
  std::cout << "hand (" << flags << "): " << partly_hidden << " of " << truth.NumRows()
            << " frames with a marker partly hidden; found " << found_eligible << " of " << eligible
            << " showing two markers whole; tip RMS " << tip_rms << " mm, rotation RMS "
            << rotation_rms << " deg; " << wrong << " found frames over 1 mm or 0.5 deg\n";
  EXPECT_GT(partly_hidden, 0);  // the hand does hide something
  EXPECT_GE(found_eligible, 0.98 * eligible);
  EXPECT_LE(tip_rms, 0.5);
  EXPECT_LE(rotation_rms, 0.1);
  EXPECT_EQ(wrong, 0);
  // visibility.csv: each marker seen at least in part, with its share.
  const CsvTable visibility = CsvTable::Read(scene + "/visibility.csv");
  int partial_rows = 0;
  for (int r = 0; r < visibility.NumRows(); ++r) {
    const double share = visibility.Number(r, "visible");
    EXPECT_GT(share, 0);
    EXPECT_LE(share, 1);
    partial_rows += share < 1;
  }
  EXPECT_GT(partial_rows, 0);
}

TEST(MarkerPenHandCli, TracksThePenInAHand) { TrackThePenInAHand("--seed 3"); }

// The palm 60 mm further up over the body (seed 1): 6.9 of the 8.7 markers facing the camera
// whole and 1.15 partly hidden per frame, against 8.6 and 0.10 with the palm beside the shaft.
// Measured on seeds 1-3 at 60 mm: tip RMS 0.10-0.15 mm (0.10 for seed 1 without), worst frame
// 0.42 mm, rotation 0.026-0.034 degrees.
TEST(MarkerPenHandCli, TracksThePenWithThePalmOverTheBody) {
  TrackThePenInAHand("--seed 1 --palm-over-body-mm 60");
}

}  // namespace
}  // namespace stereotrack
