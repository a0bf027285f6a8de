#include "stereotrack/calib/board.h"

#include <fmt/format.h>

#include <cmath>

#include "stereotrack/detect/aruco.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/parse.h"

namespace stereotrack {
namespace {

constexpr const char* kForms =
    "expected chessboard:COLSxROWS:SQUARE_MM (inner corners, e.g. chessboard:9x6:25) or "
    "charuco:SXxSY:SQUARE_MM:MARKER_MM:DICTIONARY (squares, e.g. "
    "charuco:5x7:40:20:DICT_6X6_250)";

}  // namespace

cv::Size BoardSpec::InnerCorners() const {
  return type == Type::kChessboard ? cv::Size(cols, rows) : cv::Size(cols - 1, rows - 1);
}

cv::Size BoardSpec::Squares() const {
  return type == Type::kChessboard ? cv::Size(cols + 1, rows + 1) : cv::Size(cols, rows);
}

cv::Size2d BoardSpec::SizeMm() const {
  return {Squares().width * square_mm, Squares().height * square_mm};
}

cv::Point2d BoardSpec::OriginInPatternMm() const {
  return type == Type::kChessboard ? cv::Point2d(square_mm, square_mm) : cv::Point2d(0, 0);
}

std::vector<cv::Point3f> BoardSpec::CornerPositions() const {
  if (type == Type::kCharuco) {
    return CharucoBoard(cols, rows, square_mm, marker_mm, dictionary).CornerPositions();
  }
  std::vector<cv::Point3f> corners;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      corners.emplace_back(
          static_cast<float>(c * square_mm), static_cast<float>(r * square_mm), 0.0f);
    }
  }
  return corners;
}

std::string BoardSpec::ToString() const {
  if (type == Type::kChessboard) return fmt::format("chessboard:{}x{}:{:g}", cols, rows, square_mm);
  return fmt::format("charuco:{}x{}:{:g}:{:g}:{}", cols, rows, square_mm, marker_mm, dictionary);
}

BoardSpec ParseBoardSpec(const std::string& text) {
  const std::vector<std::string> fields = Split(text, ':');
  BoardSpec spec;
  const std::string what = fmt::format("board '{}'", text);
  if (fields[0] == "chessboard") {
    spec.type = BoardSpec::Type::kChessboard;
    THROW_CHECK(fields.size() == 3, "{}: a chessboard has 3 fields; {}", what, kForms);
  } else if (fields[0] == "charuco") {
    spec.type = BoardSpec::Type::kCharuco;
    THROW_CHECK(fields.size() == 5, "{}: a ChArUco board has 5 fields; {}", what, kForms);
  } else {
    ThrowError("{}: unknown board type '{}'; {}", what, fields[0], kForms);
  }
  const std::pair<int, int> grid = ParseSize(fields[1], what + " grid");
  spec.cols = grid.first;
  spec.rows = grid.second;
  // Far beyond any printed board; without a bound, fuzz/ had a board of 10^12 corners allocated.
  constexpr int kMaxSide = 200;
  THROW_CHECK(spec.cols <= kMaxSide && spec.rows <= kMaxSide,
              "{}: at most {}x{} (a board is printed on paper)",
              what,
              kMaxSide,
              kMaxSide);
  spec.square_mm = ParseDouble(fields[2], what + " square size (mm)");
  THROW_CHECK(std::isfinite(spec.square_mm) && spec.square_mm > 0 && spec.square_mm <= 10000,
              "{}: the square size must be positive and at most 10 m, got {}",
              what,
              fields[2]);
  if (spec.type == BoardSpec::Type::kChessboard) {
    THROW_CHECK(spec.cols >= 2 && spec.rows >= 2,
                "{}: a chessboard needs at least 2x2 inner corners",
                what);
    return spec;
  }
  spec.marker_mm = ParseDouble(fields[3], what + " marker size (mm)");
  THROW_CHECK(spec.marker_mm > 0 && spec.marker_mm < spec.square_mm,
              "{}: the marker size must be positive and smaller than the square, got {}",
              what,
              fields[3]);
  THROW_CHECK(
      spec.cols >= 3 && spec.rows >= 3, "{}: a ChArUco board needs at least 3x3 squares", what);
  try {
    ArucoDictionaryId(fields[4]);
  } catch (const Error& e) {
    ThrowError("{}: {}", what, e.what());
  }
  spec.dictionary = fields[4];
  // Constructing the board checks that the dictionary has enough markers for it.
  CharucoBoard(spec.cols, spec.rows, spec.square_mm, spec.marker_mm, spec.dictionary);
  return spec;
}

}  // namespace stereotrack
