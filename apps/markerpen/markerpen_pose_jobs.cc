#include "markerpen/markerpen_pose_jobs.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core/eigen.hpp>

#include "stereotrack/estimate/rigid_alignment.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/file_storage_reader.h"
#include "stereotrack/io/pose_csv.h"
#include "stereotrack/markerpen/hand_eye.h"
#include "stereotrack/markerpen/markerpen_file.h"
#include "stereotrack/markerpen/pose_pivot.h"
#include "stereotrack/markerpen/teach_path.h"
#include "stereotrack/markerpen/ur_script.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {
namespace {

// The rows with found = 1 of a `markerpen track` CSV: time and cam_from_pen.
std::vector<std::pair<double, Rigid3d>> ReadPoses(const std::string& path) {
  const CsvTable table = CsvTable::Read(path);
  std::vector<std::pair<double, Rigid3d>> poses;
  for (int r = 0; r < table.NumRows(); ++r) {
    if (table.Number(r, "found") != 1) continue;
    poses.emplace_back(table.Number(r, "time_s"), PoseFromCsvRow(table, r));
  }
  return poses;
}

// robot_from_camera.yaml: R, T (mm) and the fit's RMS.
void WriteRobotFromCamera(const std::string& path, const Rigid3d& m, double rms_mm) {
  AtomicFileStorage file(path);
  cv::Mat rotation, translation;
  cv::eigen2cv(Eigen::Matrix3d(m.rotation.toRotationMatrix()), rotation);
  cv::eigen2cv(m.translation, translation);
  file.storage() << "frame"
                 << "robot_from_camera: x_robot = R x_camera + T (mm)"
                 << "R" << rotation << "T" << translation << "rms_mm" << rms_mm;
  file.Commit();
}

// The hand-eye alternative: full pen poses in the camera and gripper poses in the base.
void RunHandEye(const RobotArgs& args) {
  const CsvTable table = CsvTable::Read(args.stations);
  std::vector<Rigid3d> pens, grippers;
  for (int r = 0; r < table.NumRows(); ++r) {
    pens.push_back(PoseFromCsvRow(table, r));
    grippers.push_back(PoseFromCsvRow(table, r, "robot_"));
  }
  const HandEyeResult h = RobotWorldHandEye(pens, grippers);
  if (!h.success) throw Error(fmt::format("{}: {}", args.stations, h.message));
  const Rigid3d m = h.cam_from_base.Inverse();
  if (!args.out.empty()) WriteRobotFromCamera(args.out, m, h.rms_mm);
  const Eigen::Vector3d pen_in_gripper = h.pen_from_gripper.Inverse().translation;
  const nlohmann::json j = {
      {"translation_mm", {m.translation.x(), m.translation.y(), m.translation.z()}},
      {"quaternion", {m.rotation.w(), m.rotation.x(), m.rotation.y(), m.rotation.z()}},
      {"pen_in_gripper_mm", {pen_in_gripper.x(), pen_in_gripper.y(), pen_in_gripper.z()}},
      {"rms_mm", h.rms_mm},
      {"rms_deg", h.rms_deg}};
  std::cout << (args.json ? j.dump(2) + "\n"
                          : fmt::format("robot_from_camera (hand-eye, {} stations): T ({:.3f}, "
                                        "{:.3f}, {:.3f}) mm; RMS {:.3f} mm, {:.4f} deg{}\n",
                                        pens.size(),
                                        m.translation.x(),
                                        m.translation.y(),
                                        m.translation.z(),
                                        h.rms_mm,
                                        h.rms_deg,
                                        args.out.empty() ? "" : "; wrote " + args.out));
}

// robot_from_camera of `calibrate-robot` (R, T in mm).
Rigid3d ReadRobotFromCamera(const std::string& path) {
  const FileStorageReader reader(path);
  const cv::Mat r = reader.Matrix("R", 3, 3), t = reader.Matrix("T", 3, 1);
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  cv::cv2eigen(r, rotation);
  cv::cv2eigen(t, translation);
  return Rigid3d(rotation, translation);
}

}  // namespace

void RunCalibrateTip(const TipArgs& args) {
  if (!args.out.empty() && args.model.empty()) {
    throw UsageError("markerpen calibrate-tip: --out writes a model; give --model to start from");
  }
  PosePivotOptions options;
  options.max_residual_mm = args.max_residual_mm;
  options.min_rotation_deg = args.min_rotation_deg;
  std::vector<Rigid3d> poses;
  for (const auto& [time_s, pose] : ReadPoses(args.poses)) poses.push_back(pose);
  const PosePivotResult r = CalibratePosePivot(poses, options);
  if (!r.success) throw Error(fmt::format("{}: {}", args.poses, r.message));
  if (!args.out.empty()) {
    MarkerPenModel model = ReadMarkerPenFile(args.model);
    model.tip_mm = r.tip_in_body;
    WriteMarkerPenFile(args.out, model);
  }
  const nlohmann::json summary = {
      {"tip_mm", {r.tip_in_body.x(), r.tip_in_body.y(), r.tip_in_body.z()}},
      {"pivot_in_camera_mm", {r.pivot_in_camera.x(), r.pivot_in_camera.y(), r.pivot_in_camera.z()}},
      {"rms_mm", r.rms_mm},
      {"inliers", r.inliers},
      {"rotation_spread_deg", r.rotation_spread_deg},
      {"sphere_centre_mm", {r.sphere_centre.x(), r.sphere_centre.y(), r.sphere_centre.z()}},
      {"sphere_radius_mm", r.sphere_radius_mm},
      {"sphere_rms_mm", r.sphere_rms_mm}};
  if (args.json) {
    std::cout << summary.dump(2) << std::endl;
    return;
  }
  std::cout << fmt::format(
      "tip in the pen frame ({:.3f}, {:.3f}, {:.3f}) mm, {:.3f} mm from the centre; RMS {:.3f} mm "
      "over {} poses turning {:.1f} degrees; sphere fit of the centres: radius {:.3f} mm, RMS "
      "{:.3f} mm{}\n",
      r.tip_in_body.x(),
      r.tip_in_body.y(),
      r.tip_in_body.z(),
      r.tip_in_body.norm(),
      r.rms_mm,
      r.inliers,
      r.rotation_spread_deg,
      r.sphere_radius_mm,
      r.sphere_rms_mm,
      args.out.empty() ? "" : "; wrote " + args.out);
}

void RunCalibrateRobot(const RobotArgs& args) {
  if (args.pairs.empty() == args.stations.empty()) {
    throw UsageError("markerpen calibrate-robot: give --pairs (points) or --stations (poses)");
  }
  if (!args.stations.empty()) {
    RunHandEye(args);
    return;
  }
  const CsvTable table = CsvTable::Read(args.pairs);
  table.Require(
      {"camera_x_mm", "camera_y_mm", "camera_z_mm", "robot_x_mm", "robot_y_mm", "robot_z_mm"});
  std::vector<Eigen::Vector3d> camera, robot;
  for (int r = 0; r < table.NumRows(); ++r) {
    camera.emplace_back(table.Number(r, "camera_x_mm"),
                        table.Number(r, "camera_y_mm"),
                        table.Number(r, "camera_z_mm"));
    robot.emplace_back(table.Number(r, "robot_x_mm"),
                       table.Number(r, "robot_y_mm"),
                       table.Number(r, "robot_z_mm"));
  }
  RigidAlignmentOptions options;
  options.max_residual_mm = args.max_residual_mm;
  const RigidAlignmentResult r = AlignRigidRobust(camera, robot, options);
  if (!r.success) throw Error(fmt::format("{}: {}", args.pairs, r.message));
  const Rigid3d& m = r.b_from_a;
  if (!args.out.empty()) WriteRobotFromCamera(args.out, m, r.rms_mm);
  nlohmann::json points = nlohmann::json::array();
  std::string rows;
  for (size_t i = 0; i < camera.size(); ++i) {
    const double loo = r.leave_one_out_mm[i];
    points.push_back(
        {{"residual_mm", r.residuals_mm[i]},
         {"inlier", r.inliers[i] != 0},
         {"leave_one_out_mm", std::isfinite(loo) ? nlohmann::json(loo) : nlohmann::json()}});
    rows += fmt::format("  pair {:>2}: residual {:7.3f} mm, leave-one-out {:7.3f} mm{}\n",
                        i,
                        r.residuals_mm[i],
                        loo,
                        r.inliers[i] ? "" : "  (outlier)");
  }
  const Eigen::Vector3d angle_axis =
      Eigen::AngleAxisd(m.rotation).angle() * Eigen::AngleAxisd(m.rotation).axis();
  if (args.json) {
    std::cout << nlohmann::json{{"translation_mm",
                                 {m.translation.x(), m.translation.y(), m.translation.z()}},
                                {"quaternion",
                                 {m.rotation.w(), m.rotation.x(), m.rotation.y(), m.rotation.z()}},
                                {"rms_mm", r.rms_mm},
                                {"pairs", points}}
                     .dump(2)
              << std::endl;
    return;
  }
  std::cout << fmt::format(
                   "robot_from_camera: T ({:.3f}, {:.3f}, {:.3f}) mm, rotation vector ({:.5f}, "
                   "{:.5f}, {:.5f}) rad; RMS {:.3f} mm{}\n",
                   m.translation.x(),
                   m.translation.y(),
                   m.translation.z(),
                   angle_axis.x(),
                   angle_axis.y(),
                   angle_axis.z(),
                   r.rms_mm,
                   args.out.empty() ? "" : "; wrote " + args.out)
            << rows;
}

void RunTeach(const TeachArgs& args) {
  if (args.out.empty() && args.urscript.empty()) {
    throw UsageError("markerpen teach: give --out FILE.csv and/or --urscript FILE.script");
  }
  const MarkerPenModel model = ReadMarkerPenFile(args.model);
  const Rigid3d robot_from_camera =
      args.robot.empty() ? Rigid3d() : ReadRobotFromCamera(args.robot);
  const Rigid3d pen_from_tool(Eigen::Quaterniond::Identity(), model.tip_mm);
  std::vector<ToolPose> recorded;
  for (const auto& [time_s, cam_from_pen] : ReadPoses(args.poses)) {
    recorded.push_back({time_s, robot_from_camera * cam_from_pen * pen_from_tool});
  }
  THROW_CHECK(recorded.size() >= 2,
              "{}: {} frames with the pen found; a path needs 2 or more",
              args.poses,
              recorded.size());
  const std::vector<ToolPose> path = TeachPath(recorded, args.path);
  if (!args.out.empty()) {
    CsvWriter csv(args.out,
                  {"index",
                   "time_s",
                   "x_mm",
                   "y_mm",
                   "z_mm",
                   "qw",
                   "qx",
                   "qy",
                   "qz",
                   "rx_rad",
                   "ry_rad",
                   "rz_rad"});
    for (size_t i = 0; i < path.size(); ++i) {
      const Rigid3d& p = path[i].robot_from_tool;
      const Eigen::AngleAxisd a(p.rotation);
      const Eigen::Vector3d v = a.angle() * a.axis();
      csv.Row(std::vector<double>{double(i),
                                  path[i].time_s,
                                  p.translation.x(),
                                  p.translation.y(),
                                  p.translation.z(),
                                  p.rotation.w(),
                                  p.rotation.x(),
                                  p.rotation.y(),
                                  p.rotation.z(),
                                  v.x(),
                                  v.y(),
                                  v.z()});
    }
    csv.Close();
  }
  if (!args.urscript.empty()) {
    std::vector<Rigid3d> poses;
    for (const ToolPose& p : path) poses.push_back(p.robot_from_tool);
    WriteTextFile(args.urscript, UrScript(poses, args.ur));
  }
  std::cout << fmt::format("{} recorded poses -> {} waypoints in the {} frame{}{}\n",
                           recorded.size(),
                           path.size(),
                           args.robot.empty() ? "camera" : "robot",
                           args.out.empty() ? "" : "; wrote " + args.out,
                           args.urscript.empty() ? "" : "; wrote " + args.urscript);
}

}  // namespace stereotrack::apps
