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

// Frames of the glued pen turned every way at 0.6 m, seen by `cameras` (cam_from_ref each);
// each marker facing a camera within `max_angle_deg` of its normal gives a view whose corners
// have 0.05 px of noise. The starting poses are off by 0.01 rad and 2.4 mm.
struct SimulatedViews {
  std::vector<Rigid3d> start;
  std::vector<LayoutObservation> observations;
};

SimulatedViews SimulateViews(const std::vector<Camera>& cameras,
                             const std::vector<Rigid3d>& cam_from_ref,
                             const MarkerPenModel& glued,
                             int frames,
                             double max_angle_deg) {
  Random random(4);
  SimulatedViews views;
  for (int f = 0; f < frames; ++f) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(random.Gaussian(), random.Gaussian(), random.Gaussian()).normalized();
    const Rigid3d ref_from_pen(
        Eigen::Quaterniond(Eigen::AngleAxisd(random.Uniform(0, 2 * M_PI), axis)),
        Eigen::Vector3d(
            random.Uniform(-60, 60), random.Uniform(-40, 40), random.Uniform(550, 650)));
    const Eigen::Quaterniond nudge(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()));
    views.start.push_back(Rigid3d(nudge * ref_from_pen.rotation,
                                  ref_from_pen.translation + Eigen::Vector3d(1, -1, 2)));
    for (size_t cam = 0; cam < cameras.size(); ++cam) {
      const Rigid3d pose = cam_from_ref[cam] * ref_from_pen;
      for (size_t m = 0; m < glued.ids.size(); ++m) {
        const auto& c = glued.corners[m];
        const Eigen::Vector3d centre = pose * (0.25 * (c[0] + c[1] + c[2] + c[3]));
        // Outward: the corners run clockwise seen from outside.
        const Eigen::Vector3d outward =
            pose.rotation * (c[3] - c[0]).cross(c[1] - c[0]).normalized();
        if (-outward.dot(centre.normalized()) < std::cos(max_angle_deg * M_PI / 180)) continue;
        LayoutObservation o;
        o.frame = f;
        o.marker = static_cast<int>(m);
        o.camera = static_cast<int>(cam);
        for (int k = 0; k < 4; ++k) {
          o.corners_px[k] = cameras[cam].Project(pose * c[k]) +
                            0.05 * Eigen::Vector2d(random.Gaussian(), random.Gaussian());
        }
        views.observations.push_back(o);
      }
    }
  }
  return views;
}

// Per marker, against the truth (the two layouts aligned as wholes first): the worst corner
// (mm) and the worst turn (degrees).
std::pair<double, double> WorstMarkerError(const LayoutAdjustmentResult& r,
                                           const MarkerPenModel& glued) {
  std::vector<Eigen::Vector3d> found, true_corners;
  for (size_t m = 0; m < glued.ids.size(); ++m) {
    for (int k = 0; k < 4; ++k)
      found.push_back(r.model.corners[m][k]), true_corners.push_back(glued.corners[m][k]);
  }
  const Rigid3d truth_from_found = Align(found, true_corners);
  double worst_mm = 0, worst_deg = 0;
  for (size_t m = 0; m < glued.ids.size(); ++m) {
    EXPECT_GE(r.frames_per_marker[m], 3) << m;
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
  return {worst_mm, worst_deg};
}

// 200 views of the glued pen from all sides, within 60 degrees of each marker's normal; the
// layout recovered from the nominal one.
TEST(MarkerLayoutAdjustment, RecoversTheGlueErrors) {
  const Camera camera = sim::MarkerPenCamera();
  const sim::MarkerPenScene scene(camera, sim::MarkerPenSceneOptions());
  const MarkerPenModel glued = scene.glued().Model(), nominal = scene.nominal().Model();
  const SimulatedViews views = SimulateViews({camera}, {Rigid3d()}, glued, 200, 60);
  const LayoutAdjustmentResult r =
      AdjustMarkerLayout(camera, nominal, views.start, views.observations);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT(r.rms_px_after, 0.08);
  EXPECT_GT(r.rms_px_before, 1.0);
  EXPECT_EQ(r.oblique_views, 0);
  const auto [worst_mm, worst_deg] = WorstMarkerError(r, glued);
  // The targets: 0.05 mm and 0.05 degrees per marker.
  std::cout << "layout: worst marker " << worst_mm << " mm, " << worst_deg << " deg; RMS "
            << r.rms_px_before << " -> " << r.rms_px_after << " px over " << r.observations
            << " marker views\n";
  EXPECT_LT(worst_mm, 0.05);
  EXPECT_LT(worst_deg, 0.05);
}

// Two cameras 250 mm apart, the right one turned to look at the pen, 100 frames with views up
// to 85 degrees: those beyond 75 are left out (and counted), and the layout is recovered as
// well from half the frames.
TEST(MarkerLayoutAdjustment, RecoversTheGlueErrorsFromTwoCameras) {
  const Camera camera = sim::MarkerPenCamera();
  const sim::MarkerPenScene scene(camera, sim::MarkerPenSceneOptions());
  const MarkerPenModel glued = scene.glued().Model(), nominal = scene.nominal().Model();
  const Rigid3d right_from_left(
      Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(250, 600), Eigen::Vector3d::UnitY())),
      Eigen::Vector3d::Zero());
  const Rigid3d shifted(Eigen::Quaterniond::Identity(), Eigen::Vector3d(-250, 0, 0));
  const std::vector<Rigid3d> cam_from_ref = {Rigid3d(), right_from_left * shifted};
  const SimulatedViews views = SimulateViews({camera, camera}, cam_from_ref, glued, 100, 85);
  const LayoutAdjustmentResult r =
      AdjustMarkerLayout({camera, camera}, cam_from_ref, nominal, views.start, views.observations);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_GT(r.oblique_views, 0);
  EXPECT_EQ(r.observations + r.oblique_views, static_cast<int>(views.observations.size()));
  EXPECT_LT(r.rms_px_after, 0.08);
  const auto [worst_mm, worst_deg] = WorstMarkerError(r, glued);
  std::cout << "layout, two cameras: worst marker " << worst_mm << " mm, " << worst_deg
            << " deg over " << r.observations << " views (" << r.oblique_views << " too oblique)\n";
  EXPECT_LT(worst_mm, 0.05);
  EXPECT_LT(worst_deg, 0.05);
  // A view from a camera the rig does not have: a message, no layout.
  std::vector<LayoutObservation> stray = views.observations;
  stray[0].camera = 2;
  EXPECT_FALSE(
      AdjustMarkerLayout({camera, camera}, cam_from_ref, nominal, views.start, stray).success);
}

}  // namespace
}  // namespace stereotrack
