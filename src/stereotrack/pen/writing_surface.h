#pragma once

// Turns tracked pen poses into handwriting: the writing surface is the plane the tip keeps
// returning to (RANSAC over the tips seen so far, refitted as more come), pen-down is the
// tip's height above it with hysteresis, and altitude/azimuth are the axis against it.
//
// The surface frame: z = the plane's normal towards the cameras, y = the left camera's
// viewing direction projected onto the plane (away from the cameras), x = y × z. Altitude is
// the axis above the plane (90 = upright); azimuth the axis's projection measured from +y,
// clockwise seen from above towards +x (a tablet's convention), in [0, 360).
//
// Rows are held back until the plane is known (min_points tips that span an area), then
// released in order; Flush() releases what is left at the end of a stream.

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "stereotrack/estimate/plane.h"
#include "stereotrack/pen/pen_result.h"

namespace stereotrack {

struct WritingSurfaceOptions {
  /// Tips needed before the plane is fitted.
  int min_points = 45;
  /// A fifth of the inlier tips (and at least five) must lie this far off their principal line
  /// (mm), so a single straight stroke does not fix a plane tilted about it.
  double min_spread_mm = 2.0;
  /// Refit after this many more tips; keep at most max_points of the latest.
  int refit_every = 30;
  int max_points = 900;
  /// A tip within this of the plane supports it (mm): 3 sigma of the default method's tip
  /// noise. Wider bands let a plane tilted about a straight stroke take in hover points.
  double inlier_mm = 0.12;
  /// Pen-down below down_mm, pen-up above up_mm (mm above the plane).
  double down_mm = 1.5;
  double up_mm = 2.5;
  /// Rows held back at most this many frames waiting for a plane (then released without one).
  int max_held = 300;
  uint64_t seed = 1;
  /// A known surface (e.g. from a board lying on the desk) instead of the fitted one.
  std::optional<Plane> fixed_plane;

  void Check() const;
};

struct HandwritingRow {
  PenResult pen;
  /// False until a plane is known (then the fields below are 0).
  bool surface_known = false;
  double height_mm = 0;
  double altitude_deg = 0;
  double azimuth_deg = 0;
  bool pen_down = false;
  /// Stroke number from 0 while the pen is down, -1 otherwise.
  int stroke = -1;
  /// The tip in the surface frame's x, y (mm).
  Eigen::Vector2d on_surface_mm = Eigen::Vector2d::Zero();
};

class WritingSurface {
 public:
  explicit WritingSurface(const WritingSurfaceOptions& options = {});

  // Rows ready for output (possibly none, possibly several held ones).
  std::vector<HandwritingRow> Add(const PenResult& result);
  std::vector<HandwritingRow> Flush();

  const std::optional<Plane>& plane() const { return plane_; }
  // Why there is no plane yet, for the user (empty once there is one).
  std::string WhyNoPlane() const;

 private:
  void Refit();
  HandwritingRow Describe(const PenResult& result);

  WritingSurfaceOptions options_;
  std::deque<Eigen::Vector3d> tips_;
  int since_fit_ = 0;
  std::optional<Plane> plane_;
  std::vector<PenResult> held_;
  bool down_ = false;
  int strokes_ = 0;
};

}  // namespace stereotrack
