#pragma once

// OpenCV's image list files (the `imagelist` sequence that the calibration samples read, such
// as stereo_calib.xml), XML or YAML.

#include <string>
#include <vector>

namespace stereotrack {

// True if `path` has a .xml, .yml or .yaml extension (a candidate image list).
bool HasImageListExtension(const std::string& path);

// The paths in the list, each resolved relative to the list file's folder (absolute paths are
// kept). Throws Error if the file has no `imagelist` sequence of strings or it is empty.
std::vector<std::string> ReadImageList(const std::string& path);

}  // namespace stereotrack
