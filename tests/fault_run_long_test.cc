// The long fault run (README: Reliability): a pipeline fed a rendered scene looped from memory
// at several times its rate (ball: 30 minutes of stream time at 10x) while the frames go bad as
// a seeded plan says (corrupt, cut short, garbled, of the wrong size, a side missing, the camera
// stalling 2 s) and everything around it fails on a schedule: TCP clients connect, stall and
// vanish; the server it sends to goes away and returns; its serial port is unplugged and
// plugged in again; at the end, SIGTERM at a random moment. Asserted: it runs to the signal and
// exits cleanly; every fault put in is counted, with warnings in the log; resident memory after
// the first minute grows by less than 1 %; the CSV and JSON lines are whole up to the last
// frame; the outputs came back. And the disk filling up: exit 1, naming the file, which keeps
// its whole rows.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "desk_pose.h"
#include "fault_harness.h"
#include "line_clients.h"
#include "run_binary.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

struct FaultRunSetup {
  /// `simulate` arguments (the scene goes to scene/) and the pipeline's command, given the
  /// scene (the fault run's flags and outputs are added).
  std::string simulate;
  std::string command;
  double fps = 30;
  /// Stream time before the SIGTERM, and the replay's speed.
  double stream_s = 60;
  double speed = 1;
  /// Faults of each kind but stalls, and 2 s stalls.
  int each_fault = 5;
  int stalls = 2;
  unsigned seed = 1;
};

// The time of the last whole row of a CSV being written (its second column), or -1.
double LastRowTime(const std::string& path) {
  std::ifstream file(path, std::ios::ate | std::ios::binary);
  const std::streamoff size = file.tellg();
  if (size < 2) return -1;
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  file.seekg(from);
  std::string tail(static_cast<size_t>(size - from), '\0');
  file.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  const size_t end = tail.rfind('\n');
  const size_t start = end == std::string::npos ? end : tail.rfind('\n', end - 1);
  if (start == std::string::npos) return -1;
  const std::string row = tail.substr(start + 1, end - start - 1);
  const size_t comma = row.find(',');
  if (comma == std::string::npos) return -1;
  try {
    return std::stod(row.substr(comma + 1));
  } catch (const std::exception&) {
    return -1;  // the header
  }
}

// One round of the program's TCP clients: one reads for 2 s, one never reads (a small receive
// buffer, held 4 s), one takes a line and vanishes with a reset.
void ClientRound(int port, std::atomic<int>* lines_read) {
  const int reader = Connect(port);
  const int staller = Connect(port, 2048);
  const int vanisher = Connect(port);
  if (vanisher >= 0) {
    ReceiveLines(vanisher, 1);
    const linger reset{1, 0};
    setsockopt(vanisher, SOL_SOCKET, SO_LINGER, &reset, sizeof(reset));
    close(vanisher);
  }
  if (reader >= 0) {
    const timeval timeout{0, 100000};
    setsockopt(reader, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    char buffer[8192];
    while (std::chrono::steady_clock::now() < until) {
      const ssize_t n = recv(reader, buffer, sizeof(buffer), 0);
      if (n == 0) break;
      if (n > 0) *lines_read += static_cast<int>(std::count(buffer, buffer + n, '\n'));
    }
    close(reader);
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));
  if (staller >= 0) close(staller);
}

// The warnings a run gives for `n` faults of a kind: the first ten, then every hundredth.
int Warnings(int n) { return std::min(n, 10) + (n >= 100 ? n / 100 : 0); }

class FaultRun : public testing::Test {
 protected:
  // Renders the setup's scene to scene/, unless it is there.
  void Scene(const FaultRunSetup& setup) {
    if (fs::exists(folder_ / "scene")) return;
    const RunResult simulated = RunStereotrack(setup.simulate + " --out " + folder_ / "scene");
    ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  }

  void Run(const FaultRunSetup& setup) {
    const std::string scene = folder_ / "scene";
    ASSERT_NO_FATAL_FAILURE(Scene(setup));
    const auto frames = static_cast<long long>(
        std::distance(fs::directory_iterator(fs::path(scene) / "left"), fs::directory_iterator{}));
    ASSERT_GT(frames, 10);
    // Loops enough for the stream time and some, the faults in all but the first two and the
    // last few percent (which the signal may cut off).
    const double loop_s = static_cast<double>(frames) / setup.fps;
    const int loops = static_cast<int>(std::ceil(setup.stream_s * 1.05 / loop_s)) + 2;
    const long long total = frames * loops;
    const std::string plan = folder_ / "plan.csv";
    WriteFaultPlan(plan,
                   setup.seed,
                   2 * frames,
                   static_cast<long long>(std::floor(total * setup.stream_s / (loops * loop_s))),
                   setup.each_fault,
                   setup.stalls,
                   2.0);
    SerialLink serial(folder_ / "ttyUSB0");
    FlakyLineServer server;
    const std::string rows = folder_ / "rows.csv";
    const std::string jsonl = folder_ / "rows.jsonl";
    std::string command = setup.command;
    const size_t at = command.find("SCENE");
    if (at != std::string::npos) command.replace(at, 5, scene);
    const StartedRun run = StartStereotrack(
        command + fmt::format(" --realtime --speed {} --loop {} --faults {} --out {} --jsonl {} "
                              "--tcp 0 --tcp-connect 127.0.0.1:{} --serial {} --stats --json",
                              setup.speed,
                              loops,
                              plan,
                              rows,
                              jsonl,
                              server.port(),
                              serial.path()),
        folder_.path());
    ASSERT_GT(run.pid, 0);
    const int port = ServedPort(run, 300);
    ASSERT_GT(port, 0) << ReadAll(run.err_path);

    // The schedule, by the stream time the CSV has reached.
    std::mt19937 random(setup.seed);
    const double signal_s =
        setup.stream_s * (1 + std::uniform_real_distribution<double>(0, 0.02)(random));
    const auto start = std::chrono::steady_clock::now();
    auto wall_s = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const double expected_wall_s = setup.stream_s / setup.speed;
    std::vector<std::pair<double, long>> memory;  // (wall s, kB)
    std::vector<std::thread> rounds;
    std::atomic<int> lines_read = 0;
    int next_round = 1;
    bool away = false, returned = false, unplugged = false, plugged = false, signalled = false;
    bool hung = false;
    double signal_wall_s = 0;
    double stream_s = -1;
    int status = 0;
    while (waitpid(run.pid, &status, WNOHANG) == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      memory.emplace_back(wall_s(), ResidentKb(run.pid));
      stream_s = std::max(stream_s, LastRowTime(rows));
      const double done = stream_s / setup.stream_s;
      if (done >= 0.05 * next_round && next_round < 20) {
        rounds.emplace_back(ClientRound, port, &lines_read);
        ++next_round;
      }
      if (!away && done >= 0.3) away = (server.GoAway(), true);
      if (!returned && done >= 0.4) returned = (server.Return(), true);
      if (!unplugged && done >= 0.5) unplugged = (serial.Unplug(), true);
      if (!plugged && done >= 0.55) plugged = (serial.Plug(), true);
      if (!signalled && stream_s >= signal_s) {
        signalled = kill(run.pid, SIGTERM) == 0;
        signal_wall_s = wall_s();
      }
      if (!hung && wall_s() > 2 * expected_wall_s + 300) hung = kill(run.pid, SIGKILL) == 0;
    }
    for (std::thread& round : rounds) round.join();
    const std::string log = ReadAll(run.err_path);
    const std::string out = ReadAll(run.out_path);
    ASSERT_FALSE(hung) << "the run did not end:\n" << log;
    ASSERT_TRUE(signalled) << "the run ended by itself at " << stream_s << " s\n" << log;
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << "\n" << log;
    ASSERT_EQ(WEXITSTATUS(status), 0) << log;
    EXPECT_NE(log.find("stopping after the frame in hand"), std::string::npos);
    const nlohmann::json summary = nlohmann::json::parse(out);
    const nlohmann::json& runner = summary["runner"];
    EXPECT_TRUE(runner["stopped_by_signal"].get<bool>());

    // Every fault put in is counted; a garbled image is only survived.
    const std::map<std::string, int> put_in = FaultsPutIn(log);
    const nlohmann::json& faults = runner["faults"];
    auto count = [&](const std::string& kind) {
      const auto it = put_in.find(kind);
      return it == put_in.end() ? 0 : it->second;
    };
    for (const char* kind : {"corrupt", "truncate", "garble", "wrong_size", "missing", "stall"}) {
      EXPECT_GE(count(kind), 1) << kind;
    }
    EXPECT_EQ(faults["unreadable"].get<int>(), count("corrupt") + count("truncate"));
    EXPECT_EQ(faults["wrong_size"].get<int>(), count("wrong_size"));
    EXPECT_EQ(faults["stalls"].get<int>(), count("stall"));
    EXPECT_GE(faults["longest_stall_s"].get<double>(), 2.0);
    const int warned = Occurrences(log, "the pair is dropped");
    EXPECT_EQ(warned,
              Warnings(faults["unreadable"].get<int>()) +
                  Warnings(faults["missing_side"].get<int>()) +
                  Warnings(faults["wrong_size"].get<int>()));
    const int stall_warnings = Occurrences(log, "the source delivered nothing");
    EXPECT_EQ(stall_warnings, faults["stalls"].get<int>());
    EXPECT_EQ(runner["received"].get<int>(),
              runner["processed"].get<int>() + runner["dropped"].get<int>() +
                  faults["dropped"].get<int>());

    // Whole lines to the last frame processed.
    const std::string csv_text = ReadAll(rows);
    ASSERT_FALSE(csv_text.empty());
    EXPECT_EQ(csv_text.back(), '\n');
    const CsvTable table = CsvTable::Read(rows);
    if (summary.contains("plane_rows")) {
      // planes: a row per plane found, none for a pair without one.
      EXPECT_EQ(table.NumRows(), summary["plane_rows"].get<int>());
      std::set<int> frames_written;
      for (int row = 0; row < table.NumRows(); ++row) {
        frames_written.insert(table.Integer(row, "frame"));
      }
      EXPECT_EQ(static_cast<int>(frames_written.size()), summary["frames_with_planes"].get<int>());
    } else {
      EXPECT_EQ(table.NumRows(), runner["processed"].get<int>());
    }
    EXPECT_GE(table.Number(table.NumRows() - 1, "time_s"), setup.stream_s);
    const std::vector<std::string> lines = Lines(jsonl);
    EXPECT_EQ(static_cast<int>(lines.size()), summary["outputs"]["lines"].get<int>());
    for (const std::string& line : lines) {
      ASSERT_NO_THROW({ [[maybe_unused]] const auto json = nlohmann::json::parse(line); }) << line;
    }
    const std::string jsonl_text = ReadAll(jsonl);
    if (!jsonl_text.empty()) {
      EXPECT_EQ(jsonl_text.back(), '\n');
    }

    // The outputs came back after each failure.
    const nlohmann::json& outputs = summary["outputs"];
    EXPECT_GE(outputs["tcp_client"]["connections"].get<int>(), 2);
    EXPECT_GE(server.accepted(), 2);
    EXPECT_GT(server.lines(), 0);
    EXPECT_GE(outputs["serial"]["reconnects"].get<int>(), 1);
    EXPECT_GT(serial.lines(), 0);
    EXPECT_GT(lines_read.load(), 0);

    // Resident memory after the first minute: the median of the 20 s after it against that of
    // the last 20 s before the signal (single samples swing by the frames in flight).
    auto median_kb = [&](double from_s, double to_s) {
      std::vector<long> window;
      for (const auto& [t, kb] : memory) {
        if (t >= from_s && t < to_s && kb > 0) window.push_back(kb);
      }
      if (window.empty()) return 0L;
      std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
      return window[window.size() / 2];
    };
    const long base_kb = median_kb(60, 80);
    const long end_kb = median_kb(signal_wall_s - 25, signal_wall_s - 5);
    ASSERT_GT(signal_wall_s, 100) << "the run lasted too short a time to measure its memory";
    const double growth = static_cast<double>(end_kb - base_kb) / static_cast<double>(base_kb);
    EXPECT_LT(growth, 0.01) << base_kb << " kB after the first minute, " << end_kb
                            << " kB at the end";

    // For the README's table.
    std::cout
        << fmt::format(
               "fault run: {:.0f} s of stream in {:.0f} s; put in: corrupt {}, truncate {}, "
               "garble {}, wrong_size {}, missing {}, stall {}; runner faults {}; received "
               "{} processed {} dropped {} ({} from a full queue, {} behind the schedule); "
               "outputs {}; server accepted {} got {} lines; "
               "serial got {} lines; clients read {} lines; memory (median) {} kB at 60-80 s, {} "
               "kB at the end ({:+.2f} %)",
               stream_s,
               wall_s(),
               count("corrupt"),
               count("truncate"),
               count("garble"),
               count("wrong_size"),
               count("missing"),
               count("stall"),
               faults.dump(),
               runner["received"].get<int>(),
               runner["processed"].get<int>(),
               runner["dropped"].get<int>(),
               runner["dropped_queue_full"].get<int>(),
               runner["dropped_behind_schedule"].get<int>(),
               outputs.dump(),
               server.accepted(),
               server.lines(),
               serial.lines(),
               lines_read.load(),
               base_kb,
               end_kb,
               100.0 * growth)
        << std::endl;
    summary_ = summary;
    log_ = log;
  }

  TestFolder folder_;
  nlohmann::json summary_;
  std::string log_;
};

TEST_F(FaultRun, BallThirtyMinutesAtTenTimes) {
  Run({.simulate = "simulate ball --shots 2 --seed 3",
       .command = "ball --input SCENE",
       .fps = 60,
       .stream_s = 1800,
       .speed = 10,
       .each_fault = 12,
       .stalls = 4,
       .seed = 25});
  // A side missing is a row with found = 0, which the ball command counts and warns of.
  const int missing = Occurrences(log_, "(missing)");
  EXPECT_LE(summary_["bad_frames"].get<int>(), missing);
  EXPECT_GE(summary_["bad_frames"].get<int>(),
            missing - summary_["runner"]["dropped_queue_full"].get<int>());
}

TEST_F(FaultRun, PenFourMinutesAtTwice) {
  // The desk known, so that each row goes out with its frame.
  const FaultRunSetup setup{
      .simulate = "simulate pen --frames 60 --fps 30 --seed 4",
      .command = "pen --input SCENE --fps 30 --surface " + folder_ / "desk.csv",
      .fps = 30,
      .stream_s = 240,
      .speed = 2,
      .seed = 26};
  ASSERT_NO_FATAL_FAILURE(Scene(setup));
  ASSERT_TRUE(WriteDeskPose(folder_ / "scene", folder_ / "desk.csv"));
  Run(setup);
}

TEST_F(FaultRun, PlanesFourMinutesAtTwice) {
  Run({.simulate = "simulate planes --frames 30 --seed 4",
       .command = "planes --input SCENE",
       .fps = 30,
       .stream_s = 240,
       .speed = 2,
       .seed = 27});
}

// A file-size limit (a full disk to the program): the run stops with exit 1 naming the file,
// which keeps its whole rows; the JSON lines too.
TEST(FaultRunDisk, AFullDiskStopsTheRunNamingTheFile) {
  TestFolder folder;
  const std::string scene = folder / "scene";
  ASSERT_EQ(RunStereotrack("simulate ball --shots 1 --seed 3 --out " + scene).exit_code, 0);
  const std::string rows = folder / "rows.csv";
  const std::string jsonl = folder / "rows.jsonl";
  // 400 blocks of 512 bytes (dash's ulimit): 200 kB, some hundreds of rows of the 4200.
  const RunResult r = RunCommand("ulimit -f 400 && " STEREOTRACK_BINARY " ball --input " + scene +
                                 " --loop 100 --out " + rows + " --jsonl " + jsonl);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(rows + ": writing failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("whole lines"), std::string::npos) << r.err;
  const std::string text = ReadAll(rows);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_LE(text.size(), 400u * 512u);
  const CsvTable table = CsvTable::Read(rows);
  EXPECT_GT(table.NumRows(), 200);
  EXPECT_LT(table.NumRows(), 4200);
  for (const std::string& line : Lines(jsonl)) {
    ASSERT_NO_THROW({ [[maybe_unused]] const auto json = nlohmann::json::parse(line); }) << line;
  }
}

}  // namespace
}  // namespace stereotrack
