// stereotrack markerpen: the 6-DoF pose of a pen carrying ArUco markers, from one camera or two.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "common/number_checks.h"
#include "common/stop_signal.h"
#include "common/stream_flags.h"
#include "markerpen/markerpen_job.h"
#include "markerpen/markerpen_net.h"
#include "markerpen/markerpen_pose_jobs.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {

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
  track
      ->add_option("--readout-s",
                   job->options.readout_s,
                   "The camera's rolling-shutter readout, top to bottom row (s; 0: global)")
      ->check(CLI::Range(0.0, 0.999))
      ->capture_default_str();
  track->add_option("--fps", job->fps, "Frame rate of image sequences (they carry no times)")
      ->check(kPositive)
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
      "net",
      "The printable net of the marker body (SVG or PDF at true size) and its markerpen.yaml");
  net_command
      ->add_option("--polyhedron", net->polyhedron, "truncated-icosahedron, dodecahedron or cube")
      ->check(CLI::IsMember({"truncated-icosahedron", "dodecahedron", "cube"}))
      ->capture_default_str();
  net_command->add_option("--edge-mm", net->edge_mm, "Edge length")
      ->check(kPositive)
      ->capture_default_str();
  net_command->add_option("--marker-mm", net->marker_mm, "Marker side (default: fits the faces)")
      ->check(kPositive);
  net_command->add_option("--shaft-length-mm", net->shaft_length_mm, "Shaft face to tip")
      ->check(kPositive)
      ->capture_default_str();
  net_command->add_option("--dictionary", net->dictionary, "ArUco dictionary")
      ->capture_default_str();
  net_command->add_option("--svg", net->svg, "The whole net on one sheet (SVG)");
  net_command->add_option("--pdf", net->pdf, "The net in pieces on pages, with glue tabs (PDF)");
  net_command->add_option("--paper", net->paper, "Page size of --pdf: a4 or letter")
      ->check(CLI::IsMember({"a4", "letter"}, CLI::ignore_case))
      ->capture_default_str();
  net_command->add_option("--model", net->model, "markerpen.yaml of the body as designed");
  net_command->callback([net] { RunNet(*net); });

  auto readout = std::make_shared<MarkerPenJob>();
  auto readout_json = std::make_shared<bool>(false);
  CLI::App* calibrate_readout = command->add_subcommand(
      "calibrate-readout",
      "The camera's rolling-shutter readout from footage of the pen moving (for track "
      "--readout-s)");
  calibrate_readout
      ->add_option("--input",
                   readout->input,
                   "Folder with camera.yaml, markerpen.yaml, cam/; or frames with --camera and "
                   "--model")
      ->required();
  calibrate_readout->add_option("--camera", readout->camera, "Camera file");
  calibrate_readout->add_option("--model", readout->model, "markerpen.yaml");
  calibrate_readout
      ->add_option("--fps", readout->fps, "Frame rate of image sequences without timestamps.csv")
      ->check(kPositive)
      ->capture_default_str();
  calibrate_readout
      ->add_option("--max-readout-s", readout->max_readout_s, "Longest readout searched (s)")
      ->check(CLI::Range(0.001, 0.5))
      ->capture_default_str();
  calibrate_readout->add_flag("--json", *readout_json, "Print the summary as JSON on stdout");
  calibrate_readout->callback([readout, readout_json] {
    const nlohmann::json s = RunMarkerPenReadout(*readout);
    if (*readout_json) {
      std::cout << s.dump(2) << std::endl;
      return;
    }
    std::cout << fmt::format(
        "readout {:.2f} +- {:.2f} ms over {} of {} frames (the pen's fit RMS {:.3f} px as a "
        "global shutter, {:.3f} with the readout); track with --readout-s {:.5f}\n",
        1e3 * s["readout_s"].get<double>(),
        1e3 * s["readout_sigma_s"].get<double>(),
        s["views_used"].get<int>(),
        s["frames"].get<int>(),
        s["rms_px_global"].get<double>(),
        s["rms_px"].get<double>(),
        s["readout_s"].get<double>());
  });

  auto geometry = std::make_shared<MarkerPenJob>();
  auto geometry_json = std::make_shared<bool>(false);
  CLI::App* calibrate_geometry = command->add_subcommand(
      "calibrate-geometry", "Where the markers really sit on the body (bundle adjustment)");
  calibrate_geometry->add_option("--input",
                                 geometry->input,
                                 "Folder with camera.yaml (or rig.yaml, left/, right/), "
                                 "markerpen.yaml, cam/; or frames with --camera and --model");
  calibrate_geometry->add_option("--camera", geometry->camera, "Camera file");
  calibrate_geometry->add_option(
      "--rig", geometry->rig, "Two cameras in one adjustment: rig.yaml, with --left and --right");
  calibrate_geometry->add_option("--left", geometry->left, "Left frames with --rig");
  calibrate_geometry->add_option("--right", geometry->right, "Right frames with --rig");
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
      ->check(kPositive)
      ->capture_default_str();
  calibrate_tip->add_option("--min-rotation-deg", tip->min_rotation_deg, "Least rotation accepted")
      ->check(kPositive)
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
      ->check(kPositive)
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
      ->check(kNonNegative)
      ->capture_default_str();
  teach_command->add_option("--step-mm", teach->path.step_mm, "Waypoint spacing")
      ->check(kNonNegative)
      ->capture_default_str();
  teach_command->add_option("--step-deg", teach->path.step_deg, "Waypoint turn")
      ->check(kNonNegative)
      ->capture_default_str();
  teach_command->add_option("--speed-m-s", teach->ur.speed_m_s, "Tool speed in the script")
      ->check(kPositive)
      ->capture_default_str();
  teach_command->callback([teach] { RunTeach(*teach); });
}

}  // namespace stereotrack::apps
