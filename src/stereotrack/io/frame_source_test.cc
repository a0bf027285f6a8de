#include "stereotrack/io/frame_source.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "stereotrack/io/capture_source.h"
#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

cv::Mat NumberedImage(int n, cv::Size size = {64, 48}) {
  return cv::Mat(size, CV_8UC3, cv::Scalar(n * 10, 255 - n * 10, 7));
}

std::vector<int> ReadValues(FrameSource* source, std::vector<double>* times = nullptr) {
  std::vector<int> values;
  Frame frame;
  while (source->Read(&frame)) {
    values.push_back(frame.image.at<cv::Vec3b>(0, 0)[0] / 10);
    if (times) times->push_back(frame.time_s);
  }
  return values;
}

// Frames are numbered as their names are (img10 is frame 10, so a missing file moves no other
// frame), and timed by that number over the frame rate.
TEST(FrameSource, FolderIsSortedNaturallyAndTimestampedByFps) {
  TestFolder folder;
  for (int n : {10, 2, 1})
    cv::imwrite(folder / ("img" + std::to_string(n) + ".png"), NumberedImage(n));
  std::ofstream(folder / "notes.txt") << "not an image";
  FrameSourceOptions options;
  options.fps = 10;
  auto source = OpenFrameSource(folder.path(), options);
  EXPECT_EQ(source->NumFrames(), 3);
  std::vector<double> times;
  EXPECT_EQ(ReadValues(source.get(), &times), (std::vector<int>{1, 2, 10}));
  EXPECT_EQ(times, (std::vector<double>{0.1, 0.2, 1.0}));
}

TEST(FrameSource, GlobAndSingleImage) {
  TestFolder folder;
  for (int n : {3, 1, 2})
    cv::imwrite(folder / ("left" + std::to_string(n) + ".png"), NumberedImage(n));
  cv::imwrite(folder / "right1.png", NumberedImage(9));
  auto glob = OpenFrameSource(folder / "left*.png");
  EXPECT_EQ(ReadValues(glob.get()), (std::vector<int>{1, 2, 3}));
  auto single = OpenFrameSource(folder / "right1.png");
  EXPECT_EQ(ReadValues(single.get()), (std::vector<int>{9}));
  EXPECT_THROW(OpenFrameSource(folder / "none*.png"), Error);
}

TEST(FrameSource, ImageListPathsAreRelativeToTheList) {
  TestFolder folder;
  std::filesystem::create_directories(folder / "sub");
  cv::imwrite(folder / "sub/b.png", NumberedImage(4));
  cv::imwrite(folder / "a.png", NumberedImage(5));
  std::ofstream(folder / "list.xml")
      << "<?xml version=\"1.0\"?>\n<opencv_storage>\n<imagelist>\n"
         "\"sub/b.png\"\n\"a.png\"\n</imagelist>\n</opencv_storage>\n";
  auto source = OpenFrameSource(folder / "list.xml");
  EXPECT_EQ(ReadValues(source.get()), (std::vector<int>{4, 5}));
}

TEST(FrameSource, VideoFile) {
  TestFolder folder;
  const std::string path = folder / "clip.avi";
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, {64, 48});
  ASSERT_TRUE(writer.isOpened());
  for (int n = 0; n < 5; ++n) writer.write(NumberedImage(n * 5));
  writer.release();
  auto source = OpenFrameSource(path);
  std::vector<double> times;
  const std::vector<int> values = ReadValues(source.get(), &times);
  ASSERT_EQ(values.size(), 5u);
  EXPECT_NEAR(times[4], 4.0 / 25, 1e-9);
  // MJPEG is lossy: the colour levels come back within a few steps.
  EXPECT_NEAR(values[4], 20, 1);
}

TEST(FrameSource, GstreamerTestSourceStandsInForALiveCamera) {
  auto source = OpenFrameSource(
      "gst:videotestsrc num-buffers=6 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=30/1");
  EXPECT_EQ(source->NumFrames(), std::nullopt);
  Frame frame;
  int frames = 0;
  double last_time = -1;
  while (source->Read(&frame)) {
    EXPECT_EQ(frame.image.size(), cv::Size(320, 240));
    EXPECT_EQ(frame.image.type(), CV_8UC3);
    EXPECT_GE(frame.time_s, last_time);
    last_time = frame.time_s;
    ++frames;
  }
  EXPECT_EQ(frames, 6);
}

TEST(FrameSource, BadInputNamesTheSource) {
  TestFolder folder;
  std::ofstream(folder / "fake.png") << "this is text, not a PNG";
  auto source = OpenFrameSource(folder / "fake.png");
  Frame frame;
  try {
    source->Read(&frame);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fake.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not an image"), std::string::npos) << e.what();
  }
  for (const std::string& bad : {folder / "missing_folder",
                                 folder / "x.unknown",
                                 std::string("v4l2:/dev/video99"),
                                 std::string("v4l2:/dev/video0?fps=fast"),
                                 std::string("v4l2:/dev/video0?zoom=2"),
                                 std::string("")}) {
    if (bad == folder / "x.unknown") std::ofstream(bad) << "x";
    EXPECT_THROW(OpenFrameSource(bad), Error) << bad;
  }
  std::filesystem::create_directories(folder / "empty");
  EXPECT_THROW(OpenFrameSource(folder / "empty"), Error);
}

// Found by fuzz/: a negative size or a frame rate of zero passed as a camera's request.
TEST(FrameSource, CameraOptionsArePositive) {
  const CaptureSpec spec = ParseV4l2Spec("v4l2:/dev/video0?width=1280&height=720&fps=29.97");
  EXPECT_EQ(spec.width, 1280);
  EXPECT_EQ(spec.height, 720);
  EXPECT_DOUBLE_EQ(spec.fps, 29.97);
  for (const std::string bad : {"v4l2:/dev/video0?height=-6",
                                "v4l2:/dev/video0?width=0",
                                "v4l2:/dev/video0?fps=0",
                                "v4l2:/dev/video0?fps=-30"}) {
    try {
      ParseV4l2Spec(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("expected a positive"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace stereotrack
