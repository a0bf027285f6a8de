#include "stereotrack/pen/pen_pipeline.h"

#include "stereotrack/pen/pen_baseline.h"
#include "stereotrack/pen/pen_tracker.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

std::unique_ptr<PenPipeline> CreatePenPipeline(const std::string& method,
                                               const StereoRig& rig,
                                               const PenDescription& pen) {
  if (method == "default") return std::make_unique<PenTracker>(rig, pen);
  if (method == "baseline") return std::make_unique<PenBaseline>(rig, pen);
  throw UsageError(fmt::format("pen: --method must be default or baseline, got '{}'", method));
}

}  // namespace stereotrack
