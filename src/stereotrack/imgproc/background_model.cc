#include "stereotrack/imgproc/background_model.h"

#include <algorithm>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {

void BackgroundModelOptions::Check() const {
  THROW_CHECK(learn_frames >= 1, "background: learn_frames must be >= 1, got {}", learn_frames);
  THROW_CHECK(update_rate >= 0 && update_rate <= 1,
              "background: update_rate must be within 0..1, got {}",
              update_rate);
  THROW_CHECK(band_rows >= 1, "background: band_rows must be >= 1, got {}", band_rows);
}

BackgroundModel::BackgroundModel(const BackgroundModelOptions& options) : options_(options) {
  options_.Check();
}

void BackgroundModel::Relearn() {
  ready_ = false;
  learned_ = 0;
}

void BackgroundModel::Add(const cv::Mat& bgr, const cv::Rect& keep_out) {
  CHECK(bgr.type() == CV_8UC3);
  if (!ready_) {
    if (learned_ == 0 || sum_.size() != bgr.size()) {
      sum_ = cv::Mat::zeros(bgr.size(), CV_32FC3);
      learned_ = 0;
    }
    cv::accumulate(bgr, sum_);
    if (++learned_ < options_.learn_frames) return;
    sum_ /= learned_;
    sum_.convertTo(background_, CV_8UC3);
    ready_ = true;
    next_row_ = 0;
    return;
  }
  if (options_.update_rate == 0) return;
  const int rows = std::min(options_.band_rows, bgr.rows - next_row_);
  const cv::Rect band(0, next_row_, bgr.cols, rows);
  cv::Mat mask(rows, bgr.cols, CV_8U, cv::Scalar(255));
  const cv::Rect hidden = (keep_out & band) - band.tl();
  if (!hidden.empty()) mask(hidden).setTo(0);
  cv::Mat sum_band = sum_(band);
  cv::accumulateWeighted(bgr(band), sum_band, options_.update_rate, mask);
  cv::Mat background_band = background_(band);
  sum_band.convertTo(background_band, CV_8UC3);
  next_row_ = (next_row_ + rows) % bgr.rows;
}

cv::Mat ForegroundMask(
    const cv::Mat& bgr, const cv::Mat& background, const cv::Rect& roi, int threshold, int step) {
  CHECK(bgr.type() == CV_8UC3 && background.type() == CV_8UC3 && bgr.size() == background.size());
  CHECK(step >= 1);
  const cv::Rect r = roi & cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat mask((r.height + step - 1) / step, (r.width + step - 1) / step, CV_8U);
  for (int my = 0; my < mask.rows; ++my) {
    const int y = r.y + my * step;
    const uint8_t* a = bgr.ptr<uint8_t>(y) + 3 * r.x;
    const uint8_t* b = background.ptr<uint8_t>(y) + 3 * r.x;
    uint8_t* out = mask.ptr<uint8_t>(my);
    for (int mx = 0; mx < mask.cols; ++mx) {
      const int k = 3 * step * mx;
      const int d = std::max(
          {std::abs(a[k] - b[k]), std::abs(a[k + 1] - b[k + 1]), std::abs(a[k + 2] - b[k + 2])});
      out[mx] = d > threshold ? 255 : 0;
    }
  }
  return mask;
}

}  // namespace stereotrack
