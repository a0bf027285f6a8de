// PhotometricLinkTest on a rendered room pair: two pixels of the table top link under the
// table's true plane, and not under that plane moved by a few cm or under the floor's plane;
// bare images link under any plane.

#include "stereotrack/planes/photometric_links.h"

#include <gtest/gtest.h>

#include <map>
#include <opencv2/imgproc.hpp>
#include <string>

#include "stereotrack/planes/planes_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

class PhotometricLinks : public ::testing::Test {
 protected:
  void SetUp() override {
    // Rendered once for all the tests.
    static const StereoFrame frame = sim::RenderStereoSequence(
        rig_, [&](double t) { return scene_.SceneAt(t); }, 30.0, 0, 1, 1)[0];
    cv::cvtColor(frame.left, left_, cv::COLOR_BGR2GRAY);
    cv::cvtColor(frame.right, right_, cv::COLOR_BGR2GRAY);
    for (const sim::TruthPlane& truth : scene_.planes()) {
      Plane plane;
      scene_.PlaneInRig(truth, 0, &plane.normal, &plane.d);
      planes_[truth.name] = plane;
      ids_[truth.name] = truth.id;
    }
    // The segment of 100 px on the table top with the most textured samples.
    ASSERT_GE(FindTexturedTableSegment(), 8) << "no textured segment on the table";
  }

  // Textured 7x7 patches (grey-level spread >= 4) every 5 px along the row from a to b.
  int Textured(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    int count = 0;
    for (double x = a.x() + 5; x < b.x(); x += 5) {
      cv::Scalar mean, spread;
      cv::meanStdDev(left_(cv::Rect(static_cast<int>(x) - 3, static_cast<int>(a.y()) - 3, 7, 7)),
                     mean,
                     spread);
      count += spread[0] >= 4;
    }
    return count;
  }

  // Sets a_ and b_ to the ends of the segment along a row (every 10th) that sees only the
  // table and has the most textured samples; their count.
  int FindTexturedTableSegment() {
    int best = -1;
    for (int y = 20; y < left_.rows - 20; y += 10) {
      std::vector<Eigen::Vector2d> row;
      for (int x = 20; x < left_.cols - 20; ++x) row.push_back({x, y});
      const std::vector<int> seen = scene_.PlanesSeenAt(0, row);
      for (size_t start = 0; start + 100 < row.size(); start += 20) {
        bool table = true;
        for (size_t i = start; i <= start + 100 && table; ++i) table = seen[i] == ids_["table"];
        if (!table) continue;
        const int textured = Textured(row[start], row[start + 100]);
        if (textured > best) {
          best = textured;
          a_ = row[start];
          b_ = row[start + 100];
        }
      }
    }
    return best;
  }

  bool Link(const Plane& plane) const {
    const std::vector<Eigen::Vector2d> pixels = {a_, b_};
    const std::vector<Eigen::Vector2d> undistorted = {rig_.left().UndistortPoint(a_),
                                                      rig_.left().UndistortPoint(b_)};
    return PhotometricLinkTest(left_, right_, rig_, pixels, undistorted)(plane, 0, 1);
  }

  const StereoRig rig_ = sim::DefaultStereoRig();
  const sim::PlanesScene scene_{rig_, sim::PlanesSceneOptions()};
  cv::Mat left_, right_;
  std::map<std::string, Plane> planes_;
  std::map<std::string, int> ids_;
  Eigen::Vector2d a_, b_;
};

TEST_F(PhotometricLinks, HoldUnderTheTrueSurfaceOnly) {
  const Plane table = planes_["table"];
  EXPECT_TRUE(Link(table));
  // The plane 15 cm further off or nearer moves the right pixel of the segment's middle by a
  // few px; a 7x7 patch test at NCC 0.5 tells that, not a pixel or so (the texture's patches
  // are large, its edges sharp).
  const auto right_pixel = [&](const Plane& plane) {
    const Eigen::Vector3d ray = rig_.left().UndistortPoint(0.5 * (a_ + b_)).homogeneous();
    return rig_.right().Project(rig_.right_from_left() *
                                (ray * (-plane.d / plane.normal.dot(ray))));
  };
  Plane moved = table;
  for (const double offset : {150.0, -150.0}) {
    moved.d = table.d + offset;
    EXPECT_GT((right_pixel(moved) - right_pixel(table)).norm(), 2.5) << offset;
    EXPECT_FALSE(Link(moved)) << offset;
  }
  EXPECT_FALSE(Link(planes_["floor"]));
  // The opposite orientation of the same plane is the same plane.
  EXPECT_TRUE(Link(Plane{-table.normal, -table.d}));
}

TEST_F(PhotometricLinks, BareImagesSayNothingAgainstALink) {
  left_.setTo(128);
  right_.setTo(128);
  EXPECT_TRUE(Link(planes_["floor"]));
  EXPECT_TRUE(Link(planes_["table"]));
}

TEST_F(PhotometricLinks, BadInput) {
  const std::vector<Eigen::Vector2d> pixels = {a_}, none;
  cv::Mat colour;
  cv::cvtColor(left_, colour, cv::COLOR_GRAY2BGR);
  EXPECT_THROW(PhotometricLinkTest(colour, right_, rig_, pixels, pixels), InternalError);
  EXPECT_THROW(PhotometricLinkTest(left_, right_, rig_, pixels, none), InternalError);
  PhotometricLinkOptions options;
  options.half_size = 0;
  EXPECT_THROW(PhotometricLinkTest(left_, right_, rig_, pixels, pixels, options), Error);
}

}  // namespace
}  // namespace stereotrack
