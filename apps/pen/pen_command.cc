// stereotrack pen: handwriting capture with a stereo rig and a pen with two coloured bands.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "common/counted.h"
#include "common/number_checks.h"
#include "common/stop_signal.h"
#include "common/stream_flags.h"
#include "pen/pen_job.h"

namespace stereotrack::apps {

namespace {

// The options `pen` and `pen tune` share: where the rig, pen and frames come from.
void AddInputOptions(CLI::App* command, PenJob* job) {
  command->add_option("--input", job->input, "Folder with rig.yaml, pen.yaml, left/, right/");
  command->add_option("--rig", job->rig, "Rig file (default: INPUT/rig.yaml)");
  command->add_option("--pen", job->pen, "Pen description (default: INPUT/pen.yaml)");
  command->add_option("--left", job->left, "Left frames (folder, 'glob', video, v4l2:, gst:)");
  command->add_option("--right", job->right, "Right frames");
  command->add_option("--fps", job->fps, "Frame rate of image sequences (they carry no times)")
      ->check(kPositive)
      ->capture_default_str();
}

}  // namespace

void AddPenCommand(CLI::App& app) {
  auto job = std::make_shared<PenJob>();
  auto json_output = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "pen", "Track a pen with a green and a yellow band in stereo and capture handwriting");
  AddInputOptions(command, job.get());
  command->add_option("--method", job->method, "default or baseline (the reference algorithm)")
      ->check(CLI::IsMember({"default", "baseline"}))
      ->capture_default_str();
  command->add_option("--out", job->out, "Trace CSV, one row per frame (required)");
  command->add_option("--svg", job->svg, "Strokes as SVG (mm on the writing surface)");
  command->add_option("--inkml", job->inkml, "Strokes as InkML (X, Y, T, azimuth, elevation)");
  AddOutputFlags(command, &job->outputs, "each row");
  AddRunnerFlags(command, &job->runner, &job->replay);
  command->add_flag(
      "--stats", job->stats, "Report frame counts, latency and per-stage time percentiles");
  command->add_option(
      "--overlay", job->overlay, "Left camera with the overlay, as a video (.mp4 or .avi)");
  command->add_flag("--view", job->view, "Show the overlay in a window (keys: space n r q)");
  command->add_option("--surface",
                      job->surface,
                      "Writing surface from a board on the desk: a pose CSV (calibrate --poses); "
                      "default: fitted to the tips");
  command->add_flag("--self-calibrate",
                    job->self_calibrate,
                    "Refine the right camera's rotation from the pen's band edges as the frames "
                    "come (a knocked rig)");
  command->add_option(
      "--save-rig", job->save_rig, "With --self-calibrate: the rig as refined, written at the end");
  command->add_flag("--json", *json_output, "Print the summary as JSON on stdout");

  auto tune = std::make_shared<PenJob>();
  auto tune_frames = std::make_shared<int>(10);
  auto tune_json = std::make_shared<bool>(false);
  CLI::App* tune_command = command->add_subcommand(
      "tune", "Learn the bands' colour boxes from frames that show the pen; write pen.yaml");
  AddInputOptions(tune_command, tune.get());
  tune_command->add_option("--frames", *tune_frames, "Frames to learn from (the first N)")
      ->check(kPositive)
      ->capture_default_str();
  tune_command->add_option("--out", tune->out, "pen.yaml to write")->required();
  tune_command->add_flag("--json", *tune_json, "Print the summary as JSON on stdout");
  tune_command->callback([tune, tune_frames, tune_json] {
    const nlohmann::json summary = RunPenTune(*tune, *tune_frames);
    if (*tune_json) {
      std::cout << summary.dump(2) << std::endl;
      return;
    }
    std::cout << fmt::format(
        "learned from {} of {} frames: green HSV {} .. {}, yellow {} .. {}; "
        "wrote {}\n",
        summary["frames_used"].get<int>(),
        summary["frames"].get<size_t>(),
        summary["green_hsv"]["min"].dump(),
        summary["green_hsv"]["max"].dump(),
        summary["yellow_hsv"]["min"].dump(),
        summary["yellow_hsv"]["max"].dump(),
        tune->out);
  });

  auto pivot = std::make_shared<PenJob>();
  auto pivot_json = std::make_shared<bool>(false);
  CLI::App* pivot_command = command->add_subcommand(
      "pivot",
      "Measure the tip offset from frames with the tip held on one point while the pen turns");
  AddInputOptions(pivot_command, pivot.get());
  pivot_command->add_option("--out", pivot->out, "pen.yaml to write")->required();
  pivot_command->add_flag("--json", *pivot_json, "Print the summary as JSON on stdout");
  pivot_command->callback([pivot, pivot_json] {
    const nlohmann::json summary = RunPenPivot(*pivot);
    if (*pivot_json) {
      std::cout << summary.dump(2) << std::endl;
      return;
    }
    std::cout << fmt::format(
        "tip offset {:+.3f} mm ({:+.3f} mm from the pen file), pivot RMS {:.3f} mm over {} "
        "frames, axis turned {:.1f} degrees RMS; wrote {}\n",
        summary["tip_offset_mm"].get<double>(),
        summary["correction_mm"].get<double>(),
        summary["rms_mm"].get<double>(),
        summary["frames_used"].get<int>(),
        summary["axis_spread_deg"].get<double>(),
        pivot->out);
  });

  command->callback([command, job, json_output] {
    if (command->got_subcommand("tune") || command->got_subcommand("pivot")) return;
    job->runner.stop = StopOnSignals();
    const nlohmann::json summary = RunPen(*job);
    if (*json_output) {
      std::cout << summary.dump(2) << std::endl;
    } else {
      if (job->stats) std::cout << RunnerText(summary["runner"]);
      std::cout << fmt::format("{}: {}, pen found in {}, {}{}; wrote {}\n",
                               job->method,
                               Counted(summary["frames"].get<int>(), "frame"),
                               summary["found"].get<int>(),
                               Counted(summary["strokes"].get<int>(), "stroke"),
                               summary.contains("no_surface")
                                   ? fmt::format(" (no writing surface, so no pen-down: {}; "
                                                 "film more writing, or give --surface)",
                                                 summary["no_surface"].get<std::string>())
                                   : std::string(),
                               job->out);
      std::cout << RunWarnings(summary, job->replay.preloaded());
    }
  });
}

}  // namespace stereotrack::apps
