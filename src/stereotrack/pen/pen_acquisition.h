#pragma once

// Finds where a banded pen may be in a whole frame, to start (or restart) tracking: colour
// classes on a coarse grid of pixels (one table read each), connected blobs of each band
// colour, and every green blob paired with a nearby yellow blob as wide or narrower down to 30 %
// (a band partly under a finger). Each pair
// becomes a seed for MeasurePen; a distractor of a band colour gives extra seeds, which the
// stereo and geometry checks of the tracker then reject.

#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/imgproc/colour_lut.h"
#include "stereotrack/pen/pen_description.h"
#include "stereotrack/pen/pen_image.h"

namespace stereotrack {

struct PenAcquisitionOptions {
  /// Grid step (px): every step-th pixel of every step-th row is classified.
  int grid_step = 4;
  /// Smallest blob, in grid cells.
  int min_cells = 4;
  /// Most seeds returned (largest pairs first).
  int max_seeds = 6;
};

// Seeds ordered by the size of the smaller blob of the pair, largest first. `lut` sets bit 0
// for green and bit 1 for yellow.
std::vector<PenImageSeed> FindPenSeeds(const cv::Mat& bgr,
                                       const ColourLut& lut,
                                       const PenDescription& pen,
                                       const PenAcquisitionOptions& options = {});

}  // namespace stereotrack
