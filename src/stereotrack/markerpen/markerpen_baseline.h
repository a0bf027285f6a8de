#pragma once

// The reference system's approximate pose steps (../shared/references/solpen-aruco-6dof-pen.txt)
// with OpenCV: a bilateral filter over the whole frame, marker detection without subpixel
// corners, a pose per marker (IPPE), the pen's centre pose each implies, clustering of those
// centres (the ones far from their median dropped), averaging (mean position, mean
// quaternion), then least squares over all corners from that average. The reference's dense
// intensity refinement is not part of it (README says so).

#include "stereotrack/detect/aruco.h"
#include "stereotrack/markerpen/dense_pose_refinement.h"
#include "stereotrack/markerpen/markerpen_pipeline.h"

namespace stereotrack {

class MarkerPenBaseline final : public MarkerPenPipeline {
 public:
  // With `dense`, the reference's dense pose refinement after the corners' least squares
  // (dense_pose_refinement.h); without, its approximate pose estimation alone.
  MarkerPenBaseline(const Camera& camera, const MarkerPenModel& model, bool dense = true);

  MarkerPenResult Process(const Frame& frame) override;
  void Reset() override {}

 private:
  Camera camera_;
  MarkerPenModel model_;
  ArucoDetector detector_;
  bool dense_;
  DensePoseRefiner refiner_;
};

}  // namespace stereotrack
