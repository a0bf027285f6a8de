#include "demo/demo_pictures.h"

#include <map>

#include "stereotrack/ball/ball_plot.h"
#include "stereotrack/pen/handwriting_plot.h"

namespace stereotrack::apps {
namespace {

bool Filled(const CsvTable& table, int row, const std::string& column) {
  return !table.Text(row, column).empty();
}

Eigen::Vector3d Position(const CsvTable& table, int row) {
  return {table.Number(row, "x_mm"), table.Number(row, "y_mm"), table.Number(row, "z_mm")};
}

// Row of each frame.
std::map<int, int> RowsByFrame(const CsvTable& table) {
  std::map<int, int> rows;
  for (int r = 0; r < table.NumRows(); ++r) rows[table.Integer(r, "frame")] = r;
  return rows;
}

}  // namespace

cv::Mat HandwritingPicture(const CsvTable& truth, const CsvTable& trace) {
  const std::map<int, int> traced = RowsByFrame(trace);
  std::vector<HandwritingPoint> true_points, captured;
  for (int r = 0; r < truth.NumRows(); ++r) {
    HandwritingPoint t;
    t.tip = Position(truth, r);
    t.pen_down = truth.Number(r, "pen_down") != 0;
    true_points.push_back(t);
    HandwritingPoint c;
    const auto it = traced.find(truth.Integer(r, "frame"));
    c.known = it != traced.end() && trace.Number(it->second, "found") != 0;
    if (c.known) {
      c.tip = Position(trace, it->second);
      c.pen_down = trace.Number(it->second, "pen_down") != 0;
    }
    captured.push_back(c);
  }
  return DrawHandwritingPlot(true_points, captured);
}

cv::Mat BallShotsPicture(const CsvTable& truth,
                         const CsvTable& balls,
                         const GoalDescription& goal) {
  const std::map<int, int> tracked_rows = RowsByFrame(balls);
  std::map<int, BallPlotShot> shots;
  std::map<int, double> cross_time;
  for (int r = 0; r < truth.NumRows(); ++r) {
    if (truth.Number(r, "in_flight") == 0) continue;
    const int s = truth.Integer(r, "shot");
    BallPlotShot& shot = shots[s];
    shot.truth.push_back(Position(truth, r));
    shot.crossing = {truth.Number(r, "cross_y_mm"), truth.Number(r, "cross_z_mm")};
    cross_time[s] = truth.Number(r, "cross_time_s");
    const auto it = tracked_rows.find(truth.Integer(r, "frame"));
    if (it == tracked_rows.end()) continue;
    const int e = it->second;
    if (balls.Number(e, "tracking") != 0) shot.tracked.push_back(Position(balls, e));
    if (Filled(balls, e, "cross_y_mm") && balls.Number(e, "time_s") <= cross_time[s] - 0.1 + 1e-9) {
      shot.predicted =
          Eigen::Vector2d(balls.Number(e, "cross_y_mm"), balls.Number(e, "cross_z_mm"));
    }
  }
  std::vector<BallPlotShot> ordered;
  for (auto& [s, shot] : shots) ordered.push_back(std::move(shot));
  return DrawBallPlot(ordered, goal);
}

}  // namespace stereotrack::apps
