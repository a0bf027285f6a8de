// A client of stereotrack's live outputs: prints every JSON line a pipeline streams, one per
// line, until the stream ends. Plain POSIX sockets only, so it can be copied into any program.
//
//   stream_client HOST PORT      connect to `stereotrack pen|ball ... --tcp PORT`
//   stream_client --udp PORT     receive `stereotrack ... --udp 127.0.0.1:PORT`
//
// It waits (up to 30 s) for a server that is not up yet, so it may be started first.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace {

int Usage() {
  std::fprintf(stderr, "usage: stream_client HOST PORT | stream_client --udp PORT\n");
  return 2;
}

sockaddr_in Address(const char* host, const char* port) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(std::atoi(port)));
  if (inet_pton(AF_INET, host, &address.sin_addr) != 1) {
    std::fprintf(stderr, "stream_client: '%s' is not an IPv4 address\n", host);
    std::exit(2);
  }
  return address;
}

int ReceiveTcp(const char* host, const char* port) {
  const sockaddr_in address = Address(host, port);
  int fd = -1;
  for (int attempt = 0; attempt < 300 && fd < 0; ++attempt) {
    fd = socket(AF_INET, SOCK_STREAM, 0);
    if (connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
      close(fd);
      fd = -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  if (fd < 0) {
    std::fprintf(stderr, "stream_client: nobody listens on %s:%s\n", host, port);
    return 1;
  }
  // Lines arrive whole but a read may end inside one: print complete lines only.
  std::string pending;
  char buffer[4096];
  ssize_t n;
  while ((n = recv(fd, buffer, sizeof(buffer), 0)) > 0) {
    pending.append(buffer, n);
    size_t end;
    while ((end = pending.find('\n')) != std::string::npos) {
      std::printf("%s\n", pending.substr(0, end).c_str());
      pending.erase(0, end + 1);
    }
    std::fflush(stdout);
  }
  close(fd);
  return 0;
}

int ReceiveUdp(const char* port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  const sockaddr_in address = Address("127.0.0.1", port);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    std::fprintf(
        stderr, "stream_client: cannot listen on UDP port %s: %s\n", port, std::strerror(errno));
    return 1;
  }
  char buffer[65536];
  ssize_t n;
  while ((n = recv(fd, buffer, sizeof(buffer), 0)) > 0) {  // each datagram is one line + '\n'
    std::fwrite(buffer, 1, n, stdout);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return Usage();
  if (std::strcmp(argv[1], "--udp") == 0) return ReceiveUdp(argv[2]);
  return ReceiveTcp(argv[1], argv[2]);
}
