// The goalkeeper: goal.yaml and BallTracker (the pipeline of `stereotrack ball`): the ball
// measured and filtered, where and when it crosses the goal, the arm's command. Everything in
// the goal frame of goal.yaml (mm, s).

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "poses.h"
#include "stereo_tracker.h"
#include "stereotrack/ball/ball_pipeline.h"
#include "stereotrack/ball/goal_file.h"

namespace stereotrack::python {
namespace {

using BallTracker = StereoTracker<BallPipeline>;

void BindGoal(py::module_& m) {
  py::class_<GoalDescription>(m,
                              "GoalDescription",
                              "goal.yaml: the goal frame from the rig, the goal's and ball's "
                              "size, the arm.")
      .def_property_readonly(
          "goal_from_rig",
          [](const GoalDescription& g) { return MatrixFromPose(g.goal_from_rig); },
          "4x4: x_goal = goal_from_rig x_rig (mm).")
      .def_readwrite("goal_width_mm", &GoalDescription::goal_width_mm)
      .def_readwrite("goal_height_mm", &GoalDescription::goal_height_mm)
      .def_readwrite("ball_diameter_mm", &GoalDescription::ball_diameter_mm)
      .def_readwrite("arm_length_mm", &GoalDescription::arm_length_mm)
      .def_readwrite("arm_pivot_mm", &GoalDescription::arm_pivot_mm);
  m.def("read_goal", &ReadGoalFile, py::arg("path"), "Reads a goal.yaml.");
  m.def("write_goal", &WriteGoalFile, py::arg("path"), py::arg("goal"), "Writes a goal.yaml.");
}

void BindBallResult(py::module_& m) {
  py::class_<ArmCommand>(m, "ArmCommand", "The arm's command (sent only from a trusted track).")
      .def_readonly("valid", &ArmCommand::valid)
      .def_readonly("target_deg", &ArmCommand::target_deg)
      .def_readonly("time_left_s", &ArmCommand::time_left_s)
      .def_readonly("reachable", &ArmCommand::reachable);
  py::class_<BallResult>(m, "BallResult", "The ball in one stereo frame (goal frame, mm).")
      .def_readonly("frame", &BallResult::frame)
      .def_readonly("time_s", &BallResult::time_s)
      .def_readonly("found", &BallResult::found, "Measured in both images and accepted.")
      .def_readonly("tracking", &BallResult::tracking)
      .def_readonly("track", &BallResult::track, "Track number from 0, -1 without one.")
      .def_readonly("updates", &BallResult::updates)
      .def_readonly("missed", &BallResult::missed)
      .def_readonly("message", &BallResult::message)
      .def_readonly("position_mm", &BallResult::position_mm, "Filtered.")
      .def_readonly("velocity_mm_s", &BallResult::velocity_mm_s)
      .def_readonly("position_sigma_mm", &BallResult::position_sigma_mm)
      .def_readonly("measured_mm", &BallResult::measured_mm, "This frame's measurement.")
      .def_readonly("crossing", &BallResult::crossing, "A crossing of the goal plane predicted.")
      .def_readonly("cross_y_mm", &BallResult::cross_y_mm)
      .def_readonly("cross_z_mm", &BallResult::cross_z_mm)
      .def_readonly("cross_time_s", &BallResult::cross_time_s)
      .def_readonly("cross_sigma", &BallResult::cross_sigma, "y, z (mm), time (s).")
      .def_readonly("inside_goal", &BallResult::inside_goal)
      .def_readonly("arm", &BallResult::arm)
      .def_property_readonly(
          "centre_px",
          [](const BallResult& r) { return std::make_pair(r.centre_px[0], r.centre_px[1]); },
          "The ball's centre in the left and right raw image (when seen).")
      .def_property_readonly(
          "seen", [](const BallResult& r) { return std::make_pair(r.seen[0], r.seen[1]); })
      .def_readonly("radius_px", &BallResult::radius_px)
      .def_readonly("acquiring", &BallResult::acquiring)
      .def("__repr__", [](const BallResult& r) {
        return fmt::format("BallResult(frame={}, found={}, tracking={}, crossing={})",
                           r.frame,
                           r.found,
                           r.tracking,
                           r.crossing);
      });
}

void BindBallTracker(py::module_& m) {
  py::class_<BallTracker> tracker(m,
                                  "BallTracker",
                                  "The pipeline of `stereotrack ball`: detect a kicked ball, "
                                  "filter and predict its flight, command the arm.");
  tracker.def(py::init([](const StereoRig& rig,
                          const GoalDescription& goal,
                          const std::string& method,
                          double lift) {
                BallTrackerOptions options;
                options.filter.lift_prior_mm_s2 = lift;
                CheckKeywords(options);
                return BallTracker([=] { return CreateBallPipeline(method, rig, goal, options); });
              }),
              py::arg("rig"),
              py::arg("goal"),
              py::kw_only(),
              py::arg("method") = "default",
              py::arg("lift") = BallTrackerOptions().filter.lift_prior_mm_s2,
              "method: default or baseline (the reference algorithm); lift: also estimate a "
              "constant lift, its prior std (mm/s^2, 0 off), as `ball --method --lift`.");
  DefineStereoProcess(tracker, "BallResult");
  tracker
      .def(
          "relearn_background",
          [](BallTracker& t) { t.pipeline().RelearnBackground(); },
          "Learns the background again from the next frames (the scene changed).")
      .def(
          "reset_track",
          [](BallTracker& t) { t.pipeline().ResetTrack(); },
          "Drops the track in hand; the next kick starts a new one.");
}

}  // namespace

void BindBall(py::module_& m) {
  BindGoal(m);
  BindBallResult(m);
  BindBallTracker(m);
}

}  // namespace stereotrack::python
