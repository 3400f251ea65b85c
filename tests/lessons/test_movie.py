"""``relviz lessons`` and ``relviz lesson NAME``: the list, a tiny movie read back frame by frame,
PNG frames that reopen as their scenes, and one-line errors that name the argument."""

import math
import textwrap

import imageio_ffmpeg
import numpy as np
import pytest

from relviz.cli import main
from relviz.teaching.lessons import Lesson, lesson_names, load_lesson
from relviz.movie import CAPTION_BAND, HOLD_SECONDS, STILL_SECONDS, frame_count
from relviz.render.png import read_png_scene

FPS = 8.0
ANIMATION_SECONDS = 1.0

LESSON = f"""\
title = "Speeding up"
summary = "A tiny lesson for the movie tests."

[scene]
spacetime = {{ mass = 0.0 }}
observer = {{ motion = "uniform", speed = 0.0 }}
camera = {{ look = "forward", fov = 90.0 }}
render = {{ supersample = 1 }}

[[step]]
text = "At rest."

[[step]]
text = "From rest to half the speed of light."
animate = {{ key = "observer.speed", from = 0.0, to = 0.5, seconds = {ANIMATION_SECONDS} }}
"""


@pytest.fixture()
def lesson_file(tmp_path):
    path = tmp_path / "speeding_up.toml"
    path.write_text(textwrap.dedent(LESSON), encoding="utf-8")
    return path


def expected_frames():
    """A still step is held STILL_SECONDS; an animation gives ceil(seconds·fps) + 1 frames, both ends,
    its first held HOLD_SECONDS more."""
    return round(STILL_SECONDS * FPS) + round(HOLD_SECONDS * FPS) + math.ceil(ANIMATION_SECONDS * FPS) + 1


def test_lessons_lists_every_shipped_lesson(capsys):
    assert main(["lessons"]) == 0
    out = capsys.readouterr().out
    for name in lesson_names():
        lesson = load_lesson(name)
        assert f"{name}  ({len(lesson.steps)} steps)  {lesson.title}" in out
        assert lesson.summary in out


def test_frame_count_of_still_and_animated_steps(lesson_file):
    lesson = Lesson.load(lesson_file)
    assert frame_count(lesson, [1, 2], FPS) == expected_frames()
    assert frame_count(lesson, [2], FPS) == len(list(lesson.steps[1].frames(FPS))) + round(HOLD_SECONDS * FPS)


def test_movie_has_the_frames_of_its_steps(lesson_file, tmp_path, capsys, offscreen_gl):  # noqa: F811
    movie = tmp_path / "out.mp4"
    assert main(["lesson", str(lesson_file), "--movie", str(movie), "--size", "32x24", "--fps", f"{FPS:g}"]) == 0
    frames, seconds = imageio_ffmpeg.count_frames_and_secs(str(movie))
    assert frames == expected_frames() == 2 * FPS + FPS + 9  # 2 s held, then 1 s held and 1 s animated
    assert seconds == pytest.approx(frames / FPS, abs=0.2)
    reader = imageio_ffmpeg.read_frames(str(movie))
    assert next(reader)["size"] == (32, 24)
    first = np.frombuffer(next(reader), dtype=np.uint8).reshape(24, 32, 3)
    assert first.mean() > 20  # the checkerboard, not a black frame
    captured = capsys.readouterr()
    assert f"{expected_frames()}/{expected_frames()} frames" in captured.err  # the progress bar


def test_frames_carry_their_scenes(lesson_file, tmp_path, offscreen_gl):  # noqa: F811
    folder = tmp_path / "frames"
    assert main(["lesson", str(lesson_file), "--frames", str(folder), "--size", "16x12", "--fps", f"{FPS:g}",
                 "--steps", "2"]) == 0
    paths = sorted(folder.glob("frame_*.png"))
    lesson = Lesson.load(lesson_file)
    animation = list(lesson.steps[1].frames(FPS))
    expected = animation[:1] * round(HOLD_SECONDS * FPS) + animation  # the first frame held, then the motion
    assert len(paths) == len(expected)
    for path, scene in zip(paths, expected):
        assert read_png_scene(path) == scene
    assert read_png_scene(paths[-1]).observer.speed == 0.5


@pytest.mark.parametrize("argv, named", [
    (["lesson", "no_such_lesson", "--movie", "x.mp4"], "no_such_lesson"),
    (["lesson", "09_radial_plunge", "--movie", "x.mp4", "--size", "big"], "size"),
    (["lesson", "09_radial_plunge", "--movie", "x.mp4", "--size", "33x24"], "size"),
    (["lesson", "09_radial_plunge", "--movie", "x.mp4", "--steps", "9"], "steps"),
    (["lesson", "09_radial_plunge", "--movie", "x.mp4", "--steps", "two"], "steps"),
    (["lesson", "09_radial_plunge", "--movie", "x.mp4", "--steps", ""], "steps"),  # not: every step
    (["lesson", "09_radial_plunge", "--movie", "x.mp4", "--fps", "1e-300"], "fps"),  # not: ffmpeg's failure
    (["lesson", "09_radial_plunge", "--movie", "x.mp4", "--fps", "0"], "fps"),
    (["lesson", "09_radial_plunge"], "movie"),
])
def test_bad_arguments_are_one_line_naming_the_argument(argv, named, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and named in error[0]
    assert not (tmp_path / "x.mp4").exists()


def frame_images(folder):
    from PIL import Image

    return [np.asarray(Image.open(path).convert("RGB")).astype(int) for path in sorted(folder.glob("frame_*.png"))]


def test_frames_carry_the_step_title_and_hold_before_the_motion(lesson_file, tmp_path, offscreen_gl):  # noqa: F811
    titled, bare = tmp_path / "titled", tmp_path / "bare"
    common = ["lesson", str(lesson_file), "--size", "192x144", "--fps", f"{FPS:g}", "--hold", "0.5"]
    assert main(common + ["--frames", str(titled)]) == 0
    assert main(common + ["--frames", str(bare), "--captions", "none"]) == 0
    frames, plain = frame_images(titled), frame_images(bare)
    still, held = round(STILL_SECONDS * FPS), round(0.5 * FPS)
    assert len(frames) == len(plain) == still + held + math.ceil(ANIMATION_SECONDS * FPS) + 1
    band = round(144 * CAPTION_BAND)
    for image, view in zip(frames, plain):
        assert np.array_equal(image[band:], view[band:])  # the view below the band is untouched
        assert np.abs(image[:band] - view[:band]).max() > 100  # bright title letters on the shaded band
    first_of_step_2 = still
    assert (np.abs(frames[still - 1][:band] - frames[first_of_step_2][:band]).max() > 100)  # "Step 1" vs "Step 2"
    assert np.array_equal(plain[still - 1][band:], plain[first_of_step_2][band:])  # speed 0 at both: same view
    hold = frames[first_of_step_2: first_of_step_2 + held + 1]
    assert all(np.array_equal(image, hold[0]) for image in hold)  # the held first frame
    assert not np.array_equal(plain[first_of_step_2 + held + 1], plain[first_of_step_2])  # then it moves
    assert read_png_scene(sorted(titled.glob("frame_*.png"))[first_of_step_2 + held]).observer.speed == 0.0
