#pragma once

// The far ends of a run's line outputs, for end-to-end tests: files read back as lines, the port
// a `--tcp 0` run serves on, TCP clients of it, UDP receivers.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_binary.h"
#include "stereotrack/io/ipv4_address.h"

namespace stereotrack {

inline std::vector<std::string> Lines(const std::string& path) {
  std::ifstream file(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(file, line)) lines.push_back(line);
  return lines;
}

inline std::string ReadAll(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// A UDP socket bound to a free loopback port, to receive on.
inline int BoundUdpSocket(int* port) {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in address = Ipv4Address("127.0.0.1", 1, "test");
  address.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address));
  socklen_t length = sizeof(address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  *port = ntohs(address.sin_port);
  return fd;
}

// The port a run given `--tcp 0` serves on, from its log (waiting up to `wait_s` for it to
// start): the system picks a free one, so parallel tests never share a port.
inline int ServedPort(const StartedRun& run, double wait_s = 20) {
  const std::regex pattern("serving JSON lines on [0-9.]+:([0-9]+)");
  for (int attempt = 0; attempt < wait_s * 100; ++attempt) {
    std::smatch match;
    const std::string log = ReadAll(run.err_path);
    if (std::regex_search(log, match, pattern)) return std::stoi(match[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

// A client of the server on `port`; `receive_buffer` > 0 shrinks its receive buffer.
inline int Connect(int port, int receive_buffer = 0) {
  const sockaddr_in address = Ipv4Address("127.0.0.1", port, "test");
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (receive_buffer > 0) {
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof(receive_buffer));
  }
  if (connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0) return fd;
  close(fd);
  return -1;
}

// Reads lines until the peer closes (or `max_lines` have come).
inline std::vector<std::string> ReceiveLines(int fd, int max_lines = 1 << 30) {
  std::string text;
  char buffer[4096];
  while (std::count(text.begin(), text.end(), '\n') < max_lines) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    text.append(buffer, n);
  }
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

}  // namespace stereotrack
