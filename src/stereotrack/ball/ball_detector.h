#pragma once

// Finds balls in one raw (distorted) image against a background model and measures each as a
// sphere: the silhouette's edge points, undistorted to viewing rays, all make the same angle
// with the ray through the ball's centre, so a linear least-squares fit of that cone gives the
// centre's ray (free of the off-axis bias of a blob's centroid) and the ball's angular size.
// Edge points that a dark patch of the ball leaves inside the true outline (where it matches
// the background) are dropped: only points on the silhouette's convex hull are fitted, and so
// are points cut by the image border or the search window, and points on an edge of the
// background itself (a crossbar in front of the ball, or one of its colour behind it).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/core/camera.h"

namespace stereotrack {

struct BallDetectorOptions {
  /// Foreground: largest channel difference from the background above this (DN).
  int threshold = 30;
  /// Ball radius in the image (px) to accept.
  double min_radius_px = 2.5;
  double max_radius_px = 150;
  /// Foreground pixels per pixel of the fitted disc (the ball's dark patches may be missing).
  double min_fill = 0.4;
  /// Most blobs measured per search (largest first).
  int max_blobs = 8;
  /// Edge points kept: within this distance (px) of the silhouette's convex hull.
  double hull_tolerance_px = 1.0;
  /// At most about this many edge points are fitted (evenly spaced along the outline).
  int max_edge_points = 96;
  /// Outline points where the background itself has an edge stronger than `threshold` are
  /// not fitted: there a goal frame in front of the ball, or one of its colour behind it, may
  /// make the outline.
  bool skip_background_edges = true;
  /// Balls cut by the image border are measured from their visible arc when it is at least
  /// this share of the whole outline (and accept_cut is set).
  bool accept_cut = false;
  double min_cut_arc = 0.5;

  void Check() const;
};

struct BallBlob {
  /// Raw pixel where the centre's ray meets the image.
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  /// Unit ray to the ball's centre (camera frame).
  Eigen::Vector3d ray = Eigen::Vector3d::UnitZ();
  /// Angular radius of the ball (rad), and the same as an image radius (px, at the centre).
  double half_angle_rad = 0;
  double radius_px = 0;
  /// Foreground pixels, edge points fitted, and their RMS distance from the fitted cone (px).
  int area_px = 0;
  int edge_points = 0;
  double fit_rms_px = 0;
  /// The centre's standard deviation (px, the worse direction) that the fit's residuals and
  /// the outline's coverage give: a part of the outline pins the centre less than all of it.
  double centre_sigma_px = 0;
  /// The silhouette's bounding box (image pixels).
  cv::Rect box;
};

// Balls within `roi` of a BGR image, largest first. With step > 1 the search reads every
// step-th pixel (to acquire in a whole frame), then measures each blob at full resolution.
std::vector<BallBlob> FindBalls(const cv::Mat& bgr,
                                const cv::Mat& background,
                                const Camera& camera,
                                const cv::Rect& roi,
                                const BallDetectorOptions& options,
                                int step = 1);

// The cone fit alone: unit rays on a sphere's silhouette -> the centre's unit ray, the angular
// radius and the axis's largest standard deviation (rad, from the residuals), refitted without
// points > 3 RMS off. False with fewer than 5 rays.
bool FitSilhouetteCone(const std::vector<Eigen::Vector3d>& rays,
                       Eigen::Vector3d* axis,
                       double* half_angle_rad,
                       double* rms_rad,
                       double* axis_sigma_rad = nullptr);

}  // namespace stereotrack
