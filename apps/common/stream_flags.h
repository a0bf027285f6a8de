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

// How a recording is replayed: read into memory first (so a --realtime replay measures the
// pipeline, not the image decoder), that many times over (a long run from a short recording),
// with faults put in (a plan file, io/fault_injection.h).
struct ReplayOptions {
  bool preload = false;
  int loops = 1;
  std::string faults;

  bool preloaded() const { return preload || loops > 1; }
};

// The runner's flags, and --preload, --loop and --faults.
void AddRunnerFlags(CLI::App* command, RunnerOptions* options, ReplayOptions* replay);

// `source` as `replay` asks: preloaded and looped, with the faults put in; `source` itself
// where it asks for none. Throws Error for a live source given --preload or --loop, and for a
// bad plan file.
std::unique_ptr<StereoSource> PrepareReplay(std::unique_ptr<StereoSource> source,
                                            const ReplayOptions& replay);
// `what` names the lines in the help ("each row", "arm commands").
void AddOutputFlags(CLI::App* command, LineOutputOptions* options, const std::string& what);

// The runner's counts, and with `timing` the latency and per-stage percentiles (ms).
nlohmann::json RunnerJson(const RunnerStats& stats, bool timing);
// What each output did (clients dropped, lines dropped, reconnects).
nlohmann::json OutputsJson(const LineOutputs& outputs);
// The --stats lines for people: frames received / processed / dropped, the faults where there
// were any, then one line per histogram (median, 99 %, max).
std::string RunnerText(const nlohmann::json& runner);
// The runner's fault counts (RunnerJson's "faults") in a line.
std::string FaultText(const nlohmann::json& faults);
// What every run's text summary says after its line (without --stats) when something went
// wrong on the way: frames dropped (how many of how many, and --preload where a replay fell
// behind its schedule and the frames were not preloaded), bad pairs dropped and stalls, an
// output client that never connected. Empty when nothing did.
std::string RunWarnings(const nlohmann::json& summary, bool preloaded);

}  // namespace stereotrack::apps
