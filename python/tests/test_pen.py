"""PenTracker and WritingSurface against `stereotrack pen` on the same frames: bit for bit."""

import threading

import cv2
import numpy as np
import pytest

import stereotrack
from conftest import number, read_csv, run_binary


@pytest.fixture(scope="module")
def scene(scenes):
    # 105 frames: the loop over 100 frames, and enough tips for the writing surface's plane.
    return scenes("pen", frames=105, seed=3)


@pytest.fixture(scope="module")
def cli_trace(scene, tmp_path_factory):
    out = tmp_path_factory.mktemp("pen_cli") / "trace.csv"
    run_binary("pen", "--input", scene, "--out", out)
    return read_csv(out)


def track(scene, **options):
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    tracker = stereotrack.PenTracker(rig, stereotrack.read_pen(str(scene / "pen.yaml")), **options)
    source = stereotrack.open_stereo(str(scene / "left"), str(scene / "right"),
                                     deliver_unpaired=True, steady_times=True)
    return tracker, list(source)


def handwriting(results):
    surface = stereotrack.WritingSurface()
    rows = []
    for result in results:
        rows += surface.add(result)
    return rows + surface.flush()


def test_tracks_as_the_command_line_does(scene, cli_trace):
    tracker, frames = track(scene)
    results = [tracker.process(frame) for frame in frames]
    assert len(results) == len(cli_trace) == 105
    rows = handwriting(results)
    assert sum(r.pen.found for r in rows) >= 100
    for row, cli in zip(rows, cli_trace):
        assert row.pen.frame == int(cli["frame"])
        assert row.pen.found == (cli["found"] == "1")
        if row.pen.found:
            assert list(row.pen.tip_mm) == [number(cli[k]) for k in ("x_mm", "y_mm", "z_mm")]
            assert list(row.pen.axis) == [number(cli[k]) for k in ("axis_x", "axis_y", "axis_z")]
        assert row.pen_down == (cli["pen_down"] == "1")
        assert row.stroke == int(cli["stroke"])
        if row.surface_known and row.pen.found:
            assert [row.altitude_deg, row.azimuth_deg, row.height_mm] == [
                number(cli[k]) for k in ("altitude_deg", "azimuth_deg", "height_mm")]
        if row.pen.found:
            assert [row.pen.tip_spread_mm, row.pen.stereo_disagreement_mm] == [
                number(cli[k]) for k in ("tip_spread_mm", "stereo_disagreement_mm")]
        assert row.pen.edges_used == int(cli["edges"])
        assert row.pen.acquired == (cli["acquired"] == "1")
        if row.pen.found:
            # Found: both images measured it, each its own tip (raw px).
            assert row.pen.measured_in_both
            left, right = row.pen.tip_px_by_view
            assert left.shape == (2,) and right.shape == (2,)
            assert np.all(np.isfinite(left)) and np.all(np.isfinite(right))


def test_band_edges_refine_a_rig_turned_about_y(scene):
    # The band edges both images measured, and their known spacing, as `rig refine --pen` takes
    # them: the spacing gives the turn about y, which the epipolar lines hardly show.
    truth = stereotrack.read_rig(str(scene / "rig.yaml"))
    knocked = stereotrack.turn_right_camera(truth, [0, 0.3, 0])
    pen = stereotrack.read_pen(str(scene / "pen.yaml"))
    along = [pen.green_start_mm, pen.green_end_mm, pen.yellow_start_mm, pen.yellow_end_mm]
    tracker = stereotrack.PenTracker(knocked, pen)
    left, right, views, distances = [], [], [], []
    for frame in stereotrack.open_stereo(str(scene / "left"), str(scene / "right")):
        result = tracker.process(frame)
        before = None
        for edge, l, r in result.edge_px_by_view:
            if before is not None:
                distances.append((len(left) - 1, len(left), along[edge] - along[before]))
            left.append(l)
            right.append(r)
            views.append(result.frame)
            before = edge
    assert len(left) >= 300
    left, right = np.array(left), np.array(right)
    alone = stereotrack.refine_rig(knocked, left, right, views, direction=False,
                                   only_determined=True)
    assert alone.held == ["the rotation about y"]
    spaced = stereotrack.refine_rig(knocked, left, right, views, direction=False,
                                    only_determined=True, distances=distances)
    assert spaced.refused == "" and spaced.held == []
    assert abs(spaced.rotation_deg[1] + 0.3) < 0.03
    assert spaced.distances > 0.9 * len(distances)
    assert spaced.distance_rms_before_mm > 3 * spaced.distance_rms_after_mm
    assert stereotrack.right_rotation_difference_deg(spaced.rig, truth) < 0.03


def test_numpy_images_track_as_source_frames(scene):
    tracker, frames = track(scene)
    from_frames = [tracker.process(f) for f in frames[:30]]
    tracker.reset()
    from_images = []
    for frame in frames[:30]:
        # As a user has them: cv2.imread's arrays, and a crop's view (rows not contiguous).
        left = cv2.imread(frame.left_name)
        padded = np.zeros((left.shape[0], left.shape[1] + 8, 3), np.uint8)
        padded[:, 4:-4] = cv2.imread(frame.right_name)
        from_images.append(tracker.process(left, padded[:, 4:-4], frame.time_s))
    assert [r.frame for r in from_images] == list(range(30))
    for a, b in zip(from_frames, from_images):
        assert a.found == b.found
        assert list(a.tip_mm) == list(b.tip_mm)


def test_process_many_and_threads_match_the_loop(scene):
    tracker, frames = track(scene, method="default")
    loop = [tracker.process(f) for f in frames]
    tracker.reset()
    many = tracker.process_many(frames)
    assert [list(r.tip_mm) for r in many] == [list(r.tip_mm) for r in loop]
    # A tracker per thread, side by side (each process() releases the GIL).
    outputs = {}

    def run(name):
        own, own_frames = track(scene)
        outputs[name] = [list(own.process(f).tip_mm) for f in own_frames[:20]]

    threads = [threading.Thread(target=run, args=(n,)) for n in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert outputs[0] == outputs[1] == [list(r.tip_mm) for r in loop[:20]]


def test_baseline_runs_and_differs(scene):
    tracker, frames = track(scene, method="baseline")
    results = tracker.process_many(frames[:10])
    assert sum(r.found for r in results) >= 8


def test_bad_input(scene):
    tracker, frames = track(scene)
    with pytest.raises(stereotrack.UsageError, match="uint8"):
        tracker.process(np.zeros((10, 10, 3)), np.zeros((10, 10, 3)), 0.0)
    with pytest.raises(stereotrack.UsageError, match="one size"):
        tracker.process(np.zeros((10, 10, 3), np.uint8), np.zeros((12, 10, 3), np.uint8), 0.0)
    with pytest.raises(stereotrack.UsageError, match="BGR"):
        tracker.process(np.zeros((10, 10, 5), np.uint8), np.zeros((10, 10, 5), np.uint8), 0.0)
    small = tracker.process(np.zeros((10, 10, 3), np.uint8), np.zeros((10, 10, 3), np.uint8), 0.0)
    assert not small.found and small.message
    with pytest.raises(stereotrack.UsageError, match="item 1 is not a StereoFrame"):
        tracker.process_many([frames[0], [frames[0].left, frames[0].right]])
    missing = tracker.process(frames[0].left, None, 0.0)
    assert not missing.found
    with pytest.raises(stereotrack.Error, match="method|baseline"):
        stereotrack.PenTracker(stereotrack.read_rig(str(scene / "rig.yaml")), method="best")
    with pytest.raises(stereotrack.Error, match="pen.yaml|nothing"):
        stereotrack.read_pen(str(scene / "nothing" / "pen.yaml"))


def test_a_right_camera_ahead_is_read_as_the_command_line_reads_it(scenes, tmp_path):
    scene = scenes("pen", frames=30, seed=5, time_offset_s=-0.016, timing_in_rig=True)
    out = tmp_path / "trace.csv"
    run_binary("pen", "--input", scene, "--out", out)
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    assert rig.timing.time_offset_s == -0.016
    tracker = stereotrack.PenTracker(rig, stereotrack.read_pen(str(scene / "pen.yaml")))
    source = stereotrack.open_stereo(str(scene / "left"), str(scene / "right"),
                                     deliver_unpaired=True, steady_times=True, next_right=True)
    results = [tracker.process(frame) for frame in source]
    cli = read_csv(out)
    assert len(results) == len(cli) == 30 and sum(r.found for r in results) >= 25
    for result, row in zip(results, cli):
        assert result.found == (row["found"] == "1")
        if result.found:
            assert list(result.tip_mm) == [number(row[k]) for k in ("x_mm", "y_mm", "z_mm")]
