// stereotrack planes: planes from a stereo pair without rectifying it — binary features,
// matching in the epipolar band, triangulation of the matches only, RANSAC — and an AR overlay.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "common/number_checks.h"
#include "common/stop_signal.h"
#include "common/stream_flags.h"
#include "planes/planes_job.h"

namespace stereotrack::apps {

void AddPlanesCommand(CLI::App& app) {
  auto job = std::make_shared<PlanesJob>();
  auto json_output = std::make_shared<bool>(false);
  auto subpixel_off = std::make_shared<bool>(false);
  auto up = std::make_shared<std::vector<double>>();
  CLI::App* command = app.add_subcommand(
      "planes", "Find planes in stereo pairs from matched features, without rectifying them");
  command->add_option("--input", job->input, "Folder with rig.yaml, left/, right/");
  command->add_option(
      "--middlebury", job->middlebury, "Middlebury 2014 folder: calib.txt, im0.png, im1.png");
  command->add_option("--rig", job->rig, "Rig file (default: INPUT/rig.yaml)");
  command->add_option(
      "--left", job->left, "Left frames (image, folder, 'glob', video, v4l2:, gst:)");
  command->add_option("--right", job->right, "Right frames");
  command->add_flag("--rectified",
                    job->rectified,
                    "The pair is rectified: match along rows (without --rig, give --focal-px "
                    "and --baseline-mm)");
  command->add_option("--focal-px", job->focal_px, "Focal length (px) of a --rectified pair")
      ->check(kPositive);
  command->add_option("--baseline-mm", job->baseline_mm, "Baseline (mm) of a --rectified pair")
      ->check(kPositive);
  command->add_option("--fps", job->fps, "Frame rate of image sequences (they carry no times)")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--method", job->method, "default or baseline (the reference algorithm)")
      ->check(CLI::IsMember({"default", "baseline"}))
      ->capture_default_str();
  command
      ->add_option("--triangulation", job->triangulation, "optimal, midpoint, dlt or iterative-dlt")
      ->check(CLI::IsMember({"optimal", "midpoint", "dlt", "iterative-dlt"}))
      ->capture_default_str();
  command->add_option("--features", job->options.features.max_features, "Corners per image")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--band-px", job->options.band_px, "Half-width of the epipolar band (px)")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--min-depth-mm", job->options.min_depth_mm, "Nearest depth searched")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--max-depth-mm", job->options.max_depth_mm, "Farthest depth searched")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--max-planes", job->options.planes.max_planes, "Planes per frame at most")
      ->check(kPositive)
      ->capture_default_str();
  command->add_flag("--no-subpixel", *subpixel_off, "Keep matches on whole pixels");
  command
      ->add_option("--epipolar-search",
                   job->options.epipolar_search,
                   "Search unmatched corners along their epipolar lines by correlation "
                   "(true/false)")
      ->capture_default_str();
  command
      ->add_option("--seed",
                   job->options.planes.seed,
                   "Seed of the plane search's random samples (the same seed, the same planes)")
      ->capture_default_str();
  command
      ->add_option("--correct-rows",
                   job->options.correct_rows,
                   "A rectified pair (--rectified, --middlebury): estimate the vertical "
                   "disparity left in it from the matches and correct it (true/false)")
      ->capture_default_str();
  command->add_flag("--self-calibrate",
                    job->options.self_calibrate,
                    "Refine the rig (the right camera's rotation, the baseline's direction) as "
                    "the pairs come, from their own corners");
  command->add_option(
      "--save-rig", job->save_rig, "With --self-calibrate: the rig as refined, written at the end");
  command
      ->add_option("--photometric-links",
                   job->options.photometric_links,
                   "Link a plane's points only where the images agree between them under it "
                   "(true/false; false: by image distance alone)")
      ->capture_default_str();
  command->add_option("--up", *up, "Up in the rig frame, X,Y,Z (default 0,-1,0: a level rig)")
      ->expected(3)
      ->delimiter(',');
  command->add_option("--out", job->out, "Planes CSV, one row per plane and frame (required)");
  command->add_option("--matches",
                      job->matches,
                      "Matches CSV: frame,xl,yl,xr,yr,hamming (-1: found by correlation)");
  command->add_option("--points", job->points, "Triangulated points CSV with their plane");
  command->add_option(
      "--ply", job->ply, "Points as PLY (one file per frame, numbered, when there are several)");
  command->add_option("--overlay", job->overlay, "Left camera with the overlay, as a video");
  command->add_flag("--view", job->view, "Show the overlay in a window (keys: space n r q)");
  command->add_option(
      "--overlay-image", job->overlay_image, "AR: an image drawn on the main plane");
  command->add_option(
      "--overlay-video", job->overlay_video, "AR: a video played on the main plane");
  AddOutputFlags(command, &job->outputs, "each frame's planes");
  AddRunnerFlags(command, &job->runner, &job->replay);
  command->add_flag(
      "--stats", job->stats, "Report frame counts, latency and per-stage time percentiles");
  command->add_flag("--json", *json_output, "Print the summary as JSON on stdout");
  command->callback([job, json_output, subpixel_off, up] {
    job->runner.stop = StopOnSignals();
    job->options.subpixel = !*subpixel_off;
    if (!up->empty()) job->options.labels.up = Eigen::Vector3d((*up)[0], (*up)[1], (*up)[2]);
    const nlohmann::json summary = RunPlanes(*job);
    if (*json_output) {
      std::cout << summary.dump(2) << std::endl;
      return;
    }
    std::cout << fmt::format("{}: {} frames, planes in {}, {:.0f} matches per frame; wrote {}\n",
                             job->method,
                             summary["frames"].get<int>(),
                             summary["frames_with_planes"].get<int>(),
                             summary["matches_per_frame"].get<double>(),
                             job->out);
    std::cout << RunWarnings(summary, job->replay.preloaded());
    if (job->stats) std::cout << RunnerText(summary["runner"]);
  });
}

}  // namespace stereotrack::apps
