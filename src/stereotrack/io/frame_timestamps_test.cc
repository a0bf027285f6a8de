#include "stereotrack/io/frame_timestamps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "stereotrack/io/frame_source.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// Frames `numbers` of one camera as tiny images filled with their number.
void WriteFrames(const std::string& folder, const std::vector<int>& numbers) {
  std::filesystem::create_directories(folder);
  for (int n : numbers) {
    cv::imwrite(folder + "/" + cv::format("%06d.png", n),
                cv::Mat(6, 8, CV_8UC3, cv::Scalar::all(n)));
  }
}

TEST(FrameTimestamps, DropsTimesThatGoBackOrRepeatAndRefusesBadRows) {
  TestFolder folder;
  WriteText(folder / "t.csv", "frame,time_s\n0,0.0\n1,0.034\n2,0.030\n3,0.034\n4,0.133\n");
  const FrameTimestamps t = ReadFrameTimestamps(folder / "t.csv");
  EXPECT_EQ(t.time_s.size(), 3u);
  EXPECT_EQ(t.time_s.at(4), 0.133);
  ASSERT_EQ(t.dropped.size(), 2u);
  EXPECT_NE(t.dropped.at(2).find("goes back"), std::string::npos);
  EXPECT_NE(t.dropped.at(3).find("repeats"), std::string::npos);
  std::string why;
  EXPECT_FALSE(t.TimeOf(7, &why).has_value());
  EXPECT_NE(why.find("no row for frame 7"), std::string::npos);

  for (const std::string& bad : {std::string("frame,t\n0,0\n"),
                                 std::string("frame,time_s\n0,0\n0,1\n"),
                                 std::string("frame,time_s\n1.5,0\n"),
                                 std::string("frame,time_s\nx,0\n"),
                                 // Found by fuzz/: cast to long long, undefined behaviour.
                                 std::string("frame,time_s\n4e58,0\n"),
                                 std::string("frame,time_s\ninf,0\n")}) {
    WriteText(folder / "bad.csv", bad);
    try {
      ReadFrameTimestamps(folder / "bad.csv");
      FAIL() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.csv"), std::string::npos) << e.what();
    }
  }
}

// A 30 fps camera whose driver stamps jitter by 1 ms and that stalls for a second after frame 39:
// the steady clock is off the truth by a third of the stamps' error or less (a line through 40
// stamps: about sqrt(2 / 40) of it), the stall stays; a run whose stamps scatter by half a period
// is left as it is.
TEST(FrameTimestamps, SteadyTimesFollowTheFrameClockThroughAStall) {
  Random random(9);
  std::map<long long, double> stamps, truth;
  for (int k = 0; k < 80; ++k) {
    truth[k] = 5.0 + k / 30.0 + (k >= 40 ? 1.0 : 0.0);
    stamps[k] = truth[k] + 0.001 * random.Gaussian();
  }
  const std::map<long long, double> steady = SteadyTimes(stamps);
  double steady_error = 0, stamp_error = 0;
  for (const auto& [k, t] : steady) {
    steady_error += (t - truth[k]) * (t - truth[k]);
    stamp_error += (stamps[k] - truth[k]) * (stamps[k] - truth[k]);
  }
  EXPECT_LT(std::sqrt(steady_error / 80), std::sqrt(stamp_error / 80) / 3);
  EXPECT_NEAR(steady.at(40) - steady.at(39), 1.0 + 1 / 30.0, 0.001);
  for (auto& [k, t] : stamps) t = truth[k] + (k % 2 ? 0.017 : -0.017);
  EXPECT_EQ(SteadyTimes(stamps), stamps);
}

TEST(FrameTimestamps, FramesAreNumberedAsTheirFilesAre) {
  EXPECT_EQ(FrameNumbers({"a/left07.jpg", "a/left09.jpg"}), (std::vector<long long>{7, 9}));
  EXPECT_EQ(FrameNumbers({"a/x.png", "a/y.png"}), (std::vector<long long>{0, 1}));
  EXPECT_EQ(FrameNumbers({"a/1.png", "b/1.png"}), (std::vector<long long>{0, 1}));  // twice
}

// One left image missing: the frames after it keep their numbers and times (they used to be
// renumbered, which moved every later tip by a frame); asked to, the source delivers the
// frame with its left side empty.
TEST(StereoSource, AFrameMissingOnOneSideKeepsEveryFrameInItsPlace) {
  TestFolder folder;
  WriteFrames(folder / "left", {0, 1, 3, 4});
  WriteFrames(folder / "right", {0, 1, 2, 3, 4});
  for (const bool deliver : {false, true}) {
    FrameSourceOptions options;
    options.fps = 20;
    options.deliver_unpaired = deliver;
    auto source = OpenStereoSource(folder / "left", folder / "right", options);
    std::vector<int> indices;
    StereoFrame frame;
    while (source->Read(&frame)) {
      indices.push_back(frame.index);
      EXPECT_DOUBLE_EQ(frame.time_s, frame.index / 20.0);
      EXPECT_EQ(frame.left.empty(), frame.index == 2);
      EXPECT_FALSE(frame.right.empty());
      if (!frame.left.empty()) {
        EXPECT_EQ(frame.left.at<cv::Vec3b>(0, 0)[0], frame.index);
      }
    }
    EXPECT_EQ(indices,
              deliver ? std::vector<int>({0, 1, 2, 3, 4}) : std::vector<int>({0, 1, 3, 4}));
    EXPECT_EQ(source->unpaired().size(), 1u);
  }
}

TEST(StereoSource, EachCameraTakesItsTimesFromItsTimestampsFile) {
  TestFolder folder;
  WriteFrames(folder / "left", {0, 1, 2, 3});
  WriteFrames(folder / "right", {0, 1, 2, 3});
  WriteText(folder / "left/timestamps.csv", "frame,time_s\n0,10.0\n1,10.033\n2,10.067\n3,10.1\n");
  // The right camera's driver repeats a time: that frame is dropped, and said so.
  WriteText(folder / "right/timestamps.csv",
            "frame,time_s\n0,10.012\n1,10.045\n2,10.045\n3,10.112\n");
  auto source = OpenStereoSource(folder / "left", folder / "right");
  StereoFrame frame;
  std::vector<int> indices;
  while (source->Read(&frame)) {
    indices.push_back(frame.index);
    ASSERT_TRUE(frame.right_time_s.has_value());
    EXPECT_NEAR(*frame.right_time_s - frame.time_s, 0.012, 1e-9) << frame.index;
  }
  EXPECT_EQ(indices, (std::vector<int>{0, 1, 3}));
  ASSERT_EQ(source->dropped().size(), 1u);
  EXPECT_NE(source->dropped()[0].find("repeats"), std::string::npos);

  // One camera's times without the other's would mix two clocks.
  std::filesystem::remove(folder / "right/timestamps.csv");
  EXPECT_THROW(OpenStereoSource(folder / "left", folder / "right"), Error);
  // A single camera's folder takes its own.
  auto mono = OpenFrameSource(folder / "left");
  Frame one;
  ASSERT_TRUE(mono->Read(&one));
  EXPECT_EQ(one.time_s, 10.0);
}

}  // namespace
}  // namespace stereotrack
