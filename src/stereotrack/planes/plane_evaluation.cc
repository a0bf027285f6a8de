#include "stereotrack/planes/plane_evaluation.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>

namespace stereotrack {
namespace {

struct PlaneRow {
  int id = 0;
  Eigen::Vector3d n;
  double d = 0;
};

// Per frame, the planes of a table (rows with found = 0 left out where it has the column).
std::map<int, std::vector<PlaneRow>> PlanesByFrame(const CsvTable& table) {
  std::map<int, std::vector<PlaneRow>> frames;
  const bool has_found = table.Has("found");
  for (int r = 0; r < table.NumRows(); ++r) {
    if (has_found && table.Number(r, "found") != 1) continue;
    PlaneRow row;
    row.id = table.Integer(r, "plane_id");
    row.n = Eigen::Vector3d(table.Number(r, "nx"), table.Number(r, "ny"), table.Number(r, "nz"));
    row.n.normalize();
    row.d = table.Number(r, "d_mm");
    frames[table.Integer(r, "frame")].push_back(row);
  }
  return frames;
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

bool IsPlaneEvaluation(const CsvTable& truth, const CsvTable& estimate) {
  for (const char* column : {"plane_id", "nx", "ny", "nz", "d_mm"}) {
    if (!truth.Has(column) || !estimate.Has(column)) return false;
  }
  return true;
}

PlaneEvaluation EvaluatePlanes(const CsvTable& truth,
                               const CsvTable& estimate,
                               const std::optional<CsvTable>& points,
                               const PlaneEvaluationOptions& options) {
  const auto true_frames = PlanesByFrame(truth);
  const auto found_frames = PlanesByFrame(estimate);
  // Per frame, the points (x, sigma, plane id).
  std::map<int, std::vector<std::pair<Eigen::Vector4d, int>>> frame_points;
  if (points) {
    for (int r = 0; r < points->NumRows(); ++r) {
      frame_points[points->Integer(r, "frame")].push_back(
          {Eigen::Vector4d(points->Number(r, "x_mm"),
                           points->Number(r, "y_mm"),
                           points->Number(r, "z_mm"),
                           points->Number(r, "sigma_mm")),
           points->Integer(r, "plane_id")});
    }
  }
  PlaneEvaluation e;
  std::vector<double> normal, offset, percent;
  for (const auto& [frame, planes] : true_frames) {
    const auto found = found_frames.find(frame);
    const std::vector<PlaneRow> none;
    const std::vector<PlaneRow>& candidates = found == found_frames.end() ? none : found->second;
    std::vector<char> used(candidates.size(), 0);
    for (const PlaneRow& t : planes) {
      ++e.truth_planes;
      int best = -1;
      double best_score = 0;
      for (size_t k = 0; k < candidates.size(); ++k) {
        const double angle = AngleDeg(candidates[k].n, t.n);
        const double relative = std::abs(candidates[k].d - t.d) / t.d;
        if (used[k] || angle > options.max_angle_deg || relative > options.max_offset_fraction) {
          continue;
        }
        const double score = angle + 100 * relative;
        if (best < 0 || score < best_score) best = static_cast<int>(k), best_score = score;
      }
      if (best < 0) continue;
      used[best] = 1;
      ++e.matched;
      const PlaneRow& f = candidates[best];
      normal.push_back(AngleDeg(f.n, t.n));
      offset.push_back(std::abs(f.d - t.d));
      percent.push_back(100 * std::abs(f.d - t.d) / t.d);
      for (const auto& [x, plane_id] : frame_points[frame]) {
        const bool on_truth =
            std::abs(t.n.dot(x.head<3>()) + t.d) <= options.point_sigmas * std::max(x(3), 1e-9);
        const bool on_found = plane_id == f.id;
        e.points_on_truth += on_truth;
        e.points_on_found += on_found;
        e.points_right += on_truth && on_found;
      }
    }
    for (char u : used) e.false_planes += !u;
  }
  for (const auto& [frame, planes] : found_frames) {
    if (!true_frames.count(frame)) e.false_planes += static_cast<int>(planes.size());
  }
  e.normal_deg = Summarise(normal);
  e.offset_mm = Summarise(offset);
  e.offset_percent = Summarise(percent);
  return e;
}

}  // namespace stereotrack
