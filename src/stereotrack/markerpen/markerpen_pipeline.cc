#include "stereotrack/markerpen/markerpen_pipeline.h"

#include <fmt/format.h>

#include "stereotrack/markerpen/markerpen_baseline.h"
#include "stereotrack/markerpen/markerpen_rig_tracker.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// The default method on one camera: the rig tracker with a rig of one.
class MarkerPenTracker final : public MarkerPenPipeline {
 public:
  MarkerPenTracker(const Camera& camera,
                   const MarkerPenModel& model,
                   const MarkerPenOptions& options)
      : tracker_({camera}, {Rigid3d()}, model, options) {}

  MarkerPenResult Process(const Frame& frame) override { return tracker_.Process({frame}); }
  void Reset() override { tracker_.Reset(); }

 private:
  MarkerPenRigTracker tracker_;
};

}  // namespace

void MarkerPenOptions::Check() const {
  THROW_CHECK(outlier_factor > 0 && min_outlier_px > 0 && window_margin >= 0,
              "marker pen: expected outlier_factor > 0, min_outlier_px > 0, window_margin >= 0");
  THROW_CHECK(readout_s >= 0 && readout_s < 1,
              "marker pen: the readout must be in [0, 1) s, got {}",
              readout_s);
  THROW_CHECK(acquisition_threshold_px == 0 ||
                  (acquisition_threshold_px >= 3 && acquisition_threshold_px % 2 == 1),
              "marker pen: the acquisition threshold size must be 0 or odd from 3 px, got {}",
              acquisition_threshold_px);
}

void CheckFrameSize(const Frame& frame, const Camera& camera) {
  THROW_CHECK(frame.image.size() == camera.size(),
              "frame {} ({}): {}x{}, but the camera file is for {}x{}",
              frame.index,
              frame.name,
              frame.image.cols,
              frame.image.rows,
              camera.width(),
              camera.height());
}

std::unique_ptr<MarkerPenPipeline> CreateMarkerPenPipeline(const std::string& method,
                                                           const Camera& camera,
                                                           const MarkerPenModel& model,
                                                           const MarkerPenOptions& options) {
  if (method == "default") return std::make_unique<MarkerPenTracker>(camera, model, options);
  if (method == "baseline") return std::make_unique<MarkerPenBaseline>(camera, model, true);
  if (method == "baseline-ape") return std::make_unique<MarkerPenBaseline>(camera, model, false);
  throw Error(fmt::format(
      "markerpen: unknown method '{}' (expected default, baseline or baseline-ape)", method));
}

}  // namespace stereotrack
