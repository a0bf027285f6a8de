"""Cameras, rigs, triangulation, rectification: the bindings against OpenCV's own Python."""

import cv2
import numpy as np
import pytest

import stereotrack


@pytest.fixture(scope="module")
def rig(scenes):
    return stereotrack.read_rig(str(scenes("pen", frames=2, seed=5) / "rig.yaml"))


def test_camera_projects_as_opencv_does(rig):
    camera = rig.left
    points = np.array([[10.0, -20.0, 400.0], [-55.0, 30.0, 650.0], [0.0, 0.0, 300.0]])
    expected, _ = cv2.projectPoints(
        points, np.zeros(3), np.zeros(3), camera.camera_matrix, np.array(camera.distortion))
    np.testing.assert_allclose(camera.project(points), expected.reshape(-1, 2), atol=1e-9)
    # A single point may come flat; one behind the camera gives NaN.
    assert camera.project(points[0]).shape == (1, 2)
    assert np.isnan(camera.project([0.0, 0.0, -1.0])).all()


def test_undistort_and_unproject_invert_project(rig):
    camera = rig.right
    points = np.array([[10.0, -20.0, 400.0], [-55.0, 30.0, 650.0]])
    pixels = camera.project(points)
    normalised = camera.undistort_points(pixels)
    np.testing.assert_allclose(normalised, points[:, :2] / points[:, 2:], atol=1e-9)
    rays = camera.unproject(pixels)
    np.testing.assert_allclose(rays, points / np.linalg.norm(points, axis=1, keepdims=True),
                               atol=1e-9)
    opencv = cv2.undistortPoints(pixels.reshape(-1, 1, 2), camera.camera_matrix,
                                 np.array(camera.distortion)).reshape(-1, 2)
    np.testing.assert_allclose(normalised, opencv, atol=1e-4)


def test_rig_round_trips_through_its_file(rig, tmp_path):
    path = str(tmp_path / "copy.yaml")
    stereotrack.write_rig(path, rig, rms_px=0.25)
    copy = stereotrack.read_rig(path)
    np.testing.assert_allclose(copy.left.camera_matrix, rig.left.camera_matrix)
    np.testing.assert_allclose(copy.left_from_right, rig.left_from_right, atol=1e-12)
    assert copy.image_size == rig.image_size
    loaded = stereotrack.load_calibration(path)
    assert loaded["rms_px"] == 0.25 and loaded["camera"] is None
    assert loaded["format"] == "opencv"
    # OpenCV reads the same file: R, T are right_from_left.
    storage = cv2.FileStorage(path, cv2.FILE_STORAGE_READ)
    np.testing.assert_allclose(storage.getNode("R").mat(), rig.right_from_left[:3, :3], atol=1e-12)
    np.testing.assert_allclose(storage.getNode("T").mat().ravel(), rig.right_from_left[:3, 3],
                               atol=1e-9)


def test_timing_is_read_and_set(rig):
    assert rig.timing.synchronised
    rig.timing = stereotrack.RigTiming(time_offset_s=0.012, readout_left_s=0.02)
    assert rig.timing.time_offset_s == 0.012 and not rig.timing.synchronised
    with pytest.raises(stereotrack.Error, match="readout"):
        stereotrack.RigTiming(readout_left_s=2.0)


def test_triangulation_finds_the_projected_points(rig):
    points = np.array([[10.0, -20.0, 400.0], [-55.0, 30.0, 650.0]])
    right_from_left = rig.right_from_left
    in_right = points @ right_from_left[:3, :3].T + right_from_left[:3, 3]
    left_px, right_px = rig.left.project(points), rig.right.project(in_right)
    for method in ("optimal", "midpoint", "dlt", "iterative-dlt"):
        np.testing.assert_allclose(rig.triangulate(left_px, right_px, method=method), points,
                                   atol=1e-6)
    np.testing.assert_allclose(rig.epipolar_distance_px(left_px, right_px), 0, atol=1e-6)
    with pytest.raises(ValueError, match="triangulation|optimal"):
        rig.triangulate(left_px, right_px, method="best")


def test_rectification_is_opencvs(rig):
    rectification = stereotrack.rectify(rig)
    r1, r2, p1, p2, q, _, _ = cv2.stereoRectify(
        rig.left.camera_matrix, np.array(rig.left.distortion), rig.right.camera_matrix,
        np.array(rig.right.distortion), rig.image_size, rig.right_from_left[:3, :3],
        rig.right_from_left[:3, 3], flags=cv2.CALIB_ZERO_DISPARITY, alpha=0)
    np.testing.assert_allclose(rectification.r1, r1, atol=1e-9)
    np.testing.assert_allclose(rectification.p2, p2, atol=1e-6)
    w, h = rig.image_size
    left = np.full((h, w, 3), 128, np.uint8)
    out_left, out_right = stereotrack.rectify_images(rig, left, left)
    assert out_left.shape == (h, w, 3) and out_right.dtype == np.uint8


def test_bad_input_raises_with_the_librarys_message(rig, tmp_path):
    with pytest.raises(stereotrack.Error, match="nothing.yaml"):
        stereotrack.read_rig(str(tmp_path / "nothing.yaml"))
    with pytest.raises(stereotrack.UsageError, match="Nx3"):
        rig.left.project(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="rigid transform"):
        stereotrack.StereoRig(rig.left, rig.right, np.ones((4, 4)))
    assert issubclass(stereotrack.UsageError, stereotrack.Error)
    assert issubclass(stereotrack.Error, RuntimeError)
