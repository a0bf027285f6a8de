#include "stereotrack/io/stereo_source.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "stereotrack/io/live_clock.h"
#include "stereotrack/io/memory_stereo_source.h"
#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

const std::string kData = STEREOTRACK_DATA_DIR;

TEST(PairByNumber, PairsByTheNumberNotThePosition) {
  // OpenCV's sample has no pair 10; here the right side also lacks 12 and has an extra 15.
  const FilePairing pairing = PairByNumber({"l/left09.jpg", "l/left11.jpg", "l/left12.jpg"},
                                           {"r/right09.jpg", "r/right11.jpg", "r/right15.jpg"});
  ASSERT_EQ(pairing.pairs.size(), 2u);
  EXPECT_EQ(pairing.pairs[1],
            std::make_pair(std::string("l/left11.jpg"), std::string("r/right11.jpg")));
  EXPECT_EQ(pairing.unpaired, (std::vector<std::string>{"l/left12.jpg", "r/right15.jpg"}));
}

TEST(PairByNumber, FallsBackToPositionWithoutNumbers) {
  const FilePairing pairing = PairByNumber({"a.png", "b.png"}, {"c.png", "d.png"});
  EXPECT_EQ(pairing.pairs.size(), 2u);
  EXPECT_THROW(PairByNumber({"a.png"}, {"c.png", "d.png"}), Error);
}

TEST(StereoSource, OpenCvsStereoListAndGlobsGiveTheSamePairs) {
  if (!std::filesystem::exists(kData + "/opencv_stereo_chessboard")) GTEST_SKIP() << "no data";
  const std::string folder = kData + "/opencv_stereo_chessboard/";
  auto list = OpenStereoSource(folder + "stereo_calib.xml", "");
  auto globs = OpenStereoSource(folder + "left*.jpg", folder + "right*.jpg");
  EXPECT_EQ(list->NumFrames(), 13);
  EXPECT_EQ(globs->NumFrames(), 13);
  StereoFrame a;
  StereoFrame b;
  int n = 0;
  while (list->Read(&a)) {
    ASSERT_TRUE(globs->Read(&b));
    EXPECT_EQ(std::filesystem::path(a.left_name).filename(),
              std::filesystem::path(b.left_name).filename());
    EXPECT_EQ(std::filesystem::path(a.right_name).filename(),
              std::filesystem::path(b.right_name).filename());
    ++n;
  }
  EXPECT_EQ(n, 13);
  EXPECT_TRUE(globs->unpaired().empty());
  EXPECT_EQ(std::filesystem::path(a.left_name).filename(), "left14.jpg");
}

TEST(StereoSource, ReportsUnpairedFilesAndSizeMismatch) {
  TestFolder folder;
  std::filesystem::create_directories(folder / "l");
  std::filesystem::create_directories(folder / "r");
  cv::imwrite(folder / "l/left1.png", cv::Mat(48, 64, CV_8UC1, cv::Scalar(1)));
  cv::imwrite(folder / "l/left2.png", cv::Mat(48, 64, CV_8UC1, cv::Scalar(2)));
  cv::imwrite(folder / "r/right2.png", cv::Mat(60, 80, CV_8UC1, cv::Scalar(2)));
  auto source = OpenStereoSource(folder / "l", folder / "r");
  EXPECT_EQ(source->unpaired(), (std::vector<std::string>{folder / "l/left1.png"}));
  StereoFrame frame;
  EXPECT_THROW(source->Read(&frame), Error);
  EXPECT_THROW(OpenStereoSource(folder / "l", ""), Error);  // a folder alone is not stereo
}

// Each left image taken with the next pair's right image: its right image and stamp are the
// next pair's, frame numbers and left times stay, and the last left image comes alone.
TEST(StereoSource, PairWithNextRightTakesTheNextRightImageAndItsStamp) {
  std::vector<StereoFrame> frames(3);
  for (int i = 0; i < 3; ++i) {
    frames[i].index = 10 + i;
    frames[i].time_s = i / 30.0;
    frames[i].right_time_s = i / 30.0 - 0.001;
    frames[i].left = cv::Mat(2, 2, CV_8UC3, cv::Scalar::all(i));
    frames[i].right = cv::Mat(2, 2, CV_8UC3, cv::Scalar::all(100 + i));
  }
  const std::unique_ptr<StereoSource> source =
      PairWithNextRight(std::make_unique<MemoryStereoSource>(frames));
  StereoFrame frame;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(source->Read(&frame));
    EXPECT_EQ(frame.index, 10 + i);
    EXPECT_EQ(frame.time_s, i / 30.0);
    EXPECT_EQ(frame.left.at<cv::Vec3b>(0, 0)[0], i);
    if (i < 2) {
      EXPECT_EQ(frame.right.at<cv::Vec3b>(0, 0)[0], 101 + i);
      EXPECT_DOUBLE_EQ(*frame.right_time_s, (i + 1) / 30.0 - 0.001);
    } else {
      EXPECT_TRUE(frame.right.empty());
    }
  }
  EXPECT_FALSE(source->Read(&frame));
}

TEST(StereoSource, SideBySideAndTwoVideos) {
  TestFolder folder;
  cv::VideoWriter wide(
      folder / "sbs.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {128, 48});
  cv::VideoWriter left(
      folder / "left.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {64, 48});
  cv::VideoWriter right(
      folder / "right.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {64, 48});
  for (int i = 0; i < 4; ++i) {
    cv::Mat frame(48, 128, CV_8UC3, cv::Scalar(40, 40, 40));
    frame.colRange(64, 128).setTo(cv::Scalar(200, 200, 200));
    wide.write(frame);
    left.write(frame.colRange(0, 64).clone());
    if (i < 3) right.write(frame.colRange(64, 128).clone());  // one frame short
  }
  wide.release();
  left.release();
  right.release();
  auto sbs = OpenStereoSource("sbs:" + (folder / "sbs.avi"), "");
  StereoFrame frame;
  int n = 0;
  while (sbs->Read(&frame)) {
    EXPECT_EQ(frame.left.size(), cv::Size(64, 48));
    EXPECT_LT(frame.left.at<cv::Vec3b>(24, 32)[0], 100);
    EXPECT_GT(frame.right.at<cv::Vec3b>(24, 32)[0], 150);
    ++n;
  }
  EXPECT_EQ(n, 4);
  auto pair = OpenStereoSource(folder / "left.avi", folder / "right.avi");
  n = 0;
  while (pair->Read(&frame)) ++n;
  EXPECT_EQ(n, 3);
  ASSERT_EQ(pair->unpaired().size(), 1u);
  EXPECT_NE(pair->unpaired()[0].find("right ended first"), std::string::npos);
}

// Two live cameras (GStreamer's live test source): each frame carries each camera's own stamp,
// both on the process's live clock, so they compare: here taken within a frame period of each
// other, rising.
TEST(StereoSource, TwoLiveCamerasGiveEachItsOwnStampOnOneClock) {
  const std::string camera =
      "gst:videotestsrc is-live=true num-buffers=5 ! video/x-raw,width=160,height=120,"
      "framerate=30/1";
  std::unique_ptr<StereoSource> source = OpenStereoSource(camera, camera);
  StereoFrame frame;
  int frames = 0;
  double last_left = -1, last_right = -1;
  while (source->Read(&frame)) {
    ASSERT_TRUE(frame.right_time_s.has_value());
    EXPECT_GT(frame.time_s, last_left);
    EXPECT_GT(*frame.right_time_s, last_right);
    EXPECT_LT(std::abs(*frame.right_time_s - frame.time_s), 1 / 30.0);
    last_left = frame.time_s;
    last_right = *frame.right_time_s;
    ++frames;
  }
  EXPECT_EQ(frames, 5);
}

// Two free-running live cameras at 30 and 29 fps for 2 s: paired by their stamps, each right
// frame with a left one taken within about half a period of it (in step they would drift a whole
// period apart in a second), the left frames left without a partner dropped and counted. One
// left frame a second has none; over 1 s it fell in the middle or at the end as the cameras'
// phase had it (a CI run on a busy machine saw "right ended first" and no drop): over 2 s the
// first always falls in the middle.
TEST(StereoSource, TwoFreeRunningLiveCamerasPairByStamps) {
  auto camera = [](int fps, int frames) {
    return fmt::format(
        "gst:videotestsrc is-live=true num-buffers={} ! video/x-raw,width=160,height=120,"
        "framerate={}/1",
        frames,
        fps);
  };
  std::unique_ptr<StereoSource> source = OpenStereoSource(camera(30, 60), camera(29, 58));
  StereoFrame frame;
  int pairs = 0;
  double worst = 0;
  while (source->Read(&frame)) {
    ASSERT_TRUE(frame.right_time_s.has_value());
    if (pairs > 0) worst = std::max(worst, std::abs(*frame.right_time_s - frame.time_s));
    ++pairs;
  }
  EXPECT_GE(pairs, 50);
  EXPECT_LT(worst, 0.5 / 30 + 0.01);
  // Counted in one message ("N left and M right frames ... had no partner within half a frame
  // period").
  const std::vector<std::string>& unpaired = source->unpaired();
  const auto dropped = std::find_if(unpaired.begin(), unpaired.end(), [](const std::string& m) {
    return m.find("had no partner within half a frame period") != std::string::npos;
  });
  ASSERT_NE(dropped, unpaired.end()) << fmt::format("{}", fmt::join(unpaired, "; "));
  EXPECT_GE(std::stoi(*dropped), 1) << *dropped;
}

// A V4L2 driver's capture stamp (ms of the monotonic clock) goes onto the live clock; one that
// is not on that clock (in the future, or far in the past) does not.
TEST(LiveClock, TakesADriversMonotonicStampAndRefusesOthers) {
  const auto arrival = std::chrono::steady_clock::now();
  const double arrival_ms = 1e3 * std::chrono::duration<double>(arrival.time_since_epoch()).count();
  const std::optional<double> captured = LiveClockFromMonotonicMs(arrival_ms - 20, arrival);
  ASSERT_TRUE(captured.has_value());
  EXPECT_NEAR(LiveClockSeconds(arrival) - *captured, 0.020, 1e-6);
  EXPECT_FALSE(LiveClockFromMonotonicMs(0, arrival));
  EXPECT_FALSE(LiveClockFromMonotonicMs(arrival_ms + 500, arrival));
  EXPECT_FALSE(LiveClockFromMonotonicMs(arrival_ms - 5000, arrival));
}

}  // namespace
}  // namespace stereotrack
