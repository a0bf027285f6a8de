#include "stereotrack/io/serial_line_port.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>

#include "stereotrack/util/error.h"
#include "stereotrack/util/timing.h"

namespace stereotrack {
namespace {

speed_t BaudConstant(int baud) {
  static const std::map<int, speed_t> rates = {{1200, B1200},
                                               {2400, B2400},
                                               {4800, B4800},
                                               {9600, B9600},
                                               {19200, B19200},
                                               {38400, B38400},
                                               {57600, B57600},
                                               {115200, B115200},
                                               {230400, B230400},
                                               {460800, B460800},
                                               {500000, B500000},
                                               {921600, B921600},
                                               {1000000, B1000000},
                                               {2000000, B2000000},
                                               {4000000, B4000000}};
  const auto it = rates.find(baud);
  THROW_CHECK(it != rates.end(),
              "serial: baud rate {} is not a standard rate (e.g. 9600, 115200, 921600)",
              baud);
  return it->second;
}

}  // namespace

SerialLinePort::SerialLinePort(const std::string& path, int baud, double retry_s)
    : path_(path), baud_(baud), retry_s_(retry_s) {
  BaudConstant(baud_);
  const std::string problem = Open();
  THROW_CHECK(problem.empty(), "serial port {}: {}", path_, problem);
}

SerialLinePort::~SerialLinePort() {
  if (fd_ >= 0) close(fd_);
}

std::string SerialLinePort::Open() {
  last_try_s_ = SteadySeconds();
  const int fd = open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  termios tty{};
  if (tcgetattr(fd, &tty) != 0) {
    const std::string problem = fmt::format("not a terminal ({})", std::strerror(errno));
    close(fd);
    return problem;
  }
  cfmakeraw(&tty);  // 8 data bits, no parity, raw bytes
  tty.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tty.c_cflag |= CLOCAL | CREAD | CS8;
  cfsetispeed(&tty, BaudConstant(baud_));
  cfsetospeed(&tty, BaudConstant(baud_));
  if (tcsetattr(fd, TCSANOW, &tty) != 0) {
    const std::string problem =
        fmt::format("cannot set 8N1 at {} baud ({})", baud_, std::strerror(errno));
    close(fd);
    return problem;
  }
  fd_ = fd;
  return "";
}

bool SerialLinePort::Send(const std::string& line) {
  if (fd_ < 0) {
    if (SteadySeconds() - last_try_s_ < retry_s_ || !Open().empty()) {
      ++dropped_;
      return false;
    }
    ++reconnects_;
  }
  // A line the driver took only in part is finished first, so the receiver never sees a torn
  // line; while that remainder does not go out, new lines are dropped.
  if (!Flush()) {
    ++dropped_;
    return false;
  }
  pending_ = line + '\n';
  Flush();
  return true;
}

bool SerialLinePort::Flush() {
  while (!pending_.empty()) {
    const ssize_t written = write(fd_, pending_.data(), pending_.size());
    if (written > 0) {
      pending_.erase(0, static_cast<size_t>(written));
      continue;
    }
    if (written < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      close(fd_);  // gone (EIO, ENXIO, ...): reopen later, the torn line with it
      fd_ = -1;
      pending_.clear();
    }
    return false;
  }
  return true;
}

}  // namespace stereotrack
