#include "stereotrack/calib/coverage.h"

#include <algorithm>

#include "stereotrack/util/error.h"

namespace stereotrack {

double CoverageGrid::Fraction() const {
  if (counts.empty()) return 0.0;
  const auto covered = std::count_if(counts.begin(), counts.end(), [](int c) { return c > 0; });
  return static_cast<double>(covered) / static_cast<double>(counts.size());
}

CoverageGrid CornerCoverage(const std::vector<CalibrationView>& views,
                            const std::vector<ViewReport>& reports,
                            cv::Size image_size,
                            cv::Size cells) {
  CHECK(cells.width > 0 && cells.height > 0 && image_size.area() > 0);
  CHECK(reports.empty() || reports.size() == views.size());
  CoverageGrid grid;
  grid.cells = cells;
  grid.counts.assign(cells.area(), 0);
  for (size_t v = 0; v < views.size(); ++v) {
    if (!reports.empty() && reports[v].rejected) continue;
    for (const cv::Point2f& p : views[v].image_points) {
      const int cx =
          std::clamp(static_cast<int>(p.x * cells.width / image_size.width), 0, cells.width - 1);
      const int cy =
          std::clamp(static_cast<int>(p.y * cells.height / image_size.height), 0, cells.height - 1);
      ++grid.counts[cy * cells.width + cx];
    }
  }
  return grid;
}

}  // namespace stereotrack
