#pragma once

// The `planes` scene: a room corner (floor, two walls) with a table, every surface textured
// with sharp-edged patches for binary features, seen by the default stereo rig carried around
// in front of it. Truth per frame and plane: the plane in the rig frame as n·x + d = 0 with n
// towards the camera and d its distance (the convention of the Middlebury reference planes).
//
// Room frame: origin at the corner on the floor, x along one wall, y along the other, z up.

#include <cstdint>
#include <string>
#include <vector>

#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/sim/scene.h"

namespace stereotrack::sim {

struct PlanesSceneOptions {
  /// How far the rig stands from the corner (mm) and at what height.
  double distance_mm = 3200;
  double height_mm = 1500;
  /// Side-to-side sway of the rig (mm) and its period (s).
  double sway_mm = 400;
  double sway_period_s = 6;
  uint64_t seed = 1;

  void Check() const;
};

struct TruthPlane {
  int id = 0;
  std::string name;                ///< floor, wall_x, wall_y, table
  std::string kind;                ///< floor, wall or table
  Eigen::Vector3d normal_in_room;  ///< Unit, out of the surface into the room.
  double offset_in_room = 0;       ///< normal · x on the plane (room frame).
  double area_mm2 = 0;
};

class PlanesScene {
 public:
  PlanesScene(const StereoRig& rig, const PlanesSceneOptions& options);

  const std::vector<TruthPlane>& planes() const { return planes_; }
  Rigid3d RigFromRoom(double time_s) const;
  // A plane in the rig frame: n·x + d = 0, n towards the rig, d > 0 its distance.
  void PlaneInRig(const TruthPlane& plane, double time_s, Eigen::Vector3d* normal, double* d) const;
  // Per plane (in planes() order): the share of the left image where it is the first surface
  // seen, on a coarse grid (every 16th pixel), all planes in one pass.
  std::vector<double> VisibleFractions(double time_s) const;
  // Per left-image pixel (raw): the index into planes() of the surface seen first there, -1 for
  // none (the background).
  std::vector<int> PlanesSeenAt(double time_s, const std::vector<Eigen::Vector2d>& left_px) const;
  Scene SceneAt(double time_s) const;

 private:
  StereoRig rig_;
  PlanesSceneOptions options_;
  std::vector<TruthPlane> planes_;
  Texture floor_;
  Texture wall_x_;
  Texture wall_y_;
  Texture table_;
};

}  // namespace stereotrack::sim
