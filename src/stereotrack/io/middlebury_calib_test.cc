#include "stereotrack/io/middlebury_calib.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

const std::string kMiddlebury = std::string(STEREOTRACK_DATA_DIR) + "/middlebury2014_trainingQ/";

TEST(MiddleburyCalib, ReadsTheQuarterSizeFilesWithTheirStraySpaces) {
  const std::string path = kMiddlebury + "Playtable/calib.txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no data at " << path;
  const MiddleburyCalib calib = ReadMiddleburyCalib(path);
  EXPECT_DOUBLE_EQ(calib.f, 585.489);
  EXPECT_DOUBLE_EQ(calib.cx0, 285.413);
  EXPECT_DOUBLE_EQ(calib.cx1, 312.353);
  EXPECT_DOUBLE_EQ(calib.cy, 234.124);
  EXPECT_DOUBLE_EQ(calib.doffs, 26.94);
  EXPECT_DOUBLE_EQ(calib.baseline_mm, 193.006);
  EXPECT_EQ(calib.width, 680);
  EXPECT_EQ(calib.height, 463);
  EXPECT_EQ(calib.ndisp, 73);
  // The rig reproduces Middlebury's depth formula: a point at depth Z seen with disparity d
  // between the raw images has Z = B f / (d + doffs).
  const StereoRig rig = calib.Rig();
  const Eigen::Vector3d point(150, -80, 1852);
  const double xl = rig.left().Project(point).x();
  const double xr = rig.right().Project(rig.right_from_left() * point).x();
  EXPECT_NEAR(calib.DepthMm(xl - xr), point.z(), 1e-6);
}

TEST(MiddleburyCalib, MalformedFilesNameTheKey) {
  TestFolder folder;
  const std::string path = folder / "calib.txt";
  std::ofstream(path) << "cam0=[585 0 285; 0 585 234; 0 0 1]\ncam1=[585 0 312; 0 585 234]\n";
  try {
    ReadMiddleburyCalib(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'cam1'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("calib.txt"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "cam0=[585 0 285; 0 585 234; 0 0 1]\ncam1=[585 0 312; 0 585 234; 0 0 1]\n"
                         "doffs=27\nbaseline=abc\nwidth=680\nheight=463\n";
  EXPECT_THROW(ReadMiddleburyCalib(path), Error);
  EXPECT_THROW(ReadMiddleburyCalib(folder / "missing.txt"), Error);
}

}  // namespace
}  // namespace stereotrack
