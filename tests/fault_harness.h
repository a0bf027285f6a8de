#pragma once

// The far ends that fail on purpose in the long fault run: a serial pseudo-terminal that is
// unplugged and plugged in again (behind a link, as udev names a USB adapter), a TCP server the
// run sends to that goes away and returns on its port, the run's resident memory, and a seeded
// plan of frame faults (io/fault_injection.h).

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "line_clients.h"

namespace stereotrack {

// Counts the lines that come in on file descriptors, on a thread of its own, until stopped (in
// all, over every Start).
class LineCounter {
 public:
  ~LineCounter() { Stop(); }
  void Start(std::vector<int> fds) {
    Stop();
    fds_ = std::move(fds);
    running_ = true;
    thread_ = std::thread([this] { Loop(); });
  }
  // Stops reading and closes the descriptors.
  void Stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
    for (const int fd : fds_) close(fd);
    fds_.clear();
  }
  int lines() const { return lines_; }

 private:
  void Loop() {
    std::vector<pollfd> polled;
    for (const int fd : fds_) polled.push_back({fd, POLLIN, 0});
    char buffer[8192];
    while (running_) {
      if (poll(polled.data(), polled.size(), 50) <= 0) continue;
      for (pollfd& p : polled) {
        if (p.fd < 0 || !(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
        const ssize_t n = read(p.fd, buffer, sizeof(buffer));
        if (n <= 0) {
          p.fd = -1;  // closed by the far end (stays open here until Stop)
          continue;
        }
        lines_ += static_cast<int>(std::count(buffer, buffer + n, '\n'));
      }
    }
  }

  std::vector<int> fds_;
  std::atomic<bool> running_ = false;
  std::atomic<int> lines_ = 0;
  std::thread thread_;
};

// A pseudo-terminal whose slave is reached through `link`: Unplug closes the master (the
// program's writes fail: EIO, as for a USB adapter pulled out), Plug opens a new one and points
// the link at it.
class SerialLink {
 public:
  explicit SerialLink(std::string link) : link_(std::move(link)) { Plug(); }
  const std::string& path() const { return link_; }

  void Plug() {
    // Close-on-exec, as every descriptor here: a copy held by the program would keep the
    // terminal (or the server) alive after it is closed here.
    const int master = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    grantpt(master);
    unlockpt(master);
    const std::string slave = ptsname(master);
    const std::string temporary = link_ + ".new";
    std::filesystem::remove(temporary);
    std::filesystem::create_symlink(slave, temporary);
    std::filesystem::rename(temporary, link_);  // at once: the link is never missing
    counter_.Start({master});
  }
  void Unplug() { counter_.Stop(); }
  int lines() const { return counter_.lines(); }

 private:
  std::string link_;
  LineCounter counter_;
};

// A TCP server on loopback that the program connects to (--tcp-connect): it accepts and reads
// every connection; GoAway closes it all (connections refused), Return listens on its port again.
class FlakyLineServer {
 public:
  FlakyLineServer() {
    Listen(0);
    thread_ = std::thread([this] { Loop(); });
  }
  ~FlakyLineServer() {
    running_ = false;
    thread_.join();
    CloseAll();
  }
  int port() const { return port_; }
  void GoAway() {
    std::lock_guard lock(mutex_);
    CloseAll();
  }
  void Return() {
    std::lock_guard lock(mutex_);
    Listen(port_);
  }
  int lines() const { return lines_; }
  int accepted() const { return accepted_; }

 private:
  void Listen(int port) {
    listener_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int yes = 1;
    setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    sockaddr_in address = Ipv4Address("127.0.0.1", 1, "test");
    address.sin_port = htons(static_cast<uint16_t>(port));
    bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof(address));
    listen(listener_, 4);
    socklen_t length = sizeof(address);
    getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
  }
  void CloseAll() {
    if (listener_ >= 0) close(listener_);
    listener_ = -1;
    for (const int fd : connections_) close(fd);
    connections_.clear();
  }
  void Loop() {
    char buffer[8192];
    while (running_) {
      std::unique_lock lock(mutex_);
      std::vector<pollfd> polled;
      if (listener_ >= 0) polled.push_back({listener_, POLLIN, 0});
      for (const int fd : connections_) polled.push_back({fd, POLLIN, 0});
      lock.unlock();
      if (polled.empty()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      if (poll(polled.data(), polled.size(), 50) <= 0) continue;
      lock.lock();
      for (const pollfd& p : polled) {
        if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
        if (p.fd == listener_) {
          const int fd = accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
          if (fd >= 0) {
            connections_.push_back(fd);
            ++accepted_;
          }
          continue;
        }
        const auto open = std::find(connections_.begin(), connections_.end(), p.fd);
        if (open == connections_.end()) continue;  // closed by GoAway meanwhile
        const ssize_t n = read(p.fd, buffer, sizeof(buffer));
        if (n <= 0) {
          close(p.fd);
          connections_.erase(open);
          continue;
        }
        lines_ += static_cast<int>(std::count(buffer, buffer + n, '\n'));
      }
    }
  }

  std::mutex mutex_;
  int listener_ = -1;
  int port_ = 0;
  std::vector<int> connections_;
  std::atomic<bool> running_ = true;
  std::atomic<int> lines_ = 0;
  std::atomic<int> accepted_ = 0;
  std::thread thread_;
};

// The resident memory of process `pid` (kB, from /proc), 0 once it has gone.
inline long ResidentKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

// A plan of `each` faults of every kind but the stall, and `stalls` stalls of `stall_s`, at
// positions drawn from [first, end) with `seed`; written to `path` (position,fault,side,seconds).
inline void WriteFaultPlan(const std::string& path,
                           unsigned seed,
                           long long first,
                           long long end,
                           int each,
                           int stalls,
                           double stall_s) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<long long> position(first, end - 1);
  std::bernoulli_distribution left(0.5);
  std::ofstream plan(path);
  plan << "position,fault,side,seconds\n";
  for (const char* fault : {"corrupt", "truncate", "garble", "wrong_size", "missing"}) {
    for (int k = 0; k < each; ++k) {
      const long long at = position(random);
      const bool on_left = left(random);
      plan << at << ',' << fault << ',' << (on_left ? "left" : "right") << ",0\n";
    }
  }
  for (int k = 0; k < stalls; ++k) plan << position(random) << ",stall,left," << stall_s << "\n";
}

// How often `what` occurs in `text`.
inline int Occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The faults the run's log says were put in, by kind ("fault put in: frame 12 left (corrupt)").
inline std::map<std::string, int> FaultsPutIn(const std::string& log) {
  std::map<std::string, int> counts;
  const std::regex pattern(R"(fault put in: frame \d+ (left|right) \((\w+)\))");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), pattern);
       it != std::sregex_iterator();
       ++it) {
    ++counts[(*it)[2]];
  }
  return counts;
}

}  // namespace stereotrack
