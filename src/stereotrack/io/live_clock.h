#pragma once

// The clock live cameras are stamped on: seconds on the steady (monotonic) clock from one epoch
// shared by the whole process (the first stamp taken), so that two cameras' stamps can be
// compared, and a right frame paired with the left one exposed nearest it. A V4L2 driver's
// buffer timestamps are on the same monotonic clock (CLOCK_MONOTONIC, as std::chrono's steady
// clock on Linux), taken when the frame was captured rather than when it arrived.

#include <chrono>
#include <optional>

namespace stereotrack {

// Seconds from the process's live epoch to `t`.
double LiveClockSeconds(std::chrono::steady_clock::time_point t);

// A driver's timestamp in milliseconds of CLOCK_MONOTONIC (OpenCV's CAP_PROP_POS_MSEC from
// V4L2) on the live clock, if it is one: within `max_age_s` before `arrival` (and not after
// it); nullopt for 0 or a stamp on another clock.
std::optional<double> LiveClockFromMonotonicMs(double driver_ms,
                                               std::chrono::steady_clock::time_point arrival,
                                               double max_age_s = 1.0);

}  // namespace stereotrack
