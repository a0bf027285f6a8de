// stereotrack ball: a goalkeeper's stereo ball tracker — ball in 3D, its goal crossing, and
// commands for the arm.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "ball/ball_job.h"
#include "commands.h"
#include "common/number_checks.h"
#include "common/stop_signal.h"
#include "common/stream_flags.h"

namespace stereotrack::apps {

void AddBallCommand(CLI::App& app) {
  auto job = std::make_shared<BallJob>();
  auto json_output = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "ball", "Track a kicked ball in stereo, predict its goal crossing, command the arm");
  command->add_option("--input", job->input, "Folder with rig.yaml, goal.yaml, left/, right/");
  command->add_option("--rig", job->rig, "Rig file (default: INPUT/rig.yaml)");
  command->add_option("--goal", job->goal, "Goal file (default: INPUT/goal.yaml)");
  command->add_option("--left", job->left, "Left frames (folder, 'glob', video, v4l2:, gst:)");
  command->add_option("--right", job->right, "Right frames");
  command->add_option("--fps", job->fps, "Frame rate of image sequences (they carry no times)")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--method", job->method, "default or baseline (the reference algorithm)")
      ->check(CLI::IsMember({"default", "baseline"}))
      ->capture_default_str();
  command
      ->add_option("--lift",
                   job->options.filter.lift_prior_mm_s2,
                   "Also estimate a constant lift (curling shots): its prior std, mm/s^2 (0 "
                   "off; 3000 suits footballs)")
      ->check(kNonNegative)
      ->capture_default_str();
  command->add_option("--out", job->out, "CSV, one row per frame (required)");
  AddOutputFlags(command, &job->outputs, "arm commands");
  command->add_flag("--view", job->view, "Show the overlay in a window (keys: space n r b q)");
  command->add_option("--overlay", job->overlay, "Write the overlay to a video (.mp4 or .avi)");
  AddRunnerFlags(command, &job->runner, &job->replay);
  command->add_flag(
      "--stats", job->stats, "Report frame counts, latency and per-stage time percentiles");
  command->add_flag("--json", *json_output, "Print the summary as JSON on stdout");
  command->callback([job, json_output] {
    job->runner.stop = StopOnSignals();
    const nlohmann::json summary = RunBall(*job);
    if (*json_output) {
      std::cout << summary.dump(2) << std::endl;
      return;
    }
    std::cout << fmt::format(
        "{}: {} frames, ball measured in {}, {} tracks, {} arm commands; "
        "wrote {}\n",
        job->method,
        summary["frames"].get<int>(),
        summary["found"].get<int>(),
        summary["tracks"].get<int>(),
        summary["commands"].get<int>(),
        job->out);
    std::cout << RunWarnings(summary, job->replay.preloaded());
    if (job->stats) {
      const nlohmann::json& c = summary["command_latency_ms"];
      std::cout << RunnerText(summary["runner"])
                << fmt::format(
                       "  {:<28} median {:8.3f} ms   99% {:8.3f} ms   max "
                       "{:8.3f} ms ({} commands)\n",
                       "latency (arrival->command)",
                       c["p50"].get<double>(),
                       c["p99"].get<double>(),
                       c["max"].get<double>(),
                       c["count"].get<int>());
    }
  });
}

}  // namespace stereotrack::apps
