#pragma once

// The planes pipeline behind one interface (as the pen and ball ones), so the command, the
// benchmark and the tests run the default method and the reference baseline the same way.
//
// Default method: ORB corners at full resolution on both images (one thread each), our Hamming
// matcher over the epipolar band the rig gives (rows for a rectified pair), the right point
// refined to a fraction of a pixel, distortion removed from the matched points only,
// triangulation by the chosen method, each point with its depth-dependent sigma, planes in
// sigmas whose points the images link into one piece of surface (ExtractPlanes with a
// PhotometricLinkTest), then extents, classes and stable ids (PlaneLabeller).

#include <memory>
#include <string>

#include "stereotrack/calib/online_rig_refinement.h"
#include "stereotrack/core/frame.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/detect/binary_features.h"
#include "stereotrack/detect/hamming_matcher.h"
#include "stereotrack/detect/subpixel_match.h"
#include "stereotrack/estimate/row_offset.h"
#include "stereotrack/estimate/two_view_triangulation.h"
#include "stereotrack/planes/photometric_links.h"
#include "stereotrack/planes/plane_labeller.h"
#include "stereotrack/planes/plane_set.h"
#include "stereotrack/planes/planes_result.h"

namespace stereotrack {

struct PlanesOptions {
  BinaryFeatureOptions features{.max_features = 1800, .grid_cols = 8, .grid_rows = 6};
  HammingMatchOptions matching;
  /// The pair is rectified (rows are epipolar lines): matches within band_px of the same row.
  bool rectified = false;
  /// A rectified pair: the vertical disparity left in it (RowOffset: an offset, a rotation and
  /// a tilt of the rows, a part growing with the disparity) is estimated from the refined
  /// matches (PlanesResult::row_offset) and, with this, corrected where a right pixel is
  /// triangulated and where the photometric links predict one (in whole rows there). PlaytableP
  /// with its right image moved down one row: the floor 3.4 deg, 38 % off without, 1.0 deg,
  /// 1.2 % with it. Middlebury's own imperfect pairs (0.08-0.23 px on average) barely move.
  bool correct_rows = true;
  RowOffsetOptions row_offset;
  /// Half-width of the epipolar band (px).
  double band_px = 2;
  /// Depth range searched and kept (mm, along the left camera's axis).
  double min_depth_mm = 300;
  double max_depth_mm = 10000;
  /// Refine the right point of each match to a fraction of a pixel.
  bool subpixel = true;
  SubpixelMatchOptions subpixel_options;
  /// With the subpixel step: left corners the descriptors did not match are searched along
  /// their epipolar line by correlation (SearchEpipolarLine) for weakly textured surfaces
  /// whose corners' descriptors do not agree. Off by default: on the rendered room it adds
  /// 64 % more points (normal error max 0.82 -> 0.59 degrees) at about 60 % of the speed
  /// (under the 5x target), and on Middlebury it loses Playtable's floor and PlaytableP's
  /// table top (README).
  bool epipolar_search = false;
  EpipolarSearchOptions epipolar_search_options;
  /// The search stays within the depths of the matched points in the 3x3 cells of this size
  /// (px) around the corner, widened by 15 %; a corner with none around is not searched.
  int support_cell_px = 48;
  TriangulationMethod triangulation = TriangulationMethod::kOptimal;
  /// Matching error (px) that a point's sigma is made of: sigma = depth^2 / (f b) * this,
  /// plus the same error across the ray; with and without the subpixel step. Measured on the
  /// planes scene: 68 % of points lie within 0.09 px (subpixel) and 0.42 px (whole pixels) of
  /// their true plane.
  double subpixel_sigma_px = 0.4;
  double whole_pixel_sigma_px = 0.4;
  /// With the subpixel step: measure the matching error of each pair on its dominant plane and
  /// scale the sigmas to it (subpixel_sigma_px is then the largest it may be). Rendered frames
  /// measure about 0.1 px, Middlebury's real pairs 0.15-0.3 px.
  bool estimate_sigma = true;
  PlaneSetOptions planes;
  /// A plane's points link up only where the images agree between them under the plane
  /// (PhotometricLinkTest); off: by their distance in the image alone.
  bool photometric_links = true;
  PhotometricLinkOptions photometric;
  PlaneLabellerOptions labels;
  /// Refine the rig as the pairs come (OnlineRigRefinement on the pairs' own corners): a rig
  /// knocked since its calibration is turned back, and the band search uses it from then on.
  bool self_calibrate = false;
  OnlineRigOptions self_calibration;
  /// With fewer band matches than this (and enough corners), the pipeline checks whether the
  /// images fit the rig's epipolar geometry at all and says so when not.
  int epipolar_check_below = 40;
  /// The baseline's fixed plane inlier distance (mm), the same near and far.
  double baseline_max_distance_mm = 20;

  void Check() const;
};

class PlanesPipeline {
 public:
  virtual ~PlanesPipeline() = default;
  // One stereo pair (8-bit BGR or grey, the rig's size); a pair of another size throws Error,
  // one with no planes gives found = false and a message.
  virtual PlanesResult Process(const StereoFrame& frame) = 0;
  // Look-ahead for a stream: `next` is the pair that a later Process call will get (the same
  // images, not copies of them; the images must not be written to meanwhile). The default
  // method starts finding its corners now, on threads of their own, so that they overlap the
  // plane search of the pairs before it; the results do not change. A pair prepared but never
  // processed costs only the work done on it. The baseline ignores it.
  virtual void Prepare(const StereoFrame& next) { (void)next; }
  virtual void Reset() = 0;
};

// `method`: "default" or "baseline" (PlanesBaseline). Throws Error for another name.
std::unique_ptr<PlanesPipeline> CreatePlanesPipeline(const std::string& method,
                                                     const StereoRig& rig,
                                                     const PlanesOptions& options = {});

// The matches' sigma model: a point at `depth_mm` seen by a rig of focal length `focal_px` and
// baseline `baseline_mm`, matched within `sigma_px`.
double StereoPointSigmaMm(double depth_mm, double focal_px, double baseline_mm, double sigma_px);

// Checked once per pair by both methods: the images have the rig's size. Throws Error.
void CheckPairSize(const StereoFrame& frame, const StereoRig& rig);

}  // namespace stereotrack
