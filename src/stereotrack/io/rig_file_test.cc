#include "stereotrack/io/rig_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "stereotrack/io/ros_camera_info.h"
#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

const std::string kData = std::string(STEREOTRACK_DATA_DIR) + "/opencv_stereo_chessboard/";

StereoRig SomeRig() {
  const Camera left(640, 480, {534.0, 528.7, 328.4, 236.8, -0.26, -0.13, 0.001, 0, 0, 0, 0, -0.4});
  const Camera right(640, 480, {534.0, 528.7, 313.8, 241.9, -0.26, -0.01, 0, 0, 0, 0, 0, -0.2});
  const Rigid3d right_from_left(
      Eigen::AngleAxisd(0.012, Eigen::Vector3d(0.3, 1, -0.4).normalized()).toRotationMatrix(),
      Eigen::Vector3d(-83.6, 1.2, 0.09));
  return StereoRig(left, right, right_from_left.Inverse());
}

void ExpectSameRig(const StereoRig& a, const StereoRig& b, double tolerance) {
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(a.left().params()[i], b.left().params()[i], tolerance) << i;
    EXPECT_NEAR(a.right().params()[i], b.right().params()[i], tolerance) << i;
  }
  EXPECT_LT((a.left_from_right().translation - b.left_from_right().translation).norm(), tolerance);
  EXPECT_LT(a.left_from_right().rotation.angularDistance(b.left_from_right().rotation), 1e-9);
  EXPECT_EQ(a.image_size(), b.image_size());
}

std::string Write(const TestFolder& folder, const std::string& name, const std::string& text) {
  std::ofstream(folder / name) << text;
  return folder / name;
}

TEST(RigFile, RoundTripsWithOpenCvsKeyNames) {
  TestFolder folder;
  const StereoRig rig = SomeRig();
  WriteRig(folder / "rig.yaml", rig, 0.42);
  const CalibrationFile file = LoadCalibration(folder / "rig.yaml");
  ASSERT_TRUE(file.rig.has_value());
  ExpectSameRig(rig, *file.rig, 1e-12);
  EXPECT_DOUBLE_EQ(*file.rms_px, 0.42);
  // cv::FileStorage reads it on its own, with OpenCV's meaning of R, T (right_from_left).
  cv::FileStorage fs(folder / "rig.yaml", cv::FileStorage::READ);
  for (const char* key :
       {"M1", "D1", "M2", "D2", "R", "T", "E", "F", "R1", "R2", "P1", "P2", "Q"}) {
    EXPECT_FALSE(fs[key].empty()) << key;
  }
  cv::Mat t;
  fs["T"] >> t;
  EXPECT_NEAR(t.at<double>(0), -83.6, 1e-9);
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 640);
}

// What cv::FileStorage writes to a .json or .xml file reads as the same rig as its YAML.
TEST(RigFile, ReadsTheRigInEachOfOpenCvsFormats) {
  TestFolder folder;
  const StereoRig rig = SomeRig();
  WriteRig(folder / "rig.yaml", rig, 0.42);
  cv::FileStorage yaml(folder / "rig.yaml", cv::FileStorage::READ);
  for (const std::string name : {"rig.json", "rig.xml"}) {
    cv::FileStorage out(folder / name, cv::FileStorage::WRITE);
    out << "image_width" << static_cast<int>(yaml["image_width"]);
    out << "image_height" << static_cast<int>(yaml["image_height"]);
    out << "rms" << static_cast<double>(yaml["rms"]);
    for (const char* key : {"M1", "D1", "M2", "D2", "R", "T"}) {
      cv::Mat m;
      yaml[key] >> m;
      out << key << m;
    }
    out.release();
    const CalibrationFile file = LoadCalibration(folder / name);
    ASSERT_TRUE(file.rig.has_value()) << name;
    ExpectSameRig(rig, *file.rig, 1e-12);
    EXPECT_DOUBLE_EQ(*file.rms_px, 0.42) << name;
  }
}

TEST(RigFile, CameraFileRoundTrip) {
  TestFolder folder;
  const Camera camera = SomeRig().left();
  WriteCamera(folder / "camera.yaml", camera, 0.2);
  const Camera read = ReadCamera(folder / "camera.yaml");
  for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(read.params()[i], camera.params()[i]);
  EXPECT_THROW(ReadRig(folder / "camera.yaml"), Error);
}

TEST(RigFile, ReadsOpenCvsSampleFiles) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP() << "no data";
  // The camera file OpenCV ships for the left camera.
  const Camera left = ReadCamera(kData + "left_intrinsics.yml");
  EXPECT_NEAR(left.fx(), 535.9157, 1e-3);
  EXPECT_EQ(left.size(), cv::Size(640, 480));
  // stereo_calib.cpp's intrinsics.yml + extrinsics.yml (14 coefficients, no image size).
  const std::string intrinsics = kData + "reference/opencv460_stereo_calib_cpp_intrinsics.yml";
  EXPECT_THROW(LoadCalibration(intrinsics), Error);  // no size, no extrinsics beside it
  LoadCalibrationOptions options;
  options.extrinsics_path = kData + "reference/opencv460_stereo_calib_cpp_extrinsics.yml";
  options.image_size = cv::Size(640, 480);
  const CalibrationFile pair = LoadCalibration(intrinsics, options);
  ASSERT_TRUE(pair.rig.has_value());
  EXPECT_EQ(pair.format, CalibrationFormat::kOpenCvPair);
  EXPECT_NEAR(pair.rig->BaselineMm(), 3.3430, 1e-3);
  EXPECT_NEAR(pair.rig->left().params()[11], -0.39963518566258427, 1e-15);  // k6
}

TEST(RigFile, RosCameraInfoRoundTrip) {
  TestFolder folder;
  const StereoRig rig = SomeRig();
  WriteRosRig(folder / "left.yaml", folder / "right.yaml", rig);
  LoadCalibrationOptions options;
  options.ros_right_path = folder / "right.yaml";
  const CalibrationFile file = LoadCalibration(folder / "left.yaml", options);
  EXPECT_EQ(file.format, CalibrationFormat::kRos);
  ASSERT_TRUE(file.rig.has_value());
  ExpectSameRig(rig, *file.rig, 1e-9);
  // Alone, the left file is one camera.
  EXPECT_TRUE(LoadCalibration(folder / "left.yaml").camera.has_value());
}

TEST(RigFile, ReadsAHandWrittenRosFile) {
  TestFolder folder;
  const std::string path = Write(folder,
                                 "ros.yaml",
                                 "image_width: 1280\nimage_height: 720\ncamera_name: cam\n"
                                 "camera_matrix:\n  rows: 3\n  cols: 3\n"
                                 "  data: [700, 0, 640, 0, 701, 360, 0, 0, 1]\n"
                                 "distortion_model: plumb_bob\ndistortion_coefficients:\n"
                                 "  rows: 1\n  cols: 5\n  data: [-0.1, 0.02, 0, 0, 0]\n"
                                 "rectification_matrix:\n  rows: 3\n  cols: 3\n"
                                 "  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
                                 "projection_matrix:\n  rows: 3\n  cols: 4\n"
                                 "  data: [700, 0, 640, 0, 0, 701, 360, 0, 0, 0, 1, 0]\n");
  const Camera camera = ReadCamera(path);
  EXPECT_DOUBLE_EQ(camera.fy(), 701);
  EXPECT_DOUBLE_EQ(camera.params()[4], -0.1);
  EXPECT_EQ(camera.size(), cv::Size(1280, 720));
}

// Every malformed file is an Error whose message names the file and says what is wrong.
void ExpectErrorMentions(const std::string& path, const std::vector<std::string>& words) {
  try {
    LoadCalibration(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const Error& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find(path), std::string::npos) << text;
    for (const std::string& word : words) EXPECT_NE(text.find(word), std::string::npos) << text;
  }
}

TEST(RigFile, MalformedFilesNameTheFileAndTheKey) {
  TestFolder folder;
  WriteRig(folder / "good.yaml", SomeRig());
  std::ifstream good(folder / "good.yaml");
  const std::string text((std::istreambuf_iterator<char>(good)), std::istreambuf_iterator<char>());
  ExpectErrorMentions(Write(folder, "truncated.yaml", text.substr(0, text.size() / 3)),
                      {"truncated"});
  // A bracket left open: the line where the parser gave up, and why, not OpenCV's internals.
  ExpectErrorMentions(Write(folder, "bracket.yaml", "foo: 1\nbar: [1, 2\nbaz: 3\n"),
                      {"bracket.yaml: line 3: did not find expected ',' or ']'"});
  ExpectErrorMentions(folder / "missing.yaml", {"no such file"});
  ExpectErrorMentions(Write(folder, "empty.yaml", ""), {"empty"});
  // Found by fuzz/: a top level that is a list made cv::FileStorage assert (an exception the
  // program did not expect), not an Error naming the file.
  ExpectErrorMentions(Write(folder, "list.yaml", "%YAML:1.0\n- M1\n- D1\n"),
                      {"list.yaml", "top level is a list"});
  // OpenCV 4.6's XML parser reads through a null pointer on this (an attribute cut at '=');
  // expat refuses it first.
  ExpectErrorMentions(Write(folder, "cut.xml", "<?xml version="),
                      {"cut.xml: line 1", "not well-formed XML"});
  ExpectErrorMentions(Write(folder, "nul.yaml", std::string("%YAML:1.0\nM1: 1\0\n", 17)),
                      {"nul.yaml: byte 15 is NUL"});
  // cv::FileStorage would allocate 8 TB for it before finding one number of data.
  ExpectErrorMentions(Write(folder,
                            "huge.yaml",
                            "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
                            "camera_matrix: !!opencv-matrix\n  rows: 1000000\n  cols: 1000000\n"
                            "  dt: d\n  data: [ 1 ]\n"
                            "distortion_coefficients: [0, 0, 0, 0, 0]\n"),
                      {"'camera_matrix'", "rows/cols that do not match its data"});
  ExpectErrorMentions(Write(folder, "other.yaml", "%YAML:1.0\nfoo: 1\n"), {"M1", "camera_matrix"});
  ExpectErrorMentions(Write(folder,
                            "no_t.yaml",
                            "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
                            "M1: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nD1: [0, 0, 0, 0, 0]\n"
                            "M2: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nD2: [0, 0, 0, 0, 0]\n"
                            "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"),
                      {"'T'", "missing", "3x1"});
  ExpectErrorMentions(Write(folder,
                            "shape.yaml",
                            "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
                            "camera_matrix: [1, 0, 0, 0, 1, 0]\n"
                            "distortion_coefficients: [0, 0, 0, 0, 0]\n"),
                      {"'camera_matrix'", "3x3"});
  ExpectErrorMentions(Write(folder,
                            "nosize.yaml",
                            "%YAML:1.0\ncamera_matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
                            "distortion_coefficients: [0, 0, 0, 0, 0]\n"),
                      {"image size"});
  ExpectErrorMentions(Write(folder,
                            "dist.yaml",
                            "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
                            "camera_matrix: [500, 0, 320, 0, 500, 240, 0, 0, 1]\n"
                            "distortion_coefficients: [0, 0, 0]\n"),
                      {"distortion", "3 coefficients"});
}

TEST(RigFile, WriteNeverLeavesAHalfFile) {
  TestFolder folder;
  EXPECT_THROW(WriteRig(folder / "no/such/folder/rig.yaml", SomeRig()), Error);
  EXPECT_FALSE(std::filesystem::exists(folder / "no"));
}

}  // namespace
}  // namespace stereotrack

namespace stereotrack {
namespace {

TEST(RigFile, TimingKeysRoundTripAndAbsentKeysMeanASynchronisedRig) {
  TestFolder folder;
  StereoRig rig = SomeRig();
  WriteRig(folder / "plain.yaml", rig);
  cv::FileStorage plain(folder / "plain.yaml", cv::FileStorage::READ);
  for (const char* key :
       {"time_offset_s", "clock_drift_ppm", "readout_s", "readout_left_s", "readout_right_s"}) {
    EXPECT_TRUE(plain[key].empty()) << key << ": a synchronised rig's file is as before";
  }
  EXPECT_TRUE(ReadRig(folder / "plain.yaml").timing().Synchronised());

  RigTiming timing;
  timing.time_offset_s = -0.0125;
  timing.readout_left_s = timing.readout_right_s = 0.0113;
  rig.set_timing(timing);
  WriteRig(folder / "zed.yaml", rig);
  cv::FileStorage zed(folder / "zed.yaml", cv::FileStorage::READ);
  EXPECT_DOUBLE_EQ(static_cast<double>(zed["readout_s"]), 0.0113);  // one key for both
  const RigTiming read = ReadRig(folder / "zed.yaml").timing();
  EXPECT_DOUBLE_EQ(read.time_offset_s, -0.0125);
  EXPECT_DOUBLE_EQ(read.readout_left_s, 0.0113);
  EXPECT_DOUBLE_EQ(read.readout_right_s, 0.0113);

  timing.readout_right_s = 0.03;
  timing.clock_drift_ppm = -123.5;
  rig.set_timing(timing);
  WriteRig(folder / "webcams.yaml", rig);
  const RigTiming webcams = ReadRig(folder / "webcams.yaml").timing();
  EXPECT_DOUBLE_EQ(webcams.readout_left_s, 0.0113);
  EXPECT_DOUBLE_EQ(webcams.readout_right_s, 0.03);
  EXPECT_DOUBLE_EQ(webcams.clock_drift_ppm, -123.5);
}

TEST(RigFile, BadTimingKeysNameTheFile) {
  TestFolder folder;
  WriteRig(folder / "rig.yaml", SomeRig());
  std::string text;
  {
    std::ifstream in(folder / "rig.yaml");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  for (const std::string& keys : {std::string("readout_s: 0.01\nreadout_left_s: 0.02\n"),
                                  std::string("readout_s: -0.01\n"),
                                  std::string("time_offset_s: 2.5\n"),
                                  std::string("clock_drift_ppm: 20000\n")}) {
    const std::string path = Write(folder, "bad.yaml", text + keys);
    try {
      ReadRig(path);
      FAIL() << keys << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace stereotrack
