"""The presentation mode: F5 (View ▸ Present, ``relviz gui --present``) shows the view alone with
the step's caption; the keys of a presentation clicker step through the lesson; B blanks; Esc leaves."""

from __future__ import annotations

import re
from html import escape
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication

from relviz.teaching.glossary import keep_together

LESSON = "05_multiple_images"


@pytest.fixture
def lesson_window(qtbot, window):
    """The test window on a lesson's first step, active (its shortcuts fire)."""
    window.lesson_panel.show_lesson(LESSON, 0)
    window.activateWindow()
    qtbot.waitActive(window)
    return window


def press(qtbot, window, key) -> None:
    qtbot.keyClick(window.focusWidget() or window, key)
    QApplication.processEvents()


def shown(text: str) -> str:
    """A caption's words as its rich text holds them (escaped, kept together as the narration is)."""
    return keep_together(escape(text))


def coverage(window) -> float:
    view = window.viewport
    return view.width() * view.height() / (window.width() * window.height())


def test_f5_presents_the_view_alone_with_the_steps_caption_and_esc_leaves(qtbot, lesson_window):
    window = lesson_window
    assert coverage(window) < 0.85  # the panels take their share
    press(qtbot, window, Qt.Key.Key_F5)
    assert window.presenting and window.present_action.isChecked()
    qtbot.waitUntil(lambda: coverage(window) >= 0.85, timeout=5000)
    assert not window.menuBar().isVisible() and not window.statusBar().isVisible()
    assert not any(dock.isVisible() for dock in window.docks.values())
    caption = window.view_area.caption
    step = window.lesson_panel.lesson.steps[0]
    assert caption.isVisible() and shown(step.title) in caption.text()
    assert window.viewport.geometry().contains(caption.geometry())  # over the view, not beside it
    press(qtbot, window, Qt.Key.Key_C)
    assert not caption.isVisible()
    press(qtbot, window, Qt.Key.Key_C)
    assert caption.isVisible()
    press(qtbot, window, Qt.Key.Key_Escape)
    assert not window.presenting and not window.present_action.isChecked()
    assert window.menuBar().isVisible() and not caption.isVisible()
    assert window.docks["Lesson"].toggleViewAction().isChecked()


@pytest.mark.parametrize("forward, back", [(Qt.Key.Key_PageDown, Qt.Key.Key_PageUp),
                                            (Qt.Key.Key_Right, Qt.Key.Key_Left),
                                            (Qt.Key.Key_Space, Qt.Key.Key_PageUp)])
def test_clicker_keys_step_through_the_lesson_and_the_caption_follows(qtbot, lesson_window, forward, back):
    window = lesson_window
    window.present_action.trigger()
    steps = window.lesson_panel.lesson.steps
    press(qtbot, window, forward)
    assert window.lesson_panel.step_index == 1
    assert shown(steps[1].title) in window.view_area.caption.text()
    assert window.model.scene == steps[1].scene_at(0.0)
    assert not window.player.playing  # Space steps while presenting; it does not play proper time
    press(qtbot, window, back)
    assert window.lesson_panel.step_index == 0
    assert shown(steps[0].title) in window.view_area.caption.text()
    press(qtbot, window, back)  # before the first step: stays
    assert window.lesson_panel.step_index == 0


def test_b_blanks_the_screen_while_presenting_and_looks_backward_otherwise(qtbot, lesson_window):
    window = lesson_window
    look = window.model.scene.camera.look
    window.present_action.trigger()
    press(qtbot, window, Qt.Key.Key_B)
    blank = window.view_area.blank
    assert blank.isVisible() and blank.geometry() == window.view_area.rect()
    assert window.model.scene.camera.look == look  # B is the blank key here, not "look backward"
    press(qtbot, window, Qt.Key.Key_B)
    assert not blank.isVisible()
    press(qtbot, window, Qt.Key.Key_Escape)
    press(qtbot, window, Qt.Key.Key_B)
    assert window.model.scene.camera.look == "backward" and not blank.isVisible()


def test_the_view_paints_the_caption_and_the_blank_screen_over_itself(qtbot, lesson_window, grab):
    """The view is a native window, over every widget: the caption and the blank screen, widgets
    under it, are painted by the view itself (the caption's white text at its place, then black)."""
    window = lesson_window
    window.present_action.trigger()
    caption = window.view_area.caption
    qtbot.waitUntil(lambda: caption.isVisible() and coverage(window) >= 0.85, timeout=5000)
    image = grab(window.viewport).astype(int)
    top_left = caption.geometry().topLeft() - window.viewport.geometry().topLeft()
    inside = image[top_left.y(): top_left.y() + caption.height(), top_left.x(): top_left.x() + caption.width()]
    above = image[: top_left.y()]
    white = lambda pixels: float((pixels.min(axis=2) > 200).mean())  # noqa: E731
    assert white(inside) > 0.01 > white(above)  # the text, and none of it where there is no caption
    press(qtbot, window, Qt.Key.Key_B)
    assert grab(window.viewport).max() == 0
    press(qtbot, window, Qt.Key.Key_B)
    assert grab(window.viewport).max() > 100


def test_present_screenshot_is_the_view_with_its_caption(tmp_path):
    out = tmp_path / "present.png"
    done = subprocess.run([sys.executable, "-m", "relviz", "gui", "--lesson", LESSON, "--step", "2", "--present",
                           "--size", "1024x768", "--screenshot", str(out)], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    found = re.search(r"the view (\d+)×(\d+)", done.stdout)
    assert found, done.stdout
    assert int(found[1]) * int(found[2]) >= 0.85 * 1024 * 768
    with Image.open(out) as image:
        assert image.size == (1024, 768)
        pixels = np.asarray(image.convert("RGB")).astype(int)
    caption_band = pixels[-200:, 40:-40]
    assert (caption_band.min(axis=2) > 200).mean() > 0.01  # the caption's white text over the view
