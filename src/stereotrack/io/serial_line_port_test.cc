#include "stereotrack/io/serial_line_port.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <string>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A pseudo-terminal: the master end stands for the arm controller, the slave end is the port.
struct Pty {
  int master = -1;
  std::string slave;

  Pty() {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    EXPECT_GE(master, 0);
    EXPECT_EQ(grantpt(master), 0);
    EXPECT_EQ(unlockpt(master), 0);
    slave = ptsname(master);
  }
  ~Pty() {
    if (master >= 0) close(master);
  }

  // What arrived within `timeout_ms`.
  std::string Read(int timeout_ms = 500) const {
    std::string text;
    char buffer[4096];
    pollfd p{master, POLLIN, 0};
    while (poll(&p, 1, timeout_ms) == 1) {
      const ssize_t n = read(master, buffer, sizeof(buffer));
      if (n <= 0) break;
      text.append(buffer, n);
      timeout_ms = 50;
    }
    return text;
  }
};

TEST(SerialLinePort, SendsWholeLinesInRawMode) {
  Pty pty;
  SerialLinePort port(pty.slave, 115200);
  EXPECT_TRUE(port.connected());
  EXPECT_TRUE(port.Send("{\"target_deg\":12.5}"));
  EXPECT_TRUE(port.Send("{\"target_deg\":13}"));
  // Raw mode: no "\r\n" translation of the line ends.
  EXPECT_EQ(pty.Read(), "{\"target_deg\":12.5}\n{\"target_deg\":13}\n");
  termios tty{};
  const int fd = open(pty.slave.c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(tcgetattr(fd, &tty), 0);
  EXPECT_EQ(cfgetospeed(&tty), static_cast<speed_t>(B115200));
  EXPECT_EQ(tty.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(tty.c_cflag & (PARENB | CSTOPB), 0u);
  close(fd);
}

// Nobody reads: the lines that do not fit are dropped, and Send never blocks.
TEST(SerialLinePort, AFullPortDropsLinesWithoutBlocking) {
  Pty pty;
  SerialLinePort port(pty.slave, 115200);
  const std::string line(200, 'x');
  int sent = 0;
  for (int i = 0; i < 20000; ++i) sent += port.Send(line);
  EXPECT_GT(port.dropped(), 0);
  EXPECT_GT(sent, 0);
  // Whatever arrived is whole lines only.
  const std::string arrived = pty.Read(200);
  ASSERT_FALSE(arrived.empty());
  size_t start = 0;
  while (start < arrived.size()) {
    const size_t end = arrived.find('\n', start);
    if (end == std::string::npos) break;  // the tail of the queue may still be arriving
    EXPECT_EQ(end - start, line.size());
    start = end + 1;
  }
}

// The controller hangs up (the master end closes): sends fail fast and the port is closed;
// the library keeps running.
TEST(SerialLinePort, APortThatDisappearsIsDroppedAndRetried) {
  auto pty = std::make_unique<Pty>();
  SerialLinePort port(pty->slave, 9600, /*retry_s=*/0.0);
  EXPECT_TRUE(port.Send("a"));
  pty.reset();  // gone
  for (int i = 0; i < 5; ++i) port.Send("b");
  EXPECT_FALSE(port.connected());
  EXPECT_GE(port.dropped(), 1);
}

TEST(SerialLinePort, BadPortsAndRatesSayWhatIsWrong) {
  try {
    SerialLinePort port("/dev/stereotrack_no_such_port", 115200);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/stereotrack_no_such_port"), std::string::npos);
  }
  Pty pty;
  EXPECT_THROW(SerialLinePort(pty.slave, 12345), Error);
  EXPECT_THROW(SerialLinePort("/dev/null", 9600), Error);  // not a terminal
}

}  // namespace
}  // namespace stereotrack
