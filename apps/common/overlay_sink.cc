#include "common/overlay_sink.h"

#include <fmt/format.h>

#include "common/stop_signal.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {

OverlaySink::OverlaySink(const std::string& title,
                         bool view,
                         const std::string& video,
                         double fps) {
  if (view) viewer_ = std::make_unique<Viewer>(title);
  if (!video.empty()) video_ = std::make_unique<OverlayVideo>(video, fps);
}

ViewerAction OverlaySink::Show(const cv::Mat& canvas, const std::atomic<bool>* stop) {
  if (video_) video_->Write(canvas);
  if (!viewer_) return ViewerAction::kNone;
  const ViewerAction action = viewer_->Show(canvas, stop);
  if (action == ViewerAction::kQuit) RequestStop();
  return action;
}

void OverlaySink::Close() {
  if (video_) video_->Close();
}

void OverlaySink::AddTo(nlohmann::json* summary) const {
  if (video_ && video_->frames() > 0) {
    (*summary)["overlay"] = video_->path();
    (*summary)["overlay_frames"] = video_->frames();
  }
}

std::string RateMeter::Text(double latency_ms) {
  const double now_s = SteadySeconds();
  if (first_s_ < 0) first_s_ = now_s;
  ++frames_;
  const double fps = now_s > first_s_ ? (frames_ - 1) / (now_s - first_s_) : 0.0;
  return fmt::format("{:.0f} fps  {:.1f} ms", fps, latency_ms);
}

}  // namespace stereotrack::apps
