#include "stereotrack/markerpen/markerpen_readout.h"

namespace stereotrack {

std::vector<cv::Point3f> MarkerPenCornerPositions(const MarkerPenModel& model) {
  std::vector<cv::Point3f> corners;
  for (const std::array<Eigen::Vector3d, 4>& marker : model.corners) {
    for (const Eigen::Vector3d& c : marker) corners.emplace_back(c.x(), c.y(), c.z());
  }
  return corners;
}

StampedBoardView MarkerPenView(const MarkerDetections& found,
                               const MarkerPenModel& model,
                               double stamp_s) {
  StampedBoardView view;
  view.stamp_s = stamp_s;
  for (size_t d = 0; d < found.ids.size(); ++d) {
    const std::optional<int> m = model.IndexOf(found.ids[d]);
    if (!m) continue;
    for (int c = 0; c < 4; ++c) {
      view.ids.push_back(4 * *m + c);
      view.pixels.emplace_back(found.corners[d][c].x, found.corners[d][c].y);
    }
  }
  return view;
}

}  // namespace stereotrack
