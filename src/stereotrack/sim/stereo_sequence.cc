#include "stereotrack/sim/stereo_sequence.h"

#include "stereotrack/util/random.h"

namespace stereotrack::sim {

std::vector<StereoFrame> RenderStereoSequence(const StereoRig& rig,
                                              const SceneAt& scene_at,
                                              double fps,
                                              int first_frame,
                                              int frames,
                                              uint64_t seed,
                                              const RenderOptions& options) {
  RenderOptions left_options = options, right_options = options;
  left_options.readout_s = rig.timing().readout_left_s;
  right_options.readout_s = rig.timing().readout_right_s;
  const Renderer left(rig.left(), left_options);
  const Renderer right(rig.right(), right_options);
  std::vector<StereoFrame> sequence;
  for (int frame = first_frame; frame < first_frame + frames; ++frame) {
    StereoFrame stereo;
    stereo.index = frame;
    stereo.time_s = frame / fps;
    stereo.left = left.Render(scene_at, stereo.time_s, Rigid3d(), Random::Mix(seed, 2 * frame));
    stereo.right = right.Render(scene_at,
                                stereo.time_s + rig.timing().time_offset_s,
                                rig.left_from_right(),
                                Random::Mix(seed, 2 * frame + 1));
    sequence.push_back(std::move(stereo));
  }
  return sequence;
}

std::vector<StereoFrame> ForwardsAndBack(const std::vector<StereoFrame>& frames, double fps) {
  std::vector<StereoFrame> all = frames;
  for (int i = static_cast<int>(frames.size()) - 1; i >= 0; --i) {
    StereoFrame f = frames[i];
    f.index = static_cast<int>(all.size());
    f.Restamp(f.index / fps);
    all.push_back(f);
  }
  return all;
}

}  // namespace stereotrack::sim
