#pragma once

// A progress bar for long offline work, drawn on stderr only when stderr is a terminal
// (DESIGN.md: not when it is redirected to a file or a pipe).

#include <chrono>
#include <string>

namespace stereotrack {

class ProgressBar {
 public:
  // `total` steps, shown after `label`. Draws nothing unless stderr is a tty.
  ProgressBar(std::string label, int total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Advances by one step and redraws (at most every 50 ms).
  void Step();
  // Clears the line; called by the destructor too.
  void Finish();

  bool enabled() const { return enabled_; }

 private:
  void Draw();

  std::string label_;
  int total_ = 0;
  int done_ = 0;
  bool enabled_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace stereotrack
