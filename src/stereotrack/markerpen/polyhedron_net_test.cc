#include "stereotrack/markerpen/polyhedron_net.h"

#include <gtest/gtest.h>

namespace stereotrack::sim {
namespace {

TEST(PolyhedronNet, UnfoldsEveryBodyAtTrueSize) {
  for (const Polyhedron& body : {TruncatedIcosahedron(25), Dodecahedron(25), Cube(25)}) {
    const PolyhedronNet net = UnfoldPolyhedron(body);
    ASSERT_EQ(net.outlines.size(), body.faces.size());
    for (size_t f = 0; f < body.faces.size(); ++f) {
      const std::vector<Eigen::Vector2d>& o = net.outlines[f];
      for (size_t k = 0; k < o.size(); ++k) {
        // Every edge keeps its length; every point lies on the sheet.
        EXPECT_NEAR((o[(k + 1) % o.size()] - o[k]).norm(), 25.0, 1e-9);
        EXPECT_GE(o[k].minCoeff(), 0.0);
        EXPECT_LE(o[k].x(), net.size.x());
        EXPECT_LE(o[k].y(), net.size.y());
      }
    }
    EXPECT_TRUE(net.joined) << body.faces.size() << " faces";
  }
}

}  // namespace
}  // namespace stereotrack::sim
