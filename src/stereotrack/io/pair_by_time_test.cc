#include "stereotrack/io/pair_by_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// `count` frames of a camera at `fps`, starting at `start_s`, as tiny images with the
// timestamps.csv its driver would write.
void WriteCamera(const std::string& folder, int count, double fps, double start_s) {
  std::filesystem::create_directories(folder);
  std::ofstream csv(folder + "/timestamps.csv");
  csv << "frame,time_s\n";
  for (int n = 0; n < count; ++n) {
    cv::imwrite(folder + "/" + cv::format("%06d.png", n), cv::Mat(6, 8, CV_8UC3, cv::Scalar(n)));
    csv << n << "," << cv::format("%.9f", start_s + n / fps) << "\n";
  }
}

// Two free-running webcams, 30 fps and 29 fps (the right slips a whole frame behind every
// second): every pair is of stamps less than half a period apart, numbered as its left frame,
// no right frame is used twice, and the left frames the right skipped come alone (by number,
// left frame 86 would pair with a right frame taken 111 ms later).
TEST(PairByTime, FreeRunningCamerasPairByTheirStampsNotTheirNumbers) {
  TestFolder folder;
  WriteCamera(folder / "l", 90, 30.0, 100.0);
  WriteCamera(folder / "r", 87, 29.0, 100.012);
  FrameSourceOptions options;
  options.deliver_unpaired = true;
  const std::unique_ptr<StereoSource> source =
      OpenStereoSource(folder / "l", folder / "r", options);
  StereoFrame frame;
  int pairs = 0, alone = 0;
  std::set<std::string> rights;
  int last_index = -1;
  while (source->Read(&frame)) {
    EXPECT_GT(frame.index, last_index);
    last_index = frame.index;
    EXPECT_NEAR(frame.time_s, 100.0 + frame.index / 30.0, 1e-6);
    if (frame.right.empty()) {
      ++alone;
      continue;
    }
    ++pairs;
    ASSERT_TRUE(frame.right_time_s.has_value());
    EXPECT_LT(std::abs(*frame.right_time_s - frame.time_s), 0.5 / 30.0);
    EXPECT_TRUE(rights.insert(frame.right_name).second) << frame.right_name << " twice";
    EXPECT_EQ(frame.right.at<cv::Vec3b>(0, 0)[0],
              std::lround((*frame.right_time_s - 100.012) * 29.0));
  }
  EXPECT_EQ(pairs + alone, 90);
  EXPECT_GE(alone, 2);
  EXPECT_LE(alone, 4);
  EXPECT_EQ(pairs, 90 - alone);
  EXPECT_EQ(source->unpaired().size(), static_cast<size_t>(alone + 87 - pairs));
}

// Stamps from two clocks that do not match (each camera counting from its own start) pair
// nothing: the error says so and gives the first stamps.
TEST(PairByTime, StampsOnDifferentClocksAreRefused) {
  TestFolder folder;
  WriteCamera(folder / "l", 10, 30.0, 0.0);
  WriteCamera(folder / "r", 10, 30.0, 5000.0);
  try {
    OpenStereoSource(folder / "l", folder / "r");
    FAIL() << "paired stamps 5000 s apart";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("one clock"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("5000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stereotrack
