// `stereotrack pen` end to end: a simulated pen scene, the trace and strokes it writes, the
// score `stereotrack eval` gives it, the benchmark's keys, and bad input.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "desk_pose.h"
#include "run_binary.h"
#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

class PenCommand : public testing::Test {
 protected:
  void SetUp() override {
    folder_ =
        (fs::temp_directory_path() / ("stereotrack_pen_" + std::to_string(::getpid()))).string();
    fs::remove_all(folder_);
    // 12 frames at 10 fps: 1.1 s of writing, enough of it for the writing surface.
    const RunResult r =
        RunStereotrack("simulate pen --frames 12 --fps 10 --seed 4 --out " + folder_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string folder_;
};

TEST_F(PenCommand, WritesATraceThatEvalScoresWithinTheIssueFigures) {
  const std::string trace = folder_ + "/trace.csv";
  RunResult r = RunStereotrack("pen --input " + folder_ + " --fps 10 --out " + trace + " --svg " +
                               folder_ + "/strokes.svg --inkml " + folder_ +
                               "/strokes.inkml --overlay " + folder_ + "/overlay.avi --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["frames"], 12);
  EXPECT_EQ(summary["found"], 12);
  const CsvTable table = CsvTable::Read(trace);
  EXPECT_EQ(table.NumRows(), 12);
  for (const char* column : {"frame",
                             "time_s",
                             "found",
                             "x_mm",
                             "y_mm",
                             "z_mm",
                             "altitude_deg",
                             "azimuth_deg",
                             "pen_down"}) {
    EXPECT_TRUE(table.Has(column)) << column;
  }
  EXPECT_NE(ReadAll(folder_ + "/strokes.svg").find("<polyline points=\""), std::string::npos);
  EXPECT_NE(ReadAll(folder_ + "/strokes.inkml").find("<trace contextRef=\"#ctx0\">"),
            std::string::npos);
  cv::VideoCapture video(folder_ + "/overlay.avi");
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 12);
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_WIDTH), 1280);
  r = RunStereotrack("eval --truth " + folder_ + "/truth.csv --estimate " + trace + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json score = nlohmann::json::parse(r.out);
  EXPECT_EQ(score["detected"], 12);
  EXPECT_EQ(score["false_detections"], 0);
  EXPECT_LE(score["position_mm"]["rms"].get<double>(), 0.3);
  EXPECT_LE(score["position_mm"]["p95"].get<double>(), 0.6);
  EXPECT_LE(score["angles"]["altitude_deg"]["rms"].get<double>(), 1.0);
  EXPECT_LE(score["angles"]["azimuth_deg"]["rms"].get<double>(), 1.0);
  EXPECT_GE(score["events"]["pen_down"]["f1"].get<double>(), 0.98);
}

// The tip as each image places it, against the rig's epipolar geometry: centred on the
// true rig; the right camera knocked 0.3 degrees about x (the pen is then found in no frame:
// its images disagree by millimetres) or about z, off and warned, with how far.
TEST_F(PenCommand, SaysWhenTheRigNoLongerFitsTheImages) {
  RunResult r =
      RunStereotrack("pen --input " + folder_ + " --fps 10 --out " + folder_ + "/trace.csv --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json epipolar = nlohmann::json::parse(r.out)["epipolar"];
  EXPECT_EQ(epipolar["matches"].get<int>(), 12);
  EXPECT_LT(std::abs(epipolar["median_px"].get<double>()), 0.1);  // measured -0.02
  EXPECT_LT(epipolar["rms_px"].get<double>(), 0.1);               // 0.03
  EXPECT_FALSE(epipolar.contains("warning")) << epipolar;
  // Measured: about x +4.08 px ("about 0.26 deg"), about z +1.00 px.
  for (const auto& [turn, least_px] : {std::make_pair(Eigen::Vector3d(0.3, 0, 0), 3.0),
                                       std::make_pair(Eigen::Vector3d(0, 0, 0.3), 0.6)}) {
    WriteRig(folder_ + "/knocked.yaml", TurnRightCamera(ReadRig(folder_ + "/rig.yaml"), turn));
    r = RunStereotrack("pen --input " + folder_ + " --rig " + folder_ +
                       "/knocked.yaml --fps 10 --out " + folder_ + "/knocked.csv --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json knocked = nlohmann::json::parse(r.out)["epipolar"];
    EXPECT_EQ(knocked["matches"].get<int>(), 12) << turn.transpose();
    EXPECT_GT(knocked["median_px"].get<double>(), least_px) << turn.transpose();
    EXPECT_TRUE(knocked.contains("warning")) << knocked;
    EXPECT_NE(r.err.find("off their epipolar lines"), std::string::npos) << r.err;
  }
}

TEST_F(PenCommand, AKnownSurfaceFromABoardPoseGivesTheAngles) {
  // The desk's pose from the scene, as `calibrate --poses` would give it for a board lying there.
  ASSERT_TRUE(WriteDeskPose(folder_, folder_ + "/desk.csv"));
  RunResult r = RunStereotrack("pen --input " + folder_ + " --fps 10 --surface " + folder_ +
                               "/desk.csv --out " + folder_ + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunStereotrack("eval --truth " + folder_ + "/truth.csv --estimate " + folder_ +
                     "/t.csv --json");
  const nlohmann::json score = nlohmann::json::parse(r.out);
  EXPECT_LE(score["angles"]["altitude_deg"]["rms"].get<double>(), 0.3);
  EXPECT_LE(score["angles"]["azimuth_deg"]["rms"].get<double>(), 0.5);
  EXPECT_GE(score["events"]["pen_down"]["f1"].get<double>(), 0.98);
  EXPECT_NE(RunStereotrack("pen --input " + folder_ + " --surface " + folder_ +
                           "/missing.csv --out " + folder_ + "/u.csv")
                .err.find("missing.csv"),
            std::string::npos);
}

TEST_F(PenCommand, TuneWritesColourBoxesThatFindThePen) {
  RunResult r = RunStereotrack("pen tune --input " + folder_ + " --frames 3 --out " + folder_ +
                               "/tuned.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["frames_used"], 3);
  // The simulated tape's hues: green about 60, yellow about 24 (OpenCV units).
  EXPECT_LE(summary["green_hsv"]["min"][0].get<int>(), 60);
  EXPECT_GE(summary["green_hsv"]["max"][0].get<int>(), 60);
  EXPECT_LE(summary["yellow_hsv"]["min"][0].get<int>(), 24);
  EXPECT_GE(summary["yellow_hsv"]["max"][0].get<int>(), 24);
  r = RunStereotrack("pen --input " + folder_ + " --fps 10 --pen " + folder_ +
                     "/tuned.yaml --out " + folder_ + "/tuned.csv --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["found"], 12);
  // Left and right swapped: the bands are seen but no pen geometry fits both views, so it is
  // never found; a clear error, nothing written.
  fs::create_directories(folder_ + "/swapped/left");
  fs::create_directories(folder_ + "/swapped/right");
  for (const char* side : {"left", "right"}) {
    fs::copy_file(folder_ + "/" + side + "/000000.png", folder_ + "/swapped/" + side + "/0.png");
  }
  r = RunStereotrack("pen tune --rig " + folder_ + "/rig.yaml --left " + folder_ +
                     "/swapped/right --right " + folder_ + "/swapped/left --out " + folder_ +
                     "/never.yaml");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("pen tune: the pen was found in 0 of 1 frames"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder_ + "/never.yaml"));
}

TEST_F(PenCommand, BenchPrintsTheDesignKeys) {
  const RunResult r =
      RunStereotrack("bench pen --input " + folder_ + " --frames 6 --repeats 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"pipeline",
                          "width",
                          "height",
                          "frames",
                          "threads",
                          "baseline_fps",
                          "default_fps",
                          "ratio",
                          "memory_floor_fps",
                          "tracking_fps",
                          "acquisition_fps"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["frames"], 12);  // six forwards and six back
  EXPECT_EQ(j["found_default"], 12);
  EXPECT_GT(j["ratio"].get<double>(), 1.0);
}

TEST_F(PenCommand, BadInputIsAClearMessageAndKeepsTheRowsAlreadyWritten) {
  // A rig for other cameras.
  std::ofstream(folder_ + "/small.yaml") << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
                                         << [&] {
                                              std::string rig = ReadAll(folder_ + "/rig.yaml");
                                              return rig.substr(rig.find("M1:"));
                                            }();
  RunResult r = RunStereotrack("pen --input " + folder_ + " --rig " + folder_ +
                               "/small.yaml --out " + folder_ + "/a.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("small.yaml is for 640x480 images"), std::string::npos) << r.err;
  // A colour box that is empty.
  std::ofstream(folder_ + "/bad_pen.yaml")
      << "%YAML:1.0\n---\ndiameter_mm: 10\ngreen_start_mm: 25\ngreen_end_mm: 40\n"
         "yellow_start_mm: 48\nyellow_end_mm: 63\ngreen_hsv_min: [90, 100, 50]\n"
         "green_hsv_max: [45, 255, 255]\n";
  r = RunStereotrack("pen --input " + folder_ + " --pen " + folder_ + "/bad_pen.yaml --out " +
                     folder_ + "/b.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad_pen.yaml"), std::string::npos) << r.err;
  // A corrupt frame in the middle: the rows before it stay in the CSV.
  std::ofstream(folder_ + "/left/000006.png", std::ios::trunc) << "not a png";
  r = RunStereotrack("pen --input " + folder_ + " --out " + folder_ + "/c.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("000006.png"), std::string::npos) << r.err;
  EXPECT_EQ(CsvTable::Read(folder_ + "/c.csv").NumRows(), 6);
  // A missing frame on either side: reported, a row with found = 0 at its own number and time,
  // and the run goes on with every later frame in its place.
  fs::remove(folder_ + "/left/000006.png");
  fs::remove(folder_ + "/right/000003.png");
  r = RunStereotrack("pen --input " + folder_ + " --out " + folder_ + "/d.csv");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("000003.png"), std::string::npos) << r.err;
  const CsvTable d = CsvTable::Read(folder_ + "/d.csv");
  ASSERT_EQ(d.NumRows(), 12);
  for (int row = 0; row < d.NumRows(); ++row) {
    EXPECT_EQ(d.Number(row, "frame"), row);
    EXPECT_DOUBLE_EQ(d.Number(row, "time_s"), row / 10.0);  // the scene's timestamps.csv
    EXPECT_EQ(d.Number(row, "found"), row == 3 || row == 6 ? 0 : 1) << "frame " << row;
  }
  // Usage errors exit 2.
  EXPECT_EQ(RunStereotrack("pen --out x.csv").exit_code, 2);
  EXPECT_EQ(RunStereotrack("pen --input " + folder_ + " --out x.csv --method fast").exit_code, 2);
}

TEST(PenPivot, MeasuresTheTipOffsetOfAPenFileThatIsTwoMillimetresOff) {
  const std::string folder =
      (fs::temp_directory_path() / ("stereotrack_pivot_" + std::to_string(::getpid()))).string();
  fs::remove_all(folder);
  RunResult r =
      RunStereotrack("simulate pen --pivot --frames 20 --fps 5 --seed 23 --out " + folder);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Band positions measured from a point 2 mm behind the real tip.
  std::ofstream(folder + "/off.yaml")
      << "%YAML:1.0\n---\ndiameter_mm: 10\ngreen_start_mm: 27\ngreen_end_mm: 42\n"
         "yellow_start_mm: 50\nyellow_end_mm: 65\n";
  r = RunStereotrack("pen pivot --input " + folder + " --fps 5 --pen " + folder +
                     "/off.yaml --out " + folder + "/fixed.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_NEAR(summary["tip_offset_mm"].get<double>(), -2.0, 0.1);
  EXPECT_LT(summary["rms_mm"].get<double>(), 0.2);
  r = RunStereotrack("pen --input " + folder + " --fps 5 --pen " + folder + "/fixed.yaml --out " +
                     folder + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunStereotrack("eval --truth " + folder + "/truth.csv --estimate " + folder +
                     "/t.csv --json");
  EXPECT_LE(nlohmann::json::parse(r.out)["position_mm"]["rms"].get<double>(), 0.3);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace stereotrack
