#include "stereotrack/sim/shapes.h"

#include <cmath>
#include <limits>

namespace stereotrack::sim {
namespace {

constexpr double kEpsilon = 1e-9;

}  // namespace

std::optional<LocalHit> Rectangle::Intersect(const Ray& ray) const {
  if (std::abs(ray.direction.z()) < kEpsilon) return std::nullopt;
  const double t = -ray.origin.z() / ray.direction.z();
  if (t <= kEpsilon) return std::nullopt;
  const Eigen::Vector3d p = ray.origin + t * ray.direction;
  if (p.x() < 0 || p.y() < 0 || p.x() > size_mm.x() || p.y() > size_mm.y()) return std::nullopt;
  LocalHit hit;
  hit.t = t;
  hit.normal = Eigen::Vector3d(0, 0, ray.direction.z() > 0 ? -1 : 1);
  hit.uv = p.head<2>();
  return hit;
}

std::optional<LocalHit> Sphere::Intersect(const Ray& ray) const {
  // |o + t d|^2 = r^2 with |d| = 1.
  const double b = ray.origin.dot(ray.direction);
  const double c = ray.origin.squaredNorm() - radius_mm * radius_mm;
  const double discriminant = b * b - c;
  if (discriminant < 0) return std::nullopt;
  const double root = std::sqrt(discriminant);
  double t = -b - root;
  if (t <= kEpsilon) t = -b + root;
  if (t <= kEpsilon) return std::nullopt;
  LocalHit hit;
  hit.t = t;
  hit.normal = (ray.origin + t * ray.direction) / radius_mm;
  hit.uv = Eigen::Vector2d(std::atan2(hit.normal.y(), hit.normal.x()),
                           std::asin(std::clamp(hit.normal.z(), -1.0, 1.0)));
  return hit;
}

double Frustum::BoundingRadius() const {
  return std::hypot(std::max(radius0_mm, radius1_mm), 0.5 * length_mm);
}

std::optional<LocalHit> Frustum::Intersect(const Ray& ray) const {
  std::optional<LocalHit> best;
  auto consider =
      [&](double t, const Eigen::Vector3d& normal, const Eigen::Vector2d& uv, int face) {
        if (t <= kEpsilon || (best && t >= best->t)) return;
        best = LocalHit{t, normal, uv, face};
      };
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  // Side: x^2 + y^2 = (r0 + k z)^2 with k = (r1 - r0) / length, for 0 <= z <= length.
  const double k = (radius1_mm - radius0_mm) / length_mm;
  const double rz_o = radius0_mm + k * o.z();
  const double a = d.x() * d.x() + d.y() * d.y() - k * k * d.z() * d.z();
  const double b = 2 * (o.x() * d.x() + o.y() * d.y() - rz_o * k * d.z());
  const double c = o.x() * o.x() + o.y() * o.y() - rz_o * rz_o;
  auto side_hit = [&](double t) {
    const Eigen::Vector3d p = o + t * d;
    if (p.z() < 0 || p.z() > length_mm) return;
    const double r = radius0_mm + k * p.z();
    if (r < 0) return;  // the mirrored nappe of a cone
    Eigen::Vector3d normal(p.x(), p.y(), -r * k);
    if (normal.squaredNorm() < kEpsilon) return;
    consider(t, normal.normalized(), Eigen::Vector2d(std::atan2(p.y(), p.x()), p.z()), 0);
  };
  if (std::abs(a) > kEpsilon) {
    const double discriminant = b * b - 4 * a * c;
    if (discriminant >= 0) {
      const double root = std::sqrt(discriminant);
      side_hit((-b - root) / (2 * a));
      side_hit((-b + root) / (2 * a));
    }
  } else if (std::abs(b) > kEpsilon) {
    side_hit(-c / b);
  }
  // Caps.
  if (std::abs(d.z()) > kEpsilon) {
    for (int cap = 0; cap < 2; ++cap) {
      const double z = cap == 0 ? 0.0 : length_mm;
      const double r = cap == 0 ? radius0_mm : radius1_mm;
      const double t = (z - o.z()) / d.z();
      const Eigen::Vector3d p = o + t * d;
      if (p.head<2>().squaredNorm() <= r * r) {
        consider(t, Eigen::Vector3d(0, 0, cap == 0 ? -1 : 1), p.head<2>(), cap + 1);
      }
    }
  }
  return best;
}

std::optional<LocalHit> ConvexPolyhedron::Intersect(const Ray& ray) const {
  // Clip the ray against every half-space (Kay–Kajiya slabs generalised to planes).
  double t_enter = 0;
  double t_exit = std::numeric_limits<double>::infinity();
  int enter_face = -1;
  for (int i = 0; i < static_cast<int>(faces.size()); ++i) {
    const Face& face = faces[i];
    const double denominator = face.normal.dot(ray.direction);
    const double distance = face.offset - face.normal.dot(ray.origin);
    if (std::abs(denominator) < kEpsilon) {
      if (distance < 0) return std::nullopt;  // parallel and outside
      continue;
    }
    const double t = distance / denominator;
    if (denominator < 0) {
      if (t > t_enter) {
        t_enter = t;
        enter_face = i;
      }
    } else {
      t_exit = std::min(t_exit, t);
    }
    if (t_enter > t_exit) return std::nullopt;
  }
  if (enter_face < 0 || t_enter <= kEpsilon) return std::nullopt;  // origin inside, or missed
  const Face& face = faces[enter_face];
  const Eigen::Vector3d p = ray.origin + t_enter * ray.direction;
  LocalHit hit;
  hit.t = t_enter;
  hit.normal = face.normal;
  hit.uv = Eigen::Vector2d((p - face.origin).dot(face.u_axis), (p - face.origin).dot(face.v_axis));
  hit.face = enter_face;
  return hit;
}

}  // namespace stereotrack::sim
