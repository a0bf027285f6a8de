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


def test_a_knocked_rig_refined_from_natural_features_as_rig_refine_does(scenes, tmp_path):
    room = scenes("planes", frames=6, seed=2)
    truth = stereotrack.read_rig(str(room / "rig.yaml"))
    knocked = stereotrack.turn_right_camera(truth, [0.3, 0, 0])
    assert abs(stereotrack.right_rotation_difference_deg(knocked, truth) - 0.3) < 1e-9
    left, right, views = [], [], []
    for view, frame in enumerate(stereotrack.open_stereo(str(room / "left"), str(room / "right"))):
        l, r = stereotrack.match_for_rig(frame.left, frame.right, knocked)
        left.append(l)
        right.append(r)
        views += [view] * len(l)
    refined = stereotrack.refine_rig(knocked, np.vstack(left), np.vstack(right), views)
    assert isinstance(refined, stereotrack.RigRefinement) and refined.refused == "", refined.refused
    assert (refined.rotation_stddev_deg > 0).all() and (refined.direction_stddev_deg > 0).all()
    assert (abs(refined.direction_deg) < 0.2).all()
    assert refined.focal_scale == 1 and refined.focal_scale_stddev == 0  # not asked for
    assert stereotrack.right_rotation_difference_deg(refined.rig, truth) < 0.02
    assert refined.epipolar_rms_before_px > 3 and refined.epipolar_rms_after_px < 0.2
    assert abs(refined.rotation_deg[0] + 0.3) < 0.02
    # The command on the same frames and rig.
    stereotrack.write_rig(str(tmp_path / "knocked.yaml"), knocked)
    cli = json.loads(run_binary("rig", "refine", "--input", room, "--rig", tmp_path / "knocked.yaml",
                                "--out", tmp_path / "refined.yaml", "--json"))
    assert cli["matches"] == refined.matches
    assert abs(cli["rotation_deg"][0] - refined.rotation_deg[0]) < 1e-9
    # One view only: refused, with the reason.
    one = stereotrack.refine_rig(knocked, left[0], right[0], [0] * len(left[0]))
    assert "distinct view" in one.refused
    with pytest.raises(stereotrack.UsageError, match="as many of each"):
        stereotrack.refine_rig(knocked, left[0], right[0], [0])
