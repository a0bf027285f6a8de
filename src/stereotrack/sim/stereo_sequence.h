#pragma once

// Renders a stereo sequence into memory (for tests and benchmarks; `stereotrack simulate`
// writes files instead): frame i at i / fps, left camera = rig frame, noise seeded per frame and
// side exactly as the simulate command seeds it, so the images are the same bytes. The cameras
// expose as the rig's timing says (the right one `time_offset_s` later, each row at its own time
// under a rolling shutter); the frames carry the one nominal time i / fps, as a driver would.

#include <functional>
#include <vector>

#include "stereotrack/core/frame.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/sim/renderer.h"

namespace stereotrack::sim {

// Frames first_frame .. first_frame + frames - 1 of `scene_at` (a function of time).
std::vector<StereoFrame> RenderStereoSequence(const StereoRig& rig,
                                              const SceneAt& scene_at,
                                              double fps,
                                              int first_frame,
                                              int frames,
                                              uint64_t seed,
                                              const RenderOptions& options = {});

// The sequence played forwards and then backwards, indices and times running on, so that a
// tracker benchmarked over it repeatedly never sees a jump (only a reversal).
std::vector<StereoFrame> ForwardsAndBack(const std::vector<StereoFrame>& frames, double fps);

}  // namespace stereotrack::sim
