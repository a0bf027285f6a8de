#include "stereotrack/util/progress_bar.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace stereotrack {

ProgressBar::ProgressBar(std::string label, int total)
    : label_(std::move(label)), total_(std::max(total, 1)), enabled_(isatty(STDERR_FILENO)) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Step() {
  ++done_;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done_ < total_ && now - last_draw_ < std::chrono::milliseconds(50)) return;
  last_draw_ = now;
  Draw();
}

void ProgressBar::Draw() {
  constexpr int kWidth = 30;
  const int filled = std::min(kWidth, done_ * kWidth / total_);
  fmt::print(stderr,
             "\r{} [{}{}] {}/{}",
             label_,
             std::string(filled, '#'),
             std::string(kWidth - filled, '.'),
             done_,
             total_);
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  fmt::print(stderr, "\r{}\r", std::string(label_.size() + 45, ' '));
  std::fflush(stderr);
}

}  // namespace stereotrack
