// stereotrack simulate: renders a scene with exact ground truth into a folder that the
// pipelines read with --input DIR (rig.yaml or camera.yaml, left/ right/ or cam/, truth.csv,
// scene.yaml).

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/core.hpp>

#include "board_validator.h"
#include "commands.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/sim/calibration_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/progress_bar.h"
#include "stereotrack/util/random.h"

namespace stereotrack::apps {
namespace {

namespace fs = std::filesystem;

struct SimulateArgs {
  std::string scene;
  std::string out;
  int frames = 20;
  uint64_t seed = 1;
  double fps = 30;
  sim::CalibrationSceneOptions calibration;
  sim::RenderOptions render;
};

void WriteSceneYaml(const std::string& path, const SimulateArgs& args, int frames) {
  const std::string temporary = TemporaryPathFor(path);
  cv::FileStorage fs(temporary, cv::FileStorage::WRITE);
  THROW_CHECK(fs.isOpened(), "{}: cannot be written", path);
  fs << "scene" << args.scene << "frames" << frames << "seed" << static_cast<int>(args.seed)
     << "fps" << args.fps;
  fs << "board" << args.calibration.board << "mono" << static_cast<int>(args.calibration.mono)
     << "min_distance_mm" << args.calibration.min_distance_mm << "max_distance_mm"
     << args.calibration.max_distance_mm << "max_tilt_deg" << args.calibration.max_tilt_deg
     << "image_margin_px" << args.calibration.image_margin_px << "paper_margin_mm"
     << args.calibration.paper_margin_mm;
  const sim::RenderOptions& r = args.render;
  fs << "render"
     << "{"
     << "supersampling" << r.supersampling << "exposure_s" << r.exposure_s << "motion_samples"
     << r.motion_samples << "gain_dn" << r.gain_dn << "read_noise_dn" << r.read_noise_dn
     << "shot_noise" << r.shot_noise << "vignetting" << r.vignetting << "defocus_sigma_px"
     << r.defocus_sigma_px << "jpeg_quality" << r.jpeg_quality << "}";
  fs.release();
  CommitTemporary(temporary, path);
}

void RunSimulate(SimulateArgs args) {
  args.calibration.frames = args.frames;
  args.calibration.seed = args.seed;
  THROW_CHECK(args.fps > 0, "--fps: expected a positive rate, got {}", args.fps);
  const StereoRig rig = sim::DefaultStereoRig();
  const sim::CalibrationScene scene(rig, args.calibration);
  const bool mono = args.calibration.mono;

  fs::create_directories(args.out);
  if (mono) {
    WriteCamera((fs::path(args.out) / "camera.yaml").string(), rig.left());
  } else {
    WriteRig((fs::path(args.out) / "rig.yaml").string(), rig);
  }
  struct View {
    std::string folder;
    Rigid3d world_from_camera;
    std::unique_ptr<sim::Renderer> renderer;
  };
  std::vector<View> views;
  views.push_back(
      {mono ? "cam" : "left", Rigid3d(), std::make_unique<sim::Renderer>(rig.left(), args.render)});
  if (!mono) {
    views.push_back({"right",
                     rig.left_from_right(),
                     std::make_unique<sim::Renderer>(rig.right(), args.render)});
  }
  for (const View& view : views) fs::create_directories(fs::path(args.out) / view.folder);

  CsvWriter truth((fs::path(args.out) / "truth.csv").string(),
                  {"frame", "time_s", "x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz", "found"});
  ProgressBar progress("rendering", scene.NumFrames());
  for (int frame = 0; frame < scene.NumFrames(); ++frame) {
    const double time_s = frame / args.fps;
    const sim::SceneAt scene_at = [&](double) { return scene.SceneOf(frame); };
    for (size_t v = 0; v < views.size(); ++v) {
      const cv::Mat image = views[v].renderer->Render(
          scene_at, time_s, views[v].world_from_camera, Random::Mix(args.seed, frame * 2 + v));
      WriteImageFile(
          (fs::path(args.out) / views[v].folder / fmt::format("{:06d}.png", frame)).string(),
          image);
    }
    const Rigid3d& pose = scene.RigFromBoard(frame);
    truth.Row({double(frame),
               time_s,
               pose.translation.x(),
               pose.translation.y(),
               pose.translation.z(),
               pose.rotation.w(),
               pose.rotation.x(),
               pose.rotation.y(),
               pose.rotation.z(),
               1.0});
    progress.Step();
  }
  truth.Close();
  progress.Finish();
  WriteSceneYaml((fs::path(args.out) / "scene.yaml").string(), args, scene.NumFrames());
  std::cout << fmt::format("{}: {} frames of the {} scene ({}), board {}\n",
                           args.out,
                           scene.NumFrames(),
                           args.scene,
                           mono ? "mono" : "stereo",
                           scene.board().ToString());
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* command =
      app.add_subcommand("simulate", "Render a synthetic scene with exact ground truth");
  command->add_option("scene", args->scene, "Scene to render (so far: calibration)")
      ->required()
      ->check(CLI::IsMember({"calibration"}));
  command->add_option("--out", args->out, "Output folder")->required();
  command->add_option("--frames", args->frames, "Number of frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--seed", args->seed, "Seed: the same seed gives the same bytes")
      ->capture_default_str();
  command->add_option("--fps", args->fps, "Frame rate of the timestamps")->capture_default_str();
  // calibration scene
  command->add_option("--board", args->calibration.board, "Board (calibration scene)")
      ->check(BoardValidator())
      ->capture_default_str();
  command->add_flag("--mono", args->calibration.mono, "One camera (calibration scene)");
  command
      ->add_option("--min-distance-mm", args->calibration.min_distance_mm, "Nearest board distance")
      ->capture_default_str();
  command
      ->add_option(
          "--max-distance-mm", args->calibration.max_distance_mm, "Farthest board distance")
      ->capture_default_str();
  command->add_option("--max-tilt-deg", args->calibration.max_tilt_deg, "Largest board tilt")
      ->capture_default_str();
  // camera effects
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
  command->callback([args] {
    try {
      args->render.Check();
      args->calibration.Check();
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
    RunSimulate(*args);
  });
}

}  // namespace stereotrack::apps
