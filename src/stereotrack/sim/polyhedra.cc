#include "stereotrack/sim/polyhedra.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack::sim {
namespace {

const double kPhi = 0.5 * (1 + std::sqrt(5.0));

// The even (cyclic) permutations of (a, b, c) with every sign combination of non-zero entries.
std::vector<Eigen::Vector3d> CyclicSigned(double a, double b, double c) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d base(a, b, c);
  for (int shift = 0; shift < 3; ++shift) {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Vector3d p;
      for (int i = 0; i < 3; ++i) {
        const double value = base[(i + shift) % 3] * ((signs >> i) & 1 ? -1.0 : 1.0);
        p[i] = value;
      }
      bool duplicate = false;
      for (const Eigen::Vector3d& q : points) duplicate = duplicate || (p - q).norm() < 1e-9;
      if (!duplicate) points.push_back(p);
    }
  }
  return points;
}

// Builds the faces: for each direction, the vertices farthest along it, ordered around it.
Polyhedron Build(std::vector<Eigen::Vector3d> vertices,
                 const std::vector<Eigen::Vector3d>& directions,
                 double scale) {
  Polyhedron polyhedron;
  for (Eigen::Vector3d& v : vertices) v *= scale;
  polyhedron.vertices = vertices;
  for (const Eigen::Vector3d& direction : directions) {
    Polyhedron::Face face;
    face.normal = direction.normalized();
    face.offset = -1e300;
    for (const Eigen::Vector3d& v : vertices)
      face.offset = std::max(face.offset, face.normal.dot(v));
    face.centre = Eigen::Vector3d::Zero();
    for (int i = 0; i < static_cast<int>(vertices.size()); ++i) {
      if (face.normal.dot(vertices[i]) > face.offset - 1e-6 * scale) face.vertex_ids.push_back(i);
    }
    for (int id : face.vertex_ids) face.centre += vertices[id];
    face.centre /= static_cast<double>(face.vertex_ids.size());
    // Counter-clockwise seen from outside (about the outward normal).
    const Eigen::Vector3d u = (vertices[face.vertex_ids[0]] - face.centre).normalized();
    const Eigen::Vector3d w = face.normal.cross(u);
    std::sort(face.vertex_ids.begin(), face.vertex_ids.end(), [&](int a, int b) {
      const Eigen::Vector3d pa = vertices[a] - face.centre;
      const Eigen::Vector3d pb = vertices[b] - face.centre;
      return std::atan2(pa.dot(w), pa.dot(u)) < std::atan2(pb.dot(w), pb.dot(u));
    });
    polyhedron.faces.push_back(face);
  }
  const Polyhedron::Face& first = polyhedron.faces.front();
  polyhedron.edge_mm = (vertices[first.vertex_ids[0]] - vertices[first.vertex_ids[1]]).norm();
  return polyhedron;
}

std::vector<Eigen::Vector3d> Concat(std::vector<Eigen::Vector3d> a,
                                    const std::vector<Eigen::Vector3d>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

double Polyhedron::Circumradius() const {
  double r = 0;
  for (const Eigen::Vector3d& v : vertices) r = std::max(r, v.norm());
  return r;
}

double Polyhedron::Inradius(int face) const {
  const Face& f = faces.at(face);
  double r = 1e300;
  for (size_t i = 0; i < f.vertex_ids.size(); ++i) {
    const Eigen::Vector3d a = vertices[f.vertex_ids[i]];
    const Eigen::Vector3d b = vertices[f.vertex_ids[(i + 1) % f.vertex_ids.size()]];
    const Eigen::Vector3d edge = (b - a).normalized();
    const Eigen::Vector3d to_centre = f.centre - a;
    r = std::min(r, (to_centre - to_centre.dot(edge) * edge).norm());
  }
  return r;
}

Polyhedron TruncatedIcosahedron(double edge_mm) {
  THROW_CHECK(edge_mm > 0, "truncated icosahedron: the edge must be positive, got {}", edge_mm);
  // Edge 2: the even permutations of (0, ±1, ±3φ), (±1, ±(2+φ), ±2φ), (±φ, ±2, ±(2φ+1)).
  const std::vector<Eigen::Vector3d> vertices =
      Concat(Concat(CyclicSigned(0, 1, 3 * kPhi), CyclicSigned(1, 2 + kPhi, 2 * kPhi)),
             CyclicSigned(kPhi, 2, 2 * kPhi + 1));
  CHECK(vertices.size() == 60, "{} vertices", vertices.size());
  // Pentagons face the icosahedron's vertices, hexagons its faces (the dodecahedron's vertices).
  const std::vector<Eigen::Vector3d> directions = Concat(
      CyclicSigned(0, 1, kPhi), Concat(CyclicSigned(1, 1, 1), CyclicSigned(0, kPhi, 1 / kPhi)));
  Polyhedron p = Build(vertices, directions, edge_mm / 2);
  CHECK(p.faces.size() == 32 && p.faces[0].vertex_ids.size() == 5 &&
        p.faces[12].vertex_ids.size() == 6);
  return p;
}

Polyhedron Dodecahedron(double edge_mm) {
  THROW_CHECK(edge_mm > 0, "dodecahedron: the edge must be positive, got {}", edge_mm);
  // Edge 2/φ: (±1, ±1, ±1) and the cyclic permutations of (0, ±1/φ, ±φ).
  const std::vector<Eigen::Vector3d> vertices =
      Concat(CyclicSigned(1, 1, 1), CyclicSigned(0, 1 / kPhi, kPhi));
  return Build(vertices, CyclicSigned(0, kPhi, 1), edge_mm * kPhi / 2);
}

Polyhedron Cube(double edge_mm) {
  THROW_CHECK(edge_mm > 0, "cube: the edge must be positive, got {}", edge_mm);
  return Build(CyclicSigned(1, 1, 1), CyclicSigned(0, 0, 1), edge_mm / 2);
}

}  // namespace stereotrack::sim
