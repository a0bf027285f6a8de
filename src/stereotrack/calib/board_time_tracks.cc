#include "stereotrack/calib/board_time_tracks.h"

#include <algorithm>

namespace stereotrack {
namespace {

// A chessboard's corners in the order that puts its first corner nearer the image's top left
// than its last: the pattern looks the same turned half round, so findChessboardCorners may
// number it from either end, and the two cameras (or two frames) must agree on one.
void OrderFromTopLeft(StampedBoardView* view) {
  const Eigen::Vector2d& first = view->pixels.front();
  const Eigen::Vector2d& last = view->pixels.back();
  if (first.sum() > last.sum()) std::reverse(view->pixels.begin(), view->pixels.end());
}

BoardDetectorOptions WithFastCheck(BoardDetectorOptions options) {
  options.fast_check = true;
  return options;
}

}  // namespace

BoardTimeTracks::BoardTimeTracks(const BoardSpec& board, BoardDetectorOptions options)
    : detector_(board, WithFastCheck(options)) {}

void BoardTimeTracks::Add(const StereoFrame& frame) {
  ++frames_;
  for (const RigSide side : {RigSide::kLeft, RigSide::kRight}) {
    const cv::Mat& image = side == RigSide::kLeft ? frame.left : frame.right;
    if (image.empty()) continue;
    const BoardObservation observation = detector_.Detect(image);
    if (!observation.found) continue;
    StampedBoardView view;
    view.name = side == RigSide::kLeft ? frame.left_name : frame.right_name;
    view.stamp_s = frame.Stamp(side);
    view.ids = observation.ids;
    for (const cv::Point2f& p : observation.pixels) view.pixels.emplace_back(p.x, p.y);
    if (detector_.spec().type == BoardSpec::Type::kChessboard) OrderFromTopLeft(&view);
    (side == RigSide::kLeft ? left_ : right_).push_back(std::move(view));
  }
}

std::vector<ImageTrack> CornerTracks(const std::vector<StampedBoardView>& views,
                                     size_t num_corners) {
  std::vector<ImageTrack> tracks(num_corners);
  for (const StampedBoardView& view : views) {
    for (size_t i = 0; i < view.ids.size(); ++i) {
      ImageTrack& track = tracks[view.ids[i]];
      track.stamp_s.push_back(view.stamp_s);
      track.pixel.push_back(view.pixels[i]);
    }
  }
  return tracks;
}

}  // namespace stereotrack
