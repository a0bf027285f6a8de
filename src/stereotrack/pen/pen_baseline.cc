#include "stereotrack/pen/pen_baseline.h"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

namespace stereotrack {

struct PenBaseline::ImageResult {
  bool found = false;
  cv::Point2d tip;
  cv::Point2d green;
  cv::Point2d yellow;
};

namespace {

// The reference's strict inequalities (H > min and H < max ...) on integer HSV values.
cv::Mat Label(const cv::Mat& hsv, const HsvBox& box) {
  cv::Mat mask;
  cv::inRange(hsv,
              cv::Scalar(box.min[0] + 1, box.min[1] + 1, box.min[2] + 1),
              cv::Scalar(box.max[0] - 1, box.max[1] - 1, box.max[2] - 1),
              mask);
  return mask;
}

bool EdgeCentroid(const cv::Mat& edges, cv::Point2d* centroid) {
  const cv::Moments m = cv::moments(edges, true);
  if (m.m00 < 1) return false;
  *centroid = cv::Point2d(m.m10 / m.m00, m.m01 / m.m00);
  return true;
}

bool On(const cv::Mat& mask, const cv::Point2d& p) {
  const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uint8_t>(y, x) != 0;
}

}  // namespace

PenBaseline::PenBaseline(const StereoRig& rig, const PenDescription& pen)
    : rig_(rig),
      pen_(pen),
      rectification_(Rectify(rig)),
      maps_(MakeRectifyMaps(rig, rectification_)),
      kernel_(cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3))) {
  pen_.Check("pen description");
}

PenBaseline::ImageResult PenBaseline::Detect(const cv::Mat& rectified) const {
  cv::Mat hsv;
  cv::cvtColor(rectified, hsv, cv::COLOR_BGR2HSV);
  ImageResult result;
  cv::Mat closed[2];
  cv::Point2d centroids[2];
  for (int c = 0; c < 2; ++c) {
    cv::Mat mask = Label(hsv, c == 0 ? pen_.green : pen_.yellow);
    cv::erode(mask, mask, kernel_);
    cv::morphologyEx(mask, closed[c], cv::MORPH_CLOSE, kernel_);
    cv::Mat dilated, eroded;
    cv::dilate(closed[c], dilated, kernel_);
    cv::erode(closed[c], eroded, kernel_);
    const cv::Mat edges = dilated & ~eroded;
    if (!EdgeCentroid(edges, &centroids[c])) return result;
  }
  result.green = centroids[0];
  result.yellow = centroids[1];
  const cv::Point2d between = result.green - result.yellow;
  const double length = std::hypot(between.x, between.y);
  if (length < 1) return result;
  const cv::Point2d towards_tip = between / length;
  // Walk from the green centroid both ways to where the green label ends.
  double front = 0, back = 0;
  while (front < 2000 && On(closed[0], result.green + (front + 1) * towards_tip)) ++front;
  while (back < 2000 && On(closed[0], result.green - (back + 1) * towards_tip)) ++back;
  const double band_px = front + back;
  const double beyond = band_px * pen_.green_start_mm / (pen_.green_end_mm - pen_.green_start_mm);
  result.tip = result.green + (front + beyond) * towards_tip;
  result.found = true;
  return result;
}

PenResult PenBaseline::Process(const StereoFrame& frame) {
  PenResult result;
  result.frame = frame.index;
  result.time_s = frame.time_s;
  result.acquired = true;
  if (frame.left.empty() || frame.right.empty() || frame.left.size() != rig_.image_size() ||
      frame.right.size() != rig_.image_size() || frame.left.type() != CV_8UC3 ||
      frame.right.type() != CV_8UC3) {
    result.message = "frame missing, not 8-bit BGR, or not the rig's size";
    return result;
  }
  cv::Mat left, right;
  cv::remap(frame.left, left, maps_.left_map1, maps_.left_map2, cv::INTER_LINEAR);
  cv::remap(frame.right, right, maps_.right_map1, maps_.right_map2, cv::INTER_LINEAR);
  const ImageResult l = Detect(left), r = Detect(right);
  if (!l.found || !r.found) {
    result.message = "pen not found";
    return result;
  }
  const double f = rectification_.p1(0, 0);
  const double cx = rectification_.p1(0, 2), cy = rectification_.p1(1, 2);
  const double baseline = -rectification_.p2(0, 3) / rectification_.p2(0, 0);
  const cv::Matx33d rig_from_rectified = rectification_.r1.t();
  auto triangulate = [&](const cv::Point2d& pl, const cv::Point2d& pr) {
    const double disparity = pl.x - pr.x;
    const double z = f * baseline / disparity;
    const cv::Vec3d in_rig =
        rig_from_rectified * cv::Vec3d((pl.x - cx) * z / f, (pl.y - cy) * z / f, z);
    return Eigen::Vector3d(in_rig[0], in_rig[1], in_rig[2]);
  };
  if (l.tip.x - r.tip.x <= 0 || l.green.x - r.green.x <= 0 || l.yellow.x - r.yellow.x <= 0) {
    result.message = "non-positive disparity";
    return result;
  }
  result.tip_mm = triangulate(l.tip, r.tip);
  const Eigen::Vector3d axis = triangulate(l.yellow, r.yellow) - triangulate(l.green, r.green);
  if (axis.norm() < 1e-9) {
    result.message = "band centroids coincide";
    return result;
  }
  result.axis = axis.normalized();
  result.found = true;
  return result;
}

}  // namespace stereotrack
