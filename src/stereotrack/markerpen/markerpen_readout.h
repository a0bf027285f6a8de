#pragma once

// The camera's rolling-shutter readout from footage of the marker pen itself (`markerpen
// calibrate-readout`): its markers' corners, of known layout (markerpen.yaml), are the "board"
// of calib/readout_calibration.h, which moves each along its own image track to one instant
// and finds the readout that makes the pen's pose fit them best. So the readout that `markerpen
// track --readout-s` needs comes from the footage it tracks.

#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/calib/readout_calibration.h"
#include "stereotrack/detect/aruco.h"
#include "stereotrack/markerpen/marker_pen_model.h"

namespace stereotrack {

// The model's corners (pen frame, mm): corner c of the model's marker m is id 4 m + c.
std::vector<cv::Point3f> MarkerPenCornerPositions(const MarkerPenModel& model);

// The markers found in one frame that the model carries, as a view for CalibrateReadout.
StampedBoardView MarkerPenView(const MarkerDetections& found,
                               const MarkerPenModel& model,
                               double stamp_s);

}  // namespace stereotrack
