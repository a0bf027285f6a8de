"""The simulator, eval and the command line from Python."""

import json

import cv2
import numpy as np

import pytest

import stereotrack
from conftest import read_csv, run_binary


def test_simulate_writes_the_commands_scene(tmp_path):
    line = stereotrack.simulate("pen", str(tmp_path / "ours"), frames=3, seed=9,
                                time_offset_s=0.008, timing_in_rig=True, video=False)
    assert "3 frames of the pen scene" in line
    run_binary("simulate", "pen", "--out", tmp_path / "cli", "--frames", 3, "--seed", 9,
               "--time-offset-s", 0.008, "--timing-in-rig")
    for name in ("truth.csv", "left/000002.png", "right/000001.png", "rig.yaml"):
        assert (tmp_path / "ours" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    rig = stereotrack.read_rig(str(tmp_path / "ours" / "rig.yaml"))
    assert rig.timing.time_offset_s == 0.008


def test_render_in_memory_gives_the_folders_frames_and_truth(tmp_path):
    stereotrack.simulate("pen", str(tmp_path), frames=3, seed=9, drop_rate=0.5)
    scene = stereotrack.render("pen", frames=3, seed=9, drop_rate=0.5)
    assert len(scene) == 3 and not scene.mono
    assert scene.rig.baseline_mm == stereotrack.read_rig(str(tmp_path / "rig.yaml")).baseline_mm
    truth = read_csv(tmp_path / "truth.csv")
    dropped = 0
    for frame, row in zip(scene, truth):
        for side in ("left", "right"):
            path = tmp_path / side / f"{frame['index']:06d}.png"
            if frame[side] is None:
                dropped += 1
                assert not path.exists()
            else:
                np.testing.assert_array_equal(frame[side], cv2.imread(str(path)))
        assert frame["truth"][0]["x_mm"] == float(row["x_mm"])
    assert dropped == sum(1 for side in ("left", "right")
                          for f in range(3) if not (tmp_path / side / f"{f:06d}.png").exists())
    (tmp_path / "own").mkdir()
    scene.write_files(str(tmp_path / "own"))
    assert stereotrack.read_pen(str(tmp_path / "own" / "pen.yaml")).diameter_mm > 0
    with pytest.raises(IndexError):
        scene[3]
    with pytest.raises(stereotrack.UsageError, match="frames"):
        stereotrack.render("pen", frames=-2)


def test_evaluate_is_evals_json(tmp_path, scenes):
    scene = scenes("pen", frames=20, seed=2)
    trace = tmp_path / "trace.csv"
    stereotrack.run_command(["-v", "0", "pen", "--input", str(scene), "--out", str(trace)])
    assert len(read_csv(trace)) == 20
    ours = stereotrack.evaluate(str(scene / "truth.csv"), str(trace))
    cli = json.loads(run_binary("eval", "--truth", scene / "truth.csv", "--estimate", trace,
                                "--json"))
    assert ours == cli
    assert ours["position_mm"]["rms"] < 0.5


def test_errors_carry_the_commands_message(tmp_path):
    with pytest.raises(stereotrack.UsageError, match="no-such-flag"):
        stereotrack.simulate("pen", str(tmp_path), no_such_flag=3)
    with pytest.raises(stereotrack.UsageError, match="scene"):
        stereotrack.simulate("teapot", str(tmp_path))
    with pytest.raises(stereotrack.Error, match="nothing.csv"):
        stereotrack.evaluate(str(tmp_path / "nothing.csv"), str(tmp_path / "nothing.csv"))
    assert "--time-offset-s" in stereotrack.run_command(["simulate", "--help"])
