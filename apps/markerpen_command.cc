// stereotrack markerpen: the 6-DoF pose of a pen carrying ArUco markers, from one camera.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "markerpen_job.h"
#include "stream_flags.h"

namespace stereotrack::apps {

void AddMarkerPenCommand(CLI::App& app) {
  CLI::App* command =
      app.add_subcommand("markerpen", "A pen carrying ArUco markers: its 6-DoF pose and tip");
  command->require_subcommand(1);
  auto job = std::make_shared<MarkerPenJob>();
  auto json_output = std::make_shared<bool>(false);
  CLI::App* track = command->add_subcommand("track", "The pen's pose and tip in every frame");
  track
      ->add_option("--input",
                   job->input,
                   "Folder with camera.yaml, markerpen.yaml, cam/; or frames (folder, 'glob', "
                   "video, v4l2:, gst:) with --camera and --model")
      ->required();
  track->add_option("--camera", job->camera, "Camera file (default: INPUT/camera.yaml)");
  track->add_option("--model", job->model, "markerpen.yaml (default: INPUT/markerpen.yaml)");
  track->add_option("--method", job->method, "default or baseline (the reference algorithm)")
      ->check(CLI::IsMember({"default", "baseline"}))
      ->capture_default_str();
  track->add_option("--fps", job->fps, "Frame rate of image sequences (they carry no times)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  track->add_option("--out", job->out, "Pose CSV, one row per frame (required)");
  AddOutputFlags(track, &job->outputs, "each frame's pose");
  track->add_flag("--json", *json_output, "Print the summary as JSON on stdout");
  track->callback([job, json_output] {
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
}

}  // namespace stereotrack::apps
