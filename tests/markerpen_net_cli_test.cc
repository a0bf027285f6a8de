// stereotrack markerpen net end to end: the printable net as one SVG sheet and as PDF pages of
// A4 and Letter, each read back the way a printer and a camera would see it (rasterised, the
// markers detected by OpenCV, the scale bar measured), and bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "run_binary.h"
#include "stereotrack/detect/aruco.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

// The marker ids a markerpen.yaml lists, sorted, and its dictionary and marker side.
struct ModelMarkers {
  std::vector<int> ids;
  std::string dictionary;
  double marker_length_mm = 0;
};

ModelMarkers ReadModelMarkers(const std::string& path) {
  cv::FileStorage fs(path, cv::FileStorage::READ);
  cv::Mat ids;
  fs["marker_ids"] >> ids;
  ModelMarkers model;
  model.ids.assign(ids.begin<int>(), ids.end<int>());
  std::sort(model.ids.begin(), model.ids.end());
  model.dictionary = fs["dictionary"].string();
  fs["marker_length_mm"] >> model.marker_length_mm;
  return model;
}

// The printed net: its SVG rasterised (the black polygons at 8 px per mm) shows all 31 markers
// to OpenCV's detector, each with the id the model gives it; the cube's net too.
TEST(MarkerPenNetCli, SvgShowsEveryMarkerReadably) {
  TestFolder folder;
  for (const std::string body : {"truncated-icosahedron", "cube"}) {
    const std::string svg = folder / (body + ".svg"), model = folder / (body + ".yaml");
    const RunResult run = RunStereotrack("markerpen net --polyhedron " + body + " --svg " + svg +
                                         " --model " + model);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::ifstream in(svg);
    std::stringstream text;
    text << in.rdbuf();
    const std::string xml = text.str();
    const size_t view = xml.find("viewBox=\"0 0 ");
    ASSERT_NE(view, std::string::npos);
    std::istringstream size(xml.substr(view + 13));
    double width = 0, height = 0;
    size >> width >> height;
    constexpr double kScale = 8;
    cv::Mat page(static_cast<int>(height * kScale),
                 static_cast<int>(width * kScale),
                 CV_8UC1,
                 cv::Scalar(255));
    std::istringstream lines(xml);
    std::string line;
    while (std::getline(lines, line)) {
      if (line.find("fill=\"black\"") == std::string::npos) continue;
      std::istringstream points(line.substr(line.find("points=\"") + 8));
      std::vector<cv::Point> polygon;
      double x, y;
      char comma;
      while (points >> x >> comma >> y)
        polygon.emplace_back(cvRound(x * kScale), cvRound(y * kScale));
      cv::fillConvexPoly(page, polygon, cv::Scalar(0));
    }
    cv::FileStorage fs(model, cv::FileStorage::READ);
    cv::Mat ids;
    fs["marker_ids"] >> ids;
    const MarkerDetections found = ArucoDetector(fs["dictionary"].string(), true).Detect(page);
    std::vector<int> seen(found.ids.begin(), found.ids.end()),
        expected(ids.begin<int>(), ids.end<int>());
    std::sort(seen.begin(), seen.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(seen, expected) << body;
  }
}

// `pdfinfo`'s "Page size: W x H pts" and "Pages: N".
struct PdfInfo {
  int pages = 0;
  double width_mm = 0, height_mm = 0;
};

PdfInfo ReadPdfInfo(const std::string& pdf) {
  const RunResult run = RunCommand("pdfinfo " + pdf);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  PdfInfo info;
  std::istringstream lines(run.out);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("Pages:", 0) == 0) info.pages = std::stoi(line.substr(6));
    if (line.rfind("Page size:", 0) == 0) {
      std::istringstream size(line.substr(10));
      std::string by;
      size >> info.width_mm >> by >> info.height_mm;
      info.width_mm *= 25.4 / 72;
      info.height_mm *= 25.4 / 72;
    }
  }
  return info;
}

// The longest run of dark pixels along any row of `image` (px).
int LongestDarkRun(const cv::Mat& image) {
  int longest = 0;
  for (int r = 0; r < image.rows; ++r) {
    int run = 0;
    for (int c = 0; c < image.cols; ++c) {
      run = image.at<uint8_t>(r, c) < 128 ? run + 1 : 0;
      longest = std::max(longest, run);
    }
  }
  return longest;
}

// The net on A4 and on Letter, as a printer gets it: pages of the paper's size (pdfinfo); each
// page rasterised at 300 dpi (poppler's pdftoppm) shows a scale bar 100 mm long; OpenCV's
// detector finds every one of the model's 31 markers exactly once over the pages, each at the
// size the model gives it.
TEST(MarkerPenNetCli, PrintsThePdfAtTrueSizeOnA4AndLetter) {
  TestFolder folder;
  const std::string model = folder / "markerpen.yaml";
  for (const auto& [paper, width_mm, height_mm] :
       {std::make_tuple("a4", 210.0, 297.0), std::make_tuple("letter", 215.9, 279.4)}) {
    const std::string pdf = folder / (std::string(paper) + ".pdf");
    const RunResult run =
        RunStereotrack("markerpen net --pdf " + pdf + " --paper " + paper + " --model " + model);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const PdfInfo info = ReadPdfInfo(pdf);
    EXPECT_NEAR(info.width_mm, width_mm, 0.05) << paper;
    EXPECT_NEAR(info.height_mm, height_mm, 0.05) << paper;
    ASSERT_GE(info.pages, 1);
    EXPECT_LE(info.pages, 3) << paper;
    const std::string prefix = folder / paper;
    const RunResult raster = RunCommand("pdftoppm -r 300 -gray " + pdf + " " + prefix);
    ASSERT_EQ(raster.exit_code, 0) << raster.err;
    constexpr double kPxPerMm = 300 / 25.4;
    const ModelMarkers markers = ReadModelMarkers(model);
    const ArucoDetector detector(markers.dictionary, true);
    std::vector<int> seen;
    for (const auto& entry : std::filesystem::directory_iterator(folder.path())) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(std::string(paper) + "-", 0) != 0 || entry.path().extension() != ".pgm") {
        continue;
      }
      const cv::Mat page = cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE);
      ASSERT_FALSE(page.empty()) << name;
      EXPECT_NEAR(page.cols / kPxPerMm, width_mm, 0.2) << name;
      // The caption strip: the bottom 32 mm (10 mm margin, 22 mm strip) holds the scale bar.
      const int strip = static_cast<int>(32 * kPxPerMm);
      const cv::Mat bottom = page.rowRange(page.rows - strip, page.rows);
      // 100 mm, plus the half widths of the end ticks (0.1 mm each), to a pixel (0.085 mm).
      EXPECT_NEAR(LongestDarkRun(bottom) / kPxPerMm, 100.2, 0.2) << name;
      const MarkerDetections found = detector.Detect(page);
      for (size_t m = 0; m < found.ids.size(); ++m) {
        seen.push_back(found.ids[m]);
        double side_px = 0;
        for (int k = 0; k < 4; ++k)
          side_px += cv::norm(found.corners[m][(k + 1) % 4] - found.corners[m][k]) / 4;
        EXPECT_NEAR(side_px / kPxPerMm, markers.marker_length_mm, 0.15)
            << name << " marker " << found.ids[m];
      }
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, markers.ids) << paper;
  }
}

// A PDF that cannot be written: exit 1 and a message naming it; the model written before it is
// kept. A paper that is neither: exit 2 naming the flag.
TEST(MarkerPenNetCli, SaysWhenThePdfCannotBeWritten) {
  TestFolder folder;
  const std::string model = folder / "markerpen.yaml";
  const std::string pdf = folder / "missing-folder/net.pdf";
  const RunResult run = RunStereotrack("markerpen net --model " + model + " --pdf " + pdf);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(pdf), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("cannot be written"), std::string::npos) << run.err;
  EXPECT_EQ(ReadModelMarkers(model).ids.size(), 31u);
  const RunResult paper =
      RunStereotrack("markerpen net --pdf " + (folder / "a.pdf") + " --paper a5");
  EXPECT_EQ(paper.exit_code, 2);
  EXPECT_NE(paper.err.find("--paper"), std::string::npos) << paper.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "a.pdf"));
}

}  // namespace
}  // namespace stereotrack
