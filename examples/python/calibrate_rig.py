"""Notebook-style: calibrate a stereo rig from board images and look at the coverage.

    PYTHONPATH=build/python python3 examples/python/calibrate_rig.py \
        [--left DIR --right DIR] [--board chessboard:9x6:25] [--out rig.yaml]

Without --left/--right it renders a board waved in front of a rig (stereotrack.simulate) and
compares the calibration with the rig that rendered it. Run it cell by cell in Jupyter as well:
each block below is one step.
"""

import argparse
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import stereotrack  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--left")
parser.add_argument("--right")
parser.add_argument("--board", default="chessboard:9x6:25")
parser.add_argument("--out", default="rig.yaml")
parser.add_argument("--coverage", default="coverage.png")
args = parser.parse_args()

# %% The images: yours, or a simulated board in front of a known rig.
truth = None
if args.left is None:
    folder = tempfile.mkdtemp(prefix="calibration_")
    print(stereotrack.simulate("calibration", folder, frames=16, seed=6, board=args.board))
    args.left, args.right = f"{folder}/left", f"{folder}/right"
    truth = stereotrack.read_rig(f"{folder}/rig.yaml")

# %% Find the board in every image.
board = stereotrack.Board(args.board)
detector = stereotrack.BoardDetector(board)
left = [detector.detect(f.image) for f in stereotrack.open_frames(args.left)]
right = [detector.detect(f.image) for f in stereotrack.open_frames(args.right)]
image_size = next(iter(stereotrack.open_frames(args.left))).image.shape[1::-1]
print(f"board found in {sum(o.found for o in left)} left and {sum(o.found for o in right)} "
      f"right images of {len(left)}")

# %% Calibrate, and say how well.
result = stereotrack.calibrate_rig(left, right, board, tuple(image_size))
print(f"RMS {result.rms_px:.3f} px, epipolar {result.epipolar_px:.3f} px, baseline "
      f"{result.rig.baseline_mm:.2f} mm")
for view in result.views:
    print(f"  {view.name}: {view.rms_px:.3f} px{' (rejected)' if view.rejected else ''}")
if truth is not None:
    print(f"true baseline {truth.baseline_mm:.2f} mm, fx {truth.left.params[0]:.1f} px -> "
          f"{result.rig.left.params[0]:.1f} px")
stereotrack.write_rig(args.out, result.rig, rms_px=result.rms_px)

# %% Where the corners fell: edges without corners are where distortion is guessed.
figure, axes = plt.subplots(1, 2, figsize=(10, 3.8))
for ax, side, observations in ((axes[0], "left", left), (axes[1], "right", right)):
    counts = stereotrack.corner_coverage(observations, board, tuple(image_size))
    shown = ax.imshow(counts, cmap="viridis")
    ax.set_title(f"{side}: corners per cell ({np.count_nonzero(counts)} of {counts.size} cells)")
    figure.colorbar(shown, ax=ax)
figure.tight_layout()
figure.savefig(args.coverage, dpi=90)
print(f"wrote {args.out} and {args.coverage}")
