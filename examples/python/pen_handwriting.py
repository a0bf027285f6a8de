"""Track a simulated pen (or your own recording) and plot the handwriting with Matplotlib.

    PYTHONPATH=build/python python3 examples/python/pen_handwriting.py [--input DIR] [--out PNG]

Without --input it first renders a pen scene writing a tablet recording (stereotrack.simulate).
DIR holds rig.yaml, pen.yaml, left/ and right/ (as `stereotrack simulate pen` writes them).
"""

import argparse
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import stereotrack  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--input", help="pen scene folder (default: render one)")
    parser.add_argument("--frames", type=int, default=150, help="frames to render")
    parser.add_argument("--out", default="handwriting.png")
    args = parser.parse_args()
    folder = args.input
    if folder is None:
        folder = tempfile.mkdtemp(prefix="pen_")
        print(stereotrack.simulate("pen", folder, frames=args.frames, seed=3))

    rig = stereotrack.read_rig(f"{folder}/rig.yaml")
    tracker = stereotrack.PenTracker(rig, stereotrack.read_pen(f"{folder}/pen.yaml"))
    surface = stereotrack.WritingSurface()
    rows = []
    for frame in stereotrack.open_stereo(f"{folder}/left", f"{folder}/right"):
        rows += surface.add(tracker.process(frame))
    rows += surface.flush()

    found = [r for r in rows if r.pen.found]
    print(f"pen found in {len(found)} of {len(rows)} frames, "
          f"{len({r.stroke for r in rows if r.stroke >= 0})} strokes")
    figure, (page, tilt) = plt.subplots(1, 2, figsize=(11, 4.5))
    for stroke in sorted({r.stroke for r in rows if r.stroke >= 0}):
        xy = np.array([r.on_surface_mm for r in rows if r.stroke == stroke])
        page.plot(xy[:, 0], xy[:, 1], "-", lw=1.5)
    page.set_aspect("equal")
    page.set_title("strokes on the writing surface (mm)")
    known = [r for r in found if r.surface_known]
    tilt.plot([r.pen.time_s for r in known], [r.altitude_deg for r in known], label="altitude")
    tilt.plot([r.pen.time_s for r in known], [r.height_mm for r in known], label="height (mm)")
    tilt.set_xlabel("time (s)")
    tilt.legend()
    figure.tight_layout()
    figure.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
