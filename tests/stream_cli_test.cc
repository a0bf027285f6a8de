// Live operation end to end, on a rendered pen scene replayed with --realtime: SIGINT mid-run
// leaves every output complete and parseable; TCP clients that stop reading or leave do not
// stop tracking and the others get every line; UDP gets every line; the runner's counts add up.

#include <gtest/gtest.h>
#include <poll.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "desk_pose.h"
#include "line_clients.h"
#include "run_binary.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

class LiveRun : public testing::Test {
 protected:
  void SetUp() override {
    // 30 frames at 15 fps: a 2 s replay.
    const RunResult r =
        RunStereotrack("simulate pen --frames 30 --fps 15 --seed 4 --out " + folder_ / "scene");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    scene_ = folder_ / "scene";
    // With the desk known, each row goes out with its frame (fitting the surface to the tips
    // would hold them all back in a scene this short); preloaded, so that decoding PNGs on a
    // busy machine does not make the replay drop frames.
    ASSERT_TRUE(WriteDeskPose(scene_, folder_ / "desk.csv"));
    pen_ = "pen --input " + scene_ + " --fps 15 --realtime --surface " + (folder_ / "desk.csv") +
           " --preload --out " + (folder_ / "trace.csv");
  }

  TestFolder folder_;
  std::string scene_;
  /// The pen command replaying the scene, writing trace.csv; outputs to be added.
  std::string pen_;
};

TEST_F(LiveRun, SigintMidRunLeavesEveryOutputComplete) {
  const std::string trace = folder_ / "trace.csv";
  const std::string jsonl = folder_ / "rows.jsonl";
  const std::string svg = folder_ / "strokes.svg";
  const std::string inkml = folder_ / "strokes.inkml";
  const StartedRun run = StartStereotrack(
      pen_ + " --jsonl " + jsonl + " --svg " + svg + " --inkml " + inkml + " --json",
      folder_.path());
  ASSERT_GT(run.pid, 0);
  // Once a few rows are out (some 0.2 s into the 2 s replay), interrupt it.
  for (int k = 0; k < 2000 && Lines(jsonl).size() < 3; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(kill(run.pid, SIGINT), 0);
  const RunResult r = WaitStereotrack(run);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("stopping after the frame in hand"), std::string::npos) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  const nlohmann::json& runner = summary["runner"];
  EXPECT_TRUE(runner["stopped_by_signal"].get<bool>());
  const int processed = runner["processed"].get<int>();
  EXPECT_GE(processed, 3);
  EXPECT_LT(processed, 30);

  // Every frame processed is a whole row in the CSV and a whole JSON line.
  const CsvTable table = CsvTable::Read(trace);
  EXPECT_EQ(table.NumRows(), processed);
  const std::string csv_text = ReadAll(trace);
  EXPECT_EQ(csv_text.back(), '\n');
  const std::vector<std::string> rows = Lines(jsonl);
  EXPECT_EQ(static_cast<int>(rows.size()), processed);
  for (const std::string& line : rows)
    EXPECT_NO_THROW({ [[maybe_unused]] const auto json = nlohmann::json::parse(line); }) << line;
  // The strokes so far are closed files.
  const std::string svg_text = ReadAll(svg);
  EXPECT_NE(svg_text.find("</svg>"), std::string::npos);
  EXPECT_NE(ReadAll(inkml).find("</ink>"), std::string::npos);
}

TEST_F(LiveRun, ClientsThatStallOrLeaveDoNotStopTrackingOrTheOthers) {
  int udp_port = 0;
  const int udp = BoundUdpSocket(&udp_port);
  const std::string trace = folder_ / "trace.csv";
  const std::string jsonl = folder_ / "rows.jsonl";
  const StartedRun run = StartStereotrack(pen_ + " --jsonl " + jsonl + " --tcp 0 --udp 127.0.0.1:" +
                                              std::to_string(udp_port) + " --stats --json",
                                          folder_.path());
  ASSERT_GT(run.pid, 0);
  const int tcp_port = ServedPort(run);
  ASSERT_GT(tcp_port, 0) << ReadAll(run.err_path);
  const int reader = Connect(tcp_port);
  const int stalled = Connect(tcp_port, 2048);  // never reads
  const int leaving = Connect(tcp_port);
  ASSERT_GE(reader, 0);
  ASSERT_GE(stalled, 0);
  ASSERT_GE(leaving, 0);
  EXPECT_GE(ReceiveLines(leaving, 1).size(), 1u);
  close(leaving);  // mid-stream
  const std::vector<std::string> received = ReceiveLines(reader);
  const RunResult r = WaitStereotrack(run);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);

  // Tracking went on to the end (a frame or two may be dropped if this machine stalls the
  // replay for more than a frame: they are counted).
  const nlohmann::json& runner = summary["runner"];
  const int processed = runner["processed"].get<int>();
  EXPECT_EQ(runner["received"].get<int>(), 30);
  EXPECT_EQ(processed + runner["dropped"].get<int>(), 30);
  EXPECT_GE(processed, 27);
  EXPECT_EQ(summary["frames"].get<int>(), processed);
  const CsvTable table = CsvTable::Read(trace);
  ASSERT_EQ(table.NumRows(), processed);
  EXPECT_GE(table.Number(processed - 1, "frame"), 27);
  EXPECT_EQ(runner["latency_ms"]["count"].get<int>(), processed);
  EXPECT_GE(summary["outputs"]["tcp_server"]["dropped_clients"].get<int>(), 1);

  // The reader got every line from the moment it connected, in order, to the last.
  const std::vector<std::string> all = Lines(jsonl);
  ASSERT_EQ(static_cast<int>(all.size()), processed);
  ASSERT_FALSE(received.empty());
  ASSERT_LE(received.size(), all.size());
  EXPECT_TRUE(std::equal(received.begin(), received.end(), all.end() - received.size()));
  // UDP was listening from the start: every line, one datagram each.
  std::vector<std::string> datagrams;
  char buffer[65536];
  pollfd p{udp, POLLIN, 0};
  while (poll(&p, 1, 200) == 1) {
    const ssize_t n = recv(udp, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    datagrams.emplace_back(buffer, n - 1);  // less the '\n'
  }
  EXPECT_EQ(datagrams, all);
  close(reader);
  close(stalled);
  close(udp);
}

TEST_F(LiveRun, TheExampleClientPrintsTheStream) {
  const std::string jsonl = folder_ / "rows.jsonl";
  const StartedRun run = StartStereotrack(pen_ + " --jsonl " + jsonl + " --tcp 0", folder_.path());
  const int port = ServedPort(run);
  ASSERT_GT(port, 0) << ReadAll(run.err_path);
  const StartedRun client =
      StartProgram(STREAM_CLIENT_BINARY, "127.0.0.1 " + std::to_string(port), folder_.path());
  ASSERT_EQ(WaitStereotrack(run).exit_code, 0);
  const RunResult printed = WaitStereotrack(client);  // ends when the server closes
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  std::vector<std::string> lines;
  std::istringstream stream(printed.out);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  const std::vector<std::string> all = Lines(jsonl);
  ASSERT_FALSE(lines.empty());
  ASSERT_LE(lines.size(), all.size());
  EXPECT_TRUE(std::equal(lines.begin(), lines.end(), all.end() - lines.size()));
}

}  // namespace
}  // namespace stereotrack
