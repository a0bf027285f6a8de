// stereotrack bench <pipeline>: the baseline and the default method on the same frames in one
// process, alternating, the median frame rate of each over repeated runs and their ratio
// (DESIGN.md "Performance habits"). Frames come from --input DIR or are rendered in memory.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/bench_common.h"
#include "commands.h"
#include "common/number_checks.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {

void AddBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* command = app.add_subcommand(
      "bench", "Baseline against default method on the same frames, in one process");
  command->add_option("pipeline", args->pipeline, "Pipeline: pen, ball, markerpen or planes")
      ->required()
      ->check(CLI::IsMember({"pen", "ball", "markerpen", "planes"}));
  command->add_option("--input", args->input, "Scene folder (default: render one in memory)");
  command
      ->add_option("--frames",
                   args->frames,
                   "Frames to use (pen: played forwards and back, default 30; ball: default all)")
      ->check(kNonNegative)
      ->capture_default_str();
  command->add_option("--threads", args->threads, "Threads (2: one camera per thread)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command->add_option("--repeats", args->repeats, "Runs per method; the median is reported")
      ->check(kPositive)
      ->capture_default_str();
  command
      ->add_option("--min-seconds", args->min_seconds, "Shortest timed run of the default method")
      ->check(kNonNegative)
      ->capture_default_str();
  command->add_flag("--rig",
                    args->rig,
                    "markerpen: also track with two cameras, a second one 250 mm to the right");
  command->add_flag("--json", args->json, "Print one JSON object on stdout");
  command->callback([args] {
    if (args->pipeline == "ball") {
      const nlohmann::json r = BenchBall(*args);
      std::cout << (args->json ? r.dump(2) + "\n" : BallBenchText(r));
      return;
    }
    if (args->pipeline == "markerpen") {
      const nlohmann::json r = BenchMarkerPen(*args);
      std::cout << (args->json ? r.dump(2) + "\n" : MarkerPenBenchText(r));
      return;
    }
    if (args->pipeline == "planes") {
      const nlohmann::json r = BenchPlanes(*args);
      std::cout << (args->json ? r.dump(2) + "\n" : PlanesBenchText(r));
      return;
    }
    if (args->pipeline != "pen") {
      throw UsageError(fmt::format("bench: the {} pipeline does not exist yet", args->pipeline));
    }
    const nlohmann::json r = BenchPen(*args);
    std::cout << (args->json ? r.dump(2) + "\n" : PenBenchText(r));
  });
}

}  // namespace stereotrack::apps
