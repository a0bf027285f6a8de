#include "common/stop_signal.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>

namespace stereotrack::apps {
namespace {

std::atomic<bool> stop_requested = false;

void OnSignal(int) {
  if (stop_requested.exchange(true)) _exit(130);
  constexpr char kMessage[] =
      "\nstopping after the frame in hand (outputs are closed cleanly); again to quit at once\n";
  // Only async-signal-safe calls here.
  [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, kMessage, sizeof(kMessage) - 1);
}

}  // namespace

const std::atomic<bool>* StopOnSignals() {
  static const bool installed = [] {
    struct sigaction action;
    std::memset(&action, 0, sizeof(action));
    action.sa_handler = OnSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
  return &stop_requested;
}

void RequestStop() { stop_requested = true; }

}  // namespace stereotrack::apps
