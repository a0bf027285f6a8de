// stereotrack goal: writes goal.yaml from a board laid flat on the ground at the goal line, seen
// by the rig's left camera (ball/goal_from_board.h says how the board lies); --origin-mm says
// where the board's origin (its first inner corner) is in the goal frame (default: on the middle
// of the goal line).

#include <spdlog/spdlog.h>

#include <Eigen/Core>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "calibrate/board_validator.h"
#include "commands.h"
#include "stereotrack/ball/goal_file.h"
#include "stereotrack/ball/goal_from_board.h"
#include "stereotrack/calib/board_detector.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/parse.h"

namespace stereotrack::apps {
namespace {

struct GoalArgs {
  std::string rig;
  std::string board;
  std::string image;
  std::string out;
  /// Keys other than goal_from_rig come from this file (default: GoalDescription's defaults).
  std::string from;
  std::string origin = "0,0,0";
  bool json = false;
};

Eigen::Vector3d ParseVector3(const std::string& text, const std::string& flag) {
  const std::vector<std::string> parts = Split(text, ',');
  if (parts.size() != 3) throw UsageError(fmt::format("{} {}: expected X,Y,Z in mm", flag, text));
  return Eigen::Vector3d(
      ParseDouble(parts[0], flag), ParseDouble(parts[1], flag), ParseDouble(parts[2], flag));
}

void RunGoal(const GoalArgs& args) {
  const StereoRig rig = ReadRig(args.rig);
  const BoardSpec board = ParseBoardSpec(args.board);
  const cv::Mat image = cv::imread(args.image, cv::IMREAD_COLOR);
  THROW_CHECK(!image.empty(), "--image {}: cannot be read as an image", args.image);
  THROW_CHECK(image.size() == rig.image_size(),
              "--image {}: {}x{}, but {} is for {}x{} images",
              args.image,
              image.cols,
              image.rows,
              args.rig,
              rig.image_size().width,
              rig.image_size().height);
  // A board on the ground is seen at a grazing angle: its corners' subpixel search is kept
  // within their own squares (SubpixWindowFor), which a first detection with a small window
  // measures (the default's, 11, pulls corners 7 px apart a square off).
  BoardDetectorOptions options;
  options.subpix_window = 2;
  const BoardObservation first = BoardDetector(board, options).Detect(image);
  options = BoardDetectorOptions();
  if (first.found) options.subpix_window = SubpixWindowFor(first, board);
  const BoardDetector detector(board, options);
  const GoalFromBoardResult found =
      GoalFromBoard(rig.left(), detector, image, ParseVector3(args.origin, "--origin-mm"));
  THROW_CHECK(found.board_found,
              "--image {}: the board {} is not found; it must be wholly in view",
              args.image,
              args.board);
  THROW_CHECK(found.pose_solved, "--image {}: the board's pose could not be solved", args.image);
  GoalDescription goal = args.from.empty() ? GoalDescription() : ReadGoalFile(args.from);
  goal.goal_from_rig = found.goal_from_rig;
  // A goal the rig cannot watch comes from the board's pose, not from the file to write.
  try {
    goal.Check(fmt::format("the board's pose in --image {}", args.image));
  } catch (const Error& e) {
    throw Error(fmt::format(
        "{}; the board must lie flat on the ground in front of the goal, its first corner row "
        "along the goal line towards the goal's left, and --origin-mm must say where its first "
        "inner corner lies in the goal frame",
        e.what()));
  }
  WriteGoalFile(args.out, goal);
  const Eigen::Vector3d rig_in_goal = goal.goal_from_rig.translation;
  if (args.json) {
    std::cout << nlohmann::json{{"corners", found.corners},
                                {"subpix_window", options.subpix_window},
                                {"reprojection_rms_px", found.reprojection_rms_px},
                                {"rig_in_goal_mm",
                                 {rig_in_goal.x(), rig_in_goal.y(), rig_in_goal.z()}},
                                {"output", args.out}}
                     .dump(2)
              << std::endl;
    return;
  }
  std::cout << fmt::format(
      "board found ({} corners, reprojection RMS {:.3f} px); the left camera is at ({:.0f}, "
      "{:.0f}, {:.0f}) mm in the goal frame; wrote {}\n",
      found.corners,
      found.reprojection_rms_px,
      rig_in_goal.x(),
      rig_in_goal.y(),
      rig_in_goal.z(),
      args.out);
}

}  // namespace

void AddGoalCommand(CLI::App& app) {
  auto args = std::make_shared<GoalArgs>();
  CLI::App* command = app.add_subcommand(
      "goal", "Write goal.yaml from a board lying on the ground at the goal line");
  command->add_option("--rig", args->rig, "Rig file")->required();
  command->add_option("--board", args->board, "The board (as for calibrate)")
      ->required()
      ->check(BoardValidator());
  command->add_option("--image", args->image, "Left camera image showing the board")->required();
  command
      ->add_option("--origin-mm",
                   args->origin,
                   "Where the board's first inner corner is in the goal frame, X,Y,Z mm")
      ->capture_default_str();
  command->add_option("--from", args->from, "Take the goal, ball and arm keys from this goal.yaml");
  command->add_option("--out", args->out, "goal.yaml to write")->required();
  command->add_flag("--json", args->json, "Print the summary as JSON on stdout");
  command->callback([args] { RunGoal(*args); });
}

}  // namespace stereotrack::apps
