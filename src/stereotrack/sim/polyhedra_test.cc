#include "stereotrack/sim/polyhedra.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stereotrack::sim {
namespace {

TEST(Polyhedra, TruncatedIcosahedronHasItsExactGeometry) {
  const Polyhedron p = TruncatedIcosahedron(25);
  ASSERT_EQ(p.vertices.size(), 60u);
  ASSERT_EQ(p.faces.size(), 32u);
  EXPECT_NEAR(p.edge_mm, 25, 1e-9);
  // Circumradius a/2 * sqrt(1 + 9 phi^2) ~ 2.478 a.
  const double phi = 0.5 * (1 + std::sqrt(5.0));
  EXPECT_NEAR(p.Circumradius(), 12.5 * std::sqrt(1 + 9 * phi * phi), 1e-9);
  int edges = 0;
  for (size_t i = 0; i < p.faces.size(); ++i) {
    const auto& face = p.faces[i];
    EXPECT_EQ(face.vertex_ids.size(), i < 12 ? 5u : 6u);
    edges += static_cast<int>(face.vertex_ids.size());
    // Every edge of every face is 25 mm, and its vertices lie on its plane.
    for (size_t k = 0; k < face.vertex_ids.size(); ++k) {
      const Eigen::Vector3d& a = p.vertices[face.vertex_ids[k]];
      const Eigen::Vector3d& b = p.vertices[face.vertex_ids[(k + 1) % face.vertex_ids.size()]];
      EXPECT_NEAR((a - b).norm(), 25, 1e-9);
      EXPECT_NEAR(face.normal.dot(a), face.offset, 1e-9);
    }
    // Counter-clockwise about the outward normal.
    const Eigen::Vector3d a = p.vertices[face.vertex_ids[0]] - face.centre;
    const Eigen::Vector3d b = p.vertices[face.vertex_ids[1]] - face.centre;
    EXPECT_GT(a.cross(b).dot(face.normal), 0);
  }
  EXPECT_EQ(edges / 2, 90);  // Euler: 60 - 90 + 32 = 2
  // Pentagon inradius a / (2 tan 36°), hexagon a sqrt(3) / 2.
  EXPECT_NEAR(p.Inradius(0), 25 / (2 * std::tan(M_PI / 5)), 1e-9);
  EXPECT_NEAR(p.Inradius(12), 25 * std::sqrt(3.0) / 2, 1e-9);
}

TEST(Polyhedra, DodecahedronAndCube) {
  const Polyhedron d = Dodecahedron(30);
  EXPECT_EQ(d.vertices.size(), 20u);
  EXPECT_EQ(d.faces.size(), 12u);
  EXPECT_NEAR(d.edge_mm, 30, 1e-9);
  for (const auto& face : d.faces) EXPECT_EQ(face.vertex_ids.size(), 5u);
  const Polyhedron c = Cube(40);
  EXPECT_EQ(c.vertices.size(), 8u);
  EXPECT_EQ(c.faces.size(), 6u);
  EXPECT_NEAR(c.edge_mm, 40, 1e-9);
  EXPECT_NEAR(c.faces[0].offset, 20, 1e-9);
  for (const auto& face : c.faces) EXPECT_EQ(face.vertex_ids.size(), 4u);
}

}  // namespace
}  // namespace stereotrack::sim
