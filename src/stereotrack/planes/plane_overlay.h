#pragma once

// The planes overlay on the left image: each matched point in its plane's colour (grey for
// none), each plane's extent outlined with its id and class, and — for AR — a picture (an
// image, or the current frame of a video) drawn onto the first plane, filling the
// smallest rectangle on the plane around its extent, by the homography between the picture's
// corners and that rectangle's corners seen by the camera.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stereotrack/core/camera.h"

namespace stereotrack {

struct PlaneOutline {
  int id = 0;
  std::string label;
  /// The plane's unit normal and its extent's corners (left camera frame, mm).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> hull_mm;
};

struct PlaneOverlay {
  /// Left pixels (raw) and the index into `planes` of each, -1 for none.
  std::vector<Eigen::Vector2d> points_px;
  std::vector<int> point_planes;
  std::vector<PlaneOutline> planes;
  /// Drawn onto planes[0] where not empty (8-bit BGR).
  cv::Mat picture;
  std::string status;
};

// The colour of plane `id` (BGR), the same in every frame and in the PLY files.
cv::Scalar PlaneColour(int id);

// The corners (mm) of the smallest rectangle on the plane holding `outline`'s extent, the
// first two along its longer side; nothing for fewer than three hull points.
std::optional<std::vector<Eigen::Vector3d>> ExtentRectangle(const PlaneOutline& outline);

// `left`: the frame (BGR or grey); `camera`: the left camera (distortion applied when projecting).
cv::Mat DrawPlaneOverlay(const cv::Mat& left, const Camera& camera, const PlaneOverlay& overlay);

}  // namespace stereotrack
