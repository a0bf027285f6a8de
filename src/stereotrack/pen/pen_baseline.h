#pragma once

// The reference system's pen algorithm as written (../shared/references/pen-stereo-gpu-
// handwriting.txt, section 3), on the CPU with OpenCV: rectify both full frames with remap
// maps, convert to HSV, label green and yellow by its rule (strict bounds: H 45..90 and 20..30,
// S 100..255, V 50..255 unless pen.yaml says otherwise), erode, close (dilate then erode, 3x3),
// edges = dilated and not eroded, the centroid of each colour's edge pixels, the tip by walking
// from the green centroid away from the yellow one until the green label ends, then a little
// further, and depth from the rectified disparity, z = f·b/d. The pen axis joins the two
// triangulated centroids.
//
// "A little further" is not given in the paper; here it is the green band's length in the image
// scaled by green_start_mm / (green_end_mm - green_start_mm), which is exact for a pen seen
// side-on. It is the yardstick for the default method, not a method to use.

#include <opencv2/core.hpp>

#include "stereotrack/core/rectification.h"
#include "stereotrack/pen/pen_pipeline.h"

namespace stereotrack {

class PenBaseline : public PenPipeline {
 public:
  PenBaseline(const StereoRig& rig, const PenDescription& pen);

  PenResult Process(const StereoFrame& frame) override;
  void Reset() override {}

 private:
  struct ImageResult;
  ImageResult Detect(const cv::Mat& rectified) const;

  StereoRig rig_;
  PenDescription pen_;
  Rectification rectification_;
  RectifyMaps maps_;
  cv::Mat kernel_;
};

}  // namespace stereotrack
