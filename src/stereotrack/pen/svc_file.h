#pragma once

// Online handwriting in the SVC format of Wacom/BDALab tablets: a sample count, then one row
// per sample `x y time pen_status azimuth tilt pressure`. Two unit conventions occur (see
// ../shared/data/bdalab_handwriting_svc/SOURCE.md): raw device units (x, y at 200 per mm, time
// in ms) and converted ones (x, y in mm, time in s); azimuth and tilt are in tenths of a
// degree in both. Read() tells them apart by the magnitude of x and time.

#include <string>
#include <vector>

#include "stereotrack/pen/handwriting_sample.h"

namespace stereotrack {

// Reads an SVC file; throws Error naming the file and line for malformed rows. A header count
// that disagrees with the rows is not an error (the BDALab sample has one such file); the rows
// are the truth.
std::vector<HandwritingSample> ReadSvc(const std::string& path);

}  // namespace stereotrack
