#pragma once

// markerpen.yaml (OpenCV FileStorage YAML): `dictionary`, `marker_length_mm`, `marker_ids`
// (1xN), `marker_corners_mm` (Nx12: each marker's 4 corners x, y, z in the pen frame, in the
// detector's order), `tip_mm` (1x3); `net` and the simulator add `polyhedron`, `edge_mm`,
// `shaft_face`, which readers ignore.

#include <functional>
#include <opencv2/core.hpp>
#include <string>

#include "stereotrack/markerpen/marker_pen_model.h"

namespace stereotrack {

// Throws Error naming the file and the key that is missing or malformed, and for the
// problems MarkerPenModel::Check finds (duplicate ids, ...).
MarkerPenModel ReadMarkerPenFile(const std::string& path);

// Writes through a temporary (an existing file is replaced whole or left as it was); `extra`
// writes further keys.
void WriteMarkerPenFile(const std::string& path,
                        const MarkerPenModel& model,
                        const std::function<void(cv::FileStorage&)>& extra = {});

}  // namespace stereotrack
