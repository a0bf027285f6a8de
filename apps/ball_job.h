#pragma once

// stereotrack ball: runs the ball pipeline over a stereo stream, writes the CSV (flushed row by
// row, so an interrupted run leaves a valid file) and sends the arm commands as JSON lines over
// TCP (a server, or a client of the arm controller) and/or a serial port, none of which may
// stall the loop.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stereotrack/pipeline/ball_result.h"

namespace stereotrack::apps {

struct BallJob {
  /// A simulated (or recorded) folder: rig.yaml, goal.yaml, left/, right/.
  std::string input;
  std::string rig;
  std::string goal;
  std::string left;
  std::string right;
  std::string method = "default";
  double fps = 60;
  std::string out;
  /// Serve commands to TCP clients on tcp_host:tcp_port (-1: off, 0: any port).
  int tcp_port = -1;
  std::string tcp_host = "127.0.0.1";
  /// Connect to an arm controller at HOST:PORT (empty: off).
  std::string tcp_connect;
  /// Serial port (empty: off) and its baud rate (8N1).
  std::string serial;
  int baud = 115200;
  /// Report the frame-to-command latency percentiles.
  bool stats = false;
};

// The CSV's columns (the first 13 are those of a ball scene's truth.csv).
const std::vector<std::string>& BallColumns();

// The JSON line an arm command is sent as (README shows an example).
std::string BallCommandLine(const BallResult& result);

// Throws Error for bad files (naming them); frames the pipeline cannot use are rows with
// found = 0. Returns the summary that --json prints.
nlohmann::json RunBall(const BallJob& job);

}  // namespace stereotrack::apps
