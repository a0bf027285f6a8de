#include "stereotrack/ball/goal_file.h"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <opencv2/core/eigen.hpp>

#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/file_storage_reader.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A rotation written to three digits (as people copy one) is up to ~1e-3 from orthonormal;
// beyond this it is no rotation at all.
constexpr double kMaxRotationError = 1e-2;

// The 4x4 `key` as a rigid transform: a rotation within kMaxRotationError of orthonormal (|R
// R^T - I|) is taken as the nearest rotation, with a warning saying how far off it was.
Rigid3d ReadRigid(const FileStorageReader& reader, const std::string& key) {
  Eigen::Matrix4d m;
  cv::cv2eigen(reader.Matrix(key, 4, 4), m);
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double error = (r * r.transpose() - Eigen::Matrix3d::Identity()).norm();
  THROW_CHECK((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() < 1e-9,
              "{}: {} must be a rigid transform: its last row must be 0 0 0 1",
              reader.path(),
              key);
  THROW_CHECK(error < kMaxRotationError && r.determinant() > 0,
              "{}: {} must be a rigid transform (a rotation, a translation in mm, last row 0 0 0 "
              "1): its rotation is {:.3g} from orthonormal (|R R^T - I|; at most {} is taken as "
              "rounding){}",
              reader.path(),
              key,
              error,
              kMaxRotationError,
              r.determinant() > 0 ? "" : " and it mirrors (determinant < 0)");
  if (error > 1e-6) {
    spdlog::warn(
        "{}: {}'s rotation is {:.2g} from orthonormal (rounded values?); the nearest rotation "
        "is used",
        reader.path(),
        key,
        error);
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return Rigid3d(Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose()),
                 m.topRightCorner<3, 1>());
}

double RealOr(const FileStorageReader& reader, const std::string& key, double fallback) {
  return reader.Has(key) ? reader.Real(key) : fallback;
}

}  // namespace

GoalDescription ReadGoalFile(const std::string& path) {
  const FileStorageReader reader(path);
  GoalDescription goal;
  goal.goal_from_rig = ReadRigid(reader, "goal_from_rig");
  goal.goal_width_mm = reader.Real("goal_width_mm");
  goal.goal_height_mm = reader.Real("goal_height_mm");
  goal.ball_diameter_mm = reader.Real("ball_diameter_mm");
  const cv::Mat pivot = reader.Matrix("arm_pivot_mm", 1, 3);
  goal.arm_pivot_mm =
      Eigen::Vector3d(pivot.at<double>(0), pivot.at<double>(1), pivot.at<double>(2));
  goal.arm_length_mm = reader.Real("arm_length_mm");
  goal.arm_max_speed_deg_s = reader.Real("arm_max_speed_deg_s");
  goal.arm_max_accel_deg_s2 = reader.Real("arm_max_accel_deg_s2");
  goal.ball_mass_kg = RealOr(reader, "ball_mass_kg", goal.ball_mass_kg);
  goal.ball_drag_coefficient = RealOr(reader, "ball_drag_coefficient", goal.ball_drag_coefficient);
  goal.ball_restitution = RealOr(reader, "ball_restitution", goal.ball_restitution);
  goal.ball_bounce_friction = RealOr(reader, "ball_bounce_friction", goal.ball_bounce_friction);
  goal.arm_home_deg = RealOr(reader, "arm_home_deg", goal.arm_home_deg);
  goal.Check(path);
  return goal;
}

void WriteGoalFile(const std::string& path, const GoalDescription& goal) {
  AtomicFileStorage file(path);
  cv::FileStorage& fs = file.storage();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topRows<3>() = goal.goal_from_rig.ToMatrix();
  cv::Mat goal_from_rig;
  cv::eigen2cv(m, goal_from_rig);
  const Eigen::Vector3d& p = goal.arm_pivot_mm;
  fs << "goal_from_rig" << goal_from_rig << "goal_width_mm" << goal.goal_width_mm
     << "goal_height_mm" << goal.goal_height_mm << "ball_diameter_mm" << goal.ball_diameter_mm
     << "ball_mass_kg" << goal.ball_mass_kg << "ball_drag_coefficient" << goal.ball_drag_coefficient
     << "ball_restitution" << goal.ball_restitution << "ball_bounce_friction"
     << goal.ball_bounce_friction << "arm_pivot_mm" << cv::Mat(cv::Matx13d(p.x(), p.y(), p.z()))
     << "arm_length_mm" << goal.arm_length_mm << "arm_max_speed_deg_s" << goal.arm_max_speed_deg_s
     << "arm_max_accel_deg_s2" << goal.arm_max_accel_deg_s2 << "arm_home_deg" << goal.arm_home_deg;
  file.Commit();
}

}  // namespace stereotrack
