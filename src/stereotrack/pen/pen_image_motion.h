#pragma once

// How the pen moves in one camera's image, frame to frame: where each band edge crosses the
// axis's image (the mean of its pixels, moved onto the axis line: which points along an edge
// were measured varies from frame to frame, where the edge crosses the axis does not) when the
// camera last saw it, each edge on its own, over the last three frames. Two cameras
// that do not expose together (an offset, a rolling shutter's rows) see the pen at different
// times; shifting each image's measurement along its own image velocity to one instant lets the
// stereo solution pair them as if they had. Image positions of edges are precise to a tenth of a
// pixel, so this velocity is free of the depth noise a velocity of triangulated tips carries
// (which, fed back into the next frame's shift, is amplified by depth over baseline).

#include <Eigen/Core>
#include <array>
#include <deque>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/pen/pen_image.h"

namespace stereotrack {

class PenImageMotion {
 public:
  // Takes one image's measurement, seen at `seen_s` (the exposure time of its edges' mean row).
  // The velocity comes from the band edges seen both now and in the last measurement, if that
  // was at most `max_gap_s` ago; else it is unknown until the next.
  void Observe(const PenImageMeasurement& measurement,
               const Camera& camera,
               double seen_s,
               double max_gap_s = 0.2);
  // Forgets everything (a new stream).
  void Clear() { *this = PenImageMotion(); }

  // The image velocity (px/s) at the last observation, zero while unknown.
  Eigen::Vector2d velocity_px_s() const;
  bool has_velocity() const { return history_.size() >= 2; }
  // How far the pen's image moves from `from_s` to `to_s` (px), as the mean of the band edges
  // every kept observation saw: along the parabola through the last three observations between
  // the second last and half a frame past the last, else along the line through the last two
  // (zero with one). A parabola further out (and one through the mean of the edges, with the
  // tablet's whole-degree tilt steps rendered) threw tips 18 mm off.
  Eigen::Vector2d Shift(double from_s, double to_s) const;
  // How far band edge `edge` (0-3) moves (px), from its own crossings where every kept
  // observation saw it, else as the mean of the edges (Shift). Each edge its own: a pen that
  // turns moves its far band edges more than its near ones.
  Eigen::Vector2d EdgeShift(int edge, double from_s, double to_s) const;
  // Mean distance (px) of a measurement's band edges from where they were last seen; a large
  // number with nothing in common.
  double DistanceTo(const PenImageMeasurement& measurement, const Camera& camera) const;

  // Where each band edge of a measurement crosses its axis line, in pixels (absent where the
  // edge was not found), and the mean row of all of its edge pixels (the seed's origin without
  // any).
  static std::array<std::optional<Eigen::Vector2d>, 4> EdgePoints(const PenImageMeasurement& m,
                                                                  const Camera& camera);
  static double MeanRow(const PenImageMeasurement& m);

 private:
  struct Observation {
    double seen_s;
    std::array<std::optional<Eigen::Vector2d>, 4> edges;
  };
  // The mean of the edges every kept observation has, per observation (oldest first), with
  // their times; empty when they share none. With `edge` >= 0, that edge's crossing alone
  // (empty unless every observation has it).
  std::vector<std::pair<double, Eigen::Vector2d>> CommonPoints(int edge = -1) const;

  /// The last observations (at most kObservations), oldest first, each within max_gap_s of the
  /// next.
  static constexpr size_t kObservations = 3;
  std::deque<Observation> history_;
};

// The measurement as the camera would have taken it with each band edge `shift(edge, row)`
// along (px, for a pixel of that edge in that row): edge pixels moved, and the axis line
// through the two outermost edges' crossings moved with them, so that a turn of the pen turns
// the line (with one edge, the line is moved across by its shift). The lens's distortion
// changes little over a few pixels and is left out of the line's move.
PenImageMeasurement ShiftMeasurement(
    const PenImageMeasurement& m,
    const Camera& camera,
    const std::function<Eigen::Vector2d(int edge, double row)>& shift);

}  // namespace stereotrack
