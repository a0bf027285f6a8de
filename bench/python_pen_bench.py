"""PenTracker.process called from a Python loop against the same tracker's C++ loop
(process_many: one call, the GIL released throughout) on the same frames, in one run,
alternating, the median of repeated runs each (issue 24: within 10 %).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_pen_bench.py [--frames N] [--repeats R]

Prints one JSON object: frames, cpp_fps, python_fps, ratio (python over C++).
"""

import argparse
import json
import statistics
import tempfile
import time

import cv2

import stereotrack


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--input", help="a pen scene folder (default: one rendered now)")
    args = parser.parse_args()
    folder = args.input
    if not folder:
        folder = tempfile.mkdtemp(prefix="pen_bench_")
        stereotrack.simulate("pen", folder, frames=args.frames, seed=3)
    rig = stereotrack.read_rig(folder + "/rig.yaml")
    pen = stereotrack.read_pen(folder + "/pen.yaml")
    frames = list(stereotrack.open_stereo(folder + "/left", folder + "/right"))
    # As a Python user holds them: cv2.imread's arrays.
    images = [(cv2.imread(f.left_name), cv2.imread(f.right_name), f.time_s) for f in frames]

    def cpp_loop():
        tracker = stereotrack.PenTracker(rig, pen)
        start = time.perf_counter()
        tracker.process_many(images)
        return len(images) / (time.perf_counter() - start)

    def python_loop():
        tracker = stereotrack.PenTracker(rig, pen)
        start = time.perf_counter()
        for left, right, time_s in images:
            tracker.process(left, right, time_s)
        return len(images) / (time.perf_counter() - start)

    cpp, python = [], []
    for _ in range(args.repeats):
        cpp.append(cpp_loop())
        python.append(python_loop())
    result = {
        "pipeline": "pen",
        "frames": len(images),
        "width": rig.image_size[0],
        "height": rig.image_size[1],
        "repeats": args.repeats,
        "cpp_fps": statistics.median(cpp),
        "python_fps": statistics.median(python),
    }
    result["ratio"] = result["python_fps"] / result["cpp_fps"]
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
