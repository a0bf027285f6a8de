#pragma once

// A hand holding a stick (a pen's shaft) for the renderer: thumb, index and middle finger with
// their pads along the stick from the grip point towards its tip, each finger's root running
// back to the palm, the palm beside the stick and the forearm beyond it; spheres and frustums
// in a skin tone. What real users add to every pen scene: occlusion that moves with the grip.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "stereotrack/core/rigid3.h"
#include "stereotrack/sim/scene.h"

namespace stereotrack::sim {

struct HandOptions {
  /// Radius of what the hand holds (mm).
  double stick_radius_mm = 5;
  /// Skin reflectance, linear BGR.
  Colour skin = Colour(0.33f, 0.42f, 0.62f);
  /// Radius of the fingers (mm).
  double finger_radius_mm = 8;
  /// Per finger (thumb, index, middle): its direction round the stick (rad about the grip's z,
  /// from its x), and how far its pad reaches from the grip point towards the tip (mm).
  std::array<double, 3> finger_angles_rad = {-2.2, 0.5, 1.9};
  std::array<double, 3> finger_reach_mm = {22, 26, 20};
  /// The palm: a ball of this radius (mm) centred here in the grip frame (mm).
  double palm_radius_mm = 40;
  Eigen::Vector3d palm_centre_mm = Eigen::Vector3d(50, 0, -35);
  /// The forearm: from the palm, this long (mm) and thick (radius, mm), along this direction in
  /// the grip frame (unit).
  double forearm_length_mm = 250;
  double forearm_radius_mm = 32;
  Eigen::Vector3d forearm_direction = Eigen::Vector3d(0.8, 0.2, -0.56).normalized();
};

// A hand of its own per seed: a skin tone from light to dark, finger directions turned by up to
// 15 degrees and reaches of 16-30 mm, palm and fingers 15 % larger or smaller.
HandOptions RandomHand(uint64_t seed, double stick_radius_mm);

// Adds the hand's parts (objects named "hand ...") to `scene`. world_from_grip: origin on the
// stick's axis where the finger pads begin, z along the stick towards its tip.
void AddHand(const HandOptions& options, const Rigid3d& world_from_grip, Scene* scene);

}  // namespace stereotrack::sim
