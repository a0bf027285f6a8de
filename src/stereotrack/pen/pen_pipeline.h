#pragma once

// The pen pipeline behind one interface, so the command, the benchmark and the tests run the
// default method and the reference baseline the same way.

#include <memory>
#include <string>

#include "stereotrack/core/frame.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/pen/pen_description.h"
#include "stereotrack/pen/pen_result.h"

namespace stereotrack {

class PenPipeline {
 public:
  virtual ~PenPipeline() = default;
  // One stereo frame (8-bit BGR, the rig's size); bad frames give found = false and a message.
  virtual PenResult Process(const StereoFrame& frame) = 0;
  virtual void Reset() = 0;
};

// `method`: "default" (PenTracker) or "baseline" (PenBaseline). Throws Error for another name.
std::unique_ptr<PenPipeline> CreatePenPipeline(const std::string& method,
                                               const StereoRig& rig,
                                               const PenDescription& pen);

}  // namespace stereotrack
