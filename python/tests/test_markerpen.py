"""MarkerPenTracker against `stereotrack markerpen track`, one camera and a rig."""

import numpy as np
import pytest

import stereotrack
from conftest import number, read_csv, run_binary


def test_one_camera_tracks_as_the_command_line_does(scenes, tmp_path):
    scene = scenes("markerpen", frames=12, seed=2)
    out = tmp_path / "poses.csv"
    run_binary("markerpen", "track", "--input", scene, "--out", out)
    cli = read_csv(out)
    camera = stereotrack.read_camera(str(scene / "camera.yaml"))
    model = stereotrack.read_markerpen(str(scene / "markerpen.yaml"))
    assert model.dictionary.startswith("DICT_") and len(model.ids) == 31
    assert model.marker_length_mm > 0
    tracker = stereotrack.MarkerPenTracker(camera, model)
    assert tracker.cameras == 1
    results = [tracker.process(f.image, f.time_s) for f in stereotrack.open_frames(str(scene / "cam"))]
    assert len(results) == len(cli) == 12
    assert sum(r.found for r in results) >= 11
    for result, row in zip(results, cli):
        assert result.found == (row["found"] == "1")
        if result.found:
            assert list(result.tip_mm) == [number(row[k]) for k in ("tip_x_mm", "tip_y_mm", "tip_z_mm")]
            assert list(result.quaternion) == [number(row[k]) for k in ("qw", "qx", "qy", "qz")]
            np.testing.assert_allclose(result.cam_from_pen[:3, 3],
                                       [number(row[k]) for k in ("x_mm", "y_mm", "z_mm")])
            assert [result.markers, result.rms_px] == [int(row["markers"]), number(row["rms_px"])]
            assert list(result.tip_sigma_mm) == [number(row[f"tip_sigma_{k}_mm"]) for k in "xyz"]
            assert result.corners_used >= 4 * 2
        assert result.acquired == (row["acquired"] == "1")


def test_a_rig_and_bad_input(scenes):
    scene = scenes("markerpen", frames=3, seed=2, stereo_baseline_mm=120)
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    model = stereotrack.read_markerpen(str(scene / "markerpen.yaml"))
    tracker = stereotrack.MarkerPenTracker(rig, model)
    frames = list(stereotrack.open_stereo(str(scene / "left"), str(scene / "right")))
    results = [tracker.process(f.left, f.right, f.time_s) for f in frames]
    assert all(r.found for r in results)
    # The corners both cameras saw, as pairs of raw pixels (the rig's epipolar health).
    assert all(len(r.corner_matches) >= 8 for r in results)
    first, second = results[0].corner_matches[0]
    assert first.shape == (2,) and second.shape == (2,)
    with pytest.raises(stereotrack.UsageError, match="2 images"):
        tracker.process(frames[0].left, 0.0)
    with pytest.raises(stereotrack.UsageError, match="only the default"):
        stereotrack.MarkerPenTracker(rig, model, method="baseline")
    with pytest.raises(stereotrack.Error, match="readout"):
        stereotrack.MarkerPenTracker(rig.left, model, readout_s=5)
