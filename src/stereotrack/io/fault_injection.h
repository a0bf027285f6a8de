#pragma once

// Faults put into a stereo stream on purpose, to see what a setup does when its cameras go bad
// (the long fault run of `make test-long`, and users testing what their robot's side does): a
// plan names the pairs, by their position in the stream, and what happens to each. The images
// of a corrupt or cut-short pair go the way a webcam's MJPEG frames do: encoded as JPEG,
// damaged, and decoded as a camera's frame is (DecodeCameraJpeg), so that what reaches the
// runner is what such a camera would give.

#include <memory>
#include <string>
#include <vector>

#include "stereotrack/io/stereo_source.h"

namespace stereotrack {

enum class FrameFault {
  /// The JPEG's header overwritten: the decoder refuses it (an Error).
  kCorrupt,
  /// The JPEG cut to a third, its end marker lost (an Error).
  kTruncate,
  /// Bytes of the JPEG's image data overwritten: it decodes, garbled. No program can tell
  /// such an image from a scene, so this fault is not reported, only survived.
  kGarble,
  /// The image at three quarters of its size.
  kWrongSize,
  /// No image on that side.
  kMissing,
  /// The read waits `seconds` before delivering the pair (a camera that stalls and resumes).
  kStall,
};

struct PlannedFault {
  /// The pair's position in the stream (0: the first the source delivers, skipped ones counted).
  long long position = 0;
  FrameFault fault = FrameFault::kCorrupt;
  RigSide side = RigSide::kLeft;
  double seconds = 0;
};

// Reads a plan: a CSV with columns position,fault,side,seconds (fault: corrupt, truncate,
// garble, wrong_size, missing or stall; side: left or right; seconds: the stall's, 0 for the
// others). Throws Error naming the file and line of a bad row.
std::vector<PlannedFault> ReadFaultPlan(const std::string& path);

// The fault's name in a plan.
std::string FaultName(FrameFault fault);

// `source` with the plan's faults put in (several may hit one pair).
std::unique_ptr<StereoSource> InjectFaults(std::unique_ptr<StereoSource> source,
                                           std::vector<PlannedFault> plan);

// Decodes one camera frame sent as JPEG; throws Error naming `what` if the data is cut short
// (no end-of-image marker) or the decoder cannot read it.
cv::Mat DecodeCameraJpeg(const std::vector<uchar>& bytes, const std::string& what);

}  // namespace stereotrack
