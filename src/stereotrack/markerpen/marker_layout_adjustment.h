#pragma once

// Bundle adjustment of where the markers sit on a marker pen (issue "marker pen":
// calibrate-geometry): markers are glued by hand, so each one's true pose on the body differs a
// little from the design. Glued flat on its face, a marker can only turn about the face's
// normal and shift within the face. Over many frames of the pen seen from all sides, the
// per-frame pen poses and that correction per marker (3 numbers) are found
// that minimise the corners' reprojection error (Ceres, Huber loss). In-plane moves of all
// markers together nearly mimic a turn of the whole body, which the poses absorb; so afterwards
// the layout is moved as a whole by the rigid motion that brings it closest to the nominal
// one, and the pen frame stays where the design put it. (Holding one marker at its nominal
// place instead fixes that freedom but forces that marker's own glue error onto the others:
// twice the error on the test's layout.)

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"
#include "stereotrack/markerpen/marker_pen_model.h"

namespace stereotrack {

struct LayoutObservation {
  /// Index into the per-frame poses, into the model's markers, and into the cameras.
  int frame = 0;
  int marker = 0;
  int camera = 0;
  /// The marker's corners (raw pixels), in the detector's order.
  std::array<Eigen::Vector2d, 4> corners_px;
};

struct LayoutAdjustmentOptions {
  double huber_px = 1.0;
  int max_iterations = 100;
  /// Markers seen in fewer frames keep their nominal pose.
  int min_frames_per_marker = 3;
  /// Views farther than this from a marker's normal (at the starting pose) are left out: their
  /// corners are biased.
  double max_view_angle_deg = 75;
};

struct LayoutAdjustmentResult {
  bool success = false;
  std::string message;
  /// The refined layout (the model with marker_corners_mm replaced).
  MarkerPenModel model;
  double rms_px_before = 0;
  double rms_px_after = 0;
  /// Marker views used, and those left out as too oblique.
  int observations = 0;
  int oblique_views = 0;
  /// Per marker: frames it was seen in (0: kept nominal).
  std::vector<int> frames_per_marker;
};

// `poses`: cam_from_pen per frame, the starting values (from tracking with the nominal model).
LayoutAdjustmentResult AdjustMarkerLayout(const Camera& camera,
                                          const MarkerPenModel& nominal,
                                          const std::vector<Rigid3d>& poses,
                                          const std::vector<LayoutObservation>& observations,
                                          const LayoutAdjustmentOptions& options = {});

// The same over the calibrated cameras of a rig, all views of a frame in one adjustment:
// `cam_from_ref` per camera (identity for the reference camera), `poses` ref_from_pen per frame.
// The rig is held fixed: its extrinsics are what the views have in common.
LayoutAdjustmentResult AdjustMarkerLayout(const std::vector<Camera>& cameras,
                                          const std::vector<Rigid3d>& cam_from_ref,
                                          const MarkerPenModel& nominal,
                                          const std::vector<Rigid3d>& poses,
                                          const std::vector<LayoutObservation>& observations,
                                          const LayoutAdjustmentOptions& options = {});

}  // namespace stereotrack
