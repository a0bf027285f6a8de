#pragma once

// When a stereo rig's cameras expose (DESIGN.md "Files users exchange", timing keys): camera c
// exposes row v of a frame at
//     stamp_c + offset_c + v * readout_c / image_height,
// where stamp_c is that camera's own timestamp of the frame (the pair's time where a source has
// one time per pair), offset_left = 0 and offset_right = time_offset_s + clock_drift_ppm * 1e-6
// * stamp_right (a right clock that runs fast while its driver reports nominal times: the
// offset grows with the stamps, from time_offset_s at stamp 0). A readout of 0 is a
// global shutter; an offset of 0 with equal stamps is a synchronised pair. Absent from a rig
// file, every value is 0, so older files keep their meaning. The model is Kalibr's line delay
// (a row's time = frame time + delay x row) with the delay given per frame.

#include <string>

namespace stereotrack {

enum class RigSide { kLeft, kRight };

struct RigTiming {
  /// The right camera's exposure minus the left's, for frames paired together (s).
  double time_offset_s = 0;
  /// The left camera's rolling-shutter readout, top row to bottom row (s); 0: global shutter.
  double readout_left_s = 0;
  /// The right camera's readout (s).
  double readout_right_s = 0;
  /// How fast the offset grows: the right clock's rate minus the left's (parts per million of
  /// stamp time; 100 ppm: 0.1 ms more offset every second).
  double clock_drift_ppm = 0;

  // True when both cameras expose every row at the pair's one instant.
  bool Synchronised() const {
    return time_offset_s == 0 && clock_drift_ppm == 0 && readout_left_s == 0 &&
           readout_right_s == 0;
  }
  // True when `side` exposes every row of a frame at its stamp.
  bool ExposesAtStamp(RigSide side) const {
    return Readout(side) == 0 &&
           (side == RigSide::kLeft || (time_offset_s == 0 && clock_drift_ppm == 0));
  }
  double Readout(RigSide side) const {
    return side == RigSide::kLeft ? readout_left_s : readout_right_s;
  }
  // The exposure of `side`'s first row minus its stamp, for a frame stamped at `stamp_s`.
  double Offset(RigSide side, double stamp_s) const {
    return side == RigSide::kLeft ? 0.0 : time_offset_s + clock_drift_ppm * 1e-6 * stamp_s;
  }
  // When `side` exposed image row `row` (pixel rows from 0 at the top; fractional rows are
  // fine) of a frame it stamped at `stamp_s`, for images `image_height` rows high.
  double RowTime(RigSide side, double stamp_s, double row, int image_height) const {
    return stamp_s + Offset(side, stamp_s) + row * Readout(side) / image_height;
  }

  // Throws Error, naming `source` (a file or flag), unless every value is finite, each readout
  // is in [0, 1) s, the offset's magnitude is under 1 s and the drift's at most 10,000 ppm.
  void Check(const std::string& source) const;
};

}  // namespace stereotrack
