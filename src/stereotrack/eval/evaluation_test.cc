#include "stereotrack/eval/evaluation.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iomanip>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

TEST(Summarise, RmsMedianPercentileMax) {
  const ErrorStats s = Summarise({3, 1, 2, 4});
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt((1 + 4 + 9 + 16) / 4.0));
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.p95, 3.85);
  EXPECT_DOUBLE_EQ(s.max, 4);
  EXPECT_EQ(Summarise({}).count, 0);
}

TEST(Evaluate, MatchesByFrameAndCountsDetections) {
  TestFolder folder;
  std::ofstream(folder / "truth.csv") << "frame,time_s,x_mm,y_mm,z_mm,tilt_deg,found\n"
                                         "0,0,0,0,100,10,1\n1,0.1,0,0,100,179,1\n"
                                         "2,0.2,0,0,100,0,1\n3,0.3,0,0,0,0,0\n";
  // Rows out of order; frame 2 missed; frame 3 a false detection; 7 has no truth row.
  std::ofstream(folder / "estimate.csv") << "frame,time_s,x_mm,y_mm,z_mm,tilt_deg,found\n"
                                            "1,0.1,0,4,100,-179,1\n0,0,3,0,100,12,1\n"
                                            "2,0.2,0,0,0,0,0\n3,0.3,5,5,5,0,1\n7,0.7,1,1,1,0,1\n";
  const Evaluation e =
      Evaluate(CsvTable::Read(folder / "truth.csv"), CsvTable::Read(folder / "estimate.csv"));
  EXPECT_EQ(e.truth_frames, 3);
  EXPECT_EQ(e.detected, 2);
  EXPECT_EQ(e.false_detections, 2);
  EXPECT_DOUBLE_EQ(e.DetectionRate(), 2.0 / 3.0);
  EXPECT_EQ(e.position_mm.count, 2);
  EXPECT_DOUBLE_EQ(e.position_mm.max, 4);
  EXPECT_DOUBLE_EQ(e.position_mm.rms, std::sqrt((9 + 16) / 2.0));
  // 179 vs -179 is 2 degrees apart, not 358.
  EXPECT_NEAR(e.angles_deg.at("tilt_deg").max, 2.0, 1e-9);
  EXPECT_EQ(e.matches.size(), 2u);
  EXPECT_EQ(e.position_over_1mm, 2);  // 3 and 4 mm off
  EXPECT_TRUE(e.visibility.empty());  // the truth has no edges_visible columns
}

TEST(Evaluate, DetectionByHowManyBandEdgesEachCameraSaw) {
  TestFolder folder;
  // Frames 0-1 all four edges in both views, 2 three and two, 3 three and one, 4 out of view.
  std::ofstream(folder / "truth.csv")
      << "frame,found,x_mm,y_mm,z_mm,edges_visible_left,edges_visible_right\n"
         "0,1,0,0,100,4,4\n1,1,0,0,100,4,4\n2,1,0,0,100,3,2\n3,1,0,0,100,3,1\n"
         "4,0,0,0,100,0,0\n";
  std::ofstream(folder / "estimate.csv") << "frame,found,x_mm,y_mm,z_mm\n"
                                            "0,1,0,0,100.5\n1,0,,,\n2,1,0,0,101.5\n3,0,,,\n";
  const Evaluation e =
      Evaluate(CsvTable::Read(folder / "truth.csv"), CsvTable::Read(folder / "estimate.csv"));
  ASSERT_EQ(e.visibility.size(), 3u);
  EXPECT_EQ(e.visibility[0].name, "4 in each view");
  EXPECT_EQ(e.visibility[0].frames, 2);
  EXPECT_EQ(e.visibility[0].detected, 1);
  EXPECT_EQ(e.visibility[1].frames, 3);  // at least two in each: frames 0, 1, 2
  EXPECT_EQ(e.visibility[1].detected, 2);
  EXPECT_EQ(e.visibility[2].frames, 1);  // frame 3; frame 4 is out of view
  EXPECT_EQ(e.visibility[2].detected, 0);
  EXPECT_EQ(e.position_over_1mm, 1);  // frame 2, 1.5 mm off
}

TEST(Evaluate, PenDownPrecisionRecallAndEmptyAngleCells) {
  TestFolder folder;
  std::ofstream(folder / "truth.csv") << "frame,found,pen_down,altitude_deg\n"
                                         "0,1,1,50\n1,1,1,50\n2,1,0,50\n3,1,1,50\n4,0,0,0\n";
  // Frame 1 missed (says up), frame 2 a false pen-down, frame 3 not in the estimate at all;
  // frame 0's altitude is unknown (empty) and left out.
  std::ofstream(folder / "estimate.csv") << "frame,found,pen_down,altitude_deg\n"
                                            "0,1,1,\n1,1,0,52\n2,1,1,51\n4,0,0,\n";
  const Evaluation e =
      Evaluate(CsvTable::Read(folder / "truth.csv"), CsvTable::Read(folder / "estimate.csv"));
  const BinaryStats& down = e.events.at("pen_down");
  EXPECT_EQ(down.true_positives, 1);
  EXPECT_EQ(down.false_positives, 1);
  EXPECT_EQ(down.false_negatives, 2);
  EXPECT_EQ(down.true_negatives, 0);
  EXPECT_DOUBLE_EQ(down.Precision(), 0.5);
  EXPECT_DOUBLE_EQ(down.Recall(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(down.F1(), 0.4);
  EXPECT_EQ(e.angles_deg.at("altitude_deg").count, 2);
  EXPECT_DOUBLE_EQ(e.angles_deg.at("altitude_deg").max, 2.0);
}

TEST(Evaluate, AxisAngleEverywhereAzimuthOnlyAwayFromUpright) {
  TestFolder folder;
  std::ofstream(folder / "truth.csv") << "frame,altitude_deg,azimuth_deg\n0,50,10\n1,89,0\n";
  std::ofstream(folder / "estimate.csv") << "frame,altitude_deg,azimuth_deg\n0,52,10\n1,89,90\n";
  const Evaluation e =
      Evaluate(CsvTable::Read(folder / "truth.csv"), CsvTable::Read(folder / "estimate.csv"));
  EXPECT_EQ(e.azimuth_frames_upright, 1);
  EXPECT_EQ(e.angles_deg.at("azimuth_deg").count, 1);
  EXPECT_EQ(e.angles_deg.at("altitude_deg").count, 2);
  ASSERT_EQ(e.axis_deg.count, 2);
  EXPECT_NEAR(
      e.axis_deg.median,
      0.5 * (2.0 + std::acos(std::sin(89 * M_PI / 180) * std::sin(89 * M_PI / 180)) * 180 / M_PI),
      1e-9);
}

TEST(Evaluate, StrokeLengthsAlongTheirLine) {
  TestFolder folder;
  // A 30 mm stroke (frames 0-3), a lift, and a 10 mm stroke (frames 5-6).
  std::ofstream(folder / "truth.csv") << "frame,found,x_mm,y_mm,z_mm,pen_down\n"
                                         "0,1,0,0,300,1\n1,1,10,0,300,1\n2,1,20,0,300,1\n"
                                         "3,1,30,0,300,1\n4,1,30,5,300,0\n5,1,0,10,300,1\n"
                                         "6,1,0,20,300,1\n";
  // The estimate misses frame 3 (pen up) and jitters across the line.
  std::ofstream(folder / "estimate.csv") << "frame,found,x_mm,y_mm,z_mm,pen_down\n"
                                            "0,1,0,0.1,300,1\n1,1,10,-0.1,300,1\n"
                                            "2,1,20,0,300,1\n3,1,30,0,300,0\n"
                                            "4,1,30,5,300,0\n5,1,0,10,300,0\n6,1,0,20,300,0\n";
  const Evaluation e =
      Evaluate(CsvTable::Read(folder / "truth.csv"), CsvTable::Read(folder / "estimate.csv"));
  ASSERT_EQ(e.strokes.size(), 2u);
  EXPECT_EQ(e.strokes[0].first_frame, 0);
  EXPECT_EQ(e.strokes[0].last_frame, 3);
  EXPECT_NEAR(e.strokes[0].truth_mm, 30.0, 1e-9);
  EXPECT_NEAR(e.strokes[0].estimate_mm, 20.0, 0.01);
  EXPECT_NEAR(e.strokes[1].truth_mm, 10.0, 1e-9);
  EXPECT_TRUE(std::isnan(e.strokes[1].estimate_mm));
}

TEST(Evaluate, QuaternionsGiveTheRotationAngle) {
  TestFolder folder;
  std::ofstream(folder / "t.csv") << "frame,qw,qx,qy,qz\n0,1,0,0,0\n";
  const double half = 5.0 * M_PI / 180.0;  // a 10 degree turn about z
  std::ofstream(folder / "e.csv") << std::setprecision(17) << "frame,qw,qx,qy,qz\n0,"
                                  << std::cos(half) << ",0,0," << std::sin(half) << "\n";
  const Evaluation e = Evaluate(CsvTable::Read(folder / "t.csv"), CsvTable::Read(folder / "e.csv"));
  EXPECT_NEAR(e.rotation_deg.max, 10.0, 1e-6);
  std::ofstream(folder / "noframe.csv") << "x_mm\n1\n";
  EXPECT_THROW(Evaluate(CsvTable::Read(folder / "noframe.csv"), CsvTable::Read(folder / "e.csv")),
               Error);
}

}  // namespace
}  // namespace stereotrack
