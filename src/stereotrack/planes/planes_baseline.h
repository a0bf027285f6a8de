#pragma once

// The reference system's steps (../shared/references/semi-calibrated-stereo-planes.txt), with
// the parts it used from OpenCV: ORB over a pyramid of 8 levels, brute-force Hamming matching of
// every left descriptor against every right one (BFMatcher) with a distance limit, the matched
// points undistorted (cv::undistortPoints), cv::triangulatePoints (DLT), then RANSAC for the
// dominant plane and the next ones with one fixed inlier distance. Extents, classes and ids as
// the default method, so their outputs compare.

#include "stereotrack/planes/planes_pipeline.h"

namespace stereotrack {

class PlanesBaseline final : public PlanesPipeline {
 public:
  PlanesBaseline(const StereoRig& rig, const PlanesOptions& options);

  PlanesResult Process(const StereoFrame& frame) override;
  void Reset() override { labeller_.Reset(); }

 private:
  StereoRig rig_;
  PlanesOptions options_;
  PlaneLabeller labeller_;
  cv::Mat projection_left_, projection_right_;
};

}  // namespace stereotrack
