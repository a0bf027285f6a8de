#include "stereotrack/sim/scene.h"

#include <limits>

namespace stereotrack::sim {

Texture Uniform(const Colour& colour) {
  return [colour](const LocalHit&) { return colour; };
}

void Scene::Add(Object object) {
  const auto [centre, radius] = std::visit(
      [](const auto& shape) {
        return std::make_pair(shape.BoundingCentre(), shape.BoundingRadius());
      },
      object.shape);
  bounds_.push_back({object.world_from_object * centre,
                     radius * 1.0001 + 1e-6,
                     object.world_from_object.rotation.conjugate().toRotationMatrix(),
                     object.world_from_object.translation});
  objects_.push_back(std::move(object));
}

Scene::Closest Scene::FindClosest(const Ray& world_ray) const {
  Closest closest;
  closest.t = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < objects_.size(); ++i) {
    // Bounding sphere first: most rays miss most objects.
    const Eigen::Vector3d to_centre = bounds_[i].centre - world_ray.origin;
    const double along = to_centre.dot(world_ray.direction);
    const double radius = bounds_[i].radius;
    if (along < -radius || along - radius > closest.t) continue;
    if (to_centre.squaredNorm() - along * along > radius * radius) continue;
    const Eigen::Matrix3d& object_from_world = bounds_[i].object_from_world;
    const Ray local{object_from_world * (world_ray.origin - bounds_[i].world_origin),
                    object_from_world * world_ray.direction};
    const std::optional<LocalHit> hit =
        std::visit([&](const auto& shape) { return shape.Intersect(local); }, objects_[i].shape);
    if (hit && hit->t < closest.t) {
      closest.object = static_cast<int>(i);
      closest.t = hit->t;
      closest.hit = *hit;
    }
  }
  return closest;
}

int Scene::FirstHit(const Ray& world_ray, double* t) const {
  const Closest closest = FindClosest(world_ray);
  if (t) *t = closest.t;
  return closest.object;
}

Colour Scene::Trace(const Ray& world_ray, int* object_index) const {
  const Closest closest = FindClosest(world_ray);
  if (object_index) *object_index = closest.object;
  if (closest.object < 0) return background;
  const Object& object = objects_[closest.object];
  const Eigen::Vector3d normal =
      bounds_[closest.object].object_from_world.transpose() * closest.hit.normal;
  const float cosine = static_cast<float>(std::max(0.0, normal.dot(lighting.to_light)));
  return object.texture(closest.hit) * (lighting.ambient + lighting.diffuse * cosine);
}

}  // namespace stereotrack::sim
