#pragma once

// The simulated stereo rig the scenes use unless told otherwise: like the pen reference, two
// 1280x720 cameras 100 mm apart, about 70 degrees of horizontal view, mild distortion, the
// right camera turned 1.5 degrees inwards. The cameras differ a little, as real ones do.

#include "stereotrack/core/stereo_rig.h"

namespace stereotrack::sim {

StereoRig DefaultStereoRig();

// The goalkeeper's rig of the ball scene, like a ZED: 1280x720 at 60 fps, 120 mm baseline,
// 90 degrees of horizontal view, factory-rectified-like (parallel cameras, small distortion).
StereoRig ZedLikeRig();

// The marker pen's camera: 1920x1200 with an 8 mm lens on an 11.3 x 7.1 mm sensor.
Camera MarkerPenCamera();

}  // namespace stereotrack::sim
