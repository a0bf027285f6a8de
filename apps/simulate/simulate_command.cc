// stereotrack simulate: renders a scene with exact ground truth into a folder that the
// pipelines read with --input DIR (rig.yaml or camera.yaml, left/ right/ or cam/, truth.csv,
// scene.yaml, and the scene's own files).

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "calibrate/board_validator.h"
#include "commands.h"
#include "common/number_checks.h"
#include "simulate/simulation_job.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {

void AddSimulateFlags(CLI::App* command, SimulationJob* args) {
  command
      ->add_option(
          "scene",
          args->scene,
          "Scene to render: calibration, pen, ball, markerpen, planes. Defaults and time on 2 "
          "cores: calibration 20 frames, 3 s; pen 181 frames, 20 s; ball 3 shots (135 frames), "
          "16 s, about 5 s a shot; markerpen 120 frames, 16 s; planes 90 frames, 16 s")
      ->required()
      ->check(CLI::IsMember({"calibration", "pen", "ball", "markerpen", "planes"}));
  command->add_option("--out", args->out, "Output folder (required)");
  command
      ->add_option(
          "--frames",
          args->frames,
          "Number of frames (default: calibration 20, waved 20 s; pen the whole recording)")
      ->check(kNonNegative);
  command->add_option("--seed", args->seed, "Seed: the same seed gives the same bytes")
      ->capture_default_str();
  command->add_option("--fps", args->fps, "Frame rate (default: 30, the ball scene 60)");
  // calibration scene
  sim::CalibrationSceneOptions& c = args->calibration.options;
  command->add_option("--board", c.board, "Board (calibration scene)")
      ->check(BoardValidator())
      ->capture_default_str();
  command->add_flag("--mono", c.mono, "One camera (calibration scene)");
  command->add_option("--min-distance-mm", c.min_distance_mm, "Nearest board (calibration)")
      ->capture_default_str();
  command->add_option("--max-distance-mm", c.max_distance_mm, "Farthest board (calibration)")
      ->capture_default_str();
  command->add_option("--max-tilt-deg", c.max_tilt_deg, "Largest board tilt (calibration)")
      ->capture_default_str();
  command
      ->add_option("--wave-s",
                   c.wave_s,
                   "The board waved, moving on to a new pose every this many seconds "
                   "(calibration; for calibrate-time --pipeline board; default 20 s of frames)")
      ->check(kPositive);
  // pen scene
  sim::PenSceneOptions& p = args->pen.options;
  command->add_option("--trajectory",
                      args->pen.trajectory,
                      "Tablet recording (SVC) the pen writes (default: built-in loops)");
  command->add_option("--text",
                      args->pen.text,
                      "Text the pen writes in a single-stroke font; \\n starts a line (pen)");
  command->add_option("--font", args->pen.font, "Hershey font (.jhf) for --text (pen)")
      ->capture_default_str();
  command
      ->add_option("--letter-height-mm",
                   args->pen.writing.letter_height_mm,
                   "Capital letter height for --text (pen)")
      ->capture_default_str();
  command
      ->add_option("--writing-speed",
                   args->pen.writing.writing_speed_mm_s,
                   "Tip speed writing --text, mm/s (pen)")
      ->capture_default_str();
  command->add_option("--distance-mm", p.distance_mm, "Camera to writing distance (pen)")
      ->capture_default_str();
  command->add_option("--elevation-deg", p.elevation_deg, "Rig's view below horizontal (pen)")
      ->capture_default_str();
  command->add_option("--hover-mm", p.hover_mm, "Tip height while the pen is up (pen)")
      ->capture_default_str();
  command
      ->add_option("--angle-smoothing-s",
                   p.angle_smoothing_s,
                   "The recording's whole-degree tilt steps smoothed over this (s; 0 renders "
                   "the steps) (pen)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  command->add_flag("--ruler",
                    args->pen.ruler,
                    "The ruler test: 50 mm lines along x and y (pen; vary --distance-mm)");
  command->add_flag("--random-pen",
                    args->pen.random_pen,
                    "A pen of its own per seed: 7-12 mm thick, bands 10-20 mm long anywhere up "
                    "to 90 mm from the tip; pen.yaml says where (pen)");
  command->add_flag(
      "--pivot", args->pen.pivot, "The pen turning about its still tip, for tip calibration (pen)");
  command
      ->add_option(
          "--distractors", p.distractors, "Coloured patches on the desk, band colours first (pen)")
      ->check(kNonNegative)
      ->capture_default_str();
  // ball scene
  sim::BallSceneOptions& b = args->ball.options;
  command->add_option("--shots", b.shots, "Number of shots (ball)")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--min-speed", b.min_speed_m_s, "Slowest kick, m/s (ball)")
      ->capture_default_str();
  command->add_option("--max-speed", b.max_speed_m_s, "Fastest kick, m/s (ball)")
      ->capture_default_str();
  command
      ->add_option("--rest-s", b.rest_s, "The ball lies on its spot this long before a kick (ball)")
      ->capture_default_str();
  command->add_option("--gap-s", b.gap_s, "Time from a crossing to the next shot (ball)")
      ->capture_default_str();
  command
      ->add_option("--max-spin", b.max_spin_rad_s, "Fastest spin, rad/s, each shot 0..this (ball)")
      ->check(CLI::Range(0.0, 200.0))
      ->capture_default_str();
  command->add_flag(
      "--magnus", b.magnus, "The spin bends the flight (Magnus lift); off: it only turns (ball)");
  command
      ->add_option("--rig-behind-m",
                   args->ball.rig_behind_m,
                   "The rig this far behind the goal line, looking at the kick zone (ball; "
                   "default 0.5, the rig at the goal)")
      ->check(CLI::Range(0.0, 20.0));
  command
      ->add_option(
          "--rig-height-m", args->ball.rig_height_m, "The rig this high (ball; default 1.3)")
      ->check(CLI::Range(0.2, 20.0));
  command->add_flag("--second-ball", b.second_ball, "A still ball on the grass (ball)");
  command->add_flag("--walker", b.walker, "A person walking across the background (ball)");
  command
      ->add_option("--ground-board",
                   b.ground_board,
                   "A board lying on the grass for `stereotrack goal`, e.g. chessboard:9x6:100 "
                   "(ball; its first inner corner at 2500,-400,0 mm in the goal frame)")
      ->check(BoardValidator());
  // marker pen scene
  sim::MarkerPenSceneOptions& m = args->markerpen.options;
  command->add_option("--motion", m.motion, "free, pivot or static (markerpen)")
      ->check(CLI::IsMember({"free", "pivot", "static"}))
      ->capture_default_str();
  command->add_option("--pen-distance-mm", m.distance_mm, "Camera to pen centre (markerpen)")
      ->capture_default_str();
  command->add_option("--light", m.light, "Light level, 1 default, 0.4 dim (markerpen)")
      ->capture_default_str();
  command->add_flag_callback(
      "--hand",
      [args] { args->pen.options.hand = args->markerpen.options.hand = true; },
      "A hand holds the pen (pen: a writer's grip 10-45 mm from the tip, truth gains "
      "edges_visible_left/right; markerpen: the shaft below the body, truth gains "
      "markers_whole, markers_partial and visibility.csv)");
  command
      ->add_option("--palm-over-body-mm",
                   m.palm_over_body_mm,
                   "With --hand: the palm this much further up over the body (markerpen; 0-60)")
      ->check(CLI::Range(0.0, 60.0))
      ->capture_default_str();
  command
      ->add_option("--paper",
                   args->pen.options.paper,
                   "The sheet: white, lined (blue rules every 8 mm, a red margin), or pastel "
                   "yellow, blue or green (pen)")
      ->check(CLI::IsMember({"white", "lined", "yellow", "blue", "green"}))
      ->capture_default_str();
  command->add_flag("--lamp",
                    args->pen.options.lamp,
                    "A desk lamp circling the writing, 300-400 mm up, with its shading and "
                    "highlights on the pen; the room dimmer (pen)");
  command
      ->add_option("--stereo-baseline-mm",
                   args->markerpen.stereo_baseline_mm,
                   "A second camera this far right, turned in to the pen (markerpen; 0: one)")
      ->capture_default_str();
  command->add_flag("--video", args->video, "Also write left.avi/right.avi (MJPEG)");
  auto* clutter = command->add_option("--clutter",
                                      args->clutter,
                                      "Random objects in the background, half in the target's "
                                      "colours (calibration, pen, ball, markerpen)");
  clutter->check(kNonNegative)->capture_default_str();
  // camera effects
  command
      ->add_option(
          "--time-offset-s", args->right_time_offset_s, "Right camera exposes this much later (s)")
      ->capture_default_str();
  command
      ->add_option(
          "--readout-s",
          [args](const std::vector<std::string>& value) {
            args->readout_left_s = args->readout_right_s = std::stod(value.at(0));
            return true;
          },
          "Rolling-shutter readout of both cameras, top to bottom row (s; 0: global)")
      ->check(CLI::Range(0.0, 0.999))
      ->type_name("FLOAT");
  command->add_option("--readout-left-s", args->readout_left_s, "The left camera's readout (s)")
      ->check(CLI::Range(0.0, 0.999));
  command->add_option("--readout-right-s", args->readout_right_s, "The right camera's readout (s)")
      ->check(CLI::Range(0.0, 0.999));
  command
      ->add_option("--clock-drift-ppm",
                   args->clock_drift_ppm,
                   "The right camera's clock runs this much fast, so the offset grows (ppm)")
      ->capture_default_str();
  command
      ->add_option("--right-fps",
                   args->right_fps,
                   "The right camera runs free at this rate, numbering its own frames (fps; "
                   "default: frame for frame with the left)")
      ->check(kPositive);
  command
      ->add_option("--timestamp-jitter-s",
                   args->timestamp_jitter_s,
                   "Jitter of the timestamps.csv each camera's folder gets (s)")
      ->capture_default_str();
  command->add_flag("--timing-in-rig",
                    args->timing_in_rig,
                    "Write the true offset and readouts into rig.yaml (else only scene.yaml)");
  command->add_option("--drop-rate", args->drop_rate, "Share of frames missing on one side (0..1)")
      ->capture_default_str();
  command->add_flag("--auto-exposure",
                    args->response.auto_exposure,
                    "Each camera's auto-exposure moves the brightness in ramps within +-40 % "
                    "over a second, as a webcam's control loop does (its own per camera)");
  command->add_flag("--white-balance-drift",
                    args->response.white_balance_drift,
                    "Each camera's white balance wanders: red and blue gains within +-15 % on "
                    "6-12 s cycles");
  sim::RenderOptions& r = args->render;
  command->add_option("--supersampling", r.supersampling, "Samples per pixel side (1..8)")
      ->capture_default_str();
  command->add_option("--exposure-s", r.exposure_s, "Exposure for motion blur (s)")
      ->capture_default_str();
  command->add_option("--motion-samples", r.motion_samples, "Time samples per exposure (1..32)")
      ->capture_default_str();
  command->add_option("--read-noise", r.read_noise_dn, "Read noise sigma (DN, 0..10)")
      ->capture_default_str();
  command->add_option("--shot-noise", r.shot_noise, "Shot noise variance per DN (0..1)")
      ->capture_default_str();
  command->add_option("--vignetting", r.vignetting, "Light lost in the corners (0..1)")
      ->capture_default_str();
  command->add_option("--defocus-px", r.defocus_sigma_px, "Defocus blur sigma (px)")
      ->capture_default_str();
  command->add_option("--jpeg", r.jpeg_quality, "JPEG round trip quality (0 off, 1..100)")
      ->capture_default_str();
}

void FinishSimulationJob(SimulationJob* args) {
  try {
    args->calibration.options.clutter = args->clutter;
    args->ball.options.clutter = args->clutter;
    args->markerpen.options.clutter = args->clutter;
    args->pen.options.clutter = args->clutter;
    args->render.Check();
    args->calibration.options.Check();
    args->pen.options.Check();
    args->ball.options.Check();
    args->markerpen.options.Check();
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

SimulationJob ParseSimulationJob(const std::vector<std::string>& args) {
  CLI::App command("simulate", "stereotrack simulate");
  SimulationJob job;
  AddSimulateFlags(&command, &job);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // as CLI11 takes them
  try {
    command.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw UsageError(fmt::format("simulate: {}", e.what()));
  }
  FinishSimulationJob(&job);
  return job;
}

void AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulationJob>();
  CLI::App* command =
      app.add_subcommand("simulate", "Render a synthetic scene with exact ground truth");
  AddSimulateFlags(command, args.get());
  command->callback([args] {
    FinishSimulationJob(args.get());
    if (args->out.empty()) throw UsageError("simulate: give --out DIR (the folder to write)");
    std::cout << RunSimulation(*args) << "\n";
  });
}

}  // namespace stereotrack::apps
