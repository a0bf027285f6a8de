#pragma once

// Stereo rectification of a rig (cv::stereoRectify) and the fixed-point remap maps that warp
// raw frames into the rectified pair. The default pipelines avoid full-frame remaps; the
// baselines and the viewer use these.

#include <opencv2/core.hpp>

#include "stereotrack/core/stereo_rig.h"

namespace stereotrack {

struct RectifyOptions {
  /// Free scaling: 0 keeps only valid pixels, 1 keeps all source pixels (cv::stereoRectify).
  double alpha = 0.0;
  /// Rectified image size; empty means the rig's image size.
  cv::Size new_size;
};

struct Rectification {
  cv::Matx33d r1;        ///< Rotation left -> rectified left.
  cv::Matx33d r2;        ///< Rotation right -> rectified right.
  cv::Matx34d p1;        ///< Projection in the rectified left frame.
  cv::Matx34d p2;        ///< Projection in the rectified right frame (Tx = -f * baseline).
  cv::Matx44d q;         ///< Disparity-to-depth matrix.
  cv::Size size;         ///< Rectified image size.
  cv::Rect valid_left;   ///< All-valid pixel rectangle in the rectified left image.
  cv::Rect valid_right;  ///< The same in the rectified right image.

  // Rotation angle of r1 / r2 (degrees): how far each camera is turned to rectify.
  double LeftRotationDeg() const;
  double RightRotationDeg() const;
  // Fraction of the rectified image covered by the valid rectangles (both sides, the smaller).
  double ValidAreaFraction() const;
};

// Rectifies with CALIB_ZERO_DISPARITY, as OpenCV's stereo_calib sample does.
Rectification Rectify(const StereoRig& rig, const RectifyOptions& options = {});

// What rectifying a rig costs, for summaries: how far each camera is turned, the rectified
// focal length (alpha 0), and the share of the rectified image that is valid when every source
// pixel is kept (alpha 1) — low when the cameras are far from parallel or strongly distorting.
struct RectificationQuality {
  double left_rotation_deg = 0;
  double right_rotation_deg = 0;
  double rectified_focal_px = 0;
  double valid_area_fraction = 0;
};
RectificationQuality AssessRectification(const StereoRig& rig);

// Fixed-point maps for cv::remap (CV_16SC2 + CV_16UC1), the fastest form OpenCV remaps from.
struct RectifyMaps {
  cv::Mat left_map1;
  cv::Mat left_map2;
  cv::Mat right_map1;
  cv::Mat right_map2;
};
RectifyMaps MakeRectifyMaps(const StereoRig& rig, const Rectification& rectification);

}  // namespace stereotrack
