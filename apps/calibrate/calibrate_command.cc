// stereotrack calibrate: mono or stereo calibration from images of a board.

#include <iostream>
#include <memory>

#include "calibrate/board_validator.h"
#include "calibrate/calibration_job.h"
#include "commands.h"
#include "common/number_checks.h"

namespace stereotrack::apps {

void AddCalibrateCommand(CLI::App& app) {
  auto job = std::make_shared<CalibrationJob>();
  auto json_output = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "calibrate", "Calibrate one camera (--images) or a stereo rig (--left/--right or --list)");
  command->add_option("--images", job->images, "Mono: images (folder, 'glob', list file)");
  command->add_option("--left", job->left, "Stereo: left images (pairs by number in the name)");
  command->add_option("--right", job->right, "Stereo: right images");
  command->add_option("--list",
                      job->list,
                      "Stereo: OpenCV image list (stereo_calib.xml), left/right alternating; "
                      "paths relative to the list");
  command
      ->add_option(
          "--board", job->board, "Board: chessboard:9x6:25 or charuco:5x7:40:20:DICT_6X6_250")
      ->check(BoardValidator())
      ->capture_default_str();
  command
      ->add_option("--subpix-window",
                   job->subpix_window,
                   "cornerSubPix half window N (window 2N+1 px), as OpenCV's samples")
      ->capture_default_str();
  command->add_option("--out", job->out, "Rig (stereo) or camera (mono) file to write");
  command->add_option("--poses",
                      job->poses,
                      "Board pose per view in the (left) camera, as CSV for `stereotrack eval`");
  command->add_option(
      "--coverage", job->coverage, "Corner coverage PNG (default: <out stem>_coverage.png)");
  command
      ->add_option("--max-view-error",
                   job->calibration.mono.max_view_error_px,
                   "Reject views above this RMS (px), worst first; 0 keeps all")
      ->check(kNonNegative)
      ->capture_default_str();
  command->add_option("--min-views", job->calibration.mono.min_views, "Fewest views accepted")
      ->check(kPositive)
      ->capture_default_str();
  command->add_flag(
      "--rational", job->calibration.mono.rational_model, "Rational distortion model (k4 k5 k6)");
  command->add_flag("--fix-k3", job->calibration.mono.fix_k3, "Keep k3 = 0");
  command->add_flag("--fix-aspect-ratio", job->calibration.mono.fix_aspect_ratio, "Keep fx = fy");
  command->add_flag("--zero-tangent", job->calibration.mono.zero_tangent_dist, "Keep p1 = p2 = 0");
  command->add_flag("--refine-intrinsics",
                    job->calibration.refine_intrinsics,
                    "Stereo: refine the intrinsics jointly with the pose");
  command->add_flag("--time",
                    job->time,
                    "Stereo from a video of a moving board: the right camera's time offset "
                    "too (cameras that do not expose together), into the rig file");
  command->add_flag(
      "--rolling", job->rolling, "With --time: each camera's rolling-shutter readout too");
  command->add_option("--max-views",
                      job->max_views,
                      "Views per camera (and pairs) that calibrate, spread evenly over those "
                      "found (0: all; default 60), with --time the stillest of each stretch of "
                      "the video (default 30); OpenCV's solver takes time with their count cubed");
  command
      ->add_option("--fps", job->fps, "With --time: frame rate of folders without timestamps.csv")
      ->check(kPositive)
      ->capture_default_str();
  command->add_flag("--json", *json_output, "Print the summary as JSON on stdout");
  command->callback([job, json_output] {
    job->calibration.max_view_error_px = job->calibration.mono.max_view_error_px;
    const nlohmann::json summary = RunCalibration(*job);
    if (*json_output) {
      std::cout << summary.dump(2) << std::endl;
    } else {
      std::cout << DescribeCalibration(summary);
    }
  });
}

}  // namespace stereotrack::apps
