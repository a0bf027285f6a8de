// Faults put into a stream: each kind does to the pair what its name says, at the planned
// position (skipped pairs counted); damaged JPEGs go through the camera frame decoder as a
// webcam's would; plans are read with errors naming the file and line. And a memory replay
// looped, its numbers and times running on.

#include "stereotrack/io/fault_injection.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "stereotrack/io/memory_stereo_source.h"
#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// `count` pairs of 64x48 noise at 30 fps (noise, so that a JPEG of it has image data to damage).
std::vector<StereoFrame> NoisePairs(int count) {
  cv::RNG random(7);
  std::vector<StereoFrame> frames(count);
  for (int k = 0; k < count; ++k) {
    frames[k].index = k;
    frames[k].time_s = k / 30.0;
    frames[k].left = cv::Mat(48, 64, CV_8UC3);
    random.fill(frames[k].left, cv::RNG::UNIFORM, 0, 256);
    frames[k].right = frames[k].left.clone();
  }
  return frames;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(DecodeCameraJpeg, ReadsAWholeFrameAndRefusesOneCutShortOrBroken) {
  std::vector<uchar> bytes;
  cv::imencode(".jpg", NoisePairs(1)[0].left, bytes);
  EXPECT_EQ(DecodeCameraJpeg(bytes, "frame 0 left").size(), cv::Size(64, 48));
  std::vector<uchar> cut(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() / 2));
  EXPECT_NE(ErrorOf([&] { DecodeCameraJpeg(cut, "frame 0 left"); })
                .find("frame 0 left: the JPEG "
                      "image is cut short"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              DecodeCameraJpeg({1, 2, 3, 4}, "f");
            }).find("not a JPEG"),
            std::string::npos);
}

TEST(InjectFaults, EachFaultHitsItsPairAndSide) {
  const std::vector<StereoFrame> clean = NoisePairs(8);
  auto source = InjectFaults(std::make_unique<MemoryStereoSource>(clean),
                             {{1, FrameFault::kCorrupt, RigSide::kLeft, 0},
                              {2, FrameFault::kTruncate, RigSide::kRight, 0},
                              {3, FrameFault::kGarble, RigSide::kLeft, 0},
                              {4, FrameFault::kWrongSize, RigSide::kRight, 0},
                              {5, FrameFault::kMissing, RigSide::kLeft, 0},
                              {7, FrameFault::kMissing, RigSide::kRight, 0}});
  StereoFrame frame;
  ASSERT_TRUE(source->Read(&frame));
  EXPECT_EQ(cv::norm(frame.left, clean[0].left), 0);
  EXPECT_NE(ErrorOf([&] { source->Read(&frame); })
                .find("frame 1 left (corrupt): the JPEG image "
                      "cannot be decoded"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { source->Read(&frame); })
                .find("frame 2 right (truncate): the JPEG "
                      "image is cut short"),
            std::string::npos);
  ASSERT_TRUE(source->Read(&frame));
  EXPECT_EQ(frame.index, 3);
  ASSERT_EQ(frame.left.size(), clean[3].left.size());
  EXPECT_GT(cv::norm(frame.left, clean[3].left), 0);  // garbled, but an image
  EXPECT_EQ(cv::norm(frame.right, clean[3].right), 0);
  ASSERT_TRUE(source->Read(&frame));
  EXPECT_EQ(frame.right.size(), cv::Size(48, 36));
  EXPECT_EQ(frame.left.size(), cv::Size(64, 48));
  ASSERT_TRUE(source->Read(&frame));
  EXPECT_TRUE(frame.left.empty());
  EXPECT_FALSE(frame.right.empty());
  // A skipped pair counts as a position: the fault at 7 hits the pair after the next.
  ASSERT_TRUE(source->Skip());
  ASSERT_TRUE(source->Read(&frame));
  EXPECT_EQ(frame.index, 7);
  EXPECT_TRUE(frame.right.empty());
  EXPECT_FALSE(source->Read(&frame));
}

TEST(ReadFaultPlan, ReadsEveryKindAndNamesTheLineOfABadRow) {
  TestFolder folder;
  const std::string good = folder / "plan.csv";
  std::ofstream(good) << "position,fault,side,seconds\n"
                         "9,stall,left,2\n3,corrupt,right,0\n4,wrong_size,left,0\n";
  const std::vector<PlannedFault> plan = ReadFaultPlan(good);
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(plan[0].position, 9);
  EXPECT_EQ(plan[0].fault, FrameFault::kStall);
  EXPECT_EQ(plan[0].seconds, 2);
  EXPECT_EQ(plan[1].side, RigSide::kRight);
  EXPECT_EQ(FaultName(plan[2].fault), "wrong_size");
  const std::string bad = folder / "bad.csv";
  std::ofstream(bad) << "position,fault,side,seconds\n1,stall,left,1\n2,melt,left,0\n";
  EXPECT_NE(ErrorOf([&] { ReadFaultPlan(bad); }).find(bad + " line 3: fault 'melt'"),
            std::string::npos);
  std::ofstream(bad) << "position,fault,side,seconds\n1,stall,up,1\n";
  EXPECT_NE(ErrorOf([&] { ReadFaultPlan(bad); }).find("line 2: side 'up'"), std::string::npos);
  std::ofstream(bad) << "position,fault,side,seconds\n-1,stall,left,1\n";
  EXPECT_NE(ErrorOf([&] { ReadFaultPlan(bad); }).find("position -1"), std::string::npos);
  std::ofstream(bad) << "position,fault\n1,stall\n";
  EXPECT_NE(ErrorOf([&] { ReadFaultPlan(bad); }).find("side"), std::string::npos);
}

TEST(MemoryStereoSource, LoopedItsNumbersAndTimesRunOn) {
  MemoryStereoSource source(NoisePairs(3), 3);
  EXPECT_EQ(source.NumFrames(), 9);
  std::vector<int> indices;
  std::vector<double> times;
  StereoFrame frame;
  while (source.Read(&frame)) {
    indices.push_back(frame.index);
    times.push_back(frame.time_s);
  }
  EXPECT_EQ(indices, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  ASSERT_EQ(times.size(), 9u);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(times[k], k / 30.0, 1e-12) << k;
}

}  // namespace
}  // namespace stereotrack
