#pragma once

// Frame sources behind one interface, made by one factory from a source string:
//   DIR                  every image in a folder, sorted naturally (img2 before img10); a
//                        timestamps.csv beside the images gives their times (frame_timestamps.h)
//   'DIR/left*.png'      a glob (quote it so the shell passes it through)
//   FILE.png             a single image
//   FILE.mp4|.avi|...    a video file
//   LIST.xml|.yml        OpenCV's image list (<imagelist>), paths relative to the list file
//   v4l2:/dev/video0     a V4L2 camera; options ?width=1280&height=720&fps=30
//   gst:PIPELINE         a GStreamer pipeline ending in appsink (appended if missing)
// Stereo sources (stereo_source.h) add side-by-side splitting (sbs:SRC) and pairing.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stereotrack/core/frame.h"

namespace stereotrack {

struct FrameSourceOptions {
  /// Frame rate that timestamps image sequences without a timestamps.csv: time_s = index / fps
  /// (index: the frame's own number, from the file name).
  double fps = 30.0;
  /// Decode images as single-channel grey instead of BGR.
  bool grayscale = false;
  /// Stereo image sets: deliver a frame that has no partner on the other side, with that side's
  /// image empty (a pipeline reports it as not found), instead of leaving it out.
  bool deliver_unpaired = false;
  /// Image folders with a timestamps.csv: give each frame the time of the camera's steady frame
  /// clock that the driver's stamps jitter around (SteadyTimes in frame_timestamps.h), not the
  /// stamp itself.
  bool steady_times = false;

  // Throws Error unless fps > 0.
  void Check() const;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Reads the next frame into *frame; false at the end of the stream. Throws Error for input
  // that cannot be decoded (naming the file).
  virtual bool Read(Frame* frame) = 0;
  // What the source is, for messages.
  virtual std::string Describe() const = 0;
  // The number of frames if known ahead (files, videos), nullopt for live sources.
  virtual std::optional<int> NumFrames() const = 0;
  // True when its frames' times are on the process's live clock (io/live_clock.h), so that
  // they compare with another such source's: live cameras.
  virtual bool OnLiveClock() const { return false; }
};

// Opens a source from its string (see the top of this file). Throws Error naming the spec if
// it names nothing that exists or cannot be opened.
std::unique_ptr<FrameSource> OpenFrameSource(const std::string& spec,
                                             const FrameSourceOptions& options = {});

// The image files a spec names (folder, glob, single image or image list), in order; nullopt
// if the spec is a video or a camera. Throws Error if it names files that do not exist.
std::optional<std::vector<std::string>> ListImageFiles(const std::string& spec);

// True for file names with an image extension OpenCV decodes (png, jpg, bmp, tif, ...).
bool HasImageExtension(const std::string& path);

}  // namespace stereotrack
