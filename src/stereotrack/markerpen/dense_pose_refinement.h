#pragma once

// The reference's dense pose refinement (DPR, ../shared/references/solpen-aruco-6dof-pen.txt
// 4.1.2), as the marker-pen baseline runs it: each marker's design (its bits, a black border
// and white round it) drawn and blurred by a Gaussian pyramid step so its edges become a
// gradient band; the band's pixels (60..160 of 255) placed on the marker in the pen frame;
// each seen marker's image patch stretched to 0..255 (its darkest and brightest pixels); then
// the pen pose that makes the image's intensities at the projected band pixels match the
// design's (Ceres, bicubic image interpolation, derivatives through the lens model).

#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"
#include "stereotrack/detect/aruco.h"
#include "stereotrack/markerpen/marker_pen_model.h"

namespace stereotrack {

struct DenseRefinementOptions {
  /// Template resolution (pixels per marker bit) and the white margin drawn round the black
  /// border (bits). The pyramid's blur is about a template pixel: at 6 per bit it is wider
  /// than the image's own blur and the fit is worse than none (tip 1.3 mm against 1.75 before
  /// it, rotation 0.44 against 0.13 degrees, static pen at 0.6 m); from 10 per bit it helps
  /// (16: 0.27 mm, 0.025 degrees).
  int pixels_per_bit = 16;
  double margin_bits = 0.5;
  /// Template intensities that make the gradient band (the reference's thresholds).
  double band_low = 60;
  double band_high = 160;
  int max_iterations = 15;
};

class DensePoseRefiner {
 public:
  // Throws Error where the model's dictionary lacks one of its ids.
  DensePoseRefiner(const ArucoDetector& detector,
                   const MarkerPenModel& model,
                   const DenseRefinementOptions& options = {});

  // cam_from_pen refined on `grey` (8-bit, one channel, continuous) over the markers of the
  // model with indices `markers`, from `start`. Markers whose patch falls outside the image
  // are left out; `start` comes back where none remain.
  Rigid3d Refine(const cv::Mat& grey,
                 const Camera& camera,
                 const std::vector<int>& markers,
                 const Rigid3d& start) const;

 private:
  // A marker's band pixels: where they sit on the pen (mm) and the design's intensity there.
  struct Band {
    std::vector<Eigen::Vector3d> points;
    std::vector<double> values;
    /// The patch's outline on the pen (the margin's corners), for the normalisation.
    std::array<Eigen::Vector3d, 4> outline;
  };

  DenseRefinementOptions options_;
  std::vector<Band> bands_;  // per model marker
};

}  // namespace stereotrack
