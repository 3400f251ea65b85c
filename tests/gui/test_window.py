"""The window's panels: effects in teaching order with "next effect", the time slider and player,
the observer readouts, lessons, plots in step with the view, files, and refusals that never crash."""

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from relviz.teaching.glossary import narration_html
from relviz.gui.effects_panel import EFFECT_NAMES
from relviz.gui.lesson_panel import LINK_COLOUR, shipped_lesson
from relviz.teaching.lessons import DEFAULT_LESSON, DEFAULT_STEP, lesson_names
from relviz.render.png import read_png_scene
from relviz.scene import EFFECT_ORDER, Scene


def test_effect_switches_are_in_teaching_order_and_next_turns_them_on_one_at_a_time(window):
    panel = window.effects_panel
    assert list(panel.switches) == list(EFFECT_ORDER)
    layout_order = sorted(panel.switches, key=lambda name: panel.switches[name].y())
    assert layout_order == list(EFFECT_ORDER)
    panel.all_off_button.click()
    assert not any(getattr(window.model.scene.effects, name) for name in EFFECT_ORDER)
    for count, name in enumerate(EFFECT_ORDER, start=1):
        assert EFFECT_NAMES[name] in panel.next_button.text()
        panel.next_button.click()
        on = [effect for effect in EFFECT_ORDER if getattr(window.model.scene.effects, effect)]
        assert on == list(EFFECT_ORDER[:count])
        assert panel.switches[name].check_box.isChecked()
    panel.next_button.click()  # all on: the sequence starts again
    assert not any(getattr(window.model.scene.effects, name) for name in EFFECT_ORDER)


def test_time_slider_moves_the_observer_and_the_readouts_and_plots_follow(window):
    window.model.update({"observer.motion": "free-fall", "observer.r": 10.0})
    time = window.observer_panel.time
    low, high = time.span
    assert high == pytest.approx(window.model.scene.trajectory().tau_max) and math.isfinite(low)
    time.slider.setValue(time.slider.maximum())  # the end of the plunge, near r = 0
    assert window.model.scene.observer.tau == pytest.approx(high)
    readouts = window.observer_panel.readouts
    assert "II" in readouts["region"].text() and "free-falling" in readouts["speed"].text()
    time.slider.setValue(0)  # far out, where r = 100
    assert window.model.view.observer.r == pytest.approx(100.0, rel=1e-6)
    assert readouts["r"].text() == "100 M" and "I (outside" in readouts["region"].text()
    x, y = window.plots.orbit.observer.getData()
    assert math.hypot(x[0], y[0]) == pytest.approx(100.0, rel=1e-6)
    assert window.plots.potential.radius_line.value() == pytest.approx(100.0, rel=1e-6)
    assert window.plots.deflection.getPlotItem().titleLabel.text.startswith("Deflection at r = 100 M")


def test_play_advances_proper_time_and_stops_at_the_end(window):
    window.model.update({"observer.motion": "circular", "observer.r": 8.0})
    panel = window.observer_panel.time
    panel.play_button.click()
    assert window.player.playing and "Pause" in panel.play_button.text()
    window.player.advance(1.0)
    assert window.model.scene.observer.tau == pytest.approx(panel.rate)
    speed = window.observer_panel.readouts["speed"].text()
    assert speed.startswith(f"{1 / math.sqrt(8.0 - 2.0):.4f} c relative to the static")  # paper eq. 79
    window.player.advance(1e9)
    assert not window.player.playing and window.model.scene.observer.tau == pytest.approx(panel.span[1])
    assert "Play" in panel.play_button.text()


def test_observer_parameters_shown_are_those_of_the_motion_and_bad_ones_are_refused(window):
    group = window.observer_panel.motion
    window.model.set("observer.motion", "hyperbolic")
    visible = {key for key, control in group.controls.items() if group.form.isRowVisible(control)}
    assert visible == {"observer.motion", "observer.r_periastron", "observer.v_infinity"}
    before = window.model.scene
    control = group.controls["observer.v_infinity"]
    control.line_edit.setText("0.1")  # below the capture threshold at r_p = 3.5 once set
    group.controls["observer.r_periastron"].submit("3.5")
    assert window.model.scene.observer.r_periastron == 3.5
    control.line_edit.setText("0.01")
    control.line_edit.editingFinished.emit()
    assert "observer.v_infinity" in control.error_label.text() and control.error_label.isVisible()
    assert "observer.v_infinity" in window.message.text()  # and in the status bar
    assert window.model.scene.observer.v_infinity == 0.5 and window.model.scene is not before


def test_lessons_step_forward_and_back_and_play_their_animation(window):
    panel = window.lesson_panel
    assert [panel.chooser.itemText(i) for i in range(panel.chooser.count())][0] \
        == shipped_lesson(lesson_names()[0]).title
    panel.show_lesson("01_special_relativity")
    lesson = shipped_lesson("01_special_relativity")
    assert window.model.scene == lesson.steps[0].scene and not panel.previous_button.isEnabled()
    panel.next_button.click()
    assert window.model.scene == lesson.steps[1].scene
    assert panel.step_title.text().startswith("Step 2 of")
    assert panel.text.text() == narration_html(lesson.steps[1].text, link_colour=LINK_COLOUR)
    panel.show_step(len(lesson.steps) - 1)
    animation = lesson.steps[-1].animation
    assert panel.play_button.isVisible() and not panel.next_button.isEnabled()
    panel.play_button.click()
    window.player.advance(animation.seconds / 2)
    assert window.model.scene.get(animation.key) == pytest.approx(animation.value_at(animation.seconds / 2))
    panel.previous_button.click()
    assert not window.player.playing and window.model.scene == lesson.steps[-2].scene


def test_the_app_opens_on_the_default_lesson_step(qtbot):
    from relviz.gui.window import MainWindow

    main = MainWindow()
    qtbot.addWidget(main)
    main.lesson_panel.show_lesson(DEFAULT_LESSON, DEFAULT_STEP)
    step = shipped_lesson(DEFAULT_LESSON).steps[DEFAULT_STEP]
    assert main.model.scene == step.scene_at(0.0) and main.model.scene.sky.background == "milky-way"
    assert main.windowTitle() == f"relviz — {main.model.scene.title}"


def test_scenes_save_open_and_export_with_the_scene_in_the_png(window, tmp_path, grab):
    window.model.update({"observer.r": 6.5, "camera.yaw": 12.0, "title": "saved"})
    scene = window.model.scene
    window.save_scene(tmp_path / "scene.toml")
    window.export_view(tmp_path / "view.png")
    assert read_png_scene(tmp_path / "view.png") == scene
    window.model.replace(Scene())
    assert window.open_scene(tmp_path / "view.png") and window.model.scene == scene
    window.model.replace(Scene())
    assert window.open_scene(tmp_path / "scene.toml") and window.model.scene == scene
    bad = tmp_path / "bad.toml"
    bad.write_text("[observer]\nr = -3\n")
    assert not window.open_scene(bad)
    assert "observer.r" in window.message.text() and window.model.scene == scene


def test_effect_panel_exported_from_the_window_carries_the_scene(window, tmp_path):
    from PIL import Image

    window.export_effect_panel(tmp_path / "panel.png", size=(64, 48), columns=4)
    with Image.open(tmp_path / "panel.png") as image:
        width, height = image.size
        pixels = np.asarray(image.convert("RGB"))
    assert width > 4 * 64 and height > 2 * 48 and pixels.max() > 100
    assert read_png_scene(tmp_path / "panel.png") == window.model.scene


def test_the_deflection_plot_shows_the_table_of_the_observers_r(window):
    plot = window.plots.deflection
    window.model.update({"observer.motion": "free-fall", "observer.r": 1.0, "spacetime.extension": "maximal"})
    branches = window.model.view.table.branches
    ours, theirs = (plot.curves[branch.origin].getData() for branch in branches)
    assert len(branches) == 2 and len(ours[0]) == window.model.view.table.samples and len(theirs[0]) > 0
    assert plot.edges[1].isVisible() and plot.edges[0].value() == pytest.approx(math.degrees(branches[0].edge))
    window.effects_panel.switches["lensing"].check_box.click()
    assert len(plot.curves[branches[0].origin].getData()[0] or ()) == 0


def test_potential_plot_marks_e_squared_of_the_orbit(window):
    window.model.update({"observer.motion": "parabolic", "observer.r_periastron": 6.0})
    potential = window.plots.potential
    assert potential.energy_line.value() == pytest.approx(1.0)  # E = 1
    state = window.model.view.state
    potential_here = (1 - 2 / state.r) * (1 + state.L ** 2 / state.r ** 2)  # paper eq. 73
    assert potential.point.getData()[1][0] == pytest.approx(potential_here)


def test_space_plays_and_pauses(window):
    window.model.update({"observer.motion": "circular", "observer.r": 8.0})
    window.viewport.setFocus()
    play = next(action for action in window.actions() if action.shortcut().toString() == "Space")
    play.trigger()
    assert window.player.playing
    play.trigger()
    assert not window.player.playing


def test_an_opened_scene_closes_the_lesson_and_an_unreadable_lesson_says_why(window, tmp_path, monkeypatch):
    from relviz.teaching.lessons import LessonError

    panel = window.lesson_panel
    assert panel.lesson is None and panel.chooser.currentIndex() == -1  # a scene, not a lesson
    panel.show_lesson("02_light_bending", 1)
    Scene().write_toml(tmp_path / "mine.toml")
    assert window.open_scene(tmp_path / "mine.toml")
    assert panel.lesson is None and "mine.toml" in panel.text.text() and not panel.next_button.isEnabled()
    broken = LessonError("lessons/99_broken.toml", "expected a number", step=2, field="set.observer.r")
    monkeypatch.setattr("relviz.gui.lesson_panel.shipped_lesson", lambda name: broken)
    before = window.model.scene
    panel.show_lesson("02_light_bending")
    assert panel.step_title.text() == "This lesson cannot be read" and str(broken) == panel.text.text()
    assert window.model.scene is before


# -- every refusal is shown, the last good scene kept, and no frame raises -------------------

def bomb_png(path) -> None:
    """A PNG whose header declares 100000 × 100000 pixels (a decompression bomb for Pillow)."""
    import struct
    import zlib

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IEND", b""))


BAD_FILES = {
    "400-digit integer": ("bad.toml", lambda path: path.write_text(
        "[render]\nsupersample = " + "9" * 400 + "\n")),
    "5000-digit integer": ("bad.toml", lambda path: path.write_text("[observer]\nr = " + "9" * 5000 + "\n")),
    "400 levels deep": ("bad.toml", lambda path: path.write_text("x = " + "{a = " * 400 + "1" + "}" * 400)),
    "overflowing radius": ("bad.toml", lambda path: path.write_text(
        '[observer]\nmotion = "free-fall"\nr = 1e300\n')),
    "FIFO": ("bad.toml", lambda path: os.mkfifo(path)),
    "not UTF-8": ("bad.toml", lambda path: path.write_bytes(b'title = "caf\xe9"\n')),
    "decompression bomb": ("bad.png", bomb_png),
}


@pytest.mark.parametrize("case", BAD_FILES)
def test_a_bad_file_is_refused_in_the_status_bar_and_the_scene_kept(window, tmp_path, case):
    """Issue 11 item 8: OverflowError, RecursionError, the 4300-digit ValueError and
    DecompressionBombError escaped open_scene (File ▸ Open showed nothing)."""
    name, make = BAD_FILES[case]
    path = tmp_path / name
    make(path)
    before = window.model.scene
    assert window.open_scene(path) is False
    message = window.message.text()
    assert str(path) in message and "\n" not in message
    assert window.model.scene is before


@pytest.mark.parametrize("failure", [RecursionError("maximum recursion depth exceeded"),
                                     RuntimeError("orbit integration failed"),
                                     OverflowError("int too large to convert to float")])
def test_any_failure_while_opening_is_a_message_not_a_traceback(window, tmp_path, monkeypatch, failure):
    def read_scene(path):
        raise failure

    monkeypatch.setattr("relviz.gui.window.read_scene", read_scene)
    before = window.model.scene
    assert window.open_scene(tmp_path / "any.toml") is False
    assert str(failure) in window.message.text() and str(tmp_path / "any.toml") in window.message.text()
    assert window.model.scene is before


def test_relviz_gui_on_a_bad_file_prints_one_line_and_exits_2(tmp_path):
    """`relviz gui FILE` exited 1 with a traceback; a file the user named that cannot be shown is a
    usage error: one line naming the file and the field, exit 2 (no window on another scene)."""
    path = tmp_path / "bad.toml"
    path.write_text("[render]\nsupersample = " + "9" * 400 + "\n")
    done = subprocess.run([sys.executable, "-m", "relviz", "gui", str(path)], capture_output=True,
                          text=True, timeout=120, cwd=Path(__file__).resolve().parents[2])
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and str(path) in lines[0] and "render.supersample" in lines[0]


def type_into(control, text: str) -> None:
    control.line_edit.setText(text)
    control.line_edit.editingFinished.emit()


@pytest.mark.parametrize("text", ["1e9", "1e300"])
def test_a_typed_radius_is_judged_by_scene_validate(qtbot, window, text):
    """Typing 1e9 into r was accepted and paintGL then raised every frame; 1e300 raised
    OverflowError in the slot. Now the value is refused naming observer.r, or, where the physics
    can draw it, accepted and drawn."""
    control = window.observer_panel.motion.controls["observer.r"]
    frames, failures = [], []
    window.viewport.frame_drawn.connect(frames.append)
    window.viewport.draw_failed.connect(failures.append)
    type_into(control, text)
    if window.model.scene.observer.r == 10.0:  # refused
        assert "observer.r" in control.error_label.text() and "observer.r" in window.message.text()
        return
    assert window.model.scene.observer.r == float(text)
    qtbot.waitUntil(lambda: any(frame.full_quality for frame in frames) or bool(failures), timeout=60000)
    assert not failures


def test_a_value_the_physics_cannot_draw_is_refused_naming_the_field(qtbot, window, monkeypatch):
    """The one judge: a radius whose deflection table fails is refused in the panel and the status
    bar, and the view keeps drawing the last good scene."""
    import relviz.scene.model as scene_model

    real_build = scene_model.DeflectionTable.build

    def build(r, *args, **kwargs):
        if r == 12.5:
            raise FloatingPointError("overflow in the table")
        return real_build(r, *args, **kwargs)

    monkeypatch.setattr(scene_model.DeflectionTable, "build", build)
    scene_model.deflection_table.cache_clear()
    control = window.observer_panel.motion.controls["observer.r"]
    before = window.model.scene
    type_into(control, "12.5")
    assert window.model.scene is before
    assert "observer.r" in control.error_label.text() and "overflow in the table" in window.message.text()
    scene_model.deflection_table.cache_clear()


def test_paint_never_raises_and_says_why_once(qtbot, window, monkeypatch):
    """A frame that fails shows one message in the status bar (pytest-qt fails the test on an
    exception raised in paintGL) and the next good frame draws again."""
    calls = []

    def broken_draw(*args, **kwargs):
        calls.append(1)
        raise RuntimeError("the shader exploded")

    failures, frames = [], []
    window.viewport.draw_failed.connect(failures.append)
    window.viewport.frame_drawn.connect(frames.append)
    monkeypatch.setattr(window.viewport._renderer, "draw", broken_draw)
    for _ in range(3):
        window.viewport.update()
        count = len(calls)
        qtbot.waitUntil(lambda count=count: len(calls) > count, timeout=20000)
    assert len(failures) == 1 and "the shader exploded" in failures[0]
    assert "the shader exploded" in window.message.text()
    monkeypatch.undo()
    window.viewport.update()
    qtbot.waitUntil(lambda: bool(frames), timeout=60000)


def test_the_status_bar_frame_line_follows_the_moving_view_at_a_readable_pace(window, monkeypatch):
    """While the view moves the frame line changes at most every FRAME_LINE_INTERVAL_S (each change
    repaints the status bar); a full-quality frame, the one that stays, is always shown."""
    from relviz.gui.viewport import Frame

    monkeypatch.setattr("relviz.gui.window.FRAME_LINE_INTERVAL_S", 3600.0)
    line, frame_drawn = window.frame_rate_label, window.viewport.frame_drawn
    frame_drawn.emit(Frame(300, 200, True, 50.0))
    assert line.text().startswith("300×200  full quality  50 ms")
    frame_drawn.emit(Frame(300, 200, False, 30.0, 0.5))
    assert line.text().startswith("300×200  full quality  50 ms")
    frame_drawn.emit(Frame(300, 200, True, 40.0))
    assert line.text().startswith("300×200  full quality  40 ms")
    monkeypatch.setattr("relviz.gui.window.FRAME_LINE_INTERVAL_S", 0.0)
    frame_drawn.emit(Frame(300, 200, False, 30.0, 0.5))
    assert line.text().startswith("300×200  preview at 50% resolution  30 ms")
