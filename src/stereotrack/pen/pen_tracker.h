#pragma once

// The default pen method: measure the pen in the raw frames around the prediction (full-frame
// acquisition only to start or restart), reconstruct the axis as the line where the two
// back-projected axis planes meet, and place the tip on it from every observed band edge:
// each edge pixel's ray enters the pen's cylinder at a point whose distance along the axis,
// minus that edge's known distance from the tip, is an estimate of the tip (the rim offset of
// a cylinder seen at an angle is thereby modelled, not ignored). Edges from the left and right
// images must agree, which rejects a wrong pairing with a distractor.
//
// Camera timing (the rig's RigTiming and each frame's per-camera stamps): the result holds for
// the frame's time (the left camera's stamp, its first row). Each image saw the pen at its own
// time (an offset, a rolling shutter's row); its measurement is moved along that camera's own
// image motion of the pen (pen_image_motion.h) to the frame's time before the two are solved
// together; the first frame of a track, whose image motion is not known yet, seeds the track
// and is not reported. A synchronised global-shutter rig moves nothing.

#include <functional>
#include <optional>

#include "stereotrack/core/frame.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/imgproc/colour_lut.h"
#include "stereotrack/pen/pen_acquisition.h"
#include "stereotrack/pen/pen_description.h"
#include "stereotrack/pen/pen_image.h"
#include "stereotrack/pen/pen_image_motion.h"
#include "stereotrack/pen/pen_pipeline.h"

namespace stereotrack {

struct PenTrackerOptions {
  PenMeasureOptions measure;
  PenAcquisitionOptions acquisition;
  /// Smallest angle between the two axis planes (degrees); below it the pen lies (nearly) in
  /// an epipolar plane and its axis is not determined.
  double min_plane_angle_deg = 2.0;
  /// Tip estimates further than this from their median are left out (mm).
  double max_edge_deviation_mm = 1.5;
  /// Largest disagreement of the left and right tip estimates along the axis (mm), and largest
  /// RMS of the kept per-edge estimates about their mean: beyond either, the frame is measured
  /// again from a full-frame search (a tracked seed that was far off gives both).
  double max_stereo_disagreement_mm = 0.5;
  double max_tip_spread_mm = 0.35;
  /// Nearest and farthest tip accepted (mm from the left camera).
  double min_depth_mm = 50;
  double max_depth_mm = 3000;
  /// Measure the two images at once on OpenCV's thread pool (one camera per thread).
  bool parallel_cameras = false;

  void Check() const;
};

class PenTracker : public PenPipeline {
 public:
  // Throws Error for bad options or a pen description that fails its Check.
  PenTracker(const StereoRig& rig,
             const PenDescription& pen,
             const PenTrackerOptions& options = {});

  // One stereo frame (8-bit BGR, the rig's size). Frames of another size or a missing side give
  // found = false with a message; nothing throws for bad images.
  PenResult Process(const StereoFrame& frame) override;

  // Forget the track: the next frame searches the whole image.
  void Reset() override;

 private:
  struct Solution;
  // The pen from both images' measurements; nothing where they do not make one (planes too
  // close to parallel, too few edges on the axis). Plausible() then judges it.
  std::optional<Solution> Solve(const PenImageMeasurement& left,
                                const PenImageMeasurement& right) const;
  // Whether the two images agree and the tip lies in the working depth.
  bool Plausible(const Solution& solution) const;
  // A point as each image places it (rig frame; left, right), projected into that image
  // (PenResult::tip_px_by_view, edge_px_by_view).
  std::array<Eigen::Vector2d, 2> InEachView(const std::array<Eigen::Vector3d, 2>& by_view) const;
  // When `side` (0 left, 1 right) exposed image row `row` of `frame`.
  double SeenAt(const StereoFrame& frame, int side, double row) const;
  // A measurement of `side` moved along its image motion to the frame's time.
  PenImageMeasurement AtFrameTime(const StereoFrame& frame,
                                  int side,
                                  const PenImageMeasurement& measurement) const;
  // Takes a found measurement into its camera's image motion.
  void Observe(const StereoFrame& frame, int side, const PenImageMeasurement& measurement);
  // Forgets the track (not the image motion): the next frame searches the whole image.
  void ForgetTrack();
  PenImageSeed SeedFromPose(int side,
                            const Eigen::Vector3d& tip,
                            const Eigen::Vector3d& axis,
                            double half_width_px) const;
  // Track and Acquire set `pair` to the one pen both images measured, plausible or not (its
  // disagreement is what the epipolar health gathers); Acquire only where each image shows one.
  std::optional<Solution> Track(const StereoFrame& frame,
                                double time_s,
                                std::optional<Solution>* pair);
  std::optional<Solution> Acquire(const StereoFrame& frame, std::optional<Solution>* pair);
  // work(0) and work(1), on two threads when options_.parallel_cameras.
  void ForEachCamera(const std::function<void(int)>& work) const;

  StereoRig rig_;
  PenDescription pen_;
  PenTrackerOptions options_;
  ColourLut lut_;
  struct State {
    double time_s;
    Eigen::Vector3d tip;
    Eigen::Vector3d axis;
    std::array<double, 2> half_width_px;
  };
  std::optional<State> last_;
  std::optional<State> before_last_;
  /// Each camera's image motion of the pen, and the frame it last took a measurement from.
  std::array<PenImageMotion, 2> image_motion_;
  std::array<int, 2> observed_frame_{-1, -1};
};

}  // namespace stereotrack
