// stereotrack pen: handwriting capture with a stereo rig and a pen with two coloured bands.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "pen_job.h"

namespace stereotrack::apps {

void AddPenCommand(CLI::App& app) {
  auto job = std::make_shared<PenJob>();
  auto json_output = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "pen", "Track a pen with a green and a yellow band in stereo and capture handwriting");
  command->add_option("--input", job->input, "Folder with rig.yaml, pen.yaml, left/, right/");
  command->add_option("--rig", job->rig, "Rig file (default: INPUT/rig.yaml)");
  command->add_option("--pen", job->pen, "Pen description (default: INPUT/pen.yaml)");
  command->add_option("--left", job->left, "Left frames (folder, 'glob', video, v4l2:, gst:)");
  command->add_option("--right", job->right, "Right frames");
  command->add_option("--method", job->method, "default or baseline (the reference algorithm)")
      ->check(CLI::IsMember({"default", "baseline"}))
      ->capture_default_str();
  command->add_option("--fps", job->fps, "Frame rate of image sequences (they carry no times)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--out", job->out, "Trace CSV, one row per frame")->required();
  command->add_option("--svg", job->svg, "Strokes as SVG (mm on the writing surface)");
  command->add_option("--inkml", job->inkml, "Strokes as InkML (X, Y, T, azimuth, elevation)");
  command->add_flag("--json", *json_output, "Print the summary as JSON on stdout");
  command->callback([job, json_output] {
    const nlohmann::json summary = RunPen(*job);
    if (*json_output) {
      std::cout << summary.dump(2) << std::endl;
    } else {
      std::cout << fmt::format("{}: {} frames, pen found in {}, {} strokes; wrote {}\n",
                               job->method,
                               summary["frames"].get<int>(),
                               summary["found"].get<int>(),
                               summary["strokes"].get<size_t>(),
                               job->out);
    }
  });
}

}  // namespace stereotrack::apps
