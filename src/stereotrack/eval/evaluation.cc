#include "stereotrack/eval/evaluation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

bool HasPosition(const CsvTable& table) {
  return table.Has("x_mm") && table.Has("y_mm") && table.Has("z_mm");
}

bool HasQuaternion(const CsvTable& table) {
  return table.Has("qw") && table.Has("qx") && table.Has("qy") && table.Has("qz");
}

bool Found(const CsvTable& table, int row) {
  return !table.Has("found") || table.Number(row, "found") != 0.0;
}

Eigen::Quaterniond QuaternionAt(const CsvTable& table, int row) {
  return Eigen::Quaterniond(table.Number(row, "qw"),
                            table.Number(row, "qx"),
                            table.Number(row, "qy"),
                            table.Number(row, "qz"))
      .normalized();
}

double Percentile(const std::vector<double>& sorted, double fraction) {
  // Linear interpolation between closest ranks.
  const double position = fraction * (sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - below) * (sorted[above] - sorted[below]);
}

}  // namespace

ErrorStats Summarise(std::vector<double> errors) {
  ErrorStats stats;
  if (errors.empty()) return stats;
  std::sort(errors.begin(), errors.end());
  double sum_squares = 0;
  for (double e : errors) sum_squares += e * e;
  stats.count = static_cast<int>(errors.size());
  stats.rms = std::sqrt(sum_squares / errors.size());
  stats.median = Percentile(errors, 0.5);
  stats.p95 = Percentile(errors, 0.95);
  stats.max = errors.back();
  return stats;
}

Evaluation Evaluate(const CsvTable& truth, const CsvTable& estimate) {
  THROW_CHECK(truth.Has("frame"), "{}: no 'frame' column", truth.path());
  THROW_CHECK(estimate.Has("frame"), "{}: no 'frame' column", estimate.path());
  std::map<int, int> truth_rows;
  for (int r = 0; r < truth.NumRows(); ++r) {
    truth_rows[static_cast<int>(truth.Number(r, "frame"))] = r;
  }
  const bool positions = HasPosition(truth) && HasPosition(estimate);
  const bool quaternions = HasQuaternion(truth) && HasQuaternion(estimate);
  std::vector<std::string> angle_columns;
  for (const std::string& column : truth.columns()) {
    if (column.size() > 4 && column.substr(column.size() - 4) == "_deg" && estimate.Has(column)) {
      angle_columns.push_back(column);
    }
  }
  std::vector<std::string> event_columns;
  for (const char* column : {"pen_down"}) {
    if (truth.Has(column) && estimate.Has(column)) event_columns.push_back(column);
  }
  Evaluation result;
  for (int r = 0; r < truth.NumRows(); ++r) result.truth_frames += Found(truth, r) ? 1 : 0;
  std::map<int, int> estimate_rows;
  for (int e = 0; e < estimate.NumRows(); ++e) {
    estimate_rows[static_cast<int>(estimate.Number(e, "frame"))] = e;
  }
  for (const std::string& column : event_columns) {
    BinaryStats& stats = result.events[column];
    for (int t = 0; t < truth.NumRows(); ++t) {
      if (!Found(truth, t)) continue;
      const auto match = estimate_rows.find(static_cast<int>(truth.Number(t, "frame")));
      const bool said = match != estimate_rows.end() && Found(estimate, match->second) &&
                        estimate.Number(match->second, column) != 0.0;
      const bool is = truth.Number(t, column) != 0.0;
      (is ? (said ? stats.true_positives : stats.false_negatives)
          : (said ? stats.false_positives : stats.true_negatives))++;
    }
  }
  std::vector<double> position_errors;
  std::vector<double> rotation_errors;
  std::map<std::string, std::vector<double>> angle_errors;
  for (int e = 0; e < estimate.NumRows(); ++e) {
    if (!Found(estimate, e)) continue;
    const int frame = static_cast<int>(estimate.Number(e, "frame"));
    const auto match = truth_rows.find(frame);
    if (match == truth_rows.end() || !Found(truth, match->second)) {
      ++result.false_detections;
      continue;
    }
    const int t = match->second;
    ++result.detected;
    if (positions) {
      Evaluation::Match m{frame, truth.Has("time_s") ? truth.Number(t, "time_s") : 0.0, {}, {}};
      for (int i = 0; i < 3; ++i) {
        const std::string column = std::string(1, char('x' + i)) + "_mm";
        m.truth[i] = truth.Number(t, column);
        m.estimate[i] = estimate.Number(e, column);
      }
      position_errors.push_back(std::hypot(
          m.truth[0] - m.estimate[0], m.truth[1] - m.estimate[1], m.truth[2] - m.estimate[2]));
      result.matches.push_back(m);
    }
    for (const std::string& column : angle_columns) {
      if (estimate.Text(e, column).empty()) continue;
      const double difference =
          std::remainder(estimate.Number(e, column) - truth.Number(t, column), 360.0);
      angle_errors[column].push_back(std::abs(difference));
    }
    if (quaternions) {
      rotation_errors.push_back(QuaternionAt(truth, t).angularDistance(QuaternionAt(estimate, e)) *
                                180.0 / M_PI);
    }
  }
  result.position_mm = Summarise(std::move(position_errors));
  result.rotation_deg = Summarise(std::move(rotation_errors));
  for (auto& [column, errors] : angle_errors)
    result.angles_deg[column] = Summarise(std::move(errors));
  return result;
}

}  // namespace stereotrack
