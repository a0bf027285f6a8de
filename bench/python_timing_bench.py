"""What the cameras' timing costs each tracker (issue 21: no tracking rate may drop by more than
10 %). Three runs on one trajectory, in one process, alternating, the median of repeated runs
each: `synchronised` (frames rendered in step, the rig without timing keys: the figure before
the timing model), `left_out` (frames rendered with an offset and rolling shutters, the rig
still without them) and `known` (the same frames, the rig with the true timing, as
calibrate-time gives it).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_timing_bench.py [--repeats R]

Prints one JSON object per pipeline: frames, found and fps of each run, and the ratios known
over synchronised and known over left_out.
"""

import argparse
import json
import statistics
import tempfile
import time

import stereotrack


def compare(name, runs, repeats):
    """runs: {label: (frames, run)}; run() tracks every frame and returns the results."""
    rates = {label: [] for label in runs}
    found = {}
    for _ in range(repeats):
        # One of each per round, so that the machine's load hits all alike.
        for label, (frames, run) in runs.items():
            start = time.perf_counter()
            results = run()
            rates[label].append(frames / (time.perf_counter() - start))
            found[label] = sum(r.found for r in results)
    report = {"pipeline": name, "frames": next(iter(runs.values()))[0]}
    for label in runs:
        report[f"found_{label}"] = found[label]
        report[f"fps_{label}"] = statistics.median(rates[label])
    report["known_over_synchronised"] = report["fps_known"] / report["fps_synchronised"]
    report["known_over_left_out"] = report["fps_known"] / report["fps_left_out"]
    return report


def with_timing(rig, offset_s, readout_s):
    rig.timing = stereotrack.RigTiming(time_offset_s=offset_s, readout_left_s=readout_s,
                                       readout_right_s=readout_s)
    return rig


def stereo(scene_name, folder, make_tracker, offset_s, readout_s, repeats, **scene):
    synchronised = stereotrack.render(scene_name, **scene)
    unsynchronised = stereotrack.render(scene_name, time_offset_s=offset_s, readout_s=readout_s,
                                        **scene)
    synchronised.write_files(folder)
    pairs = {label: [(f["left"], f["right"], f["time_s"]) for f in s]
             for label, s in (("sync", synchronised), ("unsync", unsynchronised))}
    rig = synchronised.rig
    timed = with_timing(synchronised.rig, offset_s, readout_s)
    n = len(pairs["sync"])
    return compare(scene_name, {
        "synchronised": (n, lambda: make_tracker(rig).process_many(pairs["sync"])),
        "left_out": (n, lambda: make_tracker(rig).process_many(pairs["unsync"])),
        "known": (n, lambda: make_tracker(timed).process_many(pairs["unsync"])),
    }, repeats)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    folder = tempfile.mkdtemp(prefix="timing_bench_")
    report = []

    stereotrack.render("pen", frames=1).write_files(folder)
    pen = stereotrack.read_pen(folder + "/pen.yaml")
    report.append(stereo("pen", folder, lambda rig: stereotrack.PenTracker(rig, pen), 0.012,
                         0.02, args.repeats, frames=90, seed=3))
    stereotrack.render("ball", shots=2, seed=33).write_files(folder)
    goal = stereotrack.read_goal(folder + "/goal.yaml")
    report.append(stereo("ball", folder, lambda rig: stereotrack.BallTracker(rig, goal), 0.004,
                         0.011, args.repeats, shots=2, seed=33))

    synchronised = stereotrack.render("markerpen", frames=60, seed=2)
    rolling = stereotrack.render("markerpen", frames=60, seed=2, readout_s=0.03)
    synchronised.write_files(folder)
    model = stereotrack.read_markerpen(folder + "/markerpen.yaml")
    images = {label: [(f["left"], f["time_s"]) for f in s]
              for label, s in (("global", synchronised), ("rolling", rolling))}

    def markerpen(label, readout_s):
        tracker = stereotrack.MarkerPenTracker(synchronised.camera, model, readout_s=readout_s)
        return lambda: [tracker.process(image, t) for image, t in images[label]]

    report.append(compare("markerpen", {
        "synchronised": (60, lambda: markerpen("global", 0.0)()),
        "left_out": (60, lambda: markerpen("rolling", 0.0)()),
        "known": (60, lambda: markerpen("rolling", 0.03)()),
    }, args.repeats))
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
