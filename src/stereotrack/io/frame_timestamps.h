#pragma once

// Frame numbers and times of image files. A frame's number is the number in its file name
// (000012.png is frame 12, left07.jpg frame 7), so a missing file leaves a gap instead of
// renumbering the frames after it; names without one number each are numbered by position. A folder
// of images may hold `timestamps.csv` (`frame,time_s`: what the camera's driver reported for each
// frame number); without it a frame's time is its number over the frame rate.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace stereotrack {

struct FrameTimestamps {
  /// The file read, for messages.
  std::string path;
  /// time_s by frame number, for frames whose times rise with their numbers.
  std::map<long long, double> time_s;
  /// Frames left out because their time goes backwards or repeats: why, by frame number.
  std::map<long long, std::string> dropped;

  // The frame's time; nullopt (with why in *why) for a frame that has none here.
  std::optional<double> TimeOf(long long frame, std::string* why) const;
};

// Reads a `frame,time_s` table. Throws Error (naming the file and line) for a missing column,
// a cell that is not a number, a frame number that is not a whole number from 0 to 10^15, or a
// frame given twice. A row whose time is not later than the last kept row's (by frame number) is
// dropped and listed in `dropped`.
FrameTimestamps ReadFrameTimestamps(const std::string& path);

// The times of a camera's steady frame clock that the driver's stamps jitter around: for each
// run of frames without a stall (a step of more than 1.5 frame periods, the median step), the
// least-squares line through frame number and time. A run whose stamps scatter by more than a
// quarter of a period about its line, or that has fewer than 8 frames, keeps its stamps.
std::map<long long, double> SteadyTimes(const std::map<long long, double>& stamps);

// The timestamps.csv in the folder of `files` (that of the first), if there is one.
std::optional<FrameTimestamps> TimestampsBeside(const std::vector<std::string>& files);

// Each file's frame number: the number in its name where every name carries a different one,
// else its position in the list.
std::vector<long long> FrameNumbers(const std::vector<std::string>& files);

}  // namespace stereotrack
