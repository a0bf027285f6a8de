#include "stereotrack/imgproc/background_model.h"

#include <algorithm>
#include <cmath>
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
    sum_.convertTo(fixed_, CV_16UC3, 256.0 / learned_);
    fixed_.convertTo(background_, CV_8UC3, 1.0 / 256);
    sum_.release();
    ready_ = true;
    next_row_ = 0;
    return;
  }
  // The running average in 8.8 fixed point: b += (256 x - b) * rate, one pass over the band.
  const int rate = static_cast<int>(std::lround(options_.update_rate * 256));
  if (rate == 0) return;
  const int rows = std::min(options_.band_rows, bgr.rows - next_row_);
  const cv::Rect hidden = keep_out & cv::Rect(0, 0, bgr.cols, bgr.rows);
  for (int y = next_row_; y < next_row_ + rows; ++y) {
    const uint8_t* in = bgr.ptr<uint8_t>(y);
    uint16_t* average = fixed_.ptr<uint16_t>(y);
    uint8_t* out = background_.ptr<uint8_t>(y);
    const bool masked = y >= hidden.y && y < hidden.br().y;
    auto refresh = [&](int from, int to) {
      for (int k = 3 * from; k < 3 * to; ++k) {
        const int b = average[k];
        const int updated = b + ((((in[k] << 8) - b) * rate) >> 8);
        average[k] = static_cast<uint16_t>(updated);
        out[k] = static_cast<uint8_t>(std::min(255, (updated + 128) >> 8));
      }
    };
    if (masked) {
      refresh(0, hidden.x);
      refresh(hidden.br().x, bgr.cols);
    } else {
      refresh(0, bgr.cols);
    }
  }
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
