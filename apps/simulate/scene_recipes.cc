#include "simulate/scene_recipes.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "common/counted.h"
#include "stereotrack/ball/goal_file.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/pose_csv.h"
#include "stereotrack/markerpen/markerpen_file.h"
#include "stereotrack/pen/pen_file.h"
#include "stereotrack/pen/svc_file.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {
namespace {

// pen.yaml from the simulated pen: its true band positions, the reference's colour rule.
void WritePenYaml(const std::string& path, const sim::PenModel& model) {
  WritePenFile(path, model.Description());
}

cv::Mat Matrix4(const Rigid3d& pose) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topRows<3>() = pose.ToMatrix();
  cv::Mat out;
  cv::eigen2cv(m, out);
  return out;
}

// goal.yaml (issue "ball"): the goal frame from the rig, the goal, the ball as the scene flies
// it, the arm.
void WriteGoalYaml(const std::string& path,
                   const sim::BallScene& scene,
                   const sim::BallSceneOptions& options) {
  GoalDescription goal;
  goal.goal_from_rig = scene.GoalFromRig();
  goal.goal_width_mm = options.goal_width_mm;
  goal.goal_height_mm = options.goal_height_mm;
  goal.ball_diameter_mm = options.ball_diameter_mm;
  goal.ball_mass_kg = options.ball_mass_kg;
  goal.ball_drag_coefficient = options.drag_coefficient;
  goal.ball_restitution = sim::kBallRestitution;
  goal.ball_bounce_friction = sim::kBallBounceFriction;
  WriteGoalFile(path, goal);
}

// markerpen.yaml (issue "marker pen") of a simulated layout, with the body it sits on.
void WriteMarkerPenYaml(const std::string& path, const sim::MarkerLayout& layout, double edge_mm) {
  WriteMarkerPenFile(path, layout.Model(), [&](cv::FileStorage& fs) {
    fs << "polyhedron"
       << "truncated_icosahedron"
       << "edge_mm" << edge_mm << "shaft_face" << layout.shaft_face;
  });
}

std::vector<std::vector<std::string>> OneRow(const std::vector<double>& values) {
  std::vector<std::string> cells;
  for (double value : values) cells.push_back(CsvWriter::Format(value));
  return {cells};
}

// Each shot's spin as a row of a Nx4 matrix: the axis (goal frame) and the rate in rad/s.
cv::Mat ShotSpins(const sim::BallScene& scene) {
  cv::Mat spins(static_cast<int>(scene.shots().size()), 4, CV_64F);
  for (int i = 0; i < spins.rows; ++i) {
    const sim::Shot& shot = scene.shots()[i];
    spins.at<double>(i, 0) = shot.spin_axis.x();
    spins.at<double>(i, 1) = shot.spin_axis.y();
    spins.at<double>(i, 2) = shot.spin_axis.z();
    spins.at<double>(i, 3) = shot.spin_rad_s;
  }
  return spins;
}

// The text of --text with each two-character "\\n" a line break (a shell passes it literally).
std::string WithNewlines(const std::string& text) {
  std::string lines;
  for (size_t i = 0; i < text.size(); ++i) {
    const bool line_break = text[i] == '\\' && i + 1 < text.size() && text[i + 1] == 'n';
    lines += line_break ? '\n' : text[i];
    i += line_break;
  }
  return lines;
}

}  // namespace

SceneRecipe CalibrationRecipe(const CalibrationSceneArgs& args,
                              int frames,
                              double fps,
                              uint64_t seed) {
  const StereoRig rig = sim::DefaultStereoRig();
  sim::CalibrationSceneOptions options = args.options;
  options.Check();
  const bool waved = options.wave_s > 0;
  fps = fps > 0 ? fps : 30;
  // Still: one pose a frame. Waved: 20 s by default, and a pose every wave_s seconds of it.
  frames = frames > 0 ? frames : waved ? static_cast<int>(std::lround(20 * fps)) : 20;
  options.frames = waved ? static_cast<int>(std::ceil(frames / fps / options.wave_s)) + 1 : frames;
  options.seed = seed;
  auto scene = std::make_shared<sim::CalibrationScene>(rig, options);
  SceneRecipe recipe;
  recipe.rig = rig;
  recipe.mono = options.mono;
  recipe.frames = frames;
  recipe.fps = fps;
  recipe.truth_columns = PoseCsvColumns();
  if (waved) {
    recipe.scene_at = [scene](int, double time_s) { return scene->SceneAt(time_s); };
    recipe.truth_rows = [scene](int frame, double time_s) {
      return OneRow(PoseCsvRow(frame, time_s, scene->RigFromBoardAt(time_s), true));
    };
  } else {
    recipe.scene_at = [scene](int frame, double) { return scene->SceneOf(frame); };
    recipe.truth_rows = [scene](int frame, double time_s) {
      return OneRow(PoseCsvRow(frame, time_s, scene->RigFromBoard(frame), true));
    };
  }
  recipe.write_files = [options](const std::string&, cv::FileStorage& fs) {
    fs << "board" << options.board << "mono" << static_cast<int>(options.mono) << "min_distance_mm"
       << options.min_distance_mm << "max_distance_mm" << options.max_distance_mm << "max_tilt_deg"
       << options.max_tilt_deg << "image_margin_px" << options.image_margin_px << "paper_margin_mm"
       << options.paper_margin_mm << "wave_s" << options.wave_s << "poses" << options.frames;
  };
  recipe.description =
      fmt::format("board {}{}, truth = board pose (rig_from_board{})",
                  scene->board().ToString(),
                  waved ? fmt::format(" waved through {} poses", options.frames) : std::string(),
                  waved ? " at the left camera's frame time" : "");
  return recipe;
}

SceneRecipe PenRecipe(const PenSceneArgs& args, int frames, double fps, uint64_t seed) {
  const StereoRig rig = sim::DefaultStereoRig();
  sim::PenSceneOptions options = args.options;
  options.seed = seed;
  if (args.random_pen) options.pen = sim::RandomPen(seed);
  THROW_CHECK(args.ruler + args.pivot + !args.trajectory.empty() + !args.text.empty() <= 1,
              "simulate pen: give at most one of --ruler, --pivot, --trajectory and --text");
  std::vector<HandwritingSample> recording =
      args.ruler                 ? sim::RulerLines()
      : args.pivot               ? sim::PivotMotion()
      : !args.trajectory.empty() ? ReadSvc(args.trajectory)
      : !args.text.empty()
          ? sim::TextHandwriting(ReadHersheyFont(args.font), WithNewlines(args.text), args.writing)
          : sim::BuiltInHandwriting();
  auto scene = std::make_shared<sim::PenScene>(rig, std::move(recording), options);
  SceneRecipe recipe;
  recipe.rig = rig;
  fps = fps > 0 ? fps : 30;
  recipe.frames = frames > 0 ? frames : static_cast<int>(std::floor(scene->Duration() * fps)) + 1;
  recipe.fps = fps;
  recipe.truth_columns = {"frame",
                          "time_s",
                          "found",
                          "x_mm",
                          "y_mm",
                          "z_mm",
                          "altitude_deg",
                          "azimuth_deg",
                          "pen_down"};
  const bool hand = options.hand;
  if (hand) {
    // How many of the four band edges each camera sees past the hand (EdgesVisible).
    recipe.truth_columns.push_back("edges_visible_left");
    recipe.truth_columns.push_back("edges_visible_right");
  }
  recipe.scene_at = [scene](int, double time_s) { return scene->SceneAt(time_s); };
  recipe.truth_rows = [scene, hand](int frame, double time_s) {
    const sim::PenState state = scene->StateAt(time_s);
    const Eigen::Vector3d tip = scene->RigFromDesk() * state.tip_in_desk;
    std::vector<double> row = {double(frame),
                               time_s,
                               scene->BandsInView(state) ? 1.0 : 0.0,
                               tip.x(),
                               tip.y(),
                               tip.z(),
                               state.altitude_deg,
                               state.azimuth_deg,
                               state.pen_down ? 1.0 : 0.0};
    if (hand) {
      const std::array<int, 2> edges = scene->EdgesVisible(time_s);
      row.push_back(edges[0]);
      row.push_back(edges[1]);
    }
    return OneRow(row);
  };
  recipe.write_files = [scene, options, args](const std::string& folder, cv::FileStorage& fs) {
    WritePenYaml((std::filesystem::path(folder) / "pen.yaml").string(), options.pen);
    const cv::Mat rig_from_desk = Matrix4(scene->RigFromDesk());
    fs << "trajectory"
       << (args.ruler                ? std::string("ruler: 50 mm along x, then 50 mm along y")
           : args.pivot              ? std::string("pivot about the tip")
           : !args.text.empty()      ? fmt::format("text \"{}\" in {}, {} mm letters",
                                              args.text,
                                              args.font,
                                              args.writing.letter_height_mm)
           : args.trajectory.empty() ? std::string("built-in loops")
                                     : args.trajectory)
       << "distance_mm" << options.distance_mm << "elevation_deg" << options.elevation_deg
       << "hover_mm" << options.hover_mm << "lift_s" << options.lift_s << "angle_smoothing_s"
       << options.angle_smoothing_s << "distractors" << options.distractors << "pen_clutter"
       << options.clutter << "hand" << static_cast<int>(options.hand) << "lamp"
       << static_cast<int>(options.lamp) << "paper" << options.paper << "rig_from_desk"
       << rig_from_desk << "angles"
       << "altitude: pen axis above the desk plane; azimuth: in the desk plane, "
          "0 towards desk +y, clockwise towards +x (the tablet's convention)";
  };
  const double rendered_s = recipe.frames / fps;
  const std::string motion = args.pivot   ? "pen turning about its tip"
                             : args.ruler ? "pen ruling two lines"
                                          : "pen writing";
  recipe.description =
      rendered_s < scene->Duration()
          ? fmt::format("{} ({:.1f} s of a {:.1f} s recording), truth = tip in the rig frame",
                        motion,
                        rendered_s,
                        scene->Duration())
          : fmt::format(
                "{} ({:.1f} s recording), truth = tip in the rig frame", motion, scene->Duration());
  return recipe;
}

SceneRecipe BallRecipe(const BallSceneArgs& args, int frames, double fps, uint64_t seed) {
  sim::BallSceneOptions options = args.options;
  options.seed = seed;
  if (args.rig_behind_m || args.rig_height_m) {
    const double behind_mm = 1000 * args.rig_behind_m.value_or(-options.rig_position_mm.x() / 1000);
    const double height_mm = 1000 * args.rig_height_m.value_or(options.rig_position_mm.z() / 1000);
    options.rig_position_mm = Eigen::Vector3d(-behind_mm, 0, height_mm);
    // Looking at the middle of the kick zone, a metre up.
    const double zone_mm = 0.5 * (options.min_distance_mm + options.max_distance_mm);
    options.rig_pitch_deg = std::atan2(height_mm - 1000, zone_mm + behind_mm) * 180 / M_PI;
  }
  const StereoRig rig = sim::ZedLikeRig();
  auto scene = std::make_shared<sim::BallScene>(options, rig);
  SceneRecipe recipe;
  recipe.rig = rig;
  recipe.fps = fps > 0 ? fps : 60;
  recipe.frames =
      frames > 0 ? frames : static_cast<int>(std::floor(scene->Duration() * recipe.fps)) + 1;
  recipe.truth_columns = {"frame",
                          "time_s",
                          "shot",
                          "found",
                          "x_mm",
                          "y_mm",
                          "z_mm",
                          "vx_mm_s",
                          "vy_mm_s",
                          "vz_mm_s",
                          "cross_y_mm",
                          "cross_z_mm",
                          "cross_time_s",
                          "in_flight",
                          "visible"};
  recipe.scene_at = [scene](int, double time_s) { return scene->SceneAt(time_s); };
  recipe.truth_rows = [scene](int frame, double time_s) {
    const sim::BallState state = scene->StateAt(time_s);
    std::vector<double> row = {double(frame), time_s, double(state.shot)};
    if (state.shot < 0) {
      row.resize(15, 0.0);  // no ball between shots
      return OneRow(row);
    }
    const sim::Shot& shot = scene->shots()[state.shot];
    const bool visible = scene->BallInView(state) && !scene->BallHidden(time_s);
    row.insert(row.end(),
               {state.in_flight && visible ? 1.0 : 0.0,
                state.position.x(),
                state.position.y(),
                state.position.z(),
                state.velocity.x(),
                state.velocity.y(),
                state.velocity.z(),
                shot.cross.y(),
                shot.cross.z(),
                shot.kick_time_s + shot.cross_time_s,
                state.in_flight ? 1.0 : 0.0,
                visible ? 1.0 : 0.0});
    return OneRow(row);
  };
  recipe.write_files = [scene, options](const std::string& folder, cv::FileStorage& fs) {
    WriteGoalYaml((std::filesystem::path(folder) / "goal.yaml").string(), *scene, options);
    fs << "shots" << options.shots << "min_speed_m_s" << options.min_speed_m_s << "max_speed_m_s"
       << options.max_speed_m_s << "min_distance_mm" << options.min_distance_mm << "max_distance_mm"
       << options.max_distance_mm << "rest_s" << options.rest_s << "gap_s" << options.gap_s
       << "drag_coefficient" << options.drag_coefficient << "ball_mass_kg" << options.ball_mass_kg
       << "max_spin_rad_s" << options.max_spin_rad_s << "magnus" << static_cast<int>(options.magnus)
       << "shot_spins" << ShotSpins(*scene) << "shot_spins_columns"
       << "axis x, y, z (goal frame, unit), rad/s"
       << "second_ball" << static_cast<int>(options.second_ball) << "walker"
       << static_cast<int>(options.walker) << "ground_board" << options.ground_board
       << "ground_board_origin_mm"
       << std::vector<double>(options.ground_board_origin_mm.data(),
                              options.ground_board_origin_mm.data() + 3)
       << "frame"
       << "truth in the goal frame of goal.yaml; found = in flight and wholly in both images";
  };
  recipe.description = fmt::format("{} over {:.2f} s, truth = ball in the goal frame",
                                   Counted(options.shots, "shot"),
                                   scene->Duration());
  if (!options.ground_board.empty()) {
    const Eigen::Vector3d& o = options.ground_board_origin_mm;
    recipe.description +=
        fmt::format("; a {} on the grass for `stereotrack goal --origin-mm {:.0f},{:.0f},{:.0f}`",
                    options.ground_board,
                    o.x(),
                    o.y(),
                    o.z());
  }
  return recipe;
}

SceneRecipe MarkerPenRecipe(const MarkerPenSceneArgs& args, int frames, double fps, uint64_t seed) {
  sim::MarkerPenSceneOptions options = args.options;
  options.seed = seed;
  const Camera camera = sim::MarkerPenCamera();
  auto scene = std::make_shared<sim::MarkerPenScene>(camera, options);
  SceneRecipe recipe;
  THROW_CHECK(args.stereo_baseline_mm >= 0,
              "simulate markerpen: the stereo baseline must be >= 0 mm, got {}",
              args.stereo_baseline_mm);
  // One camera (the rig's right camera a placeholder, never rendered), or a second one to the
  // right looking at the pen's centre. The truth stays in the first camera's frame.
  recipe.rig =
      StereoRig(camera,
                camera,
                args.stereo_baseline_mm > 0
                    ? sim::SecondCameraLeftFromRight(args.stereo_baseline_mm, options.distance_mm)
                    : Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(100, 0, 0)));
  recipe.mono = args.stereo_baseline_mm == 0;
  recipe.fps = fps > 0 ? fps : 30;
  recipe.frames = frames > 0 ? frames : static_cast<int>(4 * recipe.fps);
  recipe.truth_columns = {"frame",
                          "time_s",
                          "found",
                          "x_mm",
                          "y_mm",
                          "z_mm",
                          "qw",
                          "qx",
                          "qy",
                          "qz",
                          "tip_x_mm",
                          "tip_y_mm",
                          "tip_z_mm",
                          "markers"};
  const bool hand = options.hand;
  if (hand) {
    // Markers the first camera sees whole, and in part (MarkerVisibility).
    recipe.truth_columns.push_back("markers_whole");
    recipe.truth_columns.push_back("markers_partial");
  }
  recipe.scene_at = [scene](int, double time_s) { return scene->SceneAt(time_s); };
  const Rigid3d right_from_left = recipe.rig.right_from_left();
  const bool stereo = !recipe.mono;
  recipe.truth_rows = [scene, right_from_left, stereo, hand](int frame, double time_s) {
    const Rigid3d cam_from_pen = scene->CamFromPen(time_s);
    const Eigen::Vector3d tip = cam_from_pen * scene->glued().tip_mm;
    const int markers = scene->VisibleMarkers(cam_from_pen);
    // Found: in view of every camera (the second has the first's lens, so the scene's test
    // serves it under its pose).
    const bool found = markers > 0 && scene->InView(cam_from_pen) &&
                       (!stereo || scene->InView(right_from_left * cam_from_pen));
    std::vector<double> row = {double(frame),
                               time_s,
                               found ? 1.0 : 0.0,
                               cam_from_pen.translation.x(),
                               cam_from_pen.translation.y(),
                               cam_from_pen.translation.z(),
                               cam_from_pen.rotation.w(),
                               cam_from_pen.rotation.x(),
                               cam_from_pen.rotation.y(),
                               cam_from_pen.rotation.z(),
                               tip.x(),
                               tip.y(),
                               tip.z(),
                               double(markers)};
    if (hand) {
      double whole = 0, partial = 0;
      for (double share : scene->MarkerVisibility(time_s)) {
        whole += share == 1;
        partial += share > 0 && share < 1;
      }
      row.push_back(whole);
      row.push_back(partial);
    }
    return OneRow(row);
  };
  const int frame_count = recipe.frames;
  const double fps_used = recipe.fps;
  recipe.write_files = [scene, options, args, frame_count, fps_used](const std::string& folder,
                                                                     cv::FileStorage& fs) {
    const std::filesystem::path out(folder);
    if (options.hand) {
      // Per frame, each marker the first camera sees at least in part, and how much of it.
      CsvWriter visibility((out / "visibility.csv").string(), {"frame", "marker_id", "visible"});
      for (int f = 0; f < frame_count; ++f) {
        const std::vector<double> shares = scene->MarkerVisibility(f / fps_used);
        for (size_t m = 0; m < shares.size(); ++m) {
          if (shares[m] > 0) visibility.Row({double(f), double(scene->glued().ids[m]), shares[m]});
        }
      }
    }
    WriteMarkerPenYaml((out / "markerpen.yaml").string(), scene->glued(), options.edge_mm);
    WriteMarkerPenYaml(
        (out / "markerpen_nominal.yaml").string(), scene->nominal(), options.edge_mm);
    fs << "motion" << options.motion << "distance_mm" << options.distance_mm << "light"
       << options.light << "glue_offset_mm" << options.glue_offset_mm << "glue_angle_deg"
       << options.glue_angle_deg << "stereo_baseline_mm" << args.stereo_baseline_mm << "hand"
       << static_cast<int>(options.hand) << "palm_over_body_mm" << options.palm_over_body_mm
       << "layouts"
       << "markerpen.yaml: as glued (the truth); markerpen_nominal.yaml: as designed";
  };
  recipe.description = fmt::format("{} motion at {:.0f} mm, truth = camera_from_pen and tip",
                                   options.motion,
                                   options.distance_mm);
  return recipe;
}

SceneRecipe PlanesRecipe(const PlanesSceneArgs& args, int frames, double fps, uint64_t seed) {
  sim::PlanesSceneOptions options = args.options;
  options.seed = seed;
  const StereoRig rig = sim::DefaultStereoRig();
  auto scene = std::make_shared<sim::PlanesScene>(rig, options);
  SceneRecipe recipe;
  recipe.rig = rig;
  recipe.fps = fps > 0 ? fps : 30;
  recipe.frames = frames > 0 ? frames : static_cast<int>(3 * recipe.fps);
  recipe.truth_columns = {"frame",
                          "time_s",
                          "plane_id",
                          "nx",
                          "ny",
                          "nz",
                          "d_mm",
                          "area_mm2",
                          "class",
                          "found",
                          "visible_fraction"};
  recipe.scene_at = [scene](int, double time_s) { return scene->SceneAt(time_s); };
  recipe.truth_rows = [scene](int frame, double time_s) {
    std::vector<std::vector<std::string>> rows;
    const std::vector<double> fractions = scene->VisibleFractions(time_s);
    for (const sim::TruthPlane& plane : scene->planes()) {
      Eigen::Vector3d n;
      double d;
      scene->PlaneInRig(plane, time_s, &n, &d);
      const double visible = fractions[plane.id];
      rows.push_back({CsvWriter::Format(frame),
                      CsvWriter::Format(time_s),
                      CsvWriter::Format(plane.id),
                      CsvWriter::Format(n.x()),
                      CsvWriter::Format(n.y()),
                      CsvWriter::Format(n.z()),
                      CsvWriter::Format(d),
                      CsvWriter::Format(plane.area_mm2),
                      plane.kind,
                      visible > 0.02 ? "1" : "0",
                      CsvWriter::Format(visible)});
    }
    return rows;
  };
  recipe.write_files = [options](const std::string&, cv::FileStorage& fs) {
    fs << "distance_mm" << options.distance_mm << "height_mm" << options.height_mm << "sway_mm"
       << options.sway_mm << "sway_period_s" << options.sway_period_s << "planes"
       << "n.x + d = 0 in the rig frame, n towards the rig; area = the whole surface; found = "
          "more than 2 % of the left image";
  };
  recipe.description = "a room corner with a table, truth = planes in the rig frame";
  return recipe;
}

}  // namespace stereotrack::apps
