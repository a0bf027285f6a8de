#pragma once

// A colour background model for a still camera: the mean of the first frames, then a slow
// running average refreshed a band of rows per frame (so the cost per frame stays small and
// constant), never where the caller says the object is. Foreground = the largest absolute
// difference over the three channels above a threshold.

#include <opencv2/core.hpp>

namespace stereotrack {

struct BackgroundModelOptions {
  /// Frames averaged into the first model (and again after Relearn()).
  int learn_frames = 5;
  /// Weight of the new frame when a row is refreshed.
  double update_rate = 0.15;
  /// Rows refreshed per frame: the whole image every height / band_rows frames.
  int band_rows = 16;

  void Check() const;
};

class BackgroundModel {
 public:
  explicit BackgroundModel(const BackgroundModelOptions& options = {});

  // True once learn_frames frames have been averaged.
  bool ready() const { return ready_; }
  // Starts learning again from the next frame.
  void Relearn();
  // Learns from a BGR frame while not ready; afterwards refreshes the next band of rows,
  // except inside `keep_out` (image coordinates; empty: none).
  void Add(const cv::Mat& bgr, const cv::Rect& keep_out = cv::Rect());
  // The model (8-bit BGR); empty until ready.
  const cv::Mat& image() const { return background_; }

 private:
  BackgroundModelOptions options_;
  bool ready_ = false;
  int learned_ = 0;
  int next_row_ = 0;
  cv::Mat sum_;         // CV_32FC3: the learning sum
  cv::Mat fixed_;       // CV_16UC3: the running average, 8.8 fixed point
  cv::Mat background_;  // CV_8UC3: the same, rounded
};

// Foreground mask (CV_8U, 255 = foreground) of `roi` of a BGR image against its background:
// max over channels of |image - background| > threshold. With step > 1 only every step-th
// pixel of every step-th row is read and the mask is roi / step in size.
cv::Mat ForegroundMask(const cv::Mat& bgr,
                       const cv::Mat& background,
                       const cv::Rect& roi,
                       int threshold,
                       int step = 1);

}  // namespace stereotrack
