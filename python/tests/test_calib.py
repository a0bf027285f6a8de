"""Calibration from detected corners and from images, against `stereotrack calibrate`."""

import json

import cv2
import numpy as np
import pytest

import stereotrack
from conftest import run_binary


@pytest.fixture(scope="module")
def scene(scenes):
    return scenes("calibration", frames=12, seed=6)


def observations(scene, side, detector):
    return [detector.detect(f.image)
            for f in stereotrack.open_frames(str(scene / side))]


def test_a_rig_from_detected_corners(scene):
    board = stereotrack.Board("chessboard:9x6:25")
    assert board.corner_positions.shape == (54, 3)
    detector = stereotrack.BoardDetector(board)
    left = observations(scene, "left", detector)
    right = observations(scene, "right", detector)
    assert sum(o.found for o in left) >= 8 and left[0].pixels.shape[1] == 2
    truth = stereotrack.read_rig(str(scene / "rig.yaml"))
    result = stereotrack.calibrate_rig(left, right, board, truth.image_size)
    assert result.rms_px < 0.5
    np.testing.assert_allclose(result.rig.left.camera_matrix, truth.left.camera_matrix,
                               rtol=0.01)
    assert abs(result.rig.baseline_mm - truth.baseline_mm) < 0.01 * truth.baseline_mm
    mono = stereotrack.calibrate_camera(left, board, truth.image_size)
    assert mono.rms_px < 0.5 and len(mono.views) == sum(o.found for o in left)
    coverage = stereotrack.corner_coverage(left, board, truth.image_size)
    assert coverage.shape == (6, 8) and coverage.sum() == 54 * sum(o.found for o in left)


def test_calibrate_from_images_is_the_command(scene, tmp_path):
    summary = stereotrack.calibrate(left=str(scene / "left"), right=str(scene / "right"),
                                    out=str(tmp_path / "rig.yaml"))
    cli = json.loads(run_binary("calibrate", "--left", scene / "left", "--right",
                                scene / "right", "--out", tmp_path / "cli.yaml", "--json"))
    assert summary["rms_px"] == cli["rms_px"]
    ours = stereotrack.read_rig(str(tmp_path / "rig.yaml"))
    theirs = stereotrack.read_rig(str(tmp_path / "cli.yaml"))
    assert (ours.left.camera_matrix == theirs.left.camera_matrix).all()


def test_calibrate_from_a_video_finds_the_timing_as_the_command_does(scenes, tmp_path):
    video = scenes("calibration", frames=60, seed=7, wave_s=0.5, time_offset_s=0.01)
    summary = stereotrack.calibrate(left=str(video / "left"), right=str(video / "right"),
                                    time=True, out=str(tmp_path / "rig.yaml"))
    cli = json.loads(run_binary("calibrate", "--left", video / "left", "--right",
                                video / "right", "--time", "--json"))
    # Not bit for bit: OpenCV's calibration differs in the 12th digit with where its inputs lie
    # in memory (the same command on the same frames gives 0.009975714726420004 named by a
    # relative path and ...448657 by an absolute one).
    assert summary["timing"]["time_offset_s"] == pytest.approx(cli["timing"]["time_offset_s"],
                                                               rel=1e-9)
    assert abs(summary["timing"]["time_offset_s"] - 0.01) < 0.0003
    rig = stereotrack.read_rig(str(tmp_path / "rig.yaml"))
    assert rig.timing.time_offset_s == summary["timing"]["time_offset_s"]
    with pytest.raises(stereotrack.UsageError, match="--rolling goes with --time"):
        stereotrack.calibrate(left=str(video / "left"), right=str(video / "right"), rolling=True)


def test_bad_input(scene):
    with pytest.raises(stereotrack.Error, match="chessboard"):
        stereotrack.Board("chessboard:9:25")
    board = stereotrack.Board("chessboard:9x6:25")
    with pytest.raises(stereotrack.Error, match="usable view"):
        stereotrack.calibrate_camera([], board, (640, 480))
    with pytest.raises(stereotrack.UsageError, match="left observations"):
        stereotrack.calibrate_rig([], [stereotrack.BoardObservation(False, [], np.zeros((0, 2)))],
                                  board, (640, 480))
    with pytest.raises(stereotrack.UsageError):
        stereotrack.calibrate(images=str(scene / "left"), left=str(scene / "left"))
