#include "stereotrack/ball/ball_time_tracks.h"

#include <array>
#include <optional>

#include "stereotrack/ball/ball_detector.h"
#include "stereotrack/imgproc/background_model.h"

namespace stereotrack {

BallTimeTracks MeasureBallTimeTracks(StereoSource& source,
                                     const StereoRig& rig,
                                     const BallTrackerOptions& options) {
  options.Check();
  BallTimeTracks tracks;
  tracks.left.assign(1, {});
  tracks.right.assign(1, {});
  std::array<BackgroundModel, 2> background{BackgroundModel(options.background),
                                            BackgroundModel(options.background)};
  std::array<std::vector<BallBlob>, 2> previous;
  StereoFrame frame;
  while (source.Read(&frame)) {
    ++tracks.frames;
    for (int side = 0; side < 2; ++side) {
      const RigSide rig_side = side == 0 ? RigSide::kLeft : RigSide::kRight;
      const cv::Mat& image = side == 0 ? frame.left : frame.right;
      if (image.empty() || image.type() != CV_8UC3 || image.size() != rig.image_size()) continue;
      if (!background[side].ready()) {
        background[side].Add(image);
        continue;
      }
      const std::vector<BallBlob> blobs = FindBalls(image,
                                                    background[side].image(),
                                                    rig.camera(rig_side),
                                                    cv::Rect(0, 0, image.cols, image.rows),
                                                    options.detector,
                                                    options.acquire_step);
      std::optional<BallBlob> moving;
      double most = options.still_px;
      for (const BallBlob& blob : blobs) {
        double nearest = 0.25 * image.cols;
        for (const BallBlob& before : previous[side]) {
          nearest = std::min(nearest, (blob.centre_px - before.centre_px).norm());
        }
        if (nearest > most && nearest < 0.25 * image.cols) most = nearest, moving = blob;
      }
      previous[side] = blobs;
      cv::Rect keep_out;
      if (moving) {
        ImageTrack& track = (side == 0 ? tracks.left : tracks.right)[0];
        track.stamp_s.push_back(frame.Stamp(rig_side));
        track.pixel.push_back(moving->centre_px);
        (side == 0 ? tracks.found_left : tracks.found_right) += 1;
        keep_out = cv::Rect(
            moving->box.x - 8, moving->box.y - 8, moving->box.width + 16, moving->box.height + 16);
      }
      background[side].Add(image, keep_out);
    }
  }
  return tracks;
}

}  // namespace stereotrack
