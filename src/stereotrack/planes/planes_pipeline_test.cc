// The planes pipeline on rendered room scenes (`stereotrack simulate planes`): the figures the
// issue asks of the default method, the baseline beside it, and bad input.

#include "stereotrack/planes/planes_pipeline.h"

#include <gtest/gtest.h>

#include <iostream>

#include "stereotrack/planes/planes_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"

namespace stereotrack {
namespace {

struct PlaneScore {
  std::string name;
  double distance_mm = 0;
  bool found = false;
  double normal_deg = 0;
  double offset_mm = 0;
  /// Share of the found plane's inliers whose pixel sees this surface.
  double precision = 0;
  int inliers = 0;
};

// Each visible truth plane against the found plane nearest to it (in angle, then offset).
std::vector<PlaneScore> Score(const sim::PlanesScene& scene, const PlanesResult& result) {
  std::vector<Eigen::Vector2d> pixels;
  for (const StereoMatch& m : result.matches) pixels.push_back(m.left_px);
  const std::vector<int> seen = scene.PlanesSeenAt(result.time_s, pixels);
  const std::vector<double> visible = scene.VisibleFractions(result.time_s);
  std::vector<PlaneScore> scores;
  for (const sim::TruthPlane& truth : scene.planes()) {
    if (visible[truth.id] < 0.02) continue;
    PlaneScore score;
    score.name = truth.name;
    Plane plane;
    scene.PlaneInRig(truth, result.time_s, &plane.normal, &plane.d);
    score.distance_mm = plane.d;
    int best = -1;
    for (size_t k = 0; k < result.planes.size(); ++k) {
      const Plane& found = result.planes[k].plane;
      if (found.normal.dot(plane.normal) <= 0 || PlaneAngleDeg(found, plane) > 5 ||
          std::abs(found.d - plane.d) > 0.05 * plane.d) {
        continue;
      }
      if (best < 0 || std::abs(found.d - plane.d) < std::abs(result.planes[best].plane.d - plane.d))
        best = static_cast<int>(k);
    }
    if (best >= 0) {
      score.found = true;
      score.normal_deg = PlaneAngleDeg(result.planes[best].plane, plane);
      score.offset_mm = result.planes[best].plane.d - plane.d;
      int on = 0;
      for (size_t i = 0; i < result.matches.size(); ++i) {
        if (result.matches[i].plane != best) continue;
        ++score.inliers;
        on += seen[i] == truth.id;
      }
      score.precision = score.inliers > 0 ? static_cast<double>(on) / score.inliers : 0;
    }
    scores.push_back(score);
  }
  return scores;
}

void Print(const std::string& method, const std::vector<PlaneScore>& scores) {
  for (const PlaneScore& s : scores) {
    std::cout << method << " " << s.name << " at " << s.distance_mm
              << " mm: " << (s.found ? "found" : "MISSED") << ", normal " << s.normal_deg
              << " deg, offset " << s.offset_mm << " mm, precision " << s.precision << " of "
              << s.inliers << "\n";
  }
}

TEST(PlanesPipeline, FindsTheRoomsPlanesOnRenderedFrames) {
  const StereoRig rig = sim::DefaultStereoRig();
  const sim::PlanesScene scene(rig, sim::PlanesSceneOptions());
  const std::vector<StereoFrame> frames = sim::RenderStereoSequence(
      rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 0, 2, 1);
  for (const std::string method : {"default", "baseline"}) {
    std::unique_ptr<PlanesPipeline> pipeline = CreatePlanesPipeline(method, rig);
    for (const StereoFrame& frame : {frames[0], frames[1]}) {
      const PlanesResult result = pipeline->Process(frame);
      const std::vector<PlaneScore> scores = Score(scene, result);
      Print(method, scores);
      if (method != "default") continue;
      ASSERT_TRUE(result.found) << result.message;
      for (const PlaneScore& s : scores) {
        if (s.distance_mm > 3000) continue;
        ASSERT_TRUE(s.found) << s.name;
        EXPECT_LE(s.normal_deg, 1.0) << s.name;
        EXPECT_LE(std::abs(s.offset_mm), 0.01 * s.distance_mm) << s.name;
        EXPECT_GE(s.precision, 0.95) << s.name;
      }
    }
  }
}

TEST(PlanesPipeline, TheEpipolarSearchAddsCorrectMatches) {
  const StereoRig rig = sim::DefaultStereoRig();
  const sim::PlanesScene scene(rig, sim::PlanesSceneOptions());
  const StereoFrame frame = sim::RenderStereoSequence(
      rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 0, 1, 1)[0];
  PlanesOptions options;
  const PlanesResult plain = CreatePlanesPipeline("default", rig, options)->Process(frame);
  options.epipolar_search = true;
  const PlanesResult searched = CreatePlanesPipeline("default", rig, options)->Process(frame);
  EXPECT_EQ(plain.searched_matches, 0);
  EXPECT_GT(searched.searched_matches, 200);
  EXPECT_GT(searched.matches.size(), plain.matches.size() + 200);
  // The searched matches (hamming -1) lie on the surfaces they see nearly as often as the
  // descriptor matches do: the share within 1 % of the depth of the true plane at their pixel.
  auto on_their_planes = [&](bool found_by_search) {
    std::vector<Eigen::Vector2d> pixels;
    std::vector<Eigen::Vector3d> points;
    for (const StereoMatch& m : searched.matches) {
      if ((m.hamming < 0) != found_by_search || !m.triangulated) continue;
      pixels.push_back(m.left_px);
      points.push_back(m.point_mm);
    }
    const std::vector<int> seen = scene.PlanesSeenAt(frame.time_s, pixels);
    int on = 0, known = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      if (seen[i] < 0) continue;
      ++known;
      Eigen::Vector3d n;
      double d = 0;
      scene.PlaneInRig(scene.planes()[seen[i]], frame.time_s, &n, &d);
      on += std::abs(n.dot(points[i]) + d) < 0.01 * points[i].z();
    }
    EXPECT_GT(known, 100);
    return known > 0 ? static_cast<double>(on) / known : 0.0;
  };
  const double by_search = on_their_planes(true), by_descriptor = on_their_planes(false);
  std::cout << "on their planes: searched " << by_search << ", descriptor " << by_descriptor
            << "\n";
  EXPECT_GE(by_search, 0.9);
  EXPECT_GE(by_search, by_descriptor - 0.05);
  for (const PlaneScore& s : Score(scene, searched)) {
    if (s.distance_mm > 3000) continue;
    EXPECT_TRUE(s.found) << s.name;
    EXPECT_LE(s.normal_deg, 1.0) << s.name;
  }
}

TEST(PlanesPipeline, IdsStayAndClassesFollowTheFloor) {
  const StereoRig rig = sim::DefaultStereoRig();
  const sim::PlanesScene scene(rig, sim::PlanesSceneOptions());
  const std::vector<StereoFrame> frames = sim::RenderStereoSequence(
      rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 0, 2, 1);
  std::unique_ptr<PlanesPipeline> pipeline = CreatePlanesPipeline("default", rig);
  const PlanesResult first = pipeline->Process(frames[0]);
  const PlanesResult second = pipeline->Process(frames[1]);
  ASSERT_TRUE(first.found && second.found);
  int floors = 0;
  for (const FoundPlane& p : second.planes) {
    floors += p.kind == "floor";
    EXPECT_GT(p.area_mm2, 0);
    EXPECT_GE(p.hull_mm.size(), 3u);
  }
  EXPECT_EQ(floors, 1);
  // The largest plane keeps its id from one frame to the next (the rig barely moved).
  EXPECT_EQ(first.planes[0].id, second.planes[0].id);
}

// Corners prepared ahead (for the pair after the one in hand, and for one never processed)
// give exactly the results of pairs processed one at a time.
TEST(PlanesPipeline, LookAheadChangesNothing) {
  const StereoRig rig = sim::DefaultStereoRig();
  const sim::PlanesScene scene(rig, sim::PlanesSceneOptions());
  const std::vector<StereoFrame> frames = sim::RenderStereoSequence(
      rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 0, 2, 1);
  std::unique_ptr<PlanesPipeline> alone = CreatePlanesPipeline("default", rig);
  std::unique_ptr<PlanesPipeline> ahead = CreatePlanesPipeline("default", rig);
  StereoFrame never = frames[0];
  never.left = frames[0].left.clone();
  never.right = frames[0].right.clone();
  std::vector<PlanesResult> expected, found;
  for (const StereoFrame& frame : frames) expected.push_back(alone->Process(frame));
  ahead->Prepare(frames[1]);
  found.push_back(ahead->Process(frames[0]));  // not prepared
  ahead->Prepare(never);
  found.push_back(ahead->Process(frames[1]));  // prepared two calls before
  for (size_t k = 0; k < frames.size(); ++k) {
    ASSERT_TRUE(expected[k].found);
    ASSERT_EQ(found[k].matches.size(), expected[k].matches.size()) << "pair " << k;
    for (size_t i = 0; i < found[k].matches.size(); ++i) {
      EXPECT_EQ(found[k].matches[i].right_px, expected[k].matches[i].right_px);
    }
    ASSERT_EQ(found[k].planes.size(), expected[k].planes.size()) << "pair " << k;
    for (size_t i = 0; i < found[k].planes.size(); ++i) {
      EXPECT_EQ(found[k].planes[i].id, expected[k].planes[i].id);
      EXPECT_EQ(found[k].planes[i].plane.normal, expected[k].planes[i].plane.normal);
      EXPECT_EQ(found[k].planes[i].plane.d, expected[k].planes[i].plane.d);
    }
  }
}

TEST(PlanesPipeline, BadInput) {
  const StereoRig rig = sim::DefaultStereoRig();
  StereoFrame frame;
  frame.left = cv::Mat(rig.image_size(), CV_8UC3, cv::Scalar(90, 90, 90));
  frame.right = cv::Mat(100, 100, CV_8UC3, cv::Scalar(90, 90, 90));
  for (const std::string method : {"default", "baseline"}) {
    std::unique_ptr<PlanesPipeline> pipeline = CreatePlanesPipeline(method, rig);
    EXPECT_THROW(pipeline->Process(frame), Error);
    // A textureless pair: no planes, a message, no crash.
    StereoFrame grey = frame;
    grey.right = frame.left.clone();
    const PlanesResult result = pipeline->Process(grey);
    EXPECT_FALSE(result.found);
    EXPECT_FALSE(result.message.empty());
  }
  EXPECT_THROW(CreatePlanesPipeline("fast", rig), Error);
}

}  // namespace
}  // namespace stereotrack
