"""`relviz` opens the window; `relviz gui --screenshot` saves the real window and exits;
`--measure-fps` plays the step and reports."""

import re
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from relviz import cli


def test_no_command_and_gui_both_open_the_window(monkeypatch):
    calls = []
    monkeypatch.setattr("relviz.gui.app.run", lambda *args, **kwargs: calls.append((args, kwargs)) or 0)
    assert cli.main([]) == 0
    assert cli.main(["gui", "--lesson", "02_light_bending", "--step", "2", "--size", "900x600"]) == 0
    assert calls[0] == ((None,), {"lesson": None, "step": None, "size": None, "screenshot": None,
                                  "measure_fps": None, "present": False, "full_resolution": False,
                                  "divided": False, "labels": False, "language": None})
    assert calls[1][1]["lesson"] == "02_light_bending" and calls[1][1]["step"] == 2
    assert calls[1][1]["size"] == (900, 600)
    assert cli.main(["gui", "--full-resolution"]) == 0 and calls[2][1]["full_resolution"] is True
    assert cli.main(["gui", "--divided", "--labels"]) == 0 and calls[3][1]["divided"] and calls[3][1]["labels"]


def test_bad_lesson_or_step_is_an_error_naming_the_option(capsys):
    assert cli.main(["gui", "--lesson", "no_such_lesson"]) == 2
    assert "--lesson" in capsys.readouterr().err
    assert cli.main(["gui", "--lesson", "02_light_bending", "--step", "99"]) == 2
    assert "--step: 02_light_bending has steps 1 to" in capsys.readouterr().err


def test_screenshot_of_the_real_window(tmp_path):
    out = tmp_path / "window.png"
    done = subprocess.run([sys.executable, "-m", "relviz.cli", "gui", "--lesson", "02_light_bending", "--step", "2",
                           "--size", "960x640", "--screenshot", str(out)], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    with Image.open(out) as image:
        assert image.size == (960, 640)
        pixels = np.asarray(image.convert("RGB")).reshape(-1, 3)
    assert len(np.unique(pixels, axis=0)) > 1000  # the view, the plots and the text: not a blank window


def test_the_window_opens_within_the_screen():
    """On a 1280×800 laptop or a 1024×768 projector the first window fits the screen; on a large
    screen it opens at its full size."""
    from PySide6.QtCore import QSize

    from relviz.gui.app import OPENING_SIZE, opening_size

    assert opening_size(QSize(1280, 800)) == (1280, 800)
    assert opening_size(QSize(1024, 740)) == (1024, 740)
    assert opening_size(QSize(3840, 2160)) == OPENING_SIZE
    assert opening_size(QSize(1920, 700)) == (OPENING_SIZE[0], 700)


@pytest.mark.parametrize("full_resolution", [False, True])
def test_measure_fps_plays_the_step_and_says_what_the_frames_drew(full_resolution):
    """Issue 9: the moving frames draw the scene's own stars (lesson 09: to V 8; the preview used to
    cut them to V 5), and the report says so beside the rate, the drawing time and the resolution;
    with --full-resolution every frame is drawn at 100 % (this machine draws the plunge in more than
    the preview's budget, so the view would otherwise lower it)."""
    done = subprocess.run([sys.executable, "-m", "relviz", "gui", "--lesson", "09_radial_plunge", "--step", "4",
                           "--measure-fps", "8"] + ["--full-resolution"] * full_resolution,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    found = re.fullmatch(r"8 frames of a 800×600 view in a \d+×\d+ window while the scene moves: [\d.]+ fps "
                         r"\(drawing the view: \d+ ms a frame on average, at (\d+)% resolution, stars to V 8\)",
                         done.stdout.strip())
    assert found, done.stdout
    if full_resolution:
        assert found.group(1) == "100"


def test_the_screenshot_paints_the_view_where_the_window_shows_it(qtbot, window, grab, as_array):
    """The view is a native OpenGL window, which QWidget.grab leaves out (its place comes back as
    the bare widget): the window's image paints the view in, the same pixels as its framebuffer."""
    from PySide6.QtCore import QPoint

    from relviz.gui.app import window_image

    view = window.viewport
    frames = []
    view.frame_drawn.connect(frames.append)
    view.update()
    qtbot.waitUntil(lambda: bool(frames) and frames[-1].full_quality, timeout=30000)  # not a scaled preview
    corner = view.mapTo(window, QPoint(0, 0))
    place = np.s_[corner.y(): corner.y() + view.height(), corner.x(): corner.x() + view.width()]
    drawn = grab(view).astype(int)
    assert np.abs(as_array(window_image(window).toImage())[place] - drawn).max() == 0
    assert np.abs(as_array(window.grab().toImage())[place] - drawn).mean() > 20
