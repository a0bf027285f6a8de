#include "stereotrack/sim/hand.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "stereotrack/util/random.h"

namespace stereotrack::sim {
namespace {

// A frustum from `from` (radius r0) to `to` (radius r1), as an object placed in `world_from_grip`.
void AddLimb(const std::string& name,
             const Eigen::Vector3d& from,
             const Eigen::Vector3d& to,
             double r0,
             double r1,
             const Rigid3d& world_from_grip,
             const Colour& skin,
             Scene* scene) {
  const Eigen::Vector3d along = to - from;
  const Rigid3d grip_from_limb(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), along),
                               from);
  scene->Add(
      {name, Frustum{r0, r1, along.norm()}, world_from_grip * grip_from_limb, Uniform(skin)});
}

void AddBall(const std::string& name,
             const Eigen::Vector3d& centre,
             double radius,
             const Rigid3d& world_from_grip,
             const Colour& skin,
             Scene* scene) {
  scene->Add({name,
              Sphere{radius},
              world_from_grip * Rigid3d(Eigen::Quaterniond::Identity(), centre),
              Uniform(skin)});
}

}  // namespace

HandOptions RandomHand(uint64_t seed, double stick_radius_mm) {
  Random random(Random::Mix(seed, 0x4a4d));
  HandOptions hand;
  hand.stick_radius_mm = stick_radius_mm;
  // From light to dark skin (linear BGR reflectances).
  const Colour light(0.50f, 0.62f, 0.82f), dark(0.08f, 0.11f, 0.18f);
  const float t = static_cast<float>(random.Uniform());
  hand.skin = light + t * (dark - light);
  const double scale = random.Uniform(0.85, 1.15);
  hand.finger_radius_mm *= scale;
  hand.palm_radius_mm *= scale;
  hand.palm_centre_mm *= scale;
  hand.forearm_radius_mm *= scale;
  for (int f = 0; f < 3; ++f) {
    hand.finger_angles_rad[f] += random.Uniform(-15, 15) * M_PI / 180;
    hand.finger_reach_mm[f] = random.Uniform(16, 30);
  }
  return hand;
}

void AddHand(const HandOptions& options, const Rigid3d& world_from_grip, Scene* scene) {
  const double r = options.finger_radius_mm;
  const char* names[3] = {"hand thumb", "hand index", "hand middle"};
  for (int f = 0; f < 3; ++f) {
    const double angle = options.finger_angles_rad[f];
    // The pad rests on the stick, a little pressed into the skin.
    const Eigen::Vector3d side(std::cos(angle), std::sin(angle), 0);
    const Eigen::Vector3d root = (options.stick_radius_mm + 0.85 * r) * side;
    const Eigen::Vector3d tip = root + Eigen::Vector3d(0, 0, options.finger_reach_mm[f]);
    AddLimb(names[f], root, tip, r, 0.9 * r, world_from_grip, options.skin, scene);
    AddBall(names[f], tip, 0.9 * r, world_from_grip, options.skin, scene);
    AddBall(names[f], root, r, world_from_grip, options.skin, scene);
    // The finger's root back to the palm's surface.
    const Eigen::Vector3d to_palm = (options.palm_centre_mm - root).normalized();
    const Eigen::Vector3d knuckle = options.palm_centre_mm - 0.8 * options.palm_radius_mm * to_palm;
    AddLimb(names[f], root, knuckle, r, 1.1 * r, world_from_grip, options.skin, scene);
  }
  AddBall("hand palm",
          options.palm_centre_mm,
          options.palm_radius_mm,
          world_from_grip,
          options.skin,
          scene);
  AddLimb("hand forearm",
          options.palm_centre_mm,
          options.palm_centre_mm + options.forearm_length_mm * options.forearm_direction,
          options.forearm_radius_mm,
          1.1 * options.forearm_radius_mm,
          world_from_grip,
          options.skin,
          scene);
}

}  // namespace stereotrack::sim
