#pragma once

// The one place for threads, queues, real-time pacing and dropped frames (DESIGN.md): a thread
// per camera reads the source (the left camera's part of each pair on one, the right's on the
// capture thread, for sources whose sides are separate streams) into a bounded queue, and the
// caller's thread processes what it takes from it. Offline, the capture waits when the queue is
// full, so every frame is processed as fast as the slower side allows. Live (a camera) or with
// `realtime`, frames come when they come: a full queue drops its oldest frame, and a replay that
// has fallen more than a frame behind its schedule skips frames as a camera's driver would, so
// latency stays bounded by the queue's length. Every drop is counted; each stage's time and each
// frame's latency (the frame's arrival to the end of its processing) go into histograms.
//
// Where frames are dropped, a bad pair is dropped too, with a warning, rather than ending the
// run: one the source cannot read (an Error: a corrupt or cut-short image), one with a side
// missing or of another size than the rig's; and a read that keeps the stream waiting for
// `stall_s` or more is reported as a stall. Each is counted in RunnerStats::faults.

#include <atomic>
#include <functional>
#include <map>
#include <string>

#include "stereotrack/core/frame.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/util/latency_histogram.h"

namespace stereotrack {

struct RunnerOptions {
  /// Replay the source at its frames' own rate (times `speed`), as a camera would deliver it.
  bool realtime = false;
  double speed = 1.0;
  /// A live source: frames arrive at the camera's pace whatever the processing does, so they
  /// are dropped, not waited for, when processing falls behind.
  bool live = false;
  /// Frames that may wait for processing (>= 1).
  int queue_capacity = 2;
  /// When set (a signal handler may set it), the run stops after the frame in hand.
  const std::atomic<bool>* stop = nullptr;
  /// Label of the progress bar (offline runs only; drawn only on a terminal).
  std::string progress_label;
  /// Where frames are dropped: the size each image must have (empty: the first pair's), whether
  /// a pair with one side missing goes on to the processing (else it is dropped as a fault),
  /// the read time that counts as a stall, and the unreadable pairs in a row that end the run
  /// (a source that has gone for good) with the last one's Error.
  cv::Size image_size;
  bool pass_missing_side = false;
  double stall_s = 1.0;
  int max_unreadable_in_a_row = 100;

  // Throws UsageError unless speed > 0 (and 1 unless realtime) and queue_capacity >= 1.
  void Check() const;
  // True where frames are dropped rather than waited for.
  bool drops() const { return realtime || live; }
};

// Timing of one frame's processing in stages: each Lap(name) adds the time since the previous
// lap (or since processing began) to the histogram of that stage.
class StageClock {
 public:
  void Lap(const std::string& stage);
  // Milliseconds since the frame arrived (for latencies of what processing sends out).
  double MsSinceArrival() const;

 private:
  friend class StreamRunner;
  StageClock(std::map<std::string, LatencyHistogram>* stages, double start_s, double arrival_s)
      : stages_(stages), last_s_(start_s), arrival_s_(arrival_s) {}
  std::map<std::string, LatencyHistogram>* stages_;
  double last_s_;
  double arrival_s_;
};

// What was wrong with the pairs a run dropped as faults (runs that drop frames only).
struct FaultCounts {
  /// The source threw an Error (a corrupt or cut-short image, sides of two sizes).
  int unreadable = 0;
  int missing_side = 0;
  /// An image of another size than RunnerOptions::image_size (or the first pair's).
  int wrong_size = 0;
  /// Reads that took RunnerOptions::stall_s or more (the pair itself is kept), and the longest.
  int stalls = 0;
  double longest_stall_s = 0;

  /// Pairs dropped for a fault (stalls drop none by themselves).
  int dropped() const { return unreadable + missing_side + wrong_size; }
};

struct RunnerStats {
  /// Pairs the source delivered (skipped and faulty ones included): received = processed +
  /// dropped() + faults.dropped().
  int received = 0;
  int processed = 0;
  /// Dropped from a full queue (its oldest) / skipped by a replay behind its schedule.
  int dropped_queue = 0;
  int dropped_late = 0;
  FaultCounts faults;
  /// Stopped by the stop flag before the source ended.
  bool stopped = false;
  double seconds = 0;
  /// From a frame's arrival (when it was due, in a replay; when the source returned it,
  /// otherwise) to the end of its processing.
  LatencyHistogram latency_ms;
  /// "read" (the source's decoding), "wait" (time in the queue) and the stages the processing
  /// reports through its StageClock.
  std::map<std::string, LatencyHistogram> stage_ms;

  int dropped() const { return dropped_queue + dropped_late; }
};

class StreamRunner {
 public:
  using Process = std::function<void(const StereoFrame& frame, StageClock* clock)>;
  // Sees the pair that `process` will get next, where it is already waiting, before `process`
  // gets the one before it.
  using LookAhead = std::function<void(const StereoFrame& next)>;

  StreamRunner(StereoSource* source, RunnerOptions options);

  // Runs until the source ends or the stop flag is set. `process` sees the frames in order, on
  // the calling thread; frames that were dropped never reach it. An Error from the source (in a
  // run that drops frames: max_unreadable_in_a_row of them) ends the run after the frames
  // already read are processed, and is then rethrown; one from
  // `process` stops the capture and is rethrown at once. `look_ahead` (optional) is shown each
  // frame waiting behind the one in hand, in runs that wait for the processing (a run that
  // drops frames might drop it).
  RunnerStats Run(const Process& process, const LookAhead& look_ahead = {});

 private:
  StereoSource* source_;
  RunnerOptions options_;
};

}  // namespace stereotrack
