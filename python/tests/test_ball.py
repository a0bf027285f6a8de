"""BallTracker against `stereotrack ball` on the same frames."""

import numpy as np
import pytest

import stereotrack
from conftest import number, read_csv, run_binary


@pytest.fixture(scope="module")
def scene(scenes):
    return scenes("ball", shots=1, seed=33, frames=45)


def test_tracks_as_the_command_line_does(scene, tmp_path):
    out = tmp_path / "ball.csv"
    run_binary("ball", "--input", scene, "--out", out)
    cli = read_csv(out)
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    goal = stereotrack.read_goal(str(scene / "goal.yaml"))
    tracker = stereotrack.BallTracker(rig, goal)
    source = stereotrack.open_stereo(str(scene / "left"), str(scene / "right"),
                                     deliver_unpaired=True, steady_times=True)
    results = [tracker.process(frame) for frame in source]
    assert len(results) == len(cli)
    assert sum(r.found for r in results) >= 5
    for result, row in zip(results, cli):
        assert result.found == (row["found"] == "1")
        if row["x_mm"]:
            assert list(result.position_mm) == [number(row[k]) for k in ("x_mm", "y_mm", "z_mm")]
        if row["cross_y_mm"]:
            assert result.crossing and result.cross_y_mm == number(row["cross_y_mm"])
    assert any(r.crossing for r in results)
    tracker.reset_track()
    tracker.relearn_background()
    tracker.reset()


def test_bad_input(scene):
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    goal = stereotrack.read_goal(str(scene / "goal.yaml"))
    with pytest.raises(stereotrack.UsageError):
        stereotrack.BallTracker(rig, goal, lift=-1)
    tracker = stereotrack.BallTracker(rig, goal)
    wrong = tracker.process(np.zeros((8, 8, 3), np.uint8), np.zeros((8, 8, 3), np.uint8), 0.0)
    assert not wrong.found and "8x8" in wrong.message
