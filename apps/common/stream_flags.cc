#include "common/stream_flags.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/number_checks.h"
#include "stereotrack/io/fault_injection.h"
#include "stereotrack/io/memory_stereo_source.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {
namespace {

nlohmann::json Percentiles(const LatencyHistogram& h) {
  return {{"count", h.count()},
          {"p50", h.Quantile(0.5)},
          {"p99", h.Quantile(0.99)},
          {"max", h.max()},
          {"mean", h.mean()}};
}

}  // namespace

void AddRunnerFlags(CLI::App* command, RunnerOptions* options, ReplayOptions* replay) {
  command->add_flag("--realtime",
                    options->realtime,
                    "Replay at the frames' own rate, dropping what processing cannot keep up with");
  command->add_option("--speed", options->speed, "Replay speed with --realtime (2: twice as fast)")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--queue", options->queue_capacity, "Frames that may wait for processing")
      ->check(kPositive)
      ->capture_default_str();
  command->add_flag("--preload",
                    replay->preload,
                    "Decode every frame before starting (replays that outrun decoding)");
  command
      ->add_option("--loop",
                   replay->loops,
                   "Replay the recording this many times over from memory (implies --preload), "
                   "frame numbers and times running on")
      ->check(kPositive)
      ->capture_default_str();
  command
      ->add_option("--faults",
                   replay->faults,
                   "Put the faults a plan lists into the stream (CSV: position,fault,side,seconds; "
                   "README: Reliability)")
      ->check(CLI::ExistingFile);
}

std::unique_ptr<StereoSource> PrepareReplay(std::unique_ptr<StereoSource> source,
                                            const ReplayOptions& replay) {
  // Read first, so that a bad plan is reported before the frames are decoded.
  std::vector<PlannedFault> plan;
  if (!replay.faults.empty()) plan = ReadFaultPlan(replay.faults);
  if (replay.preload || replay.loops > 1) {
    THROW_CHECK(source->NumFrames().has_value(),
                "{}: {} is a live source; only recordings can be read ahead",
                replay.loops > 1 ? "--loop" : "--preload",
                source->Describe());
    std::vector<StereoFrame> frames;
    StereoFrame frame;
    while (source->Read(&frame)) frames.push_back(frame);
    spdlog::info("preloaded {} pairs from {}", frames.size(), source->Describe());
    source = std::make_unique<MemoryStereoSource>(std::move(frames), replay.loops);
  }
  if (!replay.faults.empty()) {
    spdlog::info("putting {} faults from {} into the stream", plan.size(), replay.faults);
    source = InjectFaults(std::move(source), std::move(plan));
  }
  return source;
}

void AddOutputFlags(CLI::App* command, LineOutputOptions* options, const std::string& what) {
  command->add_option(
      "--jsonl", options->jsonl, fmt::format("Write {} as JSON lines to a file", what));
  command
      ->add_option("--tcp",
                   options->tcp_port,
                   fmt::format("Serve {} to TCP clients on this port (0: any)", what))
      ->check(CLI::Range(0, 65535));
  command->add_option("--tcp-host", options->tcp_host, "Address to serve on (0.0.0.0: all)")
      ->capture_default_str();
  command->add_option("--tcp-connect",
                      options->tcp_connect,
                      fmt::format("Send {} to a TCP server at HOST:PORT", what));
  command->add_option(
      "--udp", options->udp, fmt::format("Send {} as UDP datagrams to HOST:PORT", what));
  command->add_option(
      "--serial", options->serial, fmt::format("Send {} to a serial port (8N1)", what));
  command->add_option("--baud", options->baud, "Serial baud rate")->capture_default_str();
}

nlohmann::json RunnerJson(const RunnerStats& stats, bool timing) {
  nlohmann::json j = {{"received", stats.received},
                      {"processed", stats.processed},
                      {"dropped", stats.dropped()},
                      {"dropped_queue_full", stats.dropped_queue},
                      {"dropped_behind_schedule", stats.dropped_late},
                      {"faults",
                       {{"unreadable", stats.faults.unreadable},
                        {"missing_side", stats.faults.missing_side},
                        {"wrong_size", stats.faults.wrong_size},
                        {"dropped", stats.faults.dropped()},
                        {"stalls", stats.faults.stalls},
                        {"longest_stall_s", stats.faults.longest_stall_s}}},
                      {"stopped_by_signal", stats.stopped},
                      {"seconds", stats.seconds},
                      {"fps", stats.seconds > 0 ? stats.processed / stats.seconds : 0.0}};
  if (timing) {
    j["latency_ms"] = Percentiles(stats.latency_ms);
    for (const auto& [stage, histogram] : stats.stage_ms)
      j["stage_ms"][stage] = Percentiles(histogram);
  }
  return j;
}

nlohmann::json OutputsJson(const LineOutputs& outputs) {
  nlohmann::json j = {{"lines", outputs.lines()}};
  if (const TcpLineServer* s = outputs.server()) {
    j["tcp_server"] = {
        {"port", s->port()}, {"clients", s->clients()}, {"dropped_clients", s->dropped()}};
  }
  if (const TcpLineClient* c = outputs.client()) {
    j["tcp_client"] = {{"connections", c->connections()}, {"dropped", c->dropped()}};
  }
  if (const UdpLineSender* u = outputs.udp()) {
    j["udp"] = {{"sent", u->sent()}, {"dropped", u->dropped()}};
  }
  if (const SerialLinePort* p = outputs.serial()) {
    j["serial"] = {{"reconnects", p->reconnects()}, {"dropped", p->dropped()}};
  }
  return j;
}

std::string RunWarnings(const nlohmann::json& summary, bool preloaded) {
  std::string text;
  if (summary.contains("runner") && summary["runner"]["dropped"].get<int>() > 0) {
    const nlohmann::json& r = summary["runner"];
    const int late = r["dropped_behind_schedule"].get<int>();
    text += fmt::format(
        "warning: {} frames received, {} processed, {} dropped ({} from a full queue, {} behind "
        "the schedule){}\n",
        r["received"].get<int>(),
        r["processed"].get<int>(),
        r["dropped"].get<int>(),
        r["dropped_queue_full"].get<int>(),
        late,
        late > 0 && !preloaded
            ? "; where decoding the frames is what falls behind, --preload decodes them first"
            : "");
  }
  if (summary.contains("runner") && summary["runner"].contains("faults")) {
    const nlohmann::json& f = summary["runner"]["faults"];
    if (f["dropped"].get<int>() + f["stalls"].get<int>() > 0) {
      text += "warning: " + FaultText(f) + "\n";
    }
  }
  if (summary.contains("outputs") && summary["outputs"].contains("tcp_client") &&
      summary["outputs"]["tcp_client"]["connections"].get<int>() == 0) {
    text += "warning: --tcp-connect never reached its server: nothing was sent to it\n";
  }
  return text;
}

std::string FaultText(const nlohmann::json& faults) {
  return fmt::format(
      "{} bad pairs dropped ({} unreadable, {} with a side missing, {} of the wrong size); {} "
      "stalls of the source (the longest {:.1f} s)",
      faults["dropped"].get<int>(),
      faults["unreadable"].get<int>(),
      faults["missing_side"].get<int>(),
      faults["wrong_size"].get<int>(),
      faults["stalls"].get<int>(),
      faults["longest_stall_s"].get<double>());
}

std::string RunnerText(const nlohmann::json& runner) {
  std::string text = fmt::format(
      "frames: {} received, {} processed, {} dropped ({} from a full queue, {} behind the "
      "schedule){}\n",
      runner["received"].get<int>(),
      runner["processed"].get<int>(),
      runner["dropped"].get<int>(),
      runner["dropped_queue_full"].get<int>(),
      runner["dropped_behind_schedule"].get<int>(),
      runner["stopped_by_signal"].get<bool>() ? "; stopped by a signal" : "");
  if (runner.contains("faults") &&
      runner["faults"]["dropped"].get<int>() + runner["faults"]["stalls"].get<int>() > 0) {
    text += "faults: " + FaultText(runner["faults"]) + "\n";
  }
  auto line = [&](const std::string& name, const nlohmann::json& h) {
    text += fmt::format("  {:<28} median {:8.3f} ms   99% {:8.3f} ms   max {:8.3f} ms\n",
                        name,
                        h["p50"].get<double>(),
                        h["p99"].get<double>(),
                        h["max"].get<double>());
  };
  if (runner.contains("latency_ms")) line("latency (arrival->out)", runner["latency_ms"]);
  if (runner.contains("stage_ms")) {
    // The runner's own stages first, then the processing's.
    const nlohmann::json& stages = runner["stage_ms"];
    for (const char* stage : {"read", "wait"}) {
      if (stages.contains(stage)) line(std::string("stage ") + stage, stages[stage]);
    }
    for (const auto& [stage, h] : stages.items()) {
      if (stage != "read" && stage != "wait") line("stage " + stage, h);
    }
  }
  return text;
}

}  // namespace stereotrack::apps
