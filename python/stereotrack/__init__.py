"""stereotrack: real-time 3D tracking with calibrated cameras.

The C++ library behind the `stereotrack` command line, from Python: rigs and cameras
(read_rig, StereoRig.triangulate, rectify), frame sources (open_stereo), calibration
(BoardDetector, calibrate_rig, calibrate), the four pipelines (PenTracker with WritingSurface,
BallTracker, MarkerPenTracker, PlanesPipeline), the simulator (simulate) and eval's metrics
(evaluate). Images are NumPy arrays as cv2.imread gives them (BGR uint8); lengths in mm,
angles in degrees, times in seconds. Errors raise stereotrack.Error (a RuntimeError) or
stereotrack.UsageError (also a ValueError) with the library's message.
"""

from ._stereotrack import *  # noqa: F401,F403
from ._stereotrack import Error, UsageError  # noqa: F401

__version__ = "0.1.0"
