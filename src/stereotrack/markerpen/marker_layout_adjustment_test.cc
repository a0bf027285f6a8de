#include "stereotrack/markerpen/marker_layout_adjustment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>

#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

Rigid3d Align(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  Eigen::Matrix3Xd a(3, from.size()), b(3, to.size());
  for (size_t i = 0; i < from.size(); ++i) a.col(i) = from[i], b.col(i) = to[i];
  const Eigen::Matrix4d t = Eigen::umeyama(a, b, false);
  return Rigid3d(Eigen::Matrix3d(t.topLeftCorner<3, 3>()),
                 Eigen::Vector3d(t.topRightCorner<3, 1>()));
}

// 200 views of the glued pen from all sides at 0.6 m, corners with 0.05 px noise; the layout
// recovered from the nominal one.
TEST(MarkerLayoutAdjustment, RecoversTheGlueErrors) {
  const Camera camera = sim::MarkerPenCamera();
  const sim::MarkerPenScene scene(camera, sim::MarkerPenSceneOptions());
  const MarkerPenModel glued = scene.glued().Model(), nominal = scene.nominal().Model();
  Random random(4);
  std::vector<Rigid3d> truth, start;
  std::vector<LayoutObservation> observations;
  for (int f = 0; f < 200; ++f) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(random.Gaussian(), random.Gaussian(), random.Gaussian()).normalized();
    const Rigid3d pose(
        Eigen::Quaterniond(Eigen::AngleAxisd(random.Uniform(0, 2 * M_PI), axis)),
        Eigen::Vector3d(
            random.Uniform(-60, 60), random.Uniform(-40, 40), random.Uniform(550, 650)));
    truth.push_back(pose);
    const Eigen::Quaterniond nudge(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()));
    start.push_back(Rigid3d(nudge * pose.rotation, pose.translation + Eigen::Vector3d(1, -1, 2)));
    for (size_t m = 0; m < glued.ids.size(); ++m) {
      const auto& c = glued.corners[m];
      const Eigen::Vector3d centre = pose * (0.25 * (c[0] + c[1] + c[2] + c[3]));
      const Eigen::Vector3d normal = pose.rotation * (c[1] - c[0]).cross(c[3] - c[0]).normalized();
      if (std::abs(normal.dot(centre.normalized())) < 0.5) continue;  // within 60 degrees
      if (normal.dot(centre) > 0) continue;                           // facing away
      LayoutObservation o;
      o.frame = f;
      o.marker = static_cast<int>(m);
      for (int k = 0; k < 4; ++k) {
        o.corners_px[k] = camera.Project(pose * c[k]) +
                          0.05 * Eigen::Vector2d(random.Gaussian(), random.Gaussian());
      }
      observations.push_back(o);
    }
  }
  const LayoutAdjustmentResult r = AdjustMarkerLayout(camera, nominal, start, observations);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT(r.rms_px_after, 0.08);
  EXPECT_GT(r.rms_px_before, 1.0);
  // Per marker, against the truth (the two layouts aligned as wholes first).
  std::vector<Eigen::Vector3d> found, true_corners;
  for (size_t m = 0; m < glued.ids.size(); ++m) {
    for (int k = 0; k < 4; ++k)
      found.push_back(r.model.corners[m][k]), true_corners.push_back(glued.corners[m][k]);
  }
  const Rigid3d truth_from_found = Align(found, true_corners);
  double worst_mm = 0, worst_deg = 0;
  for (size_t m = 0; m < glued.ids.size(); ++m) {
    ASSERT_GE(r.frames_per_marker[m], 3) << m;
    std::vector<Eigen::Vector3d> a, b;
    for (int k = 0; k < 4; ++k) {
      a.push_back(truth_from_found * r.model.corners[m][k]);
      b.push_back(glued.corners[m][k]);
      worst_mm = std::max(worst_mm, (a.back() - b.back()).norm());
    }
    worst_deg =
        std::max(worst_deg,
                 Align(a, b).rotation.angularDistance(Eigen::Quaterniond::Identity()) * 180 / M_PI);
  }
  // The targets: 0.05 mm and 0.05 degrees per marker.
  std::cout << "layout: worst marker " << worst_mm << " mm, " << worst_deg << " deg; RMS "
            << r.rms_px_before << " -> " << r.rms_px_after << " px over " << r.observations
            << " marker views\n";
  EXPECT_LT(worst_mm, 0.05);
  EXPECT_LT(worst_deg, 0.05);
}

}  // namespace
}  // namespace stereotrack
