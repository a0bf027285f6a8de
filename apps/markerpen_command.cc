// stereotrack markerpen: the 6-DoF pose of a pen carrying ArUco markers, from one camera or two.

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <memory>
#include <opencv2/core/eigen.hpp>

#include "commands.h"
#include "markerpen_job.h"
#include "markerpen_net.h"
#include "stereotrack/estimate/hand_eye.h"
#include "stereotrack/estimate/pose_pivot.h"
#include "stereotrack/estimate/rigid_alignment.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/file_storage_reader.h"
#include "stereotrack/io/markerpen_file.h"
#include "stereotrack/io/ur_script.h"
#include "stereotrack/track/teach_path.h"
#include "stereotrack/util/error.h"
#include "stop_signal.h"
#include "stream_flags.h"

namespace stereotrack::apps {

namespace {

struct TipArgs {
  std::string poses;
  std::string model;
  std::string out;
  double max_residual_mm = 1.0;
  double min_rotation_deg = 15;
  bool json = false;
};

// The rows with found = 1 of a `markerpen track` CSV: time and cam_from_pen.
std::vector<std::pair<double, Rigid3d>> ReadPoses(const std::string& path) {
  const CsvTable table = CsvTable::Read(path);
  std::vector<std::pair<double, Rigid3d>> poses;
  for (int r = 0; r < table.NumRows(); ++r) {
    if (table.Number(r, "found") != 1) continue;
    poses.emplace_back(
        table.Number(r, "time_s"),
        Rigid3d(Eigen::Quaterniond(table.Number(r, "qw"),
                                   table.Number(r, "qx"),
                                   table.Number(r, "qy"),
                                   table.Number(r, "qz"))
                    .normalized(),
                Eigen::Vector3d(
                    table.Number(r, "x_mm"), table.Number(r, "y_mm"), table.Number(r, "z_mm"))));
  }
  return poses;
}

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

struct RobotArgs {
  std::string pairs;
  std::string stations;
  std::string out;
  double max_residual_mm = 2.0;
  bool json = false;
};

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
  auto pose = [&](int r, const std::string& prefix) {
    return Rigid3d(Eigen::Quaterniond(table.Number(r, prefix + "qw"),
                                      table.Number(r, prefix + "qx"),
                                      table.Number(r, prefix + "qy"),
                                      table.Number(r, prefix + "qz"))
                       .normalized(),
                   Eigen::Vector3d(table.Number(r, prefix + "x_mm"),
                                   table.Number(r, prefix + "y_mm"),
                                   table.Number(r, prefix + "z_mm")));
  };
  for (int r = 0; r < table.NumRows(); ++r) {
    pens.push_back(pose(r, ""));
    grippers.push_back(pose(r, "robot_"));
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

void RunCalibrateRobot(const RobotArgs& args) {
  if (args.pairs.empty() == args.stations.empty()) {
    throw UsageError("markerpen calibrate-robot: give --pairs (points) or --stations (poses)");
  }
  if (!args.stations.empty()) {
    RunHandEye(args);
    return;
  }
  const CsvTable table = CsvTable::Read(args.pairs);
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

struct TeachArgs {
  std::string poses;
  std::string model;
  std::string robot;
  std::string out;
  std::string urscript;
  TeachPathOptions path;
  UrScriptOptions ur;
};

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

}  // namespace

void AddMarkerPenCommand(CLI::App& app) {
  CLI::App* command =
      app.add_subcommand("markerpen", "A pen carrying ArUco markers: its 6-DoF pose and tip");
  command->require_subcommand(1);
  auto job = std::make_shared<MarkerPenJob>();
  auto json_output = std::make_shared<bool>(false);
  CLI::App* track = command->add_subcommand("track", "The pen's pose and tip in every frame");
  track->add_option("--input",
                    job->input,
                    "Folder with camera.yaml, markerpen.yaml, cam/ (or rig.yaml, left/, right/); "
                    "or frames (folder, 'glob', video, v4l2:, gst:) with --camera and --model");
  track->add_option("--camera", job->camera, "Camera file (default: INPUT/camera.yaml)");
  track->add_option("--model", job->model, "markerpen.yaml (default: INPUT/markerpen.yaml)");
  track->add_option("--rig",
                    job->rig,
                    "Two cameras: rig.yaml, with --left and --right (default: INPUT/rig.yaml "
                    "where INPUT has one)");
  track->add_option("--left", job->left, "Left frames with --rig (default: INPUT/left)");
  track->add_option("--right", job->right, "Right frames with --rig (default: INPUT/right)");
  track
      ->add_option("--method",
                   job->method,
                   "default, baseline (the reference algorithm) or baseline-ape (without its "
                   "dense refinement)")
      ->check(CLI::IsMember({"default", "baseline", "baseline-ape"}))
      ->capture_default_str();
  track->add_option("--fps", job->fps, "Frame rate of image sequences (they carry no times)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  track->add_option("--out", job->out, "Pose CSV, one row per frame (required)");
  AddOutputFlags(track, &job->outputs, "each frame's pose");
  track->add_option("--overlay", job->overlay, "The camera with the pen's axes, as a video");
  track->add_flag("--view", job->view, "Show the overlay in a window (keys: space n r q)");
  track->add_flag("--json", *json_output, "Print the summary as JSON on stdout");
  track->callback([job, json_output] {
    job->stop = StopOnSignals();
    const nlohmann::json summary = RunMarkerPenTrack(*job);
    if (*json_output) {
      std::cout << summary.dump(2) << std::endl;
      return;
    }
    std::cout << fmt::format("{}: {} frames, pen found in {}, {:.0f} frames/s; wrote {}\n",
                             job->method,
                             summary["frames"].get<int>(),
                             summary["found"].get<int>(),
                             summary["fps"].get<double>(),
                             job->out);
  });

  auto net = std::make_shared<NetArgs>();
  CLI::App* net_command = command->add_subcommand(
      "net", "The printable net of the marker body (SVG at true size) and its markerpen.yaml");
  net_command
      ->add_option("--polyhedron", net->polyhedron, "truncated-icosahedron, dodecahedron or cube")
      ->check(CLI::IsMember({"truncated-icosahedron", "dodecahedron", "cube"}))
      ->capture_default_str();
  net_command->add_option("--edge-mm", net->edge_mm, "Edge length")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  net_command->add_option("--marker-mm", net->marker_mm, "Marker side (default: fits the faces)")
      ->check(CLI::PositiveNumber);
  net_command->add_option("--shaft-length-mm", net->shaft_length_mm, "Shaft face to tip")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  net_command->add_option("--dictionary", net->dictionary, "ArUco dictionary")
      ->capture_default_str();
  net_command->add_option("--svg", net->svg, "The net to print");
  net_command->add_option("--model", net->model, "markerpen.yaml of the body as designed");
  net_command->callback([net] { RunNet(*net); });

  auto geometry = std::make_shared<MarkerPenJob>();
  auto geometry_json = std::make_shared<bool>(false);
  CLI::App* calibrate_geometry = command->add_subcommand(
      "calibrate-geometry", "Where the markers really sit on the body (bundle adjustment)");
  calibrate_geometry
      ->add_option("--input",
                   geometry->input,
                   "Folder with camera.yaml, markerpen.yaml (the design), cam/; or frames with "
                   "--camera and --model")
      ->required();
  calibrate_geometry->add_option("--camera", geometry->camera, "Camera file");
  calibrate_geometry->add_option("--model", geometry->model, "markerpen.yaml as designed");
  calibrate_geometry->add_option("--out", geometry->out, "markerpen.yaml to write (required)");
  calibrate_geometry->add_flag("--json", *geometry_json, "Print the summary as JSON on stdout");
  calibrate_geometry->callback([geometry, geometry_json] {
    const nlohmann::json s = RunMarkerPenGeometry(*geometry);
    if (*geometry_json) {
      std::cout << s.dump(2) << std::endl;
      return;
    }
    std::cout << fmt::format(
        "{} marker views in {} of {} frames: reprojection RMS {:.3f} -> {:.3f} px; {} markers "
        "seen too rarely kept as designed; wrote {}\n",
        s["marker_views"].get<int>(),
        s["frames_used"].get<int>(),
        s["frames"].get<int>(),
        s["rms_px_before"].get<double>(),
        s["rms_px_after"].get<double>(),
        s["markers_kept_nominal"].get<int>(),
        geometry->out);
  });

  auto tip = std::make_shared<TipArgs>();
  CLI::App* calibrate_tip = command->add_subcommand(
      "calibrate-tip", "The tip from poses of the pen turning about it (pivot calibration)");
  calibrate_tip->add_option("--poses", tip->poses, "Pose CSV of `markerpen track`")->required();
  calibrate_tip->add_option("--model", tip->model, "markerpen.yaml to update");
  calibrate_tip->add_option("--out", tip->out, "Write the model with the calibrated tip here");
  calibrate_tip->add_option("--max-residual-mm", tip->max_residual_mm, "RANSAC inlier distance")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  calibrate_tip->add_option("--min-rotation-deg", tip->min_rotation_deg, "Least rotation accepted")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  calibrate_tip->add_flag("--json", tip->json, "Print the result as JSON on stdout");
  calibrate_tip->callback([tip] { RunCalibrateTip(*tip); });

  auto robot = std::make_shared<RobotArgs>();
  CLI::App* calibrate_robot = command->add_subcommand(
      "calibrate-robot", "The camera-to-robot motion from tip points touched by the robot");
  calibrate_robot->add_option(
      "--pairs",
      robot->pairs,
      "CSV: camera_x_mm,camera_y_mm,camera_z_mm,robot_x_mm,robot_y_mm,robot_z_mm (at least 3 "
      "pairs, 7 or more advised)");
  calibrate_robot->add_option(
      "--stations",
      robot->stations,
      "Or full poses (OpenCV's robot-world hand-eye, the pen in the gripper): CSV with "
      "x_mm,y_mm,z_mm,qw,qx,qy,qz (pen in camera) and robot_x_mm..robot_qz (gripper in base)");
  calibrate_robot->add_option("--out", robot->out, "robot_from_camera.yaml to write (R, T in mm)");
  calibrate_robot->add_option("--max-residual-mm", robot->max_residual_mm, "RANSAC inlier distance")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  calibrate_robot->add_flag("--json", robot->json, "Print the result as JSON on stdout");
  calibrate_robot->callback([robot] { RunCalibrateRobot(*robot); });

  auto teach = std::make_shared<TeachArgs>();
  CLI::App* teach_command = command->add_subcommand(
      "teach", "A robot path from a tracked pen: down-sampled, smoothed, as CSV and URScript");
  teach_command->add_option("--poses", teach->poses, "Pose CSV of `markerpen track`")->required();
  teach_command->add_option("--model", teach->model, "markerpen.yaml (for the tip)")->required();
  teach_command->add_option(
      "--robot", teach->robot, "robot_from_camera.yaml of calibrate-robot (default: camera frame)");
  teach_command->add_option("--out", teach->out, "Waypoints CSV (mm, quaternion, rotation vector)");
  teach_command->add_option("--urscript", teach->urscript, "Universal Robots script of movel");
  teach_command->add_option("--smooth-mm", teach->path.smooth_mm, "Smoothing length")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  teach_command->add_option("--step-mm", teach->path.step_mm, "Waypoint spacing")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  teach_command->add_option("--step-deg", teach->path.step_deg, "Waypoint turn")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  teach_command->add_option("--speed-m-s", teach->ur.speed_m_s, "Tool speed in the script")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  teach_command->callback([teach] { RunTeach(*teach); });
}

}  // namespace stereotrack::apps
