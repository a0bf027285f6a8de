#include "stereotrack/eval/evaluation.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

bool HasPosition(const CsvTable& table) {
  return table.Has("x_mm") && table.Has("y_mm") && table.Has("z_mm");
}

bool HasTip(const CsvTable& table) {
  return table.Has("tip_x_mm") && table.Has("tip_y_mm") && table.Has("tip_z_mm");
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

// What a trajectory CSV is, by the columns only its writer gives (empty: not known).
std::string KindOf(const CsvTable& table) {
  if (table.Has("shot") || table.Has("cross_y_mm")) return "a ball track";
  if (table.Has("pen_down") || table.Has("altitude_deg")) return "a pen trace";
  if (HasQuaternion(table) && HasTip(table)) return "marker-pen poses";
  if (HasQuaternion(table)) return "board poses";
  return {};
}

// Refuses an estimate that eval cannot score against `truth`: one of another kind, one with
// none of the truth's measures, one whose cells in the columns read are not numbers.
void CheckScorable(const CsvTable& truth, const CsvTable& estimate) {
  const std::string truth_kind = KindOf(truth), estimate_kind = KindOf(estimate);
  THROW_CHECK(truth_kind.empty() || estimate_kind.empty() || truth_kind == estimate_kind,
              "{} is {} but {} is {}: they cannot be scored against each other",
              truth.path(),
              truth_kind,
              estimate.path(),
              estimate_kind);
  bool common = (HasPosition(truth) && HasPosition(estimate)) ||
                (HasQuaternion(truth) && HasQuaternion(estimate)) ||
                (HasTip(truth) && HasTip(estimate)) ||
                (truth.Has("pen_down") && estimate.Has("pen_down"));
  for (const std::string& column : truth.columns()) {
    const bool angle = column.size() > 4 && column.substr(column.size() - 4) == "_deg";
    common = common || (angle && estimate.Has(column));
  }
  THROW_CHECK(common,
              "{}: nothing to score against {}: it shares none of its positions (x_mm..), "
              "orientations (qw..), tips (tip_x_mm..), angles (.._deg) or pen_down (its "
              "columns: {})",
              estimate.path(),
              truth.path(),
              fmt::join(estimate.columns(), ","));
  for (int r = 0; r < estimate.NumRows(); ++r) {
    for (const char* column : {"frame", "time_s", "found"}) {
      if (estimate.Has(column)) estimate.Number(r, column);  // names the row and column
    }
  }
}

// The unit axis of altitude (above the plane) and azimuth (from +y towards +x), degrees.
Eigen::Vector3d AxisOf(double altitude_deg, double azimuth_deg) {
  const double a = altitude_deg * M_PI / 180, z = azimuth_deg * M_PI / 180;
  return Eigen::Vector3d(std::cos(a) * std::sin(z), std::cos(a) * std::cos(z), std::sin(a));
}

// Pen-down runs of found rows, in frame order: each stroke's frames and positions.
struct Stroke {
  std::vector<int> frames;
  std::vector<Eigen::Vector3d> points;
};
std::vector<Stroke> Strokes(const CsvTable& table) {
  std::map<int, int> rows;
  for (int r = 0; r < table.NumRows(); ++r) rows[table.Integer(r, "frame")] = r;
  std::vector<Stroke> strokes;
  bool down = false;
  for (const auto& [frame, r] : rows) {
    const bool now = Found(table, r) && table.Number(r, "pen_down") != 0.0;
    if (now && !down) strokes.emplace_back();
    if (now) {
      strokes.back().frames.push_back(frame);
      strokes.back().points.emplace_back(
          table.Number(r, "x_mm"), table.Number(r, "y_mm"), table.Number(r, "z_mm"));
    }
    down = now;
  }
  return strokes;
}

// Extent of the points along their principal direction.
double Extent(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::Vector3d direction =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  double low = 0, high = 0;
  for (const Eigen::Vector3d& p : points) {
    low = std::min(low, (p - centroid).dot(direction));
    high = std::max(high, (p - centroid).dot(direction));
  }
  return high - low;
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
  CheckScorable(truth, estimate);
  std::map<int, int> truth_rows;
  for (int r = 0; r < truth.NumRows(); ++r) {
    truth_rows[truth.Integer(r, "frame")] = r;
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
    estimate_rows[estimate.Integer(e, "frame")] = e;
  }
  for (const std::string& column : event_columns) {
    BinaryStats& stats = result.events[column];
    for (int t = 0; t < truth.NumRows(); ++t) {
      if (!Found(truth, t)) continue;
      const auto match = estimate_rows.find(truth.Integer(t, "frame"));
      const bool said = match != estimate_rows.end() && Found(estimate, match->second) &&
                        estimate.Number(match->second, column) != 0.0;
      const bool is = truth.Number(t, column) != 0.0;
      (is ? (said ? stats.true_positives : stats.false_negatives)
          : (said ? stats.false_positives : stats.true_negatives))++;
    }
  }
  std::vector<double> position_errors;
  std::vector<double> rotation_errors;
  std::vector<double> tip_errors;
  const bool tips = HasTip(truth) && HasTip(estimate);
  std::vector<double> axis_errors;
  std::map<std::string, std::vector<double>> angle_errors;
  for (int e = 0; e < estimate.NumRows(); ++e) {
    if (!Found(estimate, e)) continue;
    const int frame = estimate.Integer(e, "frame");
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
      result.position_over_1mm += position_errors.back() > 1.0;
      result.matches.push_back(m);
    }
    const bool axes = truth.Has("altitude_deg") && truth.Has("azimuth_deg") &&
                      estimate.Has("altitude_deg") && estimate.Has("azimuth_deg");
    if (axes && !estimate.Text(e, "altitude_deg").empty() &&
        !estimate.Text(e, "azimuth_deg").empty()) {
      const Eigen::Vector3d a =
          AxisOf(truth.Number(t, "altitude_deg"), truth.Number(t, "azimuth_deg"));
      const Eigen::Vector3d b =
          AxisOf(estimate.Number(e, "altitude_deg"), estimate.Number(e, "azimuth_deg"));
      axis_errors.push_back(std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI);
    }
    for (const std::string& column : angle_columns) {
      if (estimate.Text(e, column).empty()) continue;
      if (column == "azimuth_deg" && truth.Has("altitude_deg") &&
          truth.Number(t, "altitude_deg") > kMaxAzimuthAltitudeDeg) {
        ++result.azimuth_frames_upright;
        continue;
      }
      const double difference =
          std::remainder(estimate.Number(e, column) - truth.Number(t, column), 360.0);
      angle_errors[column].push_back(std::abs(difference));
    }
    if (tips) {
      const Eigen::Vector3d a(
          truth.Number(t, "tip_x_mm"), truth.Number(t, "tip_y_mm"), truth.Number(t, "tip_z_mm"));
      const Eigen::Vector3d b(estimate.Number(e, "tip_x_mm"),
                              estimate.Number(e, "tip_y_mm"),
                              estimate.Number(e, "tip_z_mm"));
      tip_errors.push_back((a - b).norm());
    }
    if (quaternions) {
      rotation_errors.push_back(QuaternionAt(truth, t).angularDistance(QuaternionAt(estimate, e)) *
                                180.0 / M_PI);
    }
  }
  if (positions && truth.Has("pen_down") && estimate.Has("pen_down")) {
    const std::vector<Stroke> estimated = Strokes(estimate);
    for (const Stroke& stroke : Strokes(truth)) {
      const Stroke* best = nullptr;
      size_t best_overlap = 0;
      for (const Stroke& candidate : estimated) {
        size_t overlap = 0;
        for (int frame : candidate.frames) {
          overlap += std::binary_search(stroke.frames.begin(), stroke.frames.end(), frame);
        }
        if (overlap > best_overlap) best_overlap = overlap, best = &candidate;
      }
      result.strokes.push_back({stroke.frames.front(),
                                stroke.frames.back(),
                                Extent(stroke.points),
                                best ? Extent(best->points) : std::nan("")});
    }
  }
  if (truth.Has("edges_visible_left") && truth.Has("edges_visible_right")) {
    result.visibility = {
        {"4 in each view", 4, 4}, {"2+ in each view", 2, 4}, {"<2 in a view", 0, 1}};
    for (int t = 0; t < truth.NumRows(); ++t) {
      if (!Found(truth, t)) continue;
      const double seen =
          std::min(truth.Number(t, "edges_visible_left"), truth.Number(t, "edges_visible_right"));
      const auto match = estimate_rows.find(truth.Integer(t, "frame"));
      const bool found = match != estimate_rows.end() && Found(estimate, match->second);
      for (Evaluation::VisibilityClass& c : result.visibility) {
        const bool in = seen >= c.fewest && seen <= c.most;
        c.frames += in;
        c.detected += in && found;
      }
    }
  }
  result.position_mm = Summarise(std::move(position_errors));
  result.rotation_deg = Summarise(std::move(rotation_errors));
  result.tip_mm = Summarise(std::move(tip_errors));
  result.axis_deg = Summarise(std::move(axis_errors));
  for (auto& [column, errors] : angle_errors)
    result.angles_deg[column] = Summarise(std::move(errors));
  return result;
}

}  // namespace stereotrack
