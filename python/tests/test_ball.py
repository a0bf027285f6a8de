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
    stereotrack.write_goal(str(tmp_path / "goal.yaml"), goal)
    copy = stereotrack.read_goal(str(tmp_path / "goal.yaml"))
    np.testing.assert_allclose(copy.goal_from_rig, goal.goal_from_rig, atol=1e-9)
    assert (copy.goal_width_mm, copy.goal_height_mm, copy.ball_diameter_mm, copy.arm_length_mm) \
        == (goal.goal_width_mm, goal.goal_height_mm, goal.ball_diameter_mm, goal.arm_length_mm)
    assert list(copy.arm_pivot_mm) == list(goal.arm_pivot_mm)
    tracker = stereotrack.BallTracker(rig, goal)
    source = stereotrack.open_stereo(str(scene / "left"), str(scene / "right"),
                                     deliver_unpaired=True, steady_times=True)
    frames = list(source)
    results = [tracker.process(frame) for frame in frames]
    tracker.reset()
    assert [r.cross_y_mm for r in tracker.process_many(frames)] == [r.cross_y_mm for r in results]
    assert len(results) == len(cli)
    assert sum(r.found for r in results) >= 5
    for result, row in zip(results, cli):
        # Every column of the command's CSV, from the result's fields.
        assert (result.frame, result.time_s) == (int(row["frame"]), number(row["time_s"]))
        expected = {
            "shot": result.track, "found": int(result.found), "tracking": int(result.tracking),
            "updates": result.updates, "missed": result.missed,
            "acquiring": int(result.acquiring),
            "inside_goal": int(result.crossing and result.inside_goal),
            "arm_valid": int(result.arm.valid),
            "arm_reachable": int(result.arm.valid and result.arm.reachable),
        }
        for column, value in expected.items():
            assert int(row[column]) == value, column
        vectors = {"": result.position_mm, "v": result.velocity_mm_s}
        if result.tracking:
            for prefix, vector in vectors.items():
                assert list(vector) == [number(row[f"{prefix}{k}_mm" + ("_s" if prefix else "")])
                                        for k in "xyz"]
            assert list(result.position_sigma_mm) == [number(row[f"sigma_{k}_mm"]) for k in "xyz"]
        if result.crossing:
            assert [result.cross_y_mm, result.cross_z_mm, result.cross_time_s] == [
                number(row[k]) for k in ("cross_y_mm", "cross_z_mm", "cross_time_s")]
            assert list(result.cross_sigma) == [
                number(row[k]) for k in ("cross_sigma_y_mm", "cross_sigma_z_mm", "cross_sigma_t_s")]
        if result.arm.valid:
            assert [result.arm.target_deg, result.arm.time_left_s] == [
                number(row["arm_target_deg"]), number(row["arm_time_left_s"])]
        if result.found:
            assert list(result.measured_mm) == [number(row[f"measured_{k}_mm"]) for k in "xyz"]
            assert result.radius_px == number(row["radius_px"])
        for side, (seen, centre) in enumerate(zip(result.seen, result.centre_px)):
            name = ("left", "right")[side]
            if seen:
                assert list(centre) == [number(row[f"{name}_u"]), number(row[f"{name}_v"])]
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
