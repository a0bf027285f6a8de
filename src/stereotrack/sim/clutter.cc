#include "stereotrack/sim/clutter.h"

#include "stereotrack/sim/polyhedra.h"
#include "stereotrack/util/random.h"

namespace stereotrack::sim {
namespace {

ConvexPolyhedron Box(double size) {
  const Polyhedron cube = Cube(size);
  ConvexPolyhedron box;
  box.bounding_radius_mm = cube.Circumradius();
  for (const Polyhedron::Face& f : cube.faces) {
    const Eigen::Vector3d u =
        (cube.vertices[f.vertex_ids[1]] - cube.vertices[f.vertex_ids[0]]).normalized();
    box.faces.push_back({f.normal, f.offset, f.centre, u, f.normal.cross(u)});
  }
  return box;
}

}  // namespace

void AddClutter(const ClutterOptions& options,
                const Rigid3d& world_from_region,
                const Eigen::Vector3d& extent_mm,
                Scene* scene) {
  Random random(Random::Mix(options.seed, 31337));
  for (int i = 0; i < options.count; ++i) {
    // One draw per statement, last coordinate first: the order gcc evaluated the arguments in,
    // so that a seed gives the scenes it gave before, whichever compiler builds this.
    Eigen::Vector3d position;
    for (int k = 2; k >= 0; --k) position(k) = random.Uniform(0, extent_mm(k));
    const double size = random.Uniform(options.min_size_mm, options.max_size_mm);
    Eigen::Vector4d wxyz;
    for (int k = 3; k >= 0; --k) wxyz(k) = random.Gaussian();
    const Eigen::Quaterniond orientation =
        Eigen::Quaterniond(wxyz(0), wxyz(1), wxyz(2), wxyz(3)).normalized();
    float rgb[3];
    for (int k = 2; k >= 0; --k) rgb[k] = static_cast<float>(random.Uniform(0.05, 0.95));
    Colour colour(rgb[0], rgb[1], rgb[2]);
    if (!options.distractor_colours.empty() && i % 2 == 0) {
      colour = options.distractor_colours[(i / 2) % options.distractor_colours.size()];
    }
    const Rigid3d pose = world_from_region * Rigid3d(orientation, position);
    switch (random.UniformInt(0, 2)) {
      case 0:
        scene->Add({"clutter box", Box(size), pose, Uniform(colour)});
        break;
      case 1:
        scene->Add({"clutter ball", Sphere{0.5 * size}, pose, Uniform(colour)});
        break;
      default:
        scene->Add({"clutter rod", Frustum{0.1 * size, 0.1 * size, size}, pose, Uniform(colour)});
        break;
    }
  }
}

}  // namespace stereotrack::sim
