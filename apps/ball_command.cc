// stereotrack ball: a goalkeeper's stereo ball tracker — ball in 3D, its goal crossing, and
// commands for the arm.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "ball_job.h"
#include "commands.h"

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
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--method", job->method, "default or baseline (the reference algorithm)")
      ->check(CLI::IsMember({"default", "baseline"}))
      ->capture_default_str();
  command->add_option("--out", job->out, "CSV, one row per frame (required)");
  command->add_option("--tcp", job->tcp_port, "Serve arm commands to TCP clients on this port")
      ->check(CLI::Range(0, 65535));
  command->add_option("--tcp-host", job->tcp_host, "Address to serve on (0.0.0.0: all)")
      ->capture_default_str();
  command->add_option(
      "--tcp-connect", job->tcp_connect, "Send arm commands to a controller at HOST:PORT");
  command->add_option("--serial", job->serial, "Send arm commands to a serial port (8N1)");
  command->add_option("--baud", job->baud, "Serial baud rate")->capture_default_str();
  command->add_flag("--stats", job->stats, "Report frame-to-command latency percentiles");
  command->add_flag("--json", *json_output, "Print the summary as JSON on stdout");
  command->callback([job, json_output] {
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
    if (job->stats) {
      const nlohmann::json& c = summary["command_latency_ms"];
      const nlohmann::json& f = summary["frame_latency_ms"];
      std::cout << fmt::format(
          "latency from a frame's arrival to its arm command: median {:.3f} ms, 99% {:.3f} ms, "
          "max {:.3f} ms ({} commands); per frame: median {:.3f} ms, 99% {:.3f} ms\n",
          c["p50"].get<double>(),
          c["p99"].get<double>(),
          c["max"].get<double>(),
          c["count"].get<size_t>(),
          f["p50"].get<double>(),
          f["p99"].get<double>());
    }
  });
}

}  // namespace stereotrack::apps
