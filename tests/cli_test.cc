// End-to-end: the stereotrack binary on OpenCV's real sample data and on bad input. Each bad
// input must give a clear message (naming the file or flag) and a non-zero exit code.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "run_binary.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

const std::string kData = STEREOTRACK_DATA_DIR;
const std::string kSample = kData + "/opencv_stereo_chessboard";

#define REQUIRE_SAMPLE() \
  if (!std::filesystem::exists(kSample)) GTEST_SKIP() << "no data at " << kSample

TEST(Cli, MonoCalibrationOfTheSampleMatchesOpenCvsTest) {
  REQUIRE_SAMPLE();
  TestFolder folder;
  const RunResult r = RunStereotrack("calibrate --images '" + kSample +
                                     "/left*.jpg' --board chessboard:9x6:1 "
                                     "--subpix-window 5 --json --out " +
                                     (folder / "left.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_NEAR(summary["rms_px"].get<double>(), 0.1963, 0.01);
  EXPECT_NEAR(summary["camera"]["fx"].get<double>(), 532.81, 1.0);
  EXPECT_NEAR(summary["camera"]["fy"].get<double>(), 532.93, 1.0);
  EXPECT_NEAR(summary["camera"]["cx"].get<double>(), 342.50, 1.0);
  EXPECT_NEAR(summary["camera"]["cy"].get<double>(), 233.89, 1.0);
  EXPECT_EQ(summary["camera"]["views"].size(), 13u);
  // The camera file carries OpenCV's keys and is readable by cv::FileStorage.
  cv::FileStorage fs(folder / "left.yaml", cv::FileStorage::READ);
  EXPECT_NEAR(
      static_cast<double>(fs["avg_reprojection_error"]), summary["rms_px"].get<double>(), 1e-9);
  EXPECT_FALSE(fs["camera_matrix"].empty());
  EXPECT_TRUE(std::filesystem::exists(folder / "left_coverage.png"));
  // The text says each view's error, as the README promises.
  const RunResult text =
      RunStereotrack("calibrate --images '" + kSample +
                     "/left0*.jpg' --board chessboard:9x6:25 --out " + (folder / "text.yaml"));
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("per view (px): left01.jpg 0."), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("left02.jpg 1.207 (rejected)"), std::string::npos) << text.out;
}

// More views than --max-views are thinned to that many, spread evenly, and the summary says so
// (OpenCV's solver takes time with the count cubed: all 300 frames of a video were stopped after
// 30 minutes; 60 of them calibrate in 26 s, detection included).
TEST(Cli, ManyViewsAreThinnedAndTheSummarySaysSo) {
  REQUIRE_SAMPLE();
  const std::string sample = " --left '" + kSample + "/left*.jpg' --right '" + kSample +
                             "/right*.jpg' --board chessboard:9x6:25 --json";
  RunResult r = RunStereotrack("calibrate" + sample + " --max-views 6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["views"].size(), 6u);
  EXPECT_EQ(summary["left"]["views"].size(), 6u);
  EXPECT_EQ(summary["left"]["views"][0]["name"], kSample + "/left01.jpg");
  EXPECT_EQ(summary["left"]["views"][5]["name"], kSample + "/left14.jpg");
  ASSERT_EQ(summary["warnings"].size(), 1u) << r.out;
  EXPECT_NE(summary["warnings"][0].get<std::string>().find(
                "6 of the 13 left views, 6 of the 13 right views, 6 of the 13 pairs found "
                "calibrate, spread evenly over them (--max-views"),
            std::string::npos)
      << r.out;
  // The sample's 13 are under the default, so nothing is thinned.
  r = RunStereotrack("calibrate" + sample);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["views"].size(), 13u);
  EXPECT_TRUE(summary["warnings"].empty()) << r.out;
  r = RunStereotrack("calibrate" + sample + " --max-views 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--max-views: expected 3 or more (or 0: all), got 2"), std::string::npos)
      << r.err;
}

void ExpectStereoSummary(const nlohmann::json& summary) {
  EXPECT_EQ(summary["pairs"].get<int>(), 13);
  // Per image, at OpenCV's default 11 px window: about 0.45 px RMS and 0.15 px epipolar.
  EXPECT_LT(summary["rms_px"].get<double>(), 0.6);
  EXPECT_GT(summary["rms_px"].get<double>(), 0.2);
  EXPECT_LT(summary["epipolar_px"].get<double>(), 0.3);
  EXPECT_NEAR(summary["baseline_mm"].get<double>(), 3.34 * 25, 1.5);
}

TEST(Cli, StereoCalibrationFromTheListAndFromGlobsAgree) {
  REQUIRE_SAMPLE();
  TestFolder folder;
  const RunResult list = RunStereotrack("calibrate --list " + kSample +
                                        "/stereo_calib.xml --json --out " + (folder / "rig.yaml"));
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const nlohmann::json a = nlohmann::json::parse(list.out);
  ExpectStereoSummary(a);
  const RunResult globs = RunStereotrack("calibrate --left '" + kSample + "/left*.jpg' --right '" +
                                         kSample + "/right*.jpg' --json");
  ASSERT_EQ(globs.exit_code, 0) << globs.err;
  const nlohmann::json b = nlohmann::json::parse(globs.out);
  EXPECT_NEAR(a["rms_px"].get<double>(), b["rms_px"].get<double>(), 1e-9);
  // The rig file is plain OpenCV FileStorage.
  cv::FileStorage fs(folder / "rig.yaml", cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  EXPECT_NEAR(static_cast<double>(fs["rms"]), a["rms_px"].get<double>(), 1e-9);
  cv::Mat p2;
  fs["P2"] >> p2;
  EXPECT_EQ(p2.size(), cv::Size(4, 3));
  // And `stereotrack rig` reads it back and converts it to ROS and back.
  const RunResult rig = RunStereotrack("rig " + (folder / "rig.yaml") + " --json --to ros --out " +
                                       (folder / "ros.yaml"));
  ASSERT_EQ(rig.exit_code, 0) << rig.err;
  EXPECT_NEAR(nlohmann::json::parse(rig.out)["baseline_mm"].get<double>(),
              a["baseline_mm"].get<double>(),
              1e-9);
  const RunResult ros = RunStereotrack("rig " + (folder / "ros_left.yaml") + " --right " +
                                       (folder / "ros_right.yaml") + " --json");
  ASSERT_EQ(ros.exit_code, 0) << ros.err;
  EXPECT_NEAR(nlohmann::json::parse(ros.out)["baseline_mm"].get<double>(),
              a["baseline_mm"].get<double>(),
              1e-6);
}

TEST(Cli, PairsByNumberWhenPositionsDiffer) {
  REQUIRE_SAMPLE();
  TestFolder folder;
  std::filesystem::create_directories(folder / "l");
  std::filesystem::create_directories(folder / "r");
  // Drop right03 and add a right image with no left partner: pairing by position would
  // shift every later pair.
  for (const auto& entry : std::filesystem::directory_iterator(kSample)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("left", 0) == 0) std::filesystem::copy(entry.path(), folder / ("l/" + name));
    if (name.rfind("right", 0) == 0 && name != "right03.jpg") {
      std::filesystem::copy(entry.path(), folder / ("r/" + name));
    }
  }
  std::filesystem::copy(kSample + "/right05.jpg", folder / "r/right99.jpg");
  const RunResult r = RunStereotrack("calibrate --left " + (folder / "l") + " --right " +
                                     (folder / "r") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["pairs"].get<int>(), 12);
  EXPECT_EQ(summary["unpaired"].size(), 2u);
  EXPECT_NE(r.err.find("left03.jpg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("right99.jpg"), std::string::npos) << r.err;
  EXPECT_LT(summary["epipolar_px"].get<double>(), 0.3);
}

TEST(Cli, CharucoCalibration) {
  if (!std::filesystem::exists(kData + "/opencv_aruco_charuco")) GTEST_SKIP() << "no data";
  const RunResult r = RunStereotrack("calibrate --images '" + kData +
                                     "/opencv_aruco_charuco/img_0*.jpg' "
                                     "--board charuco:5x7:40:20:DICT_6X6_250 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_NEAR(summary["camera"]["fx"].get<double>(), 452.51, 0.01 * 452.51);
  EXPECT_NEAR(summary["camera"]["fy"].get<double>(), 456.77, 0.01 * 456.77);
}

TEST(Cli, BoardWritesPngAndSvgAtTrueSize) {
  TestFolder folder;
  const RunResult r =
      RunStereotrack("board charuco:5x7:40:20:DICT_6X6_250 --dpi 127 --margin-mm 10 --out " +
                     (folder / "charuco"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat png = cv::imread(folder / "charuco.png", cv::IMREAD_UNCHANGED);
  EXPECT_EQ(png.cols, (200 + 20) * 5);  // 127 DPI = 5 px/mm
  EXPECT_EQ(png.rows, (280 + 20) * 5);
  std::ifstream svg(folder / "charuco.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("width=\"220mm\" height=\"300mm\""), std::string::npos);
}

// Bad input: a clear message that names the culprit, and a non-zero exit.
void ExpectFailure(const std::string& args, int code, const std::vector<std::string>& words) {
  const RunResult r = RunStereotrack(args);
  EXPECT_EQ(r.exit_code, code) << args << "\n" << r.err;
  for (const std::string& word : words) {
    EXPECT_NE(r.err.find(word), std::string::npos) << args << "\nstderr: " << r.err;
  }
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
}

TEST(Cli, BadInputIsAnsweredClearly) {
  TestFolder folder;
  ExpectFailure(
      "calibrate --images " + (folder / "nowhere"), 1, {"nowhere", "no such file or folder"});
  std::ofstream(folder / "notimage.jpg") << "plain text";
  ExpectFailure(
      "calibrate --images " + (folder / "notimage.jpg"), 1, {"notimage.jpg", "not an image"});
  ExpectFailure("calibrate --images x --board chessboard:9x6:-25", 2, {"--board", "positive"});
  ExpectFailure(
      "calibrate --images x --board chesboard:9x6:25", 2, {"--board", "unknown board type"});
  ExpectFailure("calibrate --images x --left y", 2, {"exactly one of"});
  ExpectFailure("calibrate --images x --subpix-window 0", 2, {"--subpix-window"});
  ExpectFailure("rig " + (folder / "missing.yaml"), 1, {"missing.yaml", "no such file"});
  ExpectFailure("rig x.yaml --to json --out y", 2, {"--to"});
  ExpectFailure("nosuchcommand", 2, {});
}

// Numbers out of range say what was expected (CLI11's own check printed the largest double,
// 300 digits), and OpenCV's log lines stay under ours: a video that is no video gives our one
// error line, OpenCV's "[ WARN:...]" lines only at -v 2.
TEST(Cli, MessagesAreOursAndSayWhatWasExpected) {
  TestFolder folder;
  RunResult r = RunStereotrack("simulate pen --frames -3 --out " + (folder / "x"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frames: expected a number >= 0, got -3"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("17976931"), std::string::npos) << r.err;
  r = RunStereotrack("ball --fps 0 --input x --out y");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected a number > 0, got 0"), std::string::npos) << r.err;
  std::ofstream(folder / "a.avi") << "not a video";
  std::ofstream(folder / "b.avi") << "not a video";
  const RunResult one = RunStereotrack("simulate pen --frames 1 --out " + (folder / "scene"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  // One frame, and a cut recording, said as such.
  EXPECT_NE(one.out.find("1 frame of the pen scene"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("pen writing (0.0 s of a "), std::string::npos) << one.out;
  const std::string pen = "pen --left " + (folder / "a.avi") + " --right " + (folder / "b.avi") +
                          " --rig " + (folder / "scene/rig.yaml") + " --out " +
                          (folder / "trace.csv");
  r = RunStereotrack(pen);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot be opened"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("[ WARN"), std::string::npos) << r.err;
  r = RunStereotrack("-v 2 " + pen);
  EXPECT_NE(r.err.find("[ "), std::string::npos) << r.err;
  // --rectified given, a number missing: the message says which.
  r = RunStereotrack("planes --left " + (folder / "a.png") + " --right " + (folder / "b.png") +
                     " --rectified --focal-px 500 --out " + (folder / "p.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--baseline-mm is missing"), std::string::npos) << r.err;
  // A pose CSV where point pairs were expected: the first missing column, and what it has.
  std::ofstream(folder / "pairs.csv") << "frame,time_s,x_mm\n0,0,1\n";
  r = RunStereotrack("markerpen calibrate-robot --pairs " + (folder / "pairs.csv"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no column 'camera_x_mm' (its columns: frame,time_s,x_mm)"),
            std::string::npos)
      << r.err;
  // A short straight stroke: no writing surface, and the pen command and eval say so.
  const std::string ruler = folder / "ruler";
  ASSERT_EQ(RunStereotrack("simulate pen --ruler --frames 10 --out " + ruler).exit_code, 0);
  r = RunStereotrack("pen --input " + ruler + " --out " + (folder / "ruler.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("no writing surface, so no pen-down: 10 tips tracked, 45 needed"),
            std::string::npos)
      << r.out;
  r = RunStereotrack("eval --truth " + ruler + "/truth.csv --estimate " + (folder / "ruler.csv"));
  EXPECT_NE(r.out.find("no estimate (the estimate has no pen-down stroke"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  // A replay that falls behind, to a server that is not there: the summary says both.
  r = RunStereotrack("pen --input " + ruler +
                     " --realtime --speed 1000 --tcp-connect 127.0.0.1:1 "
                     "--out " +
                     (folder / "rt.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("warning: 10 frames received, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("behind the schedule); where decoding the frames is what falls behind, "
                       "--preload"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("warning: --tcp-connect never reached its server"), std::string::npos)
      << r.out;
  // eval refuses what it cannot score: no measure in common, a time that is no number, a ball
  // track against a pen trace.
  const std::string truth = ruler + "/truth.csv";
  std::ofstream(folder / "nothing.csv") << "frame,time_s,found\n0,0,1\n";
  r = RunStereotrack("eval --truth " + truth + " --estimate " + (folder / "nothing.csv"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nothing to score against"), std::string::npos) << r.err;
  std::ofstream(folder / "abc.csv") << "frame,time_s,found,x_mm,y_mm,z_mm\n0,abc,1,1,2,3\n";
  r = RunStereotrack("eval --truth " + truth + " --estimate " + (folder / "abc.csv"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("row 2 column 'time_s': expected a number, got 'abc'"), std::string::npos)
      << r.err;
  const std::string ball = folder / "ball";
  ASSERT_EQ(RunStereotrack("simulate ball --frames 1 --out " + ball).exit_code, 0);
  r = RunStereotrack("eval --truth " + ball + "/truth.csv --estimate " + (folder / "ruler.csv"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is a ball track but"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is a pen trace: they cannot be scored against each other"),
            std::string::npos)
      << r.err;
}

TEST(Cli, BadImageSetsAreAnsweredClearly) {
  REQUIRE_SAMPLE();
  TestFolder folder;
  // A board that is not in the images (the sample board has 9x6 inner corners).
  ExpectFailure("calibrate --images '" + kSample + "/left0*.jpg' --board chessboard:7x5:25",
                1,
                {"no board", "chessboard:7x5:25", "shows a chessboard of 9x6 inner corners"});
  // A wrong board that a part of the real one matches in a few images: said loudly, with the
  // board the images show.
  const RunResult few =
      RunStereotrack("calibrate --images '" + kSample + "/*.jpg' --board chessboard:7x5:25 --out " +
                     (folder / "few.yaml"));
  EXPECT_EQ(few.exit_code, 0) << few.err;
  EXPECT_EQ(
      few.out.rfind("warning: the board chessboard:7x5:25 was found in only 3 of 26 images", 0), 0u)
      << few.out;
  EXPECT_NE(few.out.find("--board chessboard:9x6:25"), std::string::npos) << few.out;
  // Fewer valid views than needed.
  ExpectFailure("calibrate --images '" + kSample + "/left0[12].jpg' --board chessboard:9x6:25",
                1,
                {"2 usable view(s)", "at least 3"});
  // Left and right of different sizes.
  std::filesystem::create_directories(folder / "l");
  std::filesystem::create_directories(folder / "r");
  for (const char* n : {"01", "02", "03"}) {
    std::filesystem::copy(kSample + "/left" + n + ".jpg",
                          folder / ("l/left" + std::string(n) + ".jpg"));
    cv::Mat right = cv::imread(kSample + "/right" + n + ".jpg");
    cv::imwrite(folder / ("r/right" + std::string(n) + ".png"), right(cv::Rect(0, 0, 600, 400)));
  }
  ExpectFailure("calibrate --left " + (folder / "l") + " --right " + (folder / "r"),
                1,
                {"left01.jpg", "right01.png", "600x400"});
}

TEST(Cli, TruncatedRigFileIsAnsweredClearly) {
  REQUIRE_SAMPLE();
  TestFolder folder;
  std::ifstream in(kSample + "/left_intrinsics.yml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(folder / "cut.yml") << text.substr(0, 500);
  ExpectFailure("rig " + (folder / "cut.yml"), 1, {"cut.yml", "truncated"});
}

// OpenCV's sample intrinsics with extrinsics in board squares (T = 3.343, as its samples
// calibrate with a square of 1): the summary says the baseline is implausible in mm.
TEST(Cli, ABaselineInOtherUnitsIsSaid) {
  REQUIRE_SAMPLE();
  TestFolder folder;
  std::filesystem::copy(kSample + "/intrinsics.yml", folder / "intrinsics.yml");
  std::ofstream(folder / "extrinsics.yml")
      << "%YAML:1.0\nR: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
         "   data: [1., 0., 0., 0., 1., 0., 0., 0., 1.]\n"
         "T: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [-3.343, 0., 0.]\n";
  const RunResult r =
      RunStereotrack("rig " + (folder / "intrinsics.yml") + " --image-size 640x480");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("warning: a baseline of 3.343 mm is implausible for a stereo rig"),
            std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace stereotrack
