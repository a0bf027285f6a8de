#pragma once

// JSON lines to a serial port (8N1 at a given baud rate, raw mode) that never blocks the
// caller: a line the driver takes only in part is finished before any other, lines that come
// while it waits are dropped whole (and counted), and a port that disappears (a USB adapter pulled
// out) is closed and tried again at most every `retry_s` seconds, so the tracking loop keeps
// running.

#include <string>

namespace stereotrack {

class SerialLinePort {
 public:
  // Opens `path` (e.g. /dev/ttyUSB0) at `baud` (one of the standard rates 1200..4000000).
  // Throws Error naming the port if it cannot be opened or configured at first.
  SerialLinePort(const std::string& path, int baud, double retry_s = 1.0);
  ~SerialLinePort();
  SerialLinePort(const SerialLinePort&) = delete;
  SerialLinePort& operator=(const SerialLinePort&) = delete;

  // Sends `line` plus '\n'; false if it was dropped (port gone or full).
  bool Send(const std::string& line);

  bool connected() const { return fd_ >= 0; }
  int dropped() const { return dropped_; }
  int reconnects() const { return reconnects_; }
  const std::string& path() const { return path_; }

 private:
  // Opens and configures the port; returns the error text, empty on success.
  std::string Open();
  // Writes what is pending; true when nothing is left.
  bool Flush();

  std::string path_;
  int baud_;
  double retry_s_;
  int fd_ = -1;
  std::string pending_;
  double last_try_s_ = 0;
  int dropped_ = 0;
  int reconnects_ = 0;
};

}  // namespace stereotrack
