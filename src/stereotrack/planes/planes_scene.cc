#include "stereotrack/planes/planes_scene.h"

#include <cmath>

#include "stereotrack/sim/textures.h"
#include "stereotrack/util/error.h"

namespace stereotrack::sim {
namespace {

constexpr double kRoom = 5000;  // the walls' length (mm)
constexpr double kWallHeight = 2600;
constexpr double kTableHeight = 750;
const Eigen::Vector2d kTableSize(1400, 800);
const Eigen::Vector3d kTableCorner(900, 700, kTableHeight);  // its corner nearest the room corner

}  // namespace

void PlanesSceneOptions::Check() const {
  THROW_CHECK(distance_mm > 1000 && height_mm > 200 && sway_period_s > 0,
              "planes scene: expected distance > 1000 mm, height > 200 mm, a positive period");
}

PlanesScene::PlanesScene(const StereoRig& rig, const PlanesSceneOptions& options)
    : rig_(rig), options_(options) {
  options_.Check();
  planes_ = {
      {0, "floor", "floor", Eigen::Vector3d::UnitZ(), 0.0, kRoom * kRoom},
      {1, "wall_x", "wall", Eigen::Vector3d::UnitY(), 0.0, kRoom * kWallHeight},
      {2, "wall_y", "wall", Eigen::Vector3d::UnitX(), 0.0, kRoom * kWallHeight},
      {3,
       "table",
       "table",
       Eigen::Vector3d::UnitZ(),
       kTableHeight,
       kTableSize.x() * kTableSize.y()},
  };
  floor_ = PatchworkTexture(Colour(0.45f, 0.5f, 0.55f), 220, options_.seed);
  wall_x_ = PatchworkTexture(Colour(0.7f, 0.68f, 0.62f), 260, options_.seed + 1);
  wall_y_ = PatchworkTexture(Colour(0.55f, 0.65f, 0.7f), 260, options_.seed + 2);
  table_ = PatchworkTexture(Colour(0.25f, 0.4f, 0.6f), 90, options_.seed + 3);
}

Rigid3d PlanesScene::RigFromRoom(double t) const {
  // The rig looks at a point above the corner's diagonal, from in front of it, swaying.
  const double sway = options_.sway_mm * std::sin(2 * M_PI * t / options_.sway_period_s);
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d across = Eigen::Vector3d(1, -1, 0).normalized();
  const Eigen::Vector3d centre =
      diagonal * options_.distance_mm + across * sway + Eigen::Vector3d(0, 0, options_.height_mm);
  const Eigen::Vector3d target(900, 900, 700);
  const Eigen::Vector3d z = (target - centre).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // right in the image
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d room_from_cam;
  room_from_cam << x, y, z;
  const Rigid3d room_from_left(room_from_cam, centre - 0.5 * rig_.BaselineMm() * x);
  return room_from_left.Inverse();
}

void PlanesScene::PlaneInRig(const TruthPlane& plane,
                             double time_s,
                             Eigen::Vector3d* normal,
                             double* d) const {
  const Rigid3d rig_from_room = RigFromRoom(time_s);
  // Room: n·x = c. Rig: x_room = R^T (x_rig - t), so (R n)·x_rig - (c + (R n)·t) = 0.
  Eigen::Vector3d n = rig_from_room.rotation * plane.normal_in_room;
  double offset = -(plane.offset_in_room + n.dot(rig_from_room.translation));
  if (offset < 0) {  // make n face the camera (the origin on its positive side)
    n = -n;
    offset = -offset;
  }
  *normal = n;
  *d = offset;
}

std::vector<int> PlanesScene::PlanesSeenAt(double time_s,
                                           const std::vector<Eigen::Vector2d>& left_px) const {
  const Scene scene = SceneAt(time_s);
  const SceneView view(scene, Rigid3d());
  std::vector<int> seen;
  seen.reserve(left_px.size());
  for (const Eigen::Vector2d& pixel : left_px) {
    const int object = view.FirstHit(rig_.left().Unproject(pixel), nullptr);
    int plane = -1;
    for (size_t p = 0; object >= 0 && p < planes_.size(); ++p) {
      if (scene.objects()[object].name == planes_[p].name) plane = static_cast<int>(p);
    }
    seen.push_back(plane);
  }
  return seen;
}

std::vector<double> PlanesScene::VisibleFractions(double time_s) const {
  const Camera& camera = rig_.left();
  std::vector<Eigen::Vector2d> grid;
  for (int y = 4; y < camera.height(); y += 16) {
    for (int x = 4; x < camera.width(); x += 16) grid.emplace_back(x, y);
  }
  std::vector<int> hits(planes_.size(), 0);
  for (int plane : PlanesSeenAt(time_s, grid)) {
    if (plane >= 0) ++hits[plane];
  }
  std::vector<double> fractions;
  for (int h : hits) fractions.push_back(static_cast<double>(h) / grid.size());
  return fractions;
}

Scene PlanesScene::SceneAt(double time_s) const {
  const Rigid3d rig_from_room = RigFromRoom(time_s);
  Scene scene;
  scene.background = Colour(0.2f, 0.2f, 0.2f);
  scene.lighting.to_light = rig_from_room.rotation * Eigen::Vector3d(0.5, 0.7, 1.0).normalized();
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  scene.Add({"floor", Rectangle{Eigen::Vector2d(kRoom, kRoom)}, rig_from_room, floor_});
  // wall_x lies in the x-z plane (y = 0), wall_y in the y-z plane (x = 0).
  const Eigen::Quaterniond xz(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond yz(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()));
  scene.Add({"wall_x",
             Rectangle{Eigen::Vector2d(kRoom, kWallHeight)},
             rig_from_room * Rigid3d(xz, Eigen::Vector3d::Zero()),
             wall_x_});
  scene.Add({"wall_y",
             Rectangle{Eigen::Vector2d(kWallHeight, kRoom)},
             rig_from_room * Rigid3d(yz, Eigen::Vector3d::Zero()),
             wall_y_});
  scene.Add(
      {"table", Rectangle{kTableSize}, rig_from_room * Rigid3d(identity, kTableCorner), table_});
  // Four legs.
  for (double lx : {40.0, kTableSize.x() - 40}) {
    for (double ly : {40.0, kTableSize.y() - 40}) {
      scene.Add(
          {"table leg",
           Frustum{25, 25, kTableHeight - 1},
           rig_from_room *
               Rigid3d(identity, Eigen::Vector3d(kTableCorner.x() + lx, kTableCorner.y() + ly, 0)),
           Uniform(Colour(0.2f, 0.2f, 0.22f))});
    }
  }
  return scene;
}

}  // namespace stereotrack::sim
