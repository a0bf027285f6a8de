// stereotrack demo, cut short (one goal shot, 20 pen frames): the table, the pictures and the
// index.html that shows them.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "run_binary.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

TEST(Demo, PrintsTheTableAndWritesThePicturesAndIndex) {
  TestFolder folder;
  const std::string out = folder / "demo_out";
  const RunResult r = RunStereotrack(
      "demo --only pen,ball,markerpen,planes --pen-frames 20 --shots 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("pipeline"), std::string::npos) << r.out;
  // The default ball tracker predicts the one shot to 2 cm 100 ms before it crosses.
  EXPECT_NE(r.out.find("100 ms before crossing 1 of 1 shots within 2 cm"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("markerpen                    default       20"), std::string::npos)
      << r.out;
  // Every visible plane of the room found by the default method.
  EXPECT_NE(r.out.find("default       10  40 of 40 planes"), std::string::npos) << r.out;
  for (const char* picture : {"pen_handwriting.png", "ball_shots.png", "planes_overlay.png"}) {
    const cv::Mat image = cv::imread(out + "/" + picture);
    EXPECT_FALSE(image.empty()) << picture;
    EXPECT_GE(image.cols, 1000) << picture;
  }
  std::ifstream index(out + "/index.html");
  std::stringstream html;
  html << index.rdbuf();
  EXPECT_NE(html.str().find("<img src=\"ball_shots.png\""), std::string::npos);
  EXPECT_NE(html.str().find("<img src=\"pen_handwriting.png\""), std::string::npos);
  EXPECT_NE(html.str().find("</html>"), std::string::npos);
}

}  // namespace
}  // namespace stereotrack
