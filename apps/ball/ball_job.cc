#include "ball/ball_job.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>

#include "common/overlay_sink.h"
#include "common/stream_flags.h"
#include "common/summary_json.h"
#include "stereotrack/ball/ball_overlay.h"
#include "stereotrack/ball/ball_pipeline.h"
#include "stereotrack/ball/goal_file.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {
namespace {

std::vector<std::string> Cells(const BallResult& r) {
  auto number = [](double v) { return CsvWriter::Format(v); };
  auto when = [&](bool known, double v) { return known ? number(v) : std::string(); };
  const bool t = r.tracking;
  const bool c = r.crossing;
  const bool a = r.arm.valid;
  return {std::to_string(r.frame),
          number(r.time_s),
          std::to_string(r.track),
          r.found ? "1" : "0",
          when(t, r.position_mm.x()),
          when(t, r.position_mm.y()),
          when(t, r.position_mm.z()),
          when(t, r.velocity_mm_s.x()),
          when(t, r.velocity_mm_s.y()),
          when(t, r.velocity_mm_s.z()),
          when(c, r.cross_y_mm),
          when(c, r.cross_z_mm),
          when(c, r.cross_time_s),
          t ? "1" : "0",
          std::to_string(r.updates),
          std::to_string(r.missed),
          when(t, r.position_sigma_mm.x()),
          when(t, r.position_sigma_mm.y()),
          when(t, r.position_sigma_mm.z()),
          when(c, r.cross_sigma.x()),
          when(c, r.cross_sigma.y()),
          when(c, r.cross_sigma.z()),
          c && r.inside_goal ? "1" : "0",
          a ? "1" : "0",
          when(a, r.arm.target_deg),
          when(a, r.arm.time_left_s),
          a && r.arm.reachable ? "1" : "0",
          when(r.found, r.measured_mm.x()),
          when(r.found, r.measured_mm.y()),
          when(r.found, r.measured_mm.z()),
          when(r.seen[0], r.centre_px[0].x()),
          when(r.seen[0], r.centre_px[0].y()),
          when(r.seen[1], r.centre_px[1].x()),
          when(r.seen[1], r.centre_px[1].y()),
          when(r.found, r.radius_px),
          r.acquiring ? "1" : "0"};
}

// Fills the rig, goal and frame paths from --input DIR where they were not given.
BallJob ResolveInput(const BallJob& given) {
  BallJob job = given;
  if (!job.input.empty()) {
    const std::filesystem::path input(job.input);
    THROW_CHECK(std::filesystem::is_directory(input), "--input {}: not a folder", job.input);
    if (job.rig.empty()) job.rig = (input / "rig.yaml").string();
    if (job.goal.empty()) job.goal = (input / "goal.yaml").string();
    if (job.left.empty()) job.left = (input / "left").string();
    if (job.right.empty()) job.right = (input / "right").string();
  }
  if (job.rig.empty() || job.goal.empty() || job.left.empty() || job.right.empty()) {
    throw UsageError("ball: give --input DIR, or --rig, --goal, --left and --right");
  }
  if (job.out.empty()) throw UsageError("ball: give --out FILE");
  return job;
}

}  // namespace

const std::vector<std::string>& BallColumns() {
  static const std::vector<std::string> columns = {"frame",
                                                   "time_s",
                                                   "shot",
                                                   "found",
                                                   "x_mm",
                                                   "y_mm",
                                                   "z_mm",
                                                   "vx_mm_s",
                                                   "vy_mm_s",
                                                   "vz_mm_s",
                                                   "cross_y_mm",
                                                   "cross_z_mm",
                                                   "cross_time_s",
                                                   "tracking",
                                                   "updates",
                                                   "missed",
                                                   "sigma_x_mm",
                                                   "sigma_y_mm",
                                                   "sigma_z_mm",
                                                   "cross_sigma_y_mm",
                                                   "cross_sigma_z_mm",
                                                   "cross_sigma_t_s",
                                                   "inside_goal",
                                                   "arm_valid",
                                                   "arm_target_deg",
                                                   "arm_time_left_s",
                                                   "arm_reachable",
                                                   "measured_x_mm",
                                                   "measured_y_mm",
                                                   "measured_z_mm",
                                                   "left_u",
                                                   "left_v",
                                                   "right_u",
                                                   "right_v",
                                                   "radius_px",
                                                   "acquiring"};
  return columns;
}

std::string BallCommandLine(const BallResult& r) {
  return nlohmann::json{{"frame", r.frame},
                        {"time_s", r.time_s},
                        {"target_deg", r.arm.target_deg},
                        {"time_left_s", r.arm.time_left_s},
                        {"reachable", r.arm.reachable},
                        {"inside_goal", r.inside_goal},
                        {"cross_mm", {r.cross_y_mm, r.cross_z_mm}},
                        {"cross_sigma_mm", {r.cross_sigma.x(), r.cross_sigma.y()}}}
      .dump();
}

nlohmann::json RunBall(const BallJob& given) {
  const BallJob job = ResolveInput(given);
  const StereoRig rig = ReadRig(job.rig);
  const GoalDescription goal = ReadGoalFile(job.goal);
  std::unique_ptr<BallPipeline> pipeline = CreateBallPipeline(job.method, rig, goal, job.options);
  FrameSourceOptions source_options;
  source_options.fps = job.fps;
  // A frame missing on one side is a row with found = 0, at its own number and time.
  source_options.deliver_unpaired = true;
  source_options.steady_times = true;
  std::unique_ptr<StereoSource> source =
      PrepareReplay(OpenStereoSource(job.left, job.right, source_options), job.replay);
  LineOutputs outputs(job.outputs);
  CsvWriter table(job.out, BallColumns());
  RunnerOptions runner_options = job.runner;
  runner_options.live = !source->NumFrames().has_value();
  runner_options.progress_label = "ball";
  runner_options.image_size = rig.image_size();
  runner_options.pass_missing_side = true;  // a row with found = 0
  int found = 0, commands = 0, bad_frames = 0, tracks = 0, last_track = -1;
  double previous_time = -1;
  LatencyHistogram command_latency_ms;
  OverlaySink pictures("stereotrack ball", job.view, job.overlay, job.fps);
  std::deque<Eigen::Vector3d> trail;
  int trail_track = -1;
  RateMeter meter;
  // The measured centres against the rig's epipolar geometry: only for synchronised cameras,
  // where the ball does not move between the two exposures.
  std::optional<EpipolarHealth> health;
  if (rig.timing().Synchronised()) health.emplace(rig);
  // The overlay of one frame, shown and/or written; the viewer's keys act on the pipeline.
  auto show = [&](const StereoFrame& frame, const BallResult& result, double latency_ms) {
    if (result.track != trail_track) trail.clear();
    trail_track = result.track;
    if (result.tracking) trail.push_back(result.position_mm);
    if (trail.size() > 120) trail.pop_front();
    BallOverlay picture;
    if (result.seen[0]) {
      picture.measured_px = result.centre_px[0];
      picture.radius_px = result.radius_px;
    }
    picture.trail.assign(trail.begin(), trail.end());
    if (result.crossing) {
      picture.crossing = Eigen::Vector2d(result.cross_y_mm, result.cross_z_mm);
      picture.crossing_sigma = result.cross_sigma.head<2>();
    }
    if (result.arm.valid) picture.arm_target_deg = result.arm.target_deg;
    picture.status = fmt::format("frame {}  {:.2f} s  {}  {}",
                                 frame.index,
                                 frame.time_s,
                                 job.method,
                                 meter.Text(latency_ms));
    switch (pictures.Show(
        DrawBallOverlay(frame.left.empty() ? cv::Mat(rig.image_size(), CV_8UC3, cv::Scalar::all(0))
                                           : frame.left,
                        rig.left(),
                        goal,
                        picture),
        job.runner.stop)) {
      case ViewerAction::kResetTrack:
        pipeline->ResetTrack();
        break;
      case ViewerAction::kRelearnBackground:
        pipeline->RelearnBackground();
        break;
      default:
        break;
    }
  };
  auto process = [&](const StereoFrame& frame, StageClock* clock) {
    if (previous_time >= 0 && frame.time_s <= previous_time) {
      spdlog::warn("frame {}: time {:.4f} s does not follow {:.4f} s; frames out of order",
                   frame.index,
                   frame.time_s,
                   previous_time);
    }
    previous_time = frame.time_s;
    const BallResult result = pipeline->Process(frame);
    clock->Lap("track");
    if (result.arm.valid) {
      outputs.Send(BallCommandLine(result));
      ++commands;
      command_latency_ms.Add(clock->MsSinceArrival());
    }
    if (!result.found && !result.tracking &&
        (result.message.rfind("the images", 0) == 0 || result.message == "an image is missing")) {
      if (bad_frames++ < 5) spdlog::warn("frame {}: {}", frame.index, result.message);
    }
    table.Row(Cells(result));
    clock->Lap("write");
    if (pictures.active()) {
      show(frame, result, clock->MsSinceArrival());
      clock->Lap("view");
    }
    found += result.found;
    if (health && result.found && result.seen[0] && result.seen[1]) {
      health->Add(result.centre_px[0], result.centre_px[1]);
    }
    if (result.track != last_track && result.track >= 0) ++tracks;
    if (result.track >= 0) last_track = result.track;
  };
  RunnerStats stats;
  try {
    stats = StreamRunner(source.get(), runner_options).Run(process);
  } catch (const Error&) {
    table.Close();  // the rows so far stay
    outputs.Close();
    pictures.Close();
    throw;
  }
  table.Close();
  outputs.Close();
  pictures.Close();
  nlohmann::json summary = {{"method", job.method},
                            {"frames", stats.processed},
                            {"found", found},
                            {"tracks", tracks},
                            {"commands", commands},
                            {"bad_frames", bad_frames},
                            {"seconds", stats.seconds},
                            {"fps", stats.seconds > 0 ? stats.processed / stats.seconds : 0.0},
                            {"runner", RunnerJson(stats, job.stats)},
                            {"outputs", OutputsJson(outputs)},
                            {"output", job.out}};
  pictures.AddTo(&summary);
  if (health) {
    summary["epipolar"] = HealthSummary(*health,
                                        "ball: the ball's centres",
                                        " (or the cameras do not expose together, which a moving "
                                        "ball shows the same way: stereotrack calibrate-time)");
  } else {
    summary["epipolar"] = {{"skipped",
                            "the rig's cameras do not expose together (its timing keys): the "
                            "ball's motion between them would count as misfit"}};
  }
  if (job.stats) {
    // From a frame's arrival to its command sent.
    summary["command_latency_ms"] = {{"count", command_latency_ms.count()},
                                     {"p50", command_latency_ms.Quantile(0.5)},
                                     {"p99", command_latency_ms.Quantile(0.99)},
                                     {"max", command_latency_ms.max()}};
  }
  return summary;
}

}  // namespace stereotrack::apps
