#include "stereotrack/sim/calibration_scene.h"

#include <algorithm>
#include <cmath>

#include "stereotrack/sim/clutter.h"
#include "stereotrack/sim/textures.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr int kMaxTries = 500;

bool InsideImage(const Camera& camera, const Eigen::Vector3d& point_in_cam, double margin) {
  if (point_in_cam.z() <= 1.0) return false;
  const Eigen::Vector2d pixel = camera.Project(point_in_cam);
  return pixel.x() >= margin && pixel.y() >= margin && pixel.x() <= camera.width() - 1 - margin &&
         pixel.y() <= camera.height() - 1 - margin;
}

}  // namespace

void CalibrationSceneOptions::Check() const {
  THROW_CHECK(frames >= 1, "calibration scene: frames must be >= 1, got {}", frames);
  THROW_CHECK(min_distance_mm > 0 && max_distance_mm >= min_distance_mm,
              "calibration scene: distances must satisfy 0 < min <= max, got {} and {}",
              min_distance_mm,
              max_distance_mm);
  THROW_CHECK(wave_s >= 0, "calibration scene: the wave time must be >= 0 s, got {}", wave_s);
  THROW_CHECK(max_tilt_deg >= 0 && max_tilt_deg < 80,
              "calibration scene: the tilt must be 0..80 degrees, got {}",
              max_tilt_deg);
}

CalibrationScene::CalibrationScene(const StereoRig& rig, const CalibrationSceneOptions& options)
    : rig_(rig), options_(options), board_(ParseBoardSpec(options.board)) {
  options_.Check();
  board_texture_ = BoardTexture(board_, options_.paper_margin_mm);
  wall_texture_ = NoiseTexture(Colour(0.42f, 0.47f, 0.52f), 40.0, 0.35f, options_.seed);
  Random random(options_.seed);
  const cv::Size2d pattern = board_.SizeMm();
  const cv::Point2d origin = board_.OriginInPatternMm();
  const std::vector<Eigen::Vector3d> outline = {
      {-origin.x, -origin.y, 0},
      {pattern.width - origin.x, -origin.y, 0},
      {pattern.width - origin.x, pattern.height - origin.y, 0},
      {-origin.x, pattern.height - origin.y, 0}};
  const Eigen::Vector3d centre(pattern.width / 2 - origin.x, pattern.height / 2 - origin.y, 0);
  const Camera& left = rig_.left();
  const Rigid3d right_from_left = rig_.right_from_left();
  // Board centres aimed at a jittered grid over the image, so the corners cover it.
  const int grid = std::max(2, static_cast<int>(std::ceil(std::sqrt(options_.frames))));
  for (int frame = 0; frame < options_.frames; ++frame) {
    bool placed = false;
    for (int attempt = 0; attempt < kMaxTries && !placed; ++attempt) {
      // The centre's cell on the grid, or anywhere once the cell has proved too tight; the
      // centre stays inside the middle 80 % of the image, the board reaching further out.
      const bool in_cell = attempt < kMaxTries / 4;
      const double gx = in_cell ? ((frame % grid) + random.Uniform()) / grid : random.Uniform();
      const double gy =
          in_cell ? (((frame / grid) % grid) + random.Uniform()) / grid : random.Uniform();
      const Eigen::Vector2d target((0.1 + 0.8 * gx) * (left.width() - 1),
                                   (0.1 + 0.8 * gy) * (left.height() - 1));
      const double distance = random.Uniform(options_.min_distance_mm, options_.max_distance_mm);
      const double tilt = options_.max_tilt_deg * kDegToRad;
      // One draw per statement, last coordinate first: the order gcc evaluated the arguments in,
      // so that a seed gives the scenes it gave before, whichever compiler builds this.
      const double about_y = random.Uniform(-tilt, tilt);
      const double about_x = random.Uniform(-tilt, tilt);
      const double about_z = random.Uniform(-0.35, 0.35);
      const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(about_z, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(about_x, Eigen::Vector3d::UnitX()) *
                                        Eigen::AngleAxisd(about_y, Eigen::Vector3d::UnitY()))
                                           .toRotationMatrix();
      const Eigen::Vector3d translation = left.Unproject(target) * distance - rotation * centre;
      const Rigid3d rig_from_board(rotation, translation);
      placed = true;
      for (const Eigen::Vector3d& corner : outline) {
        const Eigen::Vector3d in_left = rig_from_board * corner;
        placed = placed && InsideImage(left, in_left, options_.image_margin_px);
        if (!options_.mono) {
          placed = placed &&
                   InsideImage(rig_.right(), right_from_left * in_left, options_.image_margin_px);
        }
      }
      if (placed) rig_from_board_.push_back(rig_from_board);
    }
    THROW_CHECK(placed,
                "calibration scene: cannot place {} in view of every camera at {}..{} mm; change "
                "the board size or the distances",
                board_.ToString(),
                options_.min_distance_mm,
                options_.max_distance_mm);
  }
}

Rigid3d CalibrationScene::RigFromBoardAt(double time_s) const {
  THROW_CHECK(options_.wave_s > 0, "calibration scene: a still board has no pose over time");
  const double u = std::clamp(time_s / options_.wave_s, 0.0, NumFrames() - 1.0);
  const int from = std::min(static_cast<int>(u), NumFrames() - 1);
  const int to = std::min(from + 1, NumFrames() - 1);
  const double f = u - from;
  const double s = f * f * (3 - 2 * f);
  const Rigid3d& a = rig_from_board_[from];
  const Rigid3d& b = rig_from_board_[to];
  return Rigid3d(a.rotation.slerp(s, b.rotation), (1 - s) * a.translation + s * b.translation);
}

Scene CalibrationScene::SceneWith(const Rigid3d& rig_from_board) const {
  Scene scene;
  const cv::Size2d pattern = board_.SizeMm();
  const cv::Point2d origin = board_.OriginInPatternMm();
  const double margin = options_.paper_margin_mm;
  // The sheet's uv origin is the top-left of its margin.
  const Rigid3d board_from_sheet(Eigen::Quaterniond::Identity(),
                                 Eigen::Vector3d(-origin.x - margin, -origin.y - margin, 0));
  scene.Add({"board",
             Rectangle{Eigen::Vector2d(pattern.width + 2 * margin, pattern.height + 2 * margin)},
             rig_from_board * board_from_sheet,
             board_texture_});
  ClutterOptions clutter;
  clutter.count = options_.clutter;
  clutter.seed = options_.seed;
  clutter.distractor_colours = {Colour(0.05f, 0.05f, 0.05f), Colour(0.85f, 0.85f, 0.85f)};
  AddClutter(clutter,
             Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(-1500, -1000, 900)),
             Eigen::Vector3d(3000, 2000, 1400),
             &scene);
  // A wall 2.5 m away behind everything.
  const double wall = 2500;
  scene.Add({"wall",
             Rectangle{Eigen::Vector2d(4 * wall, 4 * wall)},
             Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(-2 * wall, -2 * wall, wall)),
             wall_texture_});
  return scene;
}

}  // namespace stereotrack::sim
