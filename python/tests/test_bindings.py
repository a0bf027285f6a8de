"""The bindings no pipeline comparison reaches: constructors, files, fields."""

import cv2
import numpy as np
import pytest

import stereotrack


@pytest.fixture(scope="module")
def scene(scenes):
    return scenes("pen", frames=50, seed=8, timestamp_jitter_s=0.002, right_fps=29.5)


def test_cameras_from_opencv_and_their_files(tmp_path):
    k = np.array([[800.0, 0, 320], [0, 810, 240], [0, 0, 1]])
    camera = stereotrack.Camera.from_opencv(k, [-0.2, 0.05, 0.001, -0.002, 0.01], (640, 480))
    assert (camera.width, camera.height, camera.image_size) == (640, 480, (640, 480))
    same = stereotrack.Camera(640, 480, list(camera.params))
    np.testing.assert_array_equal(same.camera_matrix, k)
    pixels = np.array([[10.0, 20.0], [600.0, 400.0]])
    ideal = camera.undistort_pixels(pixels)
    expected = cv2.undistortPoints(pixels.reshape(-1, 1, 2), k, np.array(camera.distortion),
                                   P=k).reshape(-1, 2)
    np.testing.assert_allclose(ideal, expected, atol=1e-3)
    stereotrack.write_camera(str(tmp_path / "camera.yaml"), camera, 0.3)
    read = stereotrack.read_camera(str(tmp_path / "camera.yaml"))
    assert read.params == camera.params
    assert stereotrack.load_calibration(str(tmp_path / "camera.yaml"))["rig"] is None
    with pytest.raises(stereotrack.Error):
        stereotrack.Camera(0, 480, list(camera.params))


def test_rig_geometry_and_rectification(scene):
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    e, f = rig.essential_matrix, rig.fundamental_matrix
    kl, kr = rig.left.camera_matrix, rig.right.camera_matrix
    np.testing.assert_allclose(f / f[2, 2],
                               (np.linalg.inv(kr).T @ e @ np.linalg.inv(kl)) /
                               (np.linalg.inv(kr).T @ e @ np.linalg.inv(kl))[2, 2], rtol=1e-9)
    r = stereotrack.rectify(rig, alpha=1.0)
    for matrix, shape in ((r.r1, (3, 3)), (r.r2, (3, 3)), (r.p1, (3, 4)), (r.p2, (3, 4)),
                          (r.q, (4, 4))):
        assert matrix.shape == shape
    np.testing.assert_allclose(r.r2 @ r.r2.T, np.eye(3), atol=1e-12)
    assert r.image_size == rig.image_size and 0 < r.valid_area_fraction <= 1
    assert len(r.valid_left) == len(r.valid_right) == 4
    timing = stereotrack.RigTiming(0.01, 0.02, 0.03, clock_drift_ppm=50.0)
    assert (timing.readout_left_s, timing.readout_right_s) == (0.02, 0.03)
    assert timing.clock_drift_ppm == 50.0 and not timing.synchronised
    with pytest.raises(AttributeError):
        timing.readout_left_s = 0.0  # a new RigTiming is assigned, so it is checked


def test_sources_say_what_they_are_and_carry_each_cameras_stamps(scene):
    source = stereotrack.open_stereo(str(scene / "left"), str(scene / "right"))
    frames = list(source)
    assert "left" in source.description
    # A free-running right camera: paired by time, each frame with the right's own stamp.
    assert all(f.right_time_s is not None for f in frames)
    assert any(f.right_time_s != f.time_s for f in frames)
    assert all(abs(f.right_time_s - f.time_s) < 0.5 / 29.5 + 0.01 for f in frames)
    mono = stereotrack.open_frames(str(scene / "left"))
    assert "left" in mono.description and mono.num_frames == 50


def test_pen_files_and_a_known_surface(scene, tmp_path):
    pen = stereotrack.read_pen(str(scene / "pen.yaml"))
    pen.tip_offset_mm = 1.5
    stereotrack.write_pen(str(tmp_path / "pen.yaml"), pen)
    read = stereotrack.read_pen(str(tmp_path / "pen.yaml"))
    assert read.tip_offset_mm == 1.5
    assert read.green_start_mm < read.green_end_mm <= read.yellow_start_mm < read.yellow_end_mm
    default = stereotrack.PenDescription()
    default.green_end_mm = default.green_start_mm - 1
    with pytest.raises(stereotrack.Error, match="green"):
        stereotrack.write_pen(str(tmp_path / "bad.yaml"), default)
    assert not (tmp_path / "bad.yaml").exists()
    surface = stereotrack.WritingSurface()
    assert surface.why_no_plane  # says why: no tips yet
    plane = stereotrack.Plane([0, 0, 2], -600)
    assert plane.d == -300 and list(plane.normal) == [0, 0, 1]
    fixed = stereotrack.WritingSurface(plane=plane)
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    tracker = stereotrack.PenTracker(rig, pen)
    results = [tracker.process(f) for f in stereotrack.open_stereo(str(scene / "left"),
                                                                   str(scene / "right"))]
    found = next(r for r in results if r.found)
    rows = fixed.add(found)
    assert len(rows) == 1 and rows[0].surface_known and fixed.why_no_plane == ""
    # Height is measured towards the cameras: a plane at z = 300 mm, the tip nearer.
    assert rows[0].height_mm == pytest.approx(300 - rows[0].pen.tip_mm[2])


def test_boards_and_calibration_fields(scenes):
    board = stereotrack.Board("chessboard:9x6:25")
    assert board.inner_corners == (9, 6) and board.square_mm == 25 and str(board).startswith(
        "chessboard")
    folder = scenes("calibration", frames=6, seed=6, mono=True)
    detector = stereotrack.BoardDetector(board, subpix_window=5)
    observations = [detector.detect(f.image) for f in stereotrack.open_frames(str(folder / "cam"))]
    found = [o for o in observations if o.found]
    assert found and sorted(found[0].ids) == list(range(54))
    truth = stereotrack.read_camera(str(folder / "camera.yaml"))
    result = stereotrack.calibrate_camera(observations, board, truth.image_size,
                                          max_view_error_px=0)
    assert isinstance(result.camera, stereotrack.Camera)
    assert len(result.std_dev) == 12 and result.std_dev[0] > 0
    assert all(v.num_points == 54 for v in result.views)
    assert result.camera.params[0] == pytest.approx(truth.params[0], rel=0.01)


def test_render_says_what_it_renders():
    scene = stereotrack.render("markerpen", frames=2, seed=1)
    assert scene.mono and scene.fps == 30 and "motion" in scene.description
    assert scene.truth_columns[:2] == ["frame", "time_s"]
    assert scene.camera.width == scene.rig.left.width
    frame = scene[0]
    assert frame["right"] is None and frame["left"].shape[:2] == (scene.camera.height,
                                                                 scene.camera.width)
    assert isinstance(scene, stereotrack.SimulatedScene)


def test_result_classes_are_the_modules():
    for name in ("ArmCommand", "BallResult", "FoundPlane", "FrameSource", "GoalDescription",
                 "HandwritingRow", "MarkerPenModel", "MarkerPenResult", "MonoCalibration",
                 "PenResult", "PlanesResult", "Rectification", "StereoCalibration",
                 "StereoFrame", "StereoSource", "ViewReport"):
        cls = getattr(stereotrack, name)
        assert cls.__doc__, name
        with pytest.raises(TypeError):
            cls()  # made by the library only
