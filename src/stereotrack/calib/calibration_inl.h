#pragma once

#include <algorithm>
#include <vector>

namespace stereotrack {

template <typename Calibrate>
void CalibrateRejectingOutliers(std::vector<ViewReport>* views,
                                double max_view_error_px,
                                int min_views,
                                Calibrate calibrate) {
  while (true) {
    std::vector<int> kept;
    for (int i = 0; i < static_cast<int>(views->size()); ++i) {
      if (!(*views)[i].rejected) kept.push_back(i);
    }
    const std::vector<double> errors = calibrate(kept);
    int worst = -1;
    for (size_t k = 0; k < kept.size(); ++k) {
      (*views)[kept[k]].rms_px = errors[k];
      if (worst < 0 || errors[k] > errors[worst]) worst = static_cast<int>(k);
    }
    if (max_view_error_px <= 0 || worst < 0 || errors[worst] <= max_view_error_px ||
        static_cast<int>(kept.size()) <= min_views) {
      return;
    }
    (*views)[kept[worst]].rejected = true;
  }
}

}  // namespace stereotrack
