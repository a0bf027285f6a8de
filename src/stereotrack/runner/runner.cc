#include "stereotrack/runner/runner.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "stereotrack/util/error.h"
#include "stereotrack/util/progress_bar.h"
#include "stereotrack/util/task_thread.h"
#include "stereotrack/util/timing.h"

namespace stereotrack {
namespace {

struct QueuedFrame {
  StereoFrame frame;
  /// Steady-clock seconds when the frame arrived (was due, in a replay).
  double arrival_s = 0;
  double read_ms = 0;
};

// A bounded queue between the capture thread and the processing: full, it either waits or drops
// its oldest frame.
class FrameQueue {
 public:
  FrameQueue(int capacity, bool drop_oldest) : capacity_(capacity), drop_oldest_(drop_oldest) {}

  // Adds a frame; returns false if the consumer has gone. Waits while full (unless dropping),
  // checking `stop` every 50 ms.
  bool Push(QueuedFrame item, const std::atomic<bool>* stop) {
    std::unique_lock lock(mutex_);
    if (drop_oldest_) {
      if (static_cast<int>(items_.size()) >= capacity_) {
        items_.pop_front();
        ++dropped_;
      }
    } else {
      while (static_cast<int>(items_.size()) >= capacity_ && !aborted_ &&
             !(stop != nullptr && stop->load())) {
        not_full_.wait_for(lock, std::chrono::milliseconds(50));
      }
    }
    if (aborted_) return false;
    items_.push_back(std::move(item));
    not_empty_.notify_one();
    return true;
  }

  // Takes the oldest frame; false once the queue is closed and empty.
  bool Pop(QueuedFrame* item) {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return false;
    *item = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return true;
  }

  // A copy of the oldest frame (its images shared), if one is waiting.
  bool Peek(StereoFrame* frame) const {
    std::lock_guard lock(mutex_);
    if (items_.empty()) return false;
    *frame = items_.front().frame;
    return true;
  }

  // No more frames will come.
  void Close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    not_empty_.notify_all();
  }
  // The consumer has gone: pushing returns at once.
  void Abort() {
    std::lock_guard lock(mutex_);
    aborted_ = true;
    not_full_.notify_all();
  }
  int dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  const int capacity_;
  const bool drop_oldest_;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::deque<QueuedFrame> items_;
  bool closed_ = false;
  bool aborted_ = false;
  int dropped_ = 0;
};

bool Stopped(const std::atomic<bool>* stop) { return stop != nullptr && stop->load(); }

// Sleeps until steady time `until_s`, waking every 50 ms to check `stop`. The last half
// millisecond is spent yielding rather than sleeping, since a sleep overshoots by a timer's
// slack (some 0.1 ms here), which a replay would count as latency no camera has.
void SleepUntil(double until_s, const std::atomic<bool>* stop) {
  constexpr double kSpinS = 0.0005;
  while (!Stopped(stop)) {
    const double left = until_s - SteadySeconds();
    if (left <= 0) return;
    if (left <= kSpinS) {
      std::this_thread::yield();
    } else {
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left - kSpinS, 0.05)));
    }
  }
}

// What the capture thread reports once it has finished.
struct CaptureResult {
  int received = 0;
  int dropped_late = 0;
  FaultCounts faults;
  bool ended = false;
  std::exception_ptr error;
};

// A warning for each fault, the first ten of a kind and then every hundredth, so that a camera
// gone bad does not flood the log; the counts hold them all.
void WarnFault(int count, const std::string& what) {
  if (count <= 10 || count % 100 == 0) {
    spdlog::warn("{}: the pair is dropped ({} so far{})",
                 what,
                 count,
                 count == 10 ? "; the next warnings every 100th" : "");
  }
}

// Counts the fault of `frame`, if it has one, and returns true if it is to be dropped: a side
// missing (unless passed on), or an image whose size is not `*size` (which the first pair sets
// where it is empty).
bool CountFault(const StereoFrame& frame,
                const RunnerOptions& options,
                cv::Size* size,
                FaultCounts* faults) {
  const bool missing = frame.left.empty() || frame.right.empty();
  if (missing && (!options.pass_missing_side || (frame.left.empty() && frame.right.empty()))) {
    WarnFault(++faults->missing_side,
              fmt::format("frame {}: the {} image is missing",
                          frame.index,
                          frame.left.empty() ? "left" : "right"));
    return true;
  }
  for (const cv::Mat* image : {&frame.left, &frame.right}) {
    if (image->empty()) continue;
    if (size->empty()) *size = image->size();
    if (image->size() == *size) continue;
    WarnFault(++faults->wrong_size,
              fmt::format("frame {}: the {} image is {}x{}, the stream's are {}x{}",
                          frame.index,
                          image == &frame.left ? "left" : "right",
                          image->cols,
                          image->rows,
                          size->width,
                          size->height));
    return true;
  }
  return false;
}

// Reads the source into the queue, pacing a replay by the frames' times.
void Capture(StereoSource* source,
             const RunnerOptions& options,
             FrameQueue* queue,
             CaptureResult* result) {
  double first_time_s = NAN, start_s = 0, previous_time_s = NAN, period_s = 0;
  bool consecutive = false;
  cv::Size size = options.image_size;
  int unreadable_in_a_row = 0;
  // The left camera's part of each read on a thread of its own, the right's on this one.
  TaskThread left_camera;
  const BothSides both = [&](const std::function<void()>& left,
                             const std::function<void()>& right) {
    std::future<void> there = left_camera.Run([&left] { left(); });
    std::exception_ptr here_error;
    try {
      right();
    } catch (...) {
      here_error = std::current_exception();
    }
    there.get();  // waits for the left, rethrowing its error first
    if (here_error) std::rethrow_exception(here_error);
  };
  try {
    while (!Stopped(options.stop)) {
      QueuedFrame item;
      const double before_s = SteadySeconds();
      try {
        if (!source->ReadPair(&item.frame, both)) {
          result->ended = true;
          break;
        }
        unreadable_in_a_row = 0;
      } catch (const Error& e) {
        if (!options.drops() || ++unreadable_in_a_row >= options.max_unreadable_in_a_row) throw;
        ++result->received;
        WarnFault(++result->faults.unreadable, e.what());
        continue;
      }
      ++result->received;
      item.arrival_s = SteadySeconds();
      item.read_ms = 1000 * (item.arrival_s - before_s);
      if (options.drops()) {
        const double read_s = item.arrival_s - before_s;
        if (read_s >= options.stall_s) {
          ++result->faults.stalls;
          result->faults.longest_stall_s = std::max(result->faults.longest_stall_s, read_s);
          spdlog::warn("the source delivered nothing for {:.1f} s (before frame {}; {} stalls)",
                       read_s,
                       item.frame.index,
                       result->faults.stalls);
        }
        if (CountFault(item.frame, options, &size, &result->faults)) continue;
      }
      if (options.realtime) {
        if (std::isnan(first_time_s)) {
          first_time_s = item.frame.time_s;
          start_s = item.arrival_s;
        }
        const double due_s = start_s + (item.frame.time_s - first_time_s) / options.speed;
        SleepUntil(due_s, options.stop);
        item.arrival_s = due_s;
        // Behind by more than a frame: the frames due since were never fetched.
        if (consecutive && item.frame.time_s > previous_time_s) {
          period_s = (item.frame.time_s - previous_time_s) / options.speed;
        }
        previous_time_s = item.frame.time_s;
        consecutive = true;
        if (period_s > 0) {
          const int stale = static_cast<int>(std::floor((SteadySeconds() - due_s) / period_s)) - 1;
          for (int k = 0; k < stale && source->Skip(); ++k) {
            ++result->received;
            ++result->dropped_late;
            consecutive = false;
          }
        }
      }
      if (!queue->Push(std::move(item), options.stop)) break;
    }
  } catch (...) {
    result->error = std::current_exception();
  }
  queue->Close();
}

}  // namespace

void RunnerOptions::Check() const {
  if (!(speed > 0)) throw UsageError(fmt::format("--speed {}: expected a number > 0", speed));
  if (speed != 1 && !realtime) throw UsageError("--speed paces a replay: give --realtime too");
  if (queue_capacity < 1) {
    throw UsageError(fmt::format("--queue {}: expected 1 or more frames", queue_capacity));
  }
}

void StageClock::Lap(const std::string& stage) {
  const double now_s = SteadySeconds();
  (*stages_)[stage].Add(1000 * (now_s - last_s_));
  last_s_ = now_s;
}

double StageClock::MsSinceArrival() const { return 1000 * (SteadySeconds() - arrival_s_); }

StreamRunner::StreamRunner(StereoSource* source, RunnerOptions options)
    : source_(source), options_(std::move(options)) {
  CHECK(source_ != nullptr, "runner without a source");
  options_.Check();
}

RunnerStats StreamRunner::Run(const Process& process, const LookAhead& look_ahead) {
  RunnerStats stats;
  FrameQueue queue(options_.queue_capacity, options_.drops());
  CaptureResult capture;
  const auto start = std::chrono::steady_clock::now();
  std::thread capture_thread(Capture, source_, std::cref(options_), &queue, &capture);
  const bool show_progress = !options_.drops() && !options_.progress_label.empty();
  std::optional<ProgressBar> progress;
  if (show_progress) progress.emplace(options_.progress_label, source_->NumFrames().value_or(0));
  QueuedFrame item;
  StereoFrame next;
  try {
    while (queue.Pop(&item)) {
      if (look_ahead && !options_.drops() && queue.Peek(&next)) look_ahead(next);
      const double begin_s = SteadySeconds();
      stats.stage_ms["read"].Add(item.read_ms);
      stats.stage_ms["wait"].Add(1000 * (begin_s - item.arrival_s));
      StageClock clock(&stats.stage_ms, begin_s, item.arrival_s);
      process(item.frame, &clock);
      stats.latency_ms.Add(1000 * (SteadySeconds() - item.arrival_s));
      ++stats.processed;
      if (progress) progress->Step();
    }
  } catch (...) {
    queue.Abort();
    capture_thread.join();
    throw;
  }
  capture_thread.join();
  if (progress) progress->Finish();
  stats.received = capture.received;
  stats.dropped_late = capture.dropped_late;
  stats.faults = capture.faults;
  stats.dropped_queue = queue.dropped();
  stats.stopped = !capture.ended && Stopped(options_.stop);
  stats.seconds = SecondsSince(start);
  if (capture.error) std::rethrow_exception(capture.error);
  return stats;
}

}  // namespace stereotrack
