#include "stereotrack/estimate/multi_view_pose.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <random>

#include "stereotrack/sim/default_rig.h"

namespace stereotrack {
namespace {

// A 40 mm cube's corners and face centres: points on all sides of the object.
std::vector<Eigen::Vector3d> Points() {
  std::vector<Eigen::Vector3d> points;
  for (double x : {-20.0, 20.0}) {
    for (double y : {-20.0, 20.0}) {
      for (double z : {-20.0, 20.0}) points.emplace_back(x, y, z);
    }
  }
  for (int k = 0; k < 3; ++k) {
    for (double s : {-20.0, 20.0}) points.push_back(s * Eigen::Vector3d::Unit(k));
  }
  return points;
}

// The views of `points` under cam_from_object from the left camera and, with `stereo`, a right
// camera 250 mm to the right turned in towards the object 600 mm away; pixel noise `sigma_px`.
std::vector<PoseView> Views(const Rigid3d& cam_from_object,
                            bool stereo,
                            double sigma_px,
                            std::mt19937* random) {
  const Camera camera = sim::MarkerPenCamera();
  std::vector<Rigid3d> view_from_reference = {Rigid3d()};
  if (stereo) {
    const Rigid3d reference_from_right(
        Eigen::Quaterniond(Eigen::AngleAxisd(-std::atan(250.0 / 600), Eigen::Vector3d::UnitY())),
        Eigen::Vector3d(250, 0, 0));
    view_from_reference.push_back(reference_from_right.Inverse());
  }
  std::normal_distribution<double> noise(0, sigma_px);
  std::vector<PoseView> views;
  for (const Rigid3d& v : view_from_reference) {
    PoseView view{camera, v, {}, {}};
    for (const Eigen::Vector3d& x : Points()) {
      view.object.push_back(x);
      view.image.push_back(camera.Project(v * (cam_from_object * x)) +
                           Eigen::Vector2d(noise(*random), noise(*random)));
    }
    views.push_back(view);
  }
  return views;
}

const Rigid3d kTruth(Eigen::Quaterniond(Eigen::AngleAxisd(0.6,
                                                          Eigen::Vector3d(1, 2, 3).normalized())),
                     Eigen::Vector3d(10, -20, 600));

TEST(MultiViewPose, RecoversThePoseFromBothViewsOfExactPixels) {
  std::mt19937 random(1);
  const std::vector<PoseView> views = Views(kTruth, true, 0.0, &random);
  const Rigid3d start(
      kTruth.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())),
      kTruth.translation + Eigen::Vector3d(5, -3, 20));
  const MultiViewPose pose = RefineMultiViewPose(views, start);
  EXPECT_LT((pose.reference_from_object.translation - kTruth.translation).norm(), 1e-6);
  EXPECT_LT(pose.reference_from_object.rotation.angularDistance(kTruth.rotation), 1e-9);
  EXPECT_LT(pose.rms_px, 1e-6);
  ASSERT_EQ(pose.residuals.size(), 2u);
  EXPECT_EQ(pose.residuals[1].size(), Points().size());
  EXPECT_LT(MultiViewRms(views, pose.reference_from_object), 1e-6);
}

TEST(MultiViewPose, OneViewAgreesWithOpenCvsRefinement) {
  std::mt19937 random(2);
  const std::vector<PoseView> views = Views(kTruth, false, 0.3, &random);
  const MultiViewPose pose = RefineMultiViewPose(views, kTruth);
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (size_t i = 0; i < views[0].object.size(); ++i) {
    object.emplace_back(views[0].object[i].x(), views[0].object[i].y(), views[0].object[i].z());
    image.emplace_back(views[0].image[i].x(), views[0].image[i].y());
  }
  const Eigen::AngleAxisd a(kTruth.rotation);
  cv::Mat rvec, tvec;
  cv::eigen2cv(Eigen::Vector3d(a.angle() * a.axis()), rvec);
  cv::eigen2cv(kTruth.translation, tvec);
  const Camera& camera = views[0].camera;
  cv::solvePnPRefineLM(
      object,
      image,
      cv::Mat(camera.CameraMatrix()),
      camera.DistortionCoeffs(),
      rvec,
      tvec,
      cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-12));
  EXPECT_NEAR(pose.reference_from_object.translation.x(), tvec.at<double>(0), 1e-4);
  EXPECT_NEAR(pose.reference_from_object.translation.y(), tvec.at<double>(1), 1e-4);
  EXPECT_NEAR(pose.reference_from_object.translation.z(), tvec.at<double>(2), 1e-3);
}

TEST(MultiViewPose, TheCovarianceMatchesTheScatterAndTheSecondViewNarrowsIt) {
  // 200 noisy trials: the predicted standard deviation of a point 80 mm off the object's
  // centre (a pen tip) against the spread of its estimates, one view and two.
  const Eigen::Vector3d tip(0, 0, -80);
  double mono_depth_sigma = 0;
  for (bool stereo : {false, true}) {
    std::mt19937 random(stereo ? 3 : 4);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero(), predicted;
    const int trials = 200;
    for (int t = 0; t < trials; ++t) {
      const MultiViewPose pose = RefineMultiViewPose(Views(kTruth, stereo, 0.2, &random), kTruth);
      const Eigen::Vector3d x = pose.reference_from_object * tip - kTruth * tip;
      sum += x;
      sum2 += x.cwiseProduct(x);
      if (t == 0) predicted = PointSigma(pose, tip);
    }
    const Eigen::Vector3d scatter = (sum2 / trials - (sum / trials).cwiseAbs2()).cwiseSqrt();
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(predicted[k], scatter[k], 0.35 * scatter[k])
          << "stereo " << stereo << " axis " << k;
    }
    if (stereo) {
      EXPECT_LT(scatter.z(), 0.5 * mono_depth_sigma);
    } else {
      mono_depth_sigma = scatter.z();
    }
  }
}

}  // namespace
}  // namespace stereotrack
