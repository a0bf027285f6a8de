#pragma once

// One sample of online handwriting as a pen tablet records it: the truth that drives the
// simulated pen scene (pen/svc_file.h reads it, pen/pen_scene.h renders it).

namespace stereotrack {

struct HandwritingSample {
  /// Seconds from the first sample.
  double time_s = 0;
  /// Tip on the tablet (mm, the tablet's axes).
  double x_mm = 0;
  double y_mm = 0;
  /// Pen touching the surface.
  bool pen_down = false;
  /// Direction of the pen in the tablet plane (degrees, the device's convention: 0 towards
  /// the tablet's top, clockwise).
  double azimuth_deg = 0;
  /// Angle between the pen and the tablet surface (degrees; 90 = upright).
  double altitude_deg = 90;
  /// Pressure as recorded (device units or normalised).
  double pressure = 0;
};

}  // namespace stereotrack
