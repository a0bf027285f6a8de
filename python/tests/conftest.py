"""Fixtures of the stereotrack module's tests: simulated scenes (rendered once per test file by
the module's own simulate) and the command-line binary to compare with."""

import csv
import os
import subprocess

import pytest

import stereotrack

BINARY = os.environ.get("STEREOTRACK_BINARY", "")
DATA_DIR = os.environ.get("STEREOTRACK_DATA_DIR", "")


def run_binary(*args):
    """Runs the stereotrack binary; returns its stdout (fails the test on a non-zero exit)."""
    if not BINARY:
        pytest.skip("STEREOTRACK_BINARY is not set (ctest sets it)")
    done = subprocess.run([BINARY, "-v", "0", *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(cell):
    """A CSV cell as the float it was written from (the writer prints the shortest text that
    reads back as the same double, so equal floats mean equal bits)."""
    return float(cell) if cell != "" else None


@pytest.fixture(scope="module")
def scenes(tmp_path_factory):
    """Renders a scene on first use: scenes("pen", frames=40, seed=3) -> its folder."""
    made = {}

    def make(scene, **options):
        key = (scene, tuple(sorted(options.items())))
        if key not in made:
            folder = tmp_path_factory.mktemp(scene)
            stereotrack.simulate(scene, str(folder), **options)
            made[key] = folder
        return made[key]

    return make
