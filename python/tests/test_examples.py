"""examples/python/ and the README's first Python example run as written."""

import os
import pathlib
import re
import subprocess
import sys

import pytest

import stereotrack

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples" / "python"


def run(*args, cwd):
    done = subprocess.run([sys.executable, *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, env={**os.environ, "MPLBACKEND": "Agg"})
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


def test_pen_handwriting_plots_the_strokes(tmp_path):
    out = run(EXAMPLES / "pen_handwriting.py", "--frames", 90, "--out", "hw.png", cwd=tmp_path)
    found, frames = map(int, re.search(r"pen found in (\d+) of (\d+) frames", out).groups())
    assert frames == 90 and found >= 85
    assert (tmp_path / "hw.png").stat().st_size > 10000


def test_calibrate_rig_finds_the_rendering_rig(tmp_path):
    out = run(EXAMPLES / "calibrate_rig.py", cwd=tmp_path)
    baseline = float(re.search(r"baseline ([\d.]+) mm", out).group(1))
    truth = float(re.search(r"true baseline ([\d.]+) mm", out).group(1))
    assert abs(baseline - truth) < 0.01 * truth
    assert stereotrack.read_rig(str(tmp_path / "rig.yaml")).baseline_mm == pytest.approx(
        baseline, abs=0.01)
    assert (tmp_path / "coverage.png").exists()


def test_live_pen_loops_over_two_live_sources(tmp_path, scenes):
    scene = scenes("pen", frames=1, seed=1)
    width, height = stereotrack.read_rig(str(scene / "rig.yaml")).image_size
    camera = (f"gst:videotestsrc is-live=true num-buffers=8 ! video/x-raw,width={width},"
              f"height={height},framerate=30/1")
    out = run(EXAMPLES / "live_pen.py", "--rig", scene / "rig.yaml", "--left", camera,
              "--right", camera, cwd=tmp_path)
    pairs = int(re.search(r"(\d+) pairs in", out).group(1))
    assert 6 <= pairs <= 8


def test_readme_first_example_runs_as_written(tmp_path):
    readme = (REPO / "README.md").read_text()
    section = readme.split("### A first Python example", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    (tmp_path / "first.py").write_text(code)
    out = run(tmp_path / "first.py", cwd=tmp_path)
    found, frames, rms = re.search(r"pen found in (\d+) of (\d+) frames, tip RMS ([\d.]+) mm",
                                   out).groups()
    # What the README says it prints.
    assert f"pen found in {found} of {frames} frames, tip RMS {rms} mm" in readme
