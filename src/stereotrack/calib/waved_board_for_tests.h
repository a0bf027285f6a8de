#pragma once

// For the calibration tests: a board waved in front of a camera, its corners as the detector
// would report them (projected, with noise), no rendering.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "stereotrack/calib/board.h"
#include "stereotrack/calib/board_time_tracks.h"
#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"
#include "stereotrack/util/random.h"

namespace stereotrack {

// A 9x6 chessboard of 25 mm squares waved about 400 mm in front of the world origin (sideways,
// up and down, nearer and further at up to 130 mm/s, turning by up to 20 degrees at up to 26
// degrees/s; `speed` scales it), filmed at 30 fps for `seconds` by `camera`, placed at
// `camera_from_world`, whose frames are exposed `offset_s` after their stamps and whose rows
// expose `readout_s` apart from top to bottom; corners found with `noise_px` noise.
inline std::vector<StampedBoardView> FilmWavedBoard(const Camera& camera,
                                                    const Rigid3d& camera_from_world,
                                                    double offset_s,
                                                    double readout_s,
                                                    double speed,
                                                    double seconds,
                                                    double noise_px,
                                                    uint64_t seed) {
  const std::vector<cv::Point3f> corners = ParseBoardSpec("chessboard:9x6:25").CornerPositions();
  auto world_from_board = [speed](double t) {
    const Eigen::Matrix3d rotation =
        (Eigen::AngleAxisd(speed * 0.35 * std::sin(1.3 * t), Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(speed * 0.3 * std::sin(0.9 * t + 1), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(speed * 0.2 * std::sin(1.7 * t), Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    const Eigen::Vector3d translation(-100 + speed * 60 * std::sin(2.1 * t),
                                      -60 + speed * 40 * std::sin(2.9 * t + 0.3),
                                      400 + speed * 50 * std::sin(1.1 * t));
    return Rigid3d(rotation, translation);
  };
  Random random(seed);
  std::vector<StampedBoardView> views;
  for (int frame = 0; frame < seconds * 30; ++frame) {
    StampedBoardView view;
    view.stamp_s = frame / 30.0;
    for (size_t id = 0; id < corners.size(); ++id) {
      const Eigen::Vector3d corner(corners[id].x, corners[id].y, corners[id].z);
      // The row the corner is seen in sets its time: iterate time and row together.
      double t = view.stamp_s + offset_s;
      Eigen::Vector2d pixel;
      for (int pass = 0; pass < 4; ++pass) {
        pixel = camera.Project(camera_from_world * (world_from_board(t) * corner));
        t = view.stamp_s + offset_s + pixel.y() * readout_s / camera.height();
      }
      view.ids.push_back(static_cast<int>(id));
      view.pixels.push_back(pixel +
                            noise_px * Eigen::Vector2d(random.Gaussian(), random.Gaussian()));
    }
    views.push_back(view);
  }
  return views;
}

}  // namespace stereotrack
