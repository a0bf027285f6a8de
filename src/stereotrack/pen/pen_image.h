#pragma once

// Measures the banded pen in one raw (distorted) image around a hypothesis of where it lies:
//  - the silhouette: the image rows that cross the pen (its columns when it lies nearer
//    horizontal) give both edges, each at the peak of the summed B+G+R gradient (subpixel by a
//    parabola); chords narrowed by something in front of the pen (a finger: off the line the
//    widths follow along the axis) are left out; each edge is fitted with a parabola across the pen
//    (the lens bends it) and the axis taken half way between them; a few of its points,
//    undistorted, give the image of the axis as a line in normalised coordinates (the plane through
//    the camera centre that holds the axis);
//  - the four band edges: profiles along the pen at several offsets from its middle, each edge
//    where the colour, projected on the line from the neighbouring colour to the band's colour,
//    crosses half way (an anti-aliased pixel mixes the two colours linearly, so this is the
//    edge's subpixel position).
// Only the few hundred pixels on those rows and profiles are read; nothing is converted or
// undistorted over the frame.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/imgproc/colour_lut.h"
#include "stereotrack/pen/pen_description.h"

namespace stereotrack {

// Where the pen is thought to lie in one image (raw pixels).
struct PenImageSeed {
  /// A point on the image of the axis.
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  /// Unit direction of the axis in the image, from the tip towards the back end.
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  /// Half the apparent width of the body (px).
  double half_width_px = 10;
  /// How far the silhouette edges may lie from origin ± half_width (px): small when tracking
  /// from a good prediction, large from a coarse acquisition blob.
  double search_px = 4;
  /// The band edges along `direction` from `origin` (px): green start, green end, yellow start,
  /// yellow end.
  std::array<double, 4> edges_t{0, 10, 20, 30};
};

struct PenMeasureOptions {
  /// Spacing along the axis of the rows (or columns) read across the pen (px).
  double profile_spacing_px = 3.0;
  /// Profiles along the pen for the band edges, spread over the middle of its width.
  int edge_profiles = 3;
  /// Smallest gradient of the summed B+G+R at a silhouette edge (DN per px).
  double min_edge_gradient = 20;
  /// Smallest difference between a band's colour and its neighbour's (Euclidean BGR, DN).
  double min_colour_contrast = 30;
  /// Largest distance of a chord's width from the line the widths follow along the axis (px):
  /// a finger in front of the pen narrows the chords it covers, and their midpoints would tilt
  /// the axis.
  double max_width_deviation_px = 0.5;
  /// Fewest silhouette midpoints for an axis.
  int min_axis_points = 6;
  /// Points of the fitted silhouette midline that are undistorted to give the axis line (the
  /// midline is fitted in raw pixels as a parabola, which follows the lens's bending of it).
  int axis_samples = 7;
  /// Shortest stretch of silhouette (px along the axis) over which the parabola's bend is
  /// fitted; shorter ones are fitted with straight lines.
  double min_bend_length_px = 80;
};

struct PenImageMeasurement {
  bool found = false;
  /// Why not found.
  std::string message;
  /// The axis image: l·(x, y, 1) = 0 in normalised undistorted coordinates, |l.head(2)| = 1.
  Eigen::Vector3d axis_line = Eigen::Vector3d::Zero();
  /// Silhouette midpoints used, and their RMS distance to the fitted line (px).
  int axis_points = 0;
  double axis_rms_px = 0;
  /// Raw pixels on each band edge (green start, green end, yellow start, yellow end).
  std::array<std::vector<Eigen::Vector2d>, 4> edge_pixels;
  /// The refined hypothesis: where to look in the next frame.
  PenImageSeed seed;
};

PenImageMeasurement MeasurePen(const cv::Mat& bgr,
                               const Camera& camera,
                               const ColourLut& lut,
                               const PenImageSeed& seed,
                               const PenMeasureOptions& options = {});

}  // namespace stereotrack
