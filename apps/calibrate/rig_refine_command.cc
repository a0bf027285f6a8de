// stereotrack rig refine: the right camera's rotation and the baseline's direction (and, with
// --focal, the right focal length) re-estimated from natural features in stereo footage
// (calib/rig_refinement.h), written into a copy of the rig file.

#include "calibrate/rig_refine_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "common/number_checks.h"
#include "stereotrack/calib/rig_matches.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/pen/pen_file.h"
#include "stereotrack/pen/pen_pipeline.h"
#include "stereotrack/pen/pen_rig_matches.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {
namespace {

namespace fs = std::filesystem;

struct RigRefineArgs {
  std::string input;
  std::string rig;
  std::string left;
  std::string right;
  std::string out;
  std::string pen;
  int frames = 20;
  bool json = false;
  RigMatchOptions matching;
  RigRefinementOptions options;
};

// The matches of up to `frames` pairs spread evenly over the footage (the first ones of a
// stream of unknown length).
std::vector<RigMatch> Matches(const RigRefineArgs& args,
                              StereoSource* source,
                              const StereoRig& rig,
                              int* read) {
  const std::optional<int> total = source->NumFrames();
  const int every = total ? std::max(1, *total / args.frames) : 1;
  std::vector<RigMatch> matches;
  StereoFrame frame;
  *read = 0;
  for (int k = 0; *read < args.frames; ++k) {
    if (k % every != 0) {
      if (!source->Skip()) break;
      continue;
    }
    if (!source->Read(&frame)) break;
    const std::vector<RigMatch> more =
        MatchForRig(frame.left, frame.right, rig, *read, args.matching);
    matches.insert(matches.end(), more.begin(), more.end());
    ++*read;
  }
  return matches;
}

// Appends the pen's band edges in every frame of the footage and the distances between them
// (pen/pen_rig_matches.h), their views after those already there; returns in how many frames
// both images measured the pen.
int AddPenMatches(const RigRefineArgs& args,
                  const StereoRig& rig,
                  std::vector<RigMatch>* matches,
                  std::vector<RigDistance>* distances) {
  const PenDescription pen = ReadPenFile(args.pen);
  const std::unique_ptr<PenPipeline> tracker = CreatePenPipeline("default", rig, pen);
  std::unique_ptr<StereoSource> source = OpenStereoSource(args.left, args.right);
  int first_view = 0;
  for (const RigMatch& m : *matches) first_view = std::max(first_view, m.view + 1);
  const size_t before = matches->size();
  StereoFrame frame;
  int frames = 0;
  while (source->Read(&frame)) {
    const PenResult result = tracker->Process(frame);
    AppendPenRigMatches(result, pen, matches, distances);
    frames += result.measured_in_both;
  }
  for (size_t i = before; i < matches->size(); ++i) (*matches)[i].view += first_view;
  return frames;
}

// Two refinements in turn (`second` from `first`'s rig) as one from the input rig: the
// parameters' changes added (turns of hundredths of a degree compose as sums), the second's
// standard deviations, fit and counts, the first's figures before.
RigRefinement Compose(const RigRefinement& first, const RigRefinement& second) {
  RigRefinement both = second;
  both.rotation_deg += first.rotation_deg;
  both.direction_deg += first.direction_deg;
  both.focal_scale *= first.focal_scale;
  both.epipolar_rms_before_px = first.epipolar_rms_before_px;
  both.distance_rms_before_mm = first.distance_rms_before_mm;
  return both;
}

nlohmann::json Json(const RigRefinement& r, int frames, int pen_frames) {
  auto vector = [](const auto& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  return {{"frames", frames},
          {"pen_frames", pen_frames},
          {"distances", r.distances},
          {"distance_rms_before_mm", r.distance_rms_before_mm},
          {"distance_rms_after_mm", r.distance_rms_after_mm},
          {"held", r.held},
          {"views", r.views},
          {"matches", r.matches},
          {"inliers", r.inliers},
          {"rotation_deg", vector(r.rotation_deg)},
          {"rotation_stddev_deg", vector(r.rotation_stddev_deg)},
          {"direction_deg", vector(r.direction_deg)},
          {"direction_stddev_deg", vector(r.direction_stddev_deg)},
          {"focal_scale", r.focal_scale},
          {"focal_scale_stddev", r.focal_scale_stddev},
          {"epipolar_rms_before_px", r.epipolar_rms_before_px},
          {"epipolar_rms_after_px", r.epipolar_rms_after_px}};
}

std::string Text(const RigRefinement& r, int frames, int pen_frames, const RigRefineArgs& args) {
  std::string text = fmt::format(
      "rig refine: {} frames ({} distinct views), {} matches, {} kept\n"
      "  right camera turned {:+.4f} +- {:.4f} deg about its x axis, {:+.4f} +- {:.4f} about y, "
      "{:+.4f} +- {:.4f} about z\n",
      frames,
      r.views,
      r.matches,
      r.inliers,
      r.rotation_deg.x(),
      r.rotation_stddev_deg.x(),
      r.rotation_deg.y(),
      r.rotation_stddev_deg.y(),
      r.rotation_deg.z(),
      r.rotation_stddev_deg.z());
  text += args.options.direction
              ? fmt::format(
                    "  baseline turned {:+.4f} +- {:.4f} deg down, {:+.4f} +- {:.4f} "
                    "forward; its length kept ({:.3f} mm)\n",
                    r.direction_deg.x(),
                    r.direction_stddev_deg.x(),
                    r.direction_deg.y(),
                    r.direction_stddev_deg.y(),
                    r.rig.BaselineMm())
              : fmt::format("  baseline kept (--rotation-only; {:.3f} mm)\n", r.rig.BaselineMm());
  if (!args.pen.empty()) {
    text += fmt::format(
        "  the pen measured in both images in {} frames: {} band-edge spacings, their misfit RMS "
        "{:.3f} mm -> {:.3f} mm\n",
        pen_frames,
        r.distances,
        r.distance_rms_before_mm,
        r.distance_rms_after_mm);
  }
  for (const std::string& held : r.held) {
    text += fmt::format("  {} held at the input rig's: the footage does not determine it\n", held);
  }
  if (args.options.focal) {
    text += fmt::format(
        "  right focal length x {:.5f} +- {:.5f}\n", r.focal_scale, r.focal_scale_stddev);
  }
  text += fmt::format("  epipolar RMS {:.3f} px -> {:.3f} px\nwrote {}\n",
                      r.epipolar_rms_before_px,
                      r.epipolar_rms_after_px,
                      args.out);
  return text;
}

void RunRigRefine(RigRefineArgs args) {
  if (!args.input.empty()) {
    THROW_CHECK(fs::is_directory(args.input), "--input {}: not a folder", args.input);
    const fs::path input(args.input);
    if (args.rig.empty()) args.rig = (input / "rig.yaml").string();
    if (args.left.empty()) args.left = (input / "left").string();
    if (args.right.empty()) args.right = (input / "right").string();
  }
  if (args.rig.empty() || args.left.empty() || args.right.empty()) {
    throw UsageError("rig refine: give --input DIR, or --rig, --left and --right");
  }
  if (args.out.empty()) throw UsageError("rig refine: give --out FILE for the refined rig");
  if (fs::exists(args.out) && fs::equivalent(args.out, args.rig)) {
    throw UsageError(
        fmt::format("rig refine: --out {} is the input rig; give another file (the input is never "
                    "overwritten)",
                    args.out));
  }
  const StereoRig rig = ReadRig(args.rig);
  std::unique_ptr<StereoSource> source = OpenStereoSource(args.left, args.right);
  int frames = 0;
  const std::vector<RigMatch> corners = Matches(args, source.get(), rig, &frames);
  std::vector<RigMatch> matches = corners;
  std::vector<RigDistance> distances;
  int pen_frames = args.pen.empty() ? 0 : AddPenMatches(args, rig, &matches, &distances);
  RigRefinement refined = RefineRig(rig, matches, args.options, distances);
  if (!args.pen.empty() && refined.refused.empty()) {
    // The band edges are placed on the axis through the rig in use, so those of a knocked rig
    // lean its way (the first pass leaves about a tenth of a turn): tracked again with the
    // refined rig, and refined once more from there.
    matches = corners;
    distances.clear();
    pen_frames = AddPenMatches(args, refined.rig, &matches, &distances);
    const RigRefinement again = RefineRig(refined.rig, matches, args.options, distances);
    if (again.refused.empty()) refined = Compose(refined, again);
  }
  if (!refined.refused.empty()) {
    throw Error(fmt::format("rig refine: {} ({} frames of {}, {} matches): {}; {} not written",
                            args.rig,
                            frames,
                            source->Describe(),
                            refined.matches,
                            refined.refused,
                            args.out));
  }
  WriteRig(args.out, refined.rig);
  if (args.json) {
    nlohmann::json summary = Json(refined, frames, pen_frames);
    summary["written"] = args.out;
    std::cout << summary.dump(2) << std::endl;
    return;
  }
  std::cout << Text(refined, frames, pen_frames, args);
}

}  // namespace

void AddRigRefineCommand(CLI::App* rig) {
  auto args = std::make_shared<RigRefineArgs>();
  CLI::App* command = rig->add_subcommand(
      "refine",
      "Re-estimate the right camera's rotation and the baseline's direction (its length kept) "
      "from natural features in stereo footage, into a copy of the rig file");
  command->add_option("--input", args->input, "Folder with rig.yaml, left/, right/");
  command->add_option("--rig", args->rig, "Rig file to refine (default: INPUT/rig.yaml)");
  command->add_option("--left", args->left, "Left images or video (default: INPUT/left)");
  command->add_option("--right", args->right, "Right images or video (default: INPUT/right)");
  command->add_option("--out", args->out, "Refined rig file to write (required; never the input)");
  command->add_option("--frames", args->frames, "Pairs used, spread over the footage")
      ->check(kPositive)
      ->capture_default_str();
  command->add_flag("--focal", args->options.focal, "Also the right camera's focal length");
  command->add_option("--pen",
                      args->pen,
                      "Also the band edges of this pen (pen.yaml), tracked through every frame: "
                      "points off a desk whose own features lie on one plane, at known "
                      "distances apart");
  command->add_flag("--hold-undetermined",
                    args->options.only_determined,
                    "Hold what the footage does not determine at the input rig's and refine the "
                    "rest, rather than refuse");
  command->add_flag(
      "--rotation-only",
      [args](std::int64_t) { args->options.direction = false; },
      "Refine the right camera's rotation alone (keep the baseline's direction)");
  command
      ->add_option("--band-px",
                   args->matching.band_px,
                   "Half-width of the band about the rig's epipolar lines searched (px)")
      ->check(kPositive)
      ->capture_default_str();
  command->add_flag("--json", args->json, "Print the result as JSON");
  command->callback([args] { RunRigRefine(*args); });
}

}  // namespace stereotrack::apps
