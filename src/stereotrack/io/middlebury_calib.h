#pragma once

// Middlebury's stereo calibration (calib.txt of the 2014 datasets): cam0 / cam1 camera
// matrices, doffs (cx1 - cx0), baseline (mm), width, height, ndisp, vmin, vmax. The pair is
// rectified and distortion-free; the rig it gives has the right camera `baseline` mm along +x.

#include <string>

#include "stereotrack/core/stereo_rig.h"

namespace stereotrack {

struct MiddleburyCalib {
  double f = 0;
  double cx0 = 0, cx1 = 0, cy = 0;
  double doffs = 0;
  double baseline_mm = 0;
  int width = 0, height = 0;
  /// Disparity bounds (px): a conservative search range.
  int ndisp = 0;
  double vmin = 0, vmax = 0;

  // Z = baseline * f / (d + doffs) for a disparity d (px) between the two images.
  double DepthMm(double disparity_px) const { return baseline_mm * f / (disparity_px + doffs); }
  StereoRig Rig() const;
};

// Reads `path` (whitespace anywhere around keys, values and matrix entries, as the quarter-size
// files have it). Throws Error naming the file and the key that is missing or malformed.
MiddleburyCalib ReadMiddleburyCalib(const std::string& path);

}  // namespace stereotrack
