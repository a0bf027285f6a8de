#include "stereotrack/markerpen/markerpen_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "stereotrack/detect/aruco.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"

namespace stereotrack::sim {
namespace {

TEST(MarkerPenScene, LayoutHas31MarkersAndTheGlueErrorsAreSmall) {
  const MarkerPenScene scene(MarkerPenCamera(), MarkerPenSceneOptions());
  ASSERT_EQ(scene.glued().ids.size(), 31u);
  EXPECT_EQ(scene.glued().ids.front(), 1);
  EXPECT_EQ(scene.glued().ids.back(), 31);
  double largest = 0;
  for (size_t m = 0; m < 31; ++m) {
    for (int c = 0; c < 4; ++c) {
      const double moved = (scene.glued().corners[m][c] - scene.nominal().corners[m][c]).norm();
      largest = std::max(largest, moved);
      // Corners stay on their face's plane.
      const auto& face = scene.body().faces[scene.glued().faces[m]];
      EXPECT_NEAR(face.normal.dot(scene.glued().corners[m][c]), face.offset, 1e-9);
    }
    EXPECT_NEAR((scene.glued().corners[m][1] - scene.glued().corners[m][0]).norm(), 22.0, 1e-9);
  }
  EXPECT_GT(largest, 0.05);
  EXPECT_LT(largest, 0.3 * std::sqrt(2.0) + 11 * std::sqrt(2.0) * 0.5 * M_PI / 180 + 1e-9);
}

TEST(MarkerPenScene, PivotKeepsTheTipStill) {
  MarkerPenSceneOptions options;
  options.motion = "pivot";
  const MarkerPenScene scene(MarkerPenCamera(), options);
  const Eigen::Vector3d tip0 = scene.CamFromPen(0.0) * scene.glued().tip_mm;
  for (double t : {0.5, 1.3, 2.9}) {
    EXPECT_LT((scene.CamFromPen(t) * scene.glued().tip_mm - tip0).norm(), 1e-9);
    EXPECT_GT(scene.CamFromPen(t).rotation.angularDistance(scene.CamFromPen(0).rotation), 0.01);
  }
}

// OpenCV's detector, on the rendered image, finds the visible markers with the right ids, and
// their centres (where the diagonals of the refined corners cross, which cancels a symmetric
// corner bias) where the truth projects them.
TEST(MarkerPenScene, RenderedMarkersAreDetectedWhereTheTruthProjectsThem) {
  const Camera camera = MarkerPenCamera();
  const MarkerPenScene scene(camera, MarkerPenSceneOptions());
  RenderOptions options;
  options.read_noise_dn = 0;
  options.shot_noise = 0;
  const cv::Mat image =
      Renderer(camera, options).Render([&](double t) { return scene.SceneAt(t); }, 0.0, {}, 1);
  const Rigid3d cam_from_pen = scene.CamFromPen(0.0);
  ASSERT_TRUE(scene.InView(cam_from_pen));
  const MarkerDetections found = ArucoDetector("DICT_4X4_50", true).Detect(image);
  EXPECT_GE(static_cast<int>(found.ids.size()), scene.VisibleMarkers(cam_from_pen));
  double worst = 0;
  for (size_t d = 0; d < found.ids.size(); ++d) {
    const auto it = std::find(scene.glued().ids.begin(), scene.glued().ids.end(), found.ids[d]);
    ASSERT_NE(it, scene.glued().ids.end()) << "unknown id " << found.ids[d];
    const auto& corners = scene.glued().corners[it - scene.glued().ids.begin()];
    const Eigen::Vector3d centre = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
    const Eigen::Vector2d truth = camera.Project(cam_from_pen * centre);
    // Diagonals c0-c2 and c1-c3 in homogeneous form.
    auto h = [&](int c) {
      return Eigen::Vector3d(found.corners[d][c].x, found.corners[d][c].y, 1.0);
    };
    const Eigen::Vector3d crossing = h(0).cross(h(2)).cross(h(1).cross(h(3)));
    const auto& face = scene.body().faces[scene.glued().faces[it - scene.glued().ids.begin()]];
    const Eigen::Vector3d normal = cam_from_pen.rotation * face.normal;
    const double cos_view = normal.dot(-(cam_from_pen * face.centre).normalized());
    if (cos_view > 0.75) worst = std::max(worst, (crossing.hnormalized() - truth).norm());
  }
  // Markers within 40 degrees of face-on: measured 0.06 px face-on, up to 0.2 px at 40
  // degrees. (Steeper ones are detected too, but OpenCV's subpixel refinement can pull their
  // corners a pixel or more towards the neighbouring face's edge.)
  EXPECT_LT(worst, 0.25);
}

}  // namespace
}  // namespace stereotrack::sim
