"""Frame sources as iterators: the pixels and times the command line reads."""

import csv
import gc

import cv2
import numpy as np
import pytest

import stereotrack


@pytest.fixture(scope="module")
def scene(scenes):
    return scenes("pen", frames=6, seed=4, drop_rate=0.34)


def test_image_folders_give_the_files_pixels_and_times(scene):
    source = stereotrack.open_stereo(str(scene / "left"), str(scene / "right"),
                                     deliver_unpaired=True)
    assert len(source) == 6 and source.num_frames == 6
    frames = list(source)
    assert [f.index for f in frames] == list(range(6))
    with open(scene / "left" / "timestamps.csv") as f:
        times = {int(r["frame"]): float(r["time_s"]) for r in csv.DictReader(f)}
    missing = 0
    for frame in frames:
        left, right, time_s = frame
        for side, image, name in (("left", left, frame.left_name), ("right", right,
                                                                    frame.right_name)):
            if image is None:
                missing += 1
                continue
            assert name.endswith(f"{side}/{frame.index:06d}.png")
            np.testing.assert_array_equal(image, cv2.imread(name))
            assert image.dtype == np.uint8 and image.flags["C_CONTIGUOUS"]
        if left is not None:
            assert time_s == times[frame.index]
    # --drop-rate took frames off one side; they come with that side None, not left out.
    assert missing > 0 and len(source.unpaired) == missing


def test_images_are_handed_out_without_a_copy(scene):
    frame = next(iter(stereotrack.open_stereo(str(scene / "left"), str(scene / "right"))))
    # Each access wraps the frame's own pixels: two arrays over one buffer.
    assert np.shares_memory(frame.left, frame.left)
    assert not frame.left.flags["OWNDATA"]


def test_images_outlive_their_source(scene):
    frames = list(stereotrack.open_stereo(str(scene / "left"), str(scene / "right")))
    gc.collect()
    kept = [f.left for f in frames if f.left is not None]
    del frames
    gc.collect()
    assert all(image.sum() > 0 for image in kept)


def test_one_camera_and_bad_sources(scene):
    frames = list(stereotrack.open_frames(str(scene / "left"), fps=10))
    assert frames and all(f.image.ndim == 3 for f in frames)
    grey = next(iter(stereotrack.open_frames(str(scene / "left"), grayscale=True)))
    assert grey.image.ndim == 2
    with pytest.raises(stereotrack.Error, match="no_such_folder"):
        stereotrack.open_stereo(str(scene / "no_such_folder"), str(scene / "right"))
    with pytest.raises(stereotrack.Error, match="fps"):
        stereotrack.open_frames(str(scene / "left"), fps=0)


def test_gstreamer_test_source_runs_as_a_live_camera():
    source = stereotrack.open_frames(
        "gst:videotestsrc num-buffers=5 pattern=ball ! video/x-raw,width=64,height=48,framerate=30/1")
    frames = list(source)
    assert source.num_frames is None
    assert len(frames) == 5 and frames[0].image.shape == (48, 64, 3)
    assert all(b.time_s >= a.time_s for a, b in zip(frames, frames[1:]))
