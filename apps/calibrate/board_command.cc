// stereotrack board: a printable chessboard or ChArUco board, PNG and SVG at exact size.

#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>

#include "calibrate/board_validator.h"
#include "commands.h"
#include "common/number_checks.h"
#include "stereotrack/calib/board_render.h"
#include "stereotrack/io/atomic_file.h"

namespace stereotrack::apps {

namespace {

struct BoardArgs {
  std::string board;
  std::string out = "board";
  BoardRenderOptions render;
};

void RunBoard(const BoardArgs& args) {
  const BoardSpec spec = ParseBoardSpec(args.board);
  const std::string png = args.out + ".png";
  const std::string svg = args.out + ".svg";
  const cv::Mat image = RenderBoardImage(spec, args.render);
  WriteImageFile(png, image);
  WriteTextFile(svg, RenderBoardSvg(spec, args.render));
  const cv::Size2d size = spec.SizeMm();
  std::cout << fmt::format(
      "{}: pattern {:g} x {:g} mm, margin {:g} mm\nwrote {} ({}x{} px; print at {:g} DPI)\nwrote "
      "{} (sized in mm; print at 100 %)\n",
      spec.ToString(),
      size.width,
      size.height,
      args.render.margin_mm,
      png,
      image.cols,
      image.rows,
      args.render.dpi,
      svg);
}

}  // namespace

void AddBoardCommand(CLI::App& app) {
  auto args = std::make_shared<BoardArgs>();
  CLI::App* command =
      app.add_subcommand("board", "Write a printable calibration board (PNG and SVG, true size)");
  command
      ->add_option("board",
                   args->board,
                   "chessboard:COLSxROWS:SQUARE_MM (inner corners) or "
                   "charuco:SXxSY:SQUARE_MM:MARKER_MM:DICT")
      ->required()
      ->check(BoardValidator());
  command->add_option("--out", args->out, "Output path without extension (.png and .svg added)")
      ->capture_default_str();
  command->add_option("--dpi", args->render.dpi, "PNG resolution")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--margin-mm", args->render.margin_mm, "White margin (mm)")
      ->check(kNonNegative)
      ->capture_default_str();
  command->callback([args] { RunBoard(*args); });
}

}  // namespace stereotrack::apps
