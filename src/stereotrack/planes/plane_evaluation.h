#pragma once

// The planes pipeline's metrics (issue "planes"), from a planes scene's truth.csv (one row per
// frame and true plane, `found` = 1 where it is in view) and the pipeline's planes CSV (one row
// per frame and plane found): each visible true plane is matched to the found plane of its
// frame nearest to it (angle plus relative offset) within the limits below; the normal's
// angle (degrees) and the offset's error (mm and relative to the true distance) over matched
// planes; and, given the pipeline's points CSV, inlier precision and recall: a point lies on a
// true plane when within 3 of its sigmas of it; precision = share of a found plane's points on
// its true plane, recall = share of the points on a true plane that its found plane took.

#include <optional>

#include "stereotrack/eval/evaluation.h"
#include "stereotrack/io/csv.h"

namespace stereotrack {

struct PlaneEvaluationOptions {
  /// A found plane can be a true one's match only within these.
  double max_angle_deg = 10;
  double max_offset_fraction = 0.1;
  /// A point is on a plane within this many sigmas.
  double point_sigmas = 3;
};

struct PlaneEvaluation {
  /// Visible true planes (rows with found = 1), and those matched.
  int truth_planes = 0;
  int matched = 0;
  /// Found planes that match no true plane of their frame.
  int false_planes = 0;
  ErrorStats normal_deg;
  /// |found d - true d|.
  ErrorStats offset_mm;
  /// |offset error| / true distance, in percent.
  ErrorStats offset_percent;
  /// Where points were given: summed over matched planes.
  int points_on_found = 0;
  int points_right = 0;
  int points_on_truth = 0;
  double Precision() const { return points_on_found ? double(points_right) / points_on_found : 0; }
  double Recall() const { return points_on_truth ? double(points_right) / points_on_truth : 0; }
  double DetectionRate() const { return truth_planes ? double(matched) / truth_planes : 0; }
};

// True if both files carry planes (plane_id, nx, ny, nz, d_mm).
bool IsPlaneEvaluation(const CsvTable& truth, const CsvTable& estimate);

// Throws Error naming the file for a missing column or a cell that is not a number.
PlaneEvaluation EvaluatePlanes(const CsvTable& truth,
                               const CsvTable& estimate,
                               const std::optional<CsvTable>& points,
                               const PlaneEvaluationOptions& options = {});

}  // namespace stereotrack
