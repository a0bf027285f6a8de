"""PlanesPipeline against `stereotrack planes` on the same pairs."""

import numpy as np
import pytest

import stereotrack
from conftest import number, read_csv, run_binary


def test_finds_the_planes_the_command_line_finds(scenes, tmp_path):
    scene = scenes("planes", frames=2, seed=1)
    out = tmp_path / "planes.csv"
    run_binary("planes", "--input", scene, "--out", out)
    cli = read_csv(out)
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    pipeline = stereotrack.PlanesPipeline(rig)
    results = pipeline.process_many(stereotrack.open_stereo(str(scene / "left"),
                                                            str(scene / "right")))
    planes = [(r.frame, p) for r in results for p in r.planes]
    assert len(planes) == len(cli) >= 2
    for (frame, plane), row in zip(planes, cli):
        assert frame == int(row["frame"]) and plane.id == int(row["plane_id"])
        assert list(plane.normal) == [number(row[k]) for k in ("nx", "ny", "nz")]
        assert plane.d_mm == number(row["d_mm"]) and plane.kind == row["class"]
        assert plane.inliers == int(row["inliers"])
        assert [plane.area_mm2, plane.rms_mm] == [number(row["area_mm2"]), number(row["rms_mm"])]
        assert plane.hull_mm.shape[1] == 3 and len(plane.hull_mm) >= 3
        np.testing.assert_allclose(plane.plane.signed_distance(plane.hull_mm), 0, atol=1e-6)
    first = results[0]
    n = len(first.hamming)
    assert first.left_px.shape == first.right_px.shape == (n, 2) and first.points_mm.shape == (n, 3)
    assert first.triangulated.dtype == bool and first.sigma_mm.shape == (n,)
    assert first.keypoints_right > 0 and 0 < first.matching_sigma_px < 1
    assert (first.sigma_mm[first.triangulated] > 0).all()
    # The true rig: the matches centred on their epipolar lines (README: median -0.007 px).
    assert first.epipolar_px.shape == (n,) and abs(np.median(first.epipolar_px)) < 0.05
    on_plane = first.plane_index == 0
    assert on_plane.sum() == first.planes[0].inliers
    distances = first.planes[0].plane.signed_distance(first.points_mm[on_plane])
    assert np.abs(distances).max() < 50


def test_options_are_the_command_lines(scenes):
    scene = scenes("planes", frames=2, seed=1)
    rig = stereotrack.read_rig(str(scene / "rig.yaml"))
    frame = next(iter(stereotrack.open_stereo(str(scene / "left"), str(scene / "right"))))
    few = stereotrack.PlanesPipeline(rig, features=300, max_planes=1, subpixel=False,
                                     triangulation="midpoint").process(frame)
    assert len(few.planes) <= 1 and few.keypoints_left <= 300
    with pytest.raises(stereotrack.UsageError, match="triangulation|optimal"):
        stereotrack.PlanesPipeline(rig, triangulation="best")
    with pytest.raises(stereotrack.Error):
        stereotrack.PlanesPipeline(rig, band_px=-1)
