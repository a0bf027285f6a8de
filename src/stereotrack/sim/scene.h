#pragma once

// A scene for the renderer: textured objects, each a shape placed by world_from_object, under
// Lambert + ambient light. No shadows or inter-reflections: what the trackers need is exact
// geometry and plausible shading, and each effect a camera adds comes after, in the renderer.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "stereotrack/core/rigid3.h"
#include "stereotrack/sim/shapes.h"

namespace stereotrack::sim {

/// Linear reflectance per channel, BGR (OpenCV's order), 0..1.
using Colour = Eigen::Vector3f;
/// Surface colour at a hit (texture coordinates, face and normal in the object's frame).
using Texture = std::function<Colour(const LocalHit& hit)>;
using Shape = std::variant<Rectangle, Sphere, Frustum, ConvexPolyhedron>;

// A texture of one colour.
Texture Uniform(const Colour& colour);

struct Object {
  std::string name;
  Shape shape;
  Rigid3d world_from_object;
  Texture texture;
};

struct Lighting {
  /// Unit direction from the scene towards the light, world frame.
  Eigen::Vector3d to_light = Eigen::Vector3d(0.3, -0.8, -0.5).normalized();
  /// Light reaching every surface regardless of its orientation.
  float ambient = 0.35f;
  /// Light from the direction above, scaled by the cosine of incidence.
  float diffuse = 0.65f;
};

class Scene {
 public:
  void Add(Object object);
  const std::vector<Object>& objects() const { return objects_; }
  Lighting lighting;
  /// Radiance where a ray hits nothing.
  Colour background = Colour(0.45f, 0.45f, 0.45f);

  // The shaded colour seen along a world ray (linear, 0..1 before exposure); *object gets
  // the index of the object hit (-1 for the background) when given.
  Colour Trace(const Ray& world_ray, int* object = nullptr) const;
  // The closest object hit and its world distance (index -1 if none).
  int FirstHit(const Ray& world_ray, double* t) const;

 private:
  // Per object, precomputed at Add: its bounding sphere in the world and the transform of a
  // world ray into its frame (a matrix is cheaper per ray than a quaternion).
  struct Bounds {
    Eigen::Vector3d centre;
    double radius;
    Eigen::Matrix3d object_from_world;
    Eigen::Vector3d world_origin;
  };
  struct Closest {
    int object = -1;
    double t = 0;
    LocalHit hit;
  };
  Closest FindClosest(const Ray& world_ray) const;
  std::vector<Object> objects_;
  std::vector<Bounds> bounds_;
};

}  // namespace stereotrack::sim
