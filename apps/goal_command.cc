// stereotrack goal: writes goal.yaml from a board laid flat on the ground at the goal line, seen
// by the rig's left camera.
//
// The board's frame (OpenCV's: x along the first corner row, y along the columns, z into the
// board) lies on the ground with x along the goal line to the goal's left (goal +y), y into the
// field (goal +x), so z points down; --origin-mm says where the board's origin (its first inner
// corner) is in the goal frame (default: on the middle of the goal line).

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>

#include "board_validator.h"
#include "commands.h"
#include "stereotrack/calib/board_detector.h"
#include "stereotrack/io/goal_file.h"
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
  const BoardDetector detector(ParseBoardSpec(args.board));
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
  const BoardObservation seen = detector.Detect(image);
  THROW_CHECK(seen.found,
              "--image {}: the board {} is not found; it must be wholly in view",
              args.image,
              args.board);
  std::vector<cv::Point3f> object;
  for (int id : seen.ids) object.push_back(detector.CornerPositions()[id]);
  cv::Mat rvec, tvec;
  const cv::Matx33d k = rig.left().CameraMatrix();
  const cv::Mat d = rig.left().DistortionCoeffs();
  THROW_CHECK(cv::solvePnP(object, seen.pixels, k, d, rvec, tvec),
              "--image {}: the board's pose could not be solved",
              args.image);
  std::vector<cv::Point2f> reprojected;
  cv::projectPoints(object, rvec, tvec, k, d, reprojected);
  double sum = 0;
  for (size_t i = 0; i < object.size(); ++i) {
    const cv::Point2f e = reprojected[i] - seen.pixels[i];
    sum += e.dot(e);
  }
  const double rms_px = std::sqrt(sum / object.size());
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d rotation;
  cv::cv2eigen(r, rotation);
  const Rigid3d rig_from_board(
      rotation, Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)));
  Eigen::Matrix3d goal_from_board_rotation;
  goal_from_board_rotation << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Rigid3d goal_from_board(goal_from_board_rotation, ParseVector3(args.origin, "--origin-mm"));
  GoalDescription goal = args.from.empty() ? GoalDescription() : ReadGoalFile(args.from);
  goal.goal_from_rig = goal_from_board * rig_from_board.Inverse();
  goal.Check(args.out);
  WriteGoalFile(args.out, goal);
  const Eigen::Vector3d rig_in_goal = goal.goal_from_rig.translation;
  if (args.json) {
    std::cout << nlohmann::json{{"corners", object.size()},
                                {"reprojection_rms_px", rms_px},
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
      object.size(),
      rms_px,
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
