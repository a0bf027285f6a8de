#include "stereotrack/pen/band_spacing_health.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/estimate/triangulation.h"
#include "stereotrack/util/median.h"

namespace stereotrack {

namespace {

// The turn about y by which the spacing's response to a turn is measured (deg).
constexpr double kTurnDeg = 0.1;
// Of the frames where both images measured two band edges or more, one in this many is taken.
constexpr int kEvery = 4;

}  // namespace

BandSpacingHealth::BandSpacingHealth(const StereoRig& rig, const PenDescription& pen, int keep)
    : rig_(rig),
      turned_rig_(TurnRightCamera(rig, Eigen::Vector3d(0, kTurnDeg, 0))),
      edges_mm_(pen.Edges()),
      keep_(keep) {}

void BandSpacingHealth::Add(const PenResult& result) {
  if (!result.measured_in_both || result.edge_px_by_view.size() < 2) return;
  // One frame in kEvery: a median over a run needs no more, and the pen tracks a frame in
  // 40 us, of which four triangulations each time would be 5 %.
  if (seen_++ % kEvery != 0) return;
  const PenEdgePixels &first = result.edge_px_by_view.front(),
                      &last = result.edge_px_by_view.back();
  const double known = edges_mm_[last.edge] - edges_mm_[first.edge];
  // The spacing over pen.yaml's, minus 1, as `rig` places the two edges.
  auto scale_error = [&](const StereoRig& rig) -> std::optional<double> {
    std::array<Eigen::Vector3d, 2> points;
    for (int k = 0; k < 2; ++k) {
      const PenEdgePixels& edge = k == 0 ? first : last;
      const std::optional<TriangulatedPoint> point =
          TriangulateMidpoint(rig.left().Unproject(edge.left_px).normalized(),
                              rig.right().Unproject(edge.right_px).normalized(),
                              rig.left_from_right());
      if (!point) return std::nullopt;
      points[k] = point->point;
    }
    return (points[0] - points[1]).norm() / known - 1;
  };
  const std::optional<double> error = scale_error(rig_), turned = scale_error(turned_rig_);
  if (!error || !turned) return;
  Keep(*error, (*turned - *error) / kTurnDeg);
  ++frames_;
}

void BandSpacingHealth::Keep(double error, double per_deg) {
  if (static_cast<int>(scale_errors_.size()) < keep_) {
    scale_errors_.push_back(error);
    per_deg_.push_back(per_deg);
    return;
  }
  scale_errors_[next_] = error;
  per_deg_[next_] = per_deg;
  next_ = (next_ + 1) % scale_errors_.size();
}

BandSpacingReport BandSpacingHealth::Report() const {
  BandSpacingReport report;
  report.frames = frames_;
  if (scale_errors_.empty()) return report;
  report.median_scale_error = Median(scale_errors_);
  report.scale_error_per_deg = Median(per_deg_);
  return report;
}

std::string BandSpacingHealth::Warning(double limit) const {
  const BandSpacingReport report = Report();
  if (report.frames < 5 || std::abs(report.median_scale_error) <= limit) return {};
  const double turn_deg = std::abs(report.median_scale_error / report.scale_error_per_deg);
  return fmt::format(
      "the rig places the pen's bands {:.1f} % {} than pen.yaml says (median of {} frames): as "
      "if the right camera had turned about {:.2f} deg about its y axis since the calibration "
      "(every depth, and the tip with it, scales the same way; `stereotrack rig refine --pen` "
      "or pen --self-calibrate re-estimates it), or pen.yaml's band positions are not the pen's",
      100 * std::abs(report.median_scale_error),
      report.median_scale_error < 0 ? "closer together" : "further apart",
      report.frames,
      turn_deg);
}

}  // namespace stereotrack
