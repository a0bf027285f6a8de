#include "stereotrack/calib/board_render.h"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereotrack/detect/aruco.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr double kMmPerInch = 25.4;

// Black squares of a chessboard pattern: the top-left square is black (as OpenCV draws them).
void AddChessboardSquares(const BoardSpec& spec, std::vector<cv::Rect2d>* areas) {
  const cv::Size squares = spec.Squares();
  for (int y = 0; y < squares.height; ++y) {
    for (int x = 0; x < squares.width; ++x) {
      if ((x + y) % 2 == 0) {
        areas->emplace_back(x * spec.square_mm, y * spec.square_mm, spec.square_mm, spec.square_mm);
      }
    }
  }
}

void AddCharuco(const BoardSpec& spec, std::vector<cv::Rect2d>* areas) {
  const CharucoBoard board(spec.cols, spec.rows, spec.square_mm, spec.marker_mm, spec.dictionary);
  const cv::Size squares = spec.Squares();
  std::vector<bool> has_marker(squares.area(), false);
  const int n = board.detector().marker_bits() + 2;
  for (size_t m = 0; m < board.MarkerIds().size(); ++m) {
    const std::vector<cv::Point3f>& c = board.MarkerCorners()[m];
    const cv::Point2d origin(c[0].x, c[0].y);
    const cv::Point2d ex = (cv::Point2d(c[1].x, c[1].y) - origin) / n;
    const cv::Point2d ey = (cv::Point2d(c[3].x, c[3].y) - origin) / n;
    const cv::Point2d centre = origin + (ex + ey) * (n / 2.0);
    const int sx = static_cast<int>(std::floor(centre.x / spec.square_mm));
    const int sy = static_cast<int>(std::floor(centre.y / spec.square_mm));
    CHECK(sx >= 0 && sy >= 0 && sx < squares.width && sy < squares.height);
    has_marker[sy * squares.width + sx] = true;
    const cv::Mat bits = board.detector().MarkerBits(board.MarkerIds()[m]);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (bits.at<uchar>(i, j) != 0) continue;
        const cv::Point2d a = origin + ex * j + ey * i;
        const cv::Point2d b = origin + ex * (j + 1) + ey * (i + 1);
        areas->emplace_back(cv::Point2d(std::min(a.x, b.x), std::min(a.y, b.y)),
                            cv::Point2d(std::max(a.x, b.x), std::max(a.y, b.y)));
      }
    }
  }
  for (int y = 0; y < squares.height; ++y) {
    for (int x = 0; x < squares.width; ++x) {
      if (!has_marker[y * squares.width + x]) {
        areas->emplace_back(x * spec.square_mm, y * spec.square_mm, spec.square_mm, spec.square_mm);
      }
    }
  }
}

}  // namespace

void BoardRenderOptions::Check() const {
  THROW_CHECK(dpi > 0 && std::isfinite(dpi), "board: the DPI must be positive, got {}", dpi);
  THROW_CHECK(margin_mm >= 0, "board: the margin must be >= 0 mm, got {}", margin_mm);
}

std::vector<cv::Rect2d> BoardBlackAreasMm(const BoardSpec& spec) {
  std::vector<cv::Rect2d> areas;
  if (spec.type == BoardSpec::Type::kChessboard) {
    AddChessboardSquares(spec, &areas);
  } else {
    AddCharuco(spec, &areas);
  }
  return areas;
}

cv::Mat RenderBoardImage(const BoardSpec& spec, const BoardRenderOptions& options) {
  options.Check();
  const double px_per_mm = options.dpi / kMmPerInch;
  const cv::Size2d size_mm = spec.SizeMm();
  auto to_px = [&](double mm) { return static_cast<int>(std::lround(mm * px_per_mm)); };
  const cv::Size size(to_px(size_mm.width + 2 * options.margin_mm),
                      to_px(size_mm.height + 2 * options.margin_mm));
  THROW_CHECK(static_cast<double>(size.width) * size.height < 4e8,
              "board: a {}x{} pixel image is too large; lower the DPI",
              size.width,
              size.height);
  cv::Mat image(size, CV_8UC1, cv::Scalar(255));
  for (const cv::Rect2d& area : BoardBlackAreasMm(spec)) {
    const int x0 = to_px(area.x + options.margin_mm);
    const int y0 = to_px(area.y + options.margin_mm);
    const int x1 = to_px(area.x + area.width + options.margin_mm);
    const int y1 = to_px(area.y + area.height + options.margin_mm);
    image(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(0);
  }
  return image;
}

std::string RenderBoardSvg(const BoardSpec& spec, const BoardRenderOptions& options) {
  options.Check();
  const cv::Size2d size_mm = spec.SizeMm();
  const double width = size_mm.width + 2 * options.margin_mm;
  const double height = size_mm.height + 2 * options.margin_mm;
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- {} : print at 100 % (no scaling); the pattern is {:g} x {:g} mm -->\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:g}mm\" height=\"{:g}mm\" "
      "viewBox=\"0 0 {:g} {:g}\" shape-rendering=\"crispEdges\">\n"
      "<rect width=\"{:g}\" height=\"{:g}\" fill=\"#fff\"/>\n<g fill=\"#000\">\n",
      spec.ToString(),
      size_mm.width,
      size_mm.height,
      width,
      height,
      width,
      height,
      width,
      height);
  for (const cv::Rect2d& area : BoardBlackAreasMm(spec)) {
    svg += fmt::format("<rect x=\"{:.4f}\" y=\"{:.4f}\" width=\"{:.4f}\" height=\"{:.4f}\"/>\n",
                       area.x + options.margin_mm,
                       area.y + options.margin_mm,
                       area.width,
                       area.height);
  }
  svg += "</g>\n</svg>\n";
  return svg;
}

}  // namespace stereotrack
