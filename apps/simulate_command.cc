// stereotrack simulate: renders a scene with exact ground truth into a folder that the
// pipelines read with --input DIR (rig.yaml or camera.yaml, left/ right/ or cam/, truth.csv,
// scene.yaml, and the scene's own files).

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/core.hpp>

#include "board_validator.h"
#include "commands.h"
#include "scene_recipes.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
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
  int frames = 0;
  uint64_t seed = 1;
  double fps = 30;
  CalibrationSceneArgs calibration;
  PenSceneArgs pen;
  sim::RenderOptions render;
};

void WriteRenderOptions(cv::FileStorage& fs, const sim::RenderOptions& r) {
  fs << "render"
     << "{"
     << "supersampling" << r.supersampling << "adaptive" << static_cast<int>(r.adaptive)
     << "adaptive_contrast" << r.adaptive_contrast << "exposure_s" << r.exposure_s
     << "motion_samples" << r.motion_samples << "gain_dn" << r.gain_dn << "read_noise_dn"
     << r.read_noise_dn << "shot_noise" << r.shot_noise << "vignetting" << r.vignetting
     << "defocus_sigma_px" << r.defocus_sigma_px << "jpeg_quality" << r.jpeg_quality << "}";
}

void RunSimulate(const SimulateArgs& args) {
  THROW_CHECK(args.fps > 0, "--fps: expected a positive rate, got {}", args.fps);
  const StereoRig rig = sim::DefaultStereoRig();
  const SceneRecipe recipe =
      args.scene == "calibration"
          ? CalibrationRecipe(rig, args.calibration, args.frames, args.fps, args.seed)
          : PenRecipe(rig, args.pen, args.frames, args.fps, args.seed);
  const fs::path out(args.out);
  fs::create_directories(out);
  if (recipe.mono) {
    WriteCamera((out / "camera.yaml").string(), rig.left());
  } else {
    WriteRig((out / "rig.yaml").string(), rig);
  }
  struct View {
    std::string folder;
    Rigid3d world_from_camera;
    std::unique_ptr<sim::Renderer> renderer;
  };
  std::vector<View> views;
  views.push_back({recipe.mono ? "cam" : "left",
                   Rigid3d(),
                   std::make_unique<sim::Renderer>(rig.left(), args.render)});
  if (!recipe.mono) {
    views.push_back({"right",
                     rig.left_from_right(),
                     std::make_unique<sim::Renderer>(rig.right(), args.render)});
  }
  for (const View& view : views) fs::create_directories(out / view.folder);

  CsvWriter truth((out / "truth.csv").string(), recipe.truth_columns);
  ProgressBar progress("rendering", recipe.frames);
  for (int frame = 0; frame < recipe.frames; ++frame) {
    const double time_s = frame / recipe.fps;
    const sim::SceneAt scene_at = [&](double t) { return recipe.scene_at(frame, t); };
    for (size_t v = 0; v < views.size(); ++v) {
      const cv::Mat image = views[v].renderer->Render(
          scene_at, time_s, views[v].world_from_camera, Random::Mix(args.seed, frame * 2 + v));
      WriteImageFile((out / views[v].folder / fmt::format("{:06d}.png", frame)).string(), image);
    }
    truth.Row(recipe.truth_row(frame, time_s));
    progress.Step();
  }
  truth.Close();
  progress.Finish();

  const std::string scene_yaml = (out / "scene.yaml").string();
  const std::string temporary = TemporaryPathFor(scene_yaml);
  {
    cv::FileStorage fs(temporary, cv::FileStorage::WRITE);
    THROW_CHECK(fs.isOpened(), "{}: cannot be written", scene_yaml);
    fs << "scene" << args.scene << "frames" << recipe.frames << "seed"
       << static_cast<int>(args.seed) << "fps" << recipe.fps;
    recipe.write_files(args.out, fs);
    WriteRenderOptions(fs, args.render);
  }
  CommitTemporary(temporary, scene_yaml);
  std::cout << fmt::format("{}: {} frames of the {} scene ({}), {}\n",
                           args.out,
                           recipe.frames,
                           args.scene,
                           recipe.mono ? "mono" : "stereo",
                           recipe.description);
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* command =
      app.add_subcommand("simulate", "Render a synthetic scene with exact ground truth");
  command->add_option("scene", args->scene, "Scene to render (so far: calibration, pen)")
      ->required()
      ->check(CLI::IsMember({"calibration", "pen"}));
  command->add_option("--out", args->out, "Output folder")->required();
  command
      ->add_option("--frames",
                   args->frames,
                   "Number of frames (default: calibration 20, pen the whole recording)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--seed", args->seed, "Seed: the same seed gives the same bytes")
      ->capture_default_str();
  command->add_option("--fps", args->fps, "Frame rate of the timestamps")->capture_default_str();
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
  // pen scene
  sim::PenSceneOptions& p = args->pen.options;
  command->add_option("--trajectory",
                      args->pen.trajectory,
                      "Tablet recording (SVC) the pen writes (default: built-in loops)");
  command->add_option("--distance-mm", p.distance_mm, "Camera to writing distance (pen)")
      ->capture_default_str();
  command->add_option("--elevation-deg", p.elevation_deg, "Rig's view below horizontal (pen)")
      ->capture_default_str();
  command->add_option("--hover-mm", p.hover_mm, "Tip height while the pen is up (pen)")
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
      args->calibration.options.Check();
      args->pen.options.Check();
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
    RunSimulate(*args);
  });
}

}  // namespace stereotrack::apps
