#pragma once

// What every streaming command (pen, ball, ...) shares on its command line and in its summary:
// the runner's flags (--realtime, --speed, --queue), the output layer's flags (--jsonl, --tcp,
// --tcp-host, --tcp-connect, --udp, --serial, --baud), and the --stats report.

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "stereotrack/io/line_outputs.h"
#include "stereotrack/runner/runner.h"

namespace stereotrack::apps {

// The runner's flags, and --preload (decode every pair before the run starts).
void AddRunnerFlags(CLI::App* command, RunnerOptions* options, bool* preload);

// With `preload`, every pair of `source` read into memory first (so a --realtime replay
// measures the pipeline, not the image decoder); otherwise `source` itself.
std::unique_ptr<StereoSource> MaybePreload(std::unique_ptr<StereoSource> source, bool preload);
// `what` names the lines in the help ("each row", "arm commands").
void AddOutputFlags(CLI::App* command, LineOutputOptions* options, const std::string& what);

// The runner's counts, and with `timing` the latency and per-stage percentiles (ms).
nlohmann::json RunnerJson(const RunnerStats& stats, bool timing);
// What each output did (clients dropped, lines dropped, reconnects).
nlohmann::json OutputsJson(const LineOutputs& outputs);
// The --stats lines for people: frames received / processed / dropped, then one line per
// histogram (median, 99 %, max).
std::string RunnerText(const nlohmann::json& runner);
// What every run's text summary says after its line (without --stats) when something went
// wrong on the way: frames dropped (how many of how many, and --preload where a replay fell
// behind its schedule and the frames were not preloaded), an output client that never
// connected. Empty when nothing did.
std::string RunWarnings(const nlohmann::json& summary, bool preloaded);

}  // namespace stereotrack::apps
