// stereotrack eval: scores a pipeline's output CSV against a scene's truth.csv.

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "stereotrack/ball/ball_evaluation.h"
#include "stereotrack/ball/goal_file.h"
#include "stereotrack/eval/evaluation.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/planes/plane_evaluation.h"
#include "stereotrack/viz/trajectory_plot.h"

namespace stereotrack::apps {
namespace {

using nlohmann::json;

struct EvalArgs {
  std::string truth;
  std::string estimate;
  std::string plot;
  std::string goal;
  std::string points;
  bool json = false;
};

json StatsJson(const ErrorStats& s) {
  return {{"count", s.count}, {"rms", s.rms}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}};
}

// `what`: what was counted (frames, planes).
std::string StatsText(const std::string& name,
                      const std::string& unit,
                      const ErrorStats& s,
                      const std::string& what = "frames") {
  return fmt::format(
      "  {:<16} RMS {:.4f} {u}, median {:.4f} {u}, 95% {:.4f} {u}, max {:.4f} {u} ({} {w})\n",
      name,
      s.rms,
      s.median,
      s.p95,
      s.max,
      s.count,
      fmt::arg("u", unit),
      fmt::arg("w", what));
}

// A JSON number, or null for an infinite or undefined figure.
json Finite(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

// The ball pipeline's metrics, as JSON and as text.
void AddBallMetrics(const BallEvaluation& b, json* summary, std::string* text) {
  json horizons = json::array();
  *text += "  crossing prediction, latest one at each time before the crossing:\n";
  for (const BallHorizon& h : b.horizons) {
    horizons.push_back({{"before_crossing_s", h.horizon_s},
                        {"shots", h.shots},
                        {"predicted", h.predicted},
                        {"within_20mm", h.within_20mm},
                        {"within_50mm", h.within_50mm},
                        {"point_p95_mm", Finite(h.point_p95_mm)},
                        {"time_within_5ms", h.time_within_5ms},
                        {"time_p95_s", Finite(h.time_p95_s)},
                        {"point_mm", StatsJson(h.point_mm)}});
    *text += fmt::format(
        "    {:>4.0f} ms: {:>3} shots, point <= 2 cm {:5.1f} %, <= 5 cm {:5.1f} %, 95% {} mm; "
        "time <= 5 ms {:5.1f} %\n",
        1000 * h.horizon_s,
        h.shots,
        100 * h.within_20mm,
        100 * h.within_50mm,
        std::isfinite(h.point_p95_mm) ? fmt::format("{:.1f}", h.point_p95_mm) : "inf",
        100 * h.time_within_5ms);
  }
  (*summary)["ball"] = {{"shots", b.shots.size()},
                        {"horizons", horizons},
                        {"usable_in_time", b.usable_in_time},
                        {"usable_share", b.UsableShare()},
                        {"arm_allowed", b.arm_allowed},
                        {"saved_allowed", b.saved_allowed},
                        {"saved", b.saved},
                        {"save_rate", b.SaveRate()}};
  *text += fmt::format(
      "  usable first prediction (<= 10 cm) by 150 ms after the kick: {} of {} shots ({:.1f} %)\n"
      "  simulated arm: saved {} of the {} shots it could reach in time ({:.1f} %), {} in all\n",
      b.usable_in_time,
      b.shots.size(),
      100 * b.UsableShare(),
      b.saved_allowed,
      b.arm_allowed,
      100 * b.SaveRate(),
      b.saved);
}

// The planes pipeline's metrics (a planes truth.csv against a planes CSV).
void RunPlaneEval(const EvalArgs& args, const CsvTable& truth, const CsvTable& estimate) {
  std::optional<CsvTable> points;
  if (!args.points.empty()) points = CsvTable::Read(args.points);
  const PlaneEvaluation e = EvaluatePlanes(truth, estimate, points);
  json summary = {{"truth", args.truth},
                  {"estimate", args.estimate},
                  {"truth_planes", e.truth_planes},
                  {"matched", e.matched},
                  {"detection_rate", e.DetectionRate()},
                  {"false_planes", e.false_planes},
                  {"normal_deg", StatsJson(e.normal_deg)},
                  {"offset_mm", StatsJson(e.offset_mm)},
                  {"offset_percent", StatsJson(e.offset_percent)}};
  if (points) {
    summary["points"] = args.points;
    summary["inlier_precision"] = e.Precision();
    summary["inlier_recall"] = e.Recall();
  }
  if (args.json) {
    std::cout << summary.dump(2) << std::endl;
    return;
  }
  std::string text =
      fmt::format("{} against {}\n  matched {} of {} visible planes ({:.1f} %), {} false planes\n",
                  args.estimate,
                  args.truth,
                  e.matched,
                  e.truth_planes,
                  100 * e.DetectionRate(),
                  e.false_planes);
  text += StatsText("normal", "deg", e.normal_deg, "planes") +
          StatsText("offset", "mm", e.offset_mm, "planes") +
          StatsText("offset", "%", e.offset_percent, "planes");
  if (points) {
    text += fmt::format(
        "  inliers          precision {:.4f}, recall {:.4f} (points within 3 "
        "sigma of the true plane)\n",
        e.Precision(),
        e.Recall());
  }
  std::cout << text;
}

void RunEval(const EvalArgs& args) {
  const CsvTable truth = CsvTable::Read(args.truth);
  const CsvTable estimate = CsvTable::Read(args.estimate);
  if (IsPlaneEvaluation(truth, estimate)) {
    RunPlaneEval(args, truth, estimate);
    return;
  }
  const Evaluation e = Evaluate(truth, estimate);
  json summary = {{"truth", args.truth},
                  {"estimate", args.estimate},
                  {"truth_frames", e.truth_frames},
                  {"detected", e.detected},
                  {"detection_rate", e.DetectionRate()},
                  {"false_detections", e.false_detections}};
  if (e.position_mm.count > 0) {
    summary["position_mm"] = StatsJson(e.position_mm);
    summary["position_over_1mm"] = e.position_over_1mm;
  }
  for (const Evaluation::VisibilityClass& c : e.visibility) {
    summary["edges_visible"][c.name] = {{"frames", c.frames}, {"detected", c.detected}};
  }
  if (e.rotation_deg.count > 0) summary["rotation_deg"] = StatsJson(e.rotation_deg);
  if (e.tip_mm.count > 0) summary["tip_mm"] = StatsJson(e.tip_mm);
  if (e.axis_deg.count > 0) summary["axis_deg"] = StatsJson(e.axis_deg);
  if (e.azimuth_frames_upright > 0) summary["azimuth_frames_upright"] = e.azimuth_frames_upright;
  for (const auto& [column, stats] : e.angles_deg) summary["angles"][column] = StatsJson(stats);
  for (const auto& [column, stats] : e.events) {
    summary["events"][column] = {{"precision", stats.Precision()},
                                 {"recall", stats.Recall()},
                                 {"f1", stats.F1()},
                                 {"true_positives", stats.true_positives},
                                 {"false_positives", stats.false_positives},
                                 {"false_negatives", stats.false_negatives}};
  }
  for (const Evaluation::StrokeLength& stroke : e.strokes) {
    summary["strokes"].push_back({{"first_frame", stroke.first_frame},
                                  {"last_frame", stroke.last_frame},
                                  {"truth_length_mm", stroke.truth_mm},
                                  {"estimate_length_mm", stroke.estimate_mm},
                                  {"length_error_mm", stroke.estimate_mm - stroke.truth_mm}});
  }
  if (!args.plot.empty()) {
    std::vector<TrajectoryPoint> points;
    for (const Evaluation::Match& m : e.matches) {
      points.push_back({m.time_s,
                        Eigen::Vector3d(m.truth[0], m.truth[1], m.truth[2]),
                        Eigen::Vector3d(m.estimate[0], m.estimate[1], m.estimate[2])});
    }
    WriteImageFile(args.plot, DrawTrajectoryPlot(points));
    summary["plot"] = args.plot;
  }
  std::string ball_text;
  if (IsBallEvaluation(truth, estimate)) {
    const std::string goal_path =
        args.goal.empty() ? (std::filesystem::path(args.truth).parent_path() / "goal.yaml").string()
                          : args.goal;
    AddBallMetrics(EvaluateBall(truth, estimate, ReadGoalFile(goal_path)), &summary, &ball_text);
  }
  if (args.json) {
    std::cout << summary.dump(2) << std::endl;
    return;
  }
  std::string text =
      fmt::format("{} against {}\n  detected {} of {} frames ({:.1f} %), {} false detections\n",
                  args.estimate,
                  args.truth,
                  e.detected,
                  e.truth_frames,
                  100 * e.DetectionRate(),
                  e.false_detections);
  if (e.position_mm.count > 0) {
    text += StatsText("3D position", "mm", e.position_mm);
    text += fmt::format("  {} detected frames more than 1 mm off\n", e.position_over_1mm);
  }
  for (const Evaluation::VisibilityClass& c : e.visibility) {
    text += fmt::format(
        "  band edges seen {:<16} detected {} of {} frames{}\n",
        c.name,
        c.detected,
        c.frames,
        c.frames ? fmt::format(" ({:.1f} %)", 100.0 * c.detected / c.frames) : std::string());
  }
  if (e.rotation_deg.count > 0) text += StatsText("rotation", "deg", e.rotation_deg);
  if (e.tip_mm.count > 0) text += StatsText("tip", "mm", e.tip_mm);
  for (const auto& [column, stats] : e.angles_deg) text += StatsText(column, "deg", stats);
  if (e.azimuth_frames_upright > 0) {
    text +=
        fmt::format("  (azimuth leaves out {} frames with the pen within {} degrees of upright)\n",
                    e.azimuth_frames_upright,
                    90 - kMaxAzimuthAltitudeDeg);
  }
  if (e.axis_deg.count > 0) text += StatsText("pen axis", "deg", e.axis_deg);
  for (const auto& [column, stats] : e.events) {
    text +=
        fmt::format("  {:<16} precision {:.4f}, recall {:.4f}, F1 {:.4f} ({} false, {} missed)\n",
                    column,
                    stats.Precision(),
                    stats.Recall(),
                    stats.F1(),
                    stats.false_positives,
                    stats.false_negatives);
  }
  if (!e.strokes.empty() && e.strokes.size() <= 10) {
    for (const Evaluation::StrokeLength& stroke : e.strokes) {
      text += fmt::format("  stroke {:>4}-{:<4}   length {:.3f} mm, ",
                          stroke.first_frame,
                          stroke.last_frame,
                          stroke.truth_mm);
      text += std::isnan(stroke.estimate_mm)
                  ? std::string(
                        "no estimate (the estimate has no pen-down stroke over these "
                        "frames)\n")
                  : fmt::format("estimate {:.3f} mm ({:+.3f})\n",
                                stroke.estimate_mm,
                                stroke.estimate_mm - stroke.truth_mm);
    }
  } else if (!e.strokes.empty()) {
    text += fmt::format("  {} strokes (see --json for their lengths)\n", e.strokes.size());
  }
  text += ball_text;
  if (!args.plot.empty()) text += "wrote " + args.plot + "\n";
  std::cout << text;
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* command = app.add_subcommand("eval", "Score a trajectory CSV against the truth");
  command->add_option("--truth", args->truth, "truth.csv of a simulated scene")->required();
  command->add_option("--estimate", args->estimate, "The pipeline's output CSV")->required();
  command->add_option("--plot", args->plot, "PNG: top view and error over time");
  command->add_option(
      "--goal", args->goal, "goal.yaml for the ball metrics (default: beside the truth)");
  command->add_option(
      "--points", args->points, "planes: the points CSV (planes --points), for inlier scores");
  command->add_flag("--json", args->json, "Print the figures as JSON");
  command->callback([args] { RunEval(*args); });
}

}  // namespace stereotrack::apps
