#pragma once

// stereotrack markerpen track: the marker pen's pose per frame from one camera or a calibrated
// pair, written as a CSV row by row (so an interrupted run leaves a valid file) and optionally sent
// as JSON lines.

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stereotrack/io/line_outputs.h"
#include "stereotrack/markerpen/markerpen_pipeline.h"

namespace stereotrack::apps {

struct MarkerPenJob {
  /// A folder with camera.yaml, markerpen.yaml and cam/, or a frame source (folder of images,
  /// 'glob', video, v4l2:, gst:) when --camera and --model are given.
  std::string input;
  std::string camera;
  std::string model;
  /// Two calibrated cameras instead of one (track, calibrate-geometry): rig.yaml with the left and right
  /// sources (--input DIR with rig.yaml finds them as DIR/rig.yaml, left/, right/). The pose
  /// is in the left camera's frame.
  std::string rig;
  std::string left;
  std::string right;
  std::string method = "default";
  double fps = 30;
  std::string out;
  LineOutputOptions outputs;
  MarkerPenOptions options;
  /// The overlay (the pen's axes and tip): a window and/or a video (.mp4 or .avi).
  bool view = false;
  std::string overlay;
  /// calibrate-readout: the longest readout searched (s).
  double max_readout_s = 0.04;
  /// Set (by a signal, or the viewer's quit key) to stop after the frame in hand.
  const std::atomic<bool>* stop = nullptr;
};

// frame,time_s,found,x_mm,y_mm,z_mm,qw,qx,qy,qz,tip_x_mm,tip_y_mm,tip_z_mm,markers,rms_px, then
// the tip's standard deviations and whether the frame was searched whole.
const std::vector<std::string>& MarkerPenColumns();

// Throws UsageError for missing flags, Error for bad files (naming them); frames without the
// pen are rows with found = 0. Returns the summary that --json prints.
nlohmann::json RunMarkerPenTrack(const MarkerPenJob& job);

// markerpen calibrate-geometry: the glued marker layout by bundle adjustment over the frames
// (each tracked on its own with the given model), written to job.out. Throws Error where the
// frames show too little of the pen.
nlohmann::json RunMarkerPenGeometry(const MarkerPenJob& job);

// markerpen calibrate-readout: the camera's rolling-shutter readout from footage of the pen
// moving (markerpen/markerpen_readout.h), for track --readout-s; writes nothing. Throws Error
// where the footage does not determine it.
nlohmann::json RunMarkerPenReadout(const MarkerPenJob& job);

}  // namespace stereotrack::apps
