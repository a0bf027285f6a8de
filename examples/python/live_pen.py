"""A live loop over two cameras: the pen's tip, printed as it is tracked.

    PYTHONPATH=build/python python3 examples/python/live_pen.py \
        --rig rig.yaml --pen pen.yaml --left v4l2:/dev/video0 --right v4l2:/dev/video2

Any source string the command line takes works (gst:PIPELINE, a video, a folder); each read and
each frame's tracking run with the GIL released, so the loop keeps the C++ speed. Stop with
Ctrl-C, or give --frames.
"""

import argparse
import time

import stereotrack


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rig", required=True)
    parser.add_argument("--pen", help="pen.yaml (default: the default pen)")
    parser.add_argument("--left", required=True)
    parser.add_argument("--right", required=True)
    parser.add_argument("--frames", type=int, default=0, help="stop after N pairs (0: never)")
    args = parser.parse_args()
    rig = stereotrack.read_rig(args.rig)
    pen = stereotrack.read_pen(args.pen) if args.pen else None
    tracker = stereotrack.PenTracker(rig, pen)
    source = stereotrack.open_stereo(args.left, args.right)
    start, count, found = time.perf_counter(), 0, 0
    try:
        for frame in source:
            result = tracker.process(frame)
            count += 1
            found += result.found
            if result.found:
                x, y, z = result.tip_mm
                print(f"{frame.time_s:8.3f} s  tip {x:8.2f} {y:8.2f} {z:8.2f} mm")
            if args.frames and count >= args.frames:
                break
    except KeyboardInterrupt:
        pass
    seconds = time.perf_counter() - start
    print(f"{count} pairs in {seconds:.1f} s ({count / max(seconds, 1e-9):.1f} fps), pen found "
          f"in {found}; dropped {len(source.dropped)}")


if __name__ == "__main__":
    main()
