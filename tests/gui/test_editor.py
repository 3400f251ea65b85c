"""The lesson editor in the window (relviz/gui/editor.py): a lesson built from the window alone, saved,
reopened, presented, answered and found; any lesson file opened from the File menu's path, a drop or
the chooser's "My lessons", and a bad one refused in one line while the open lesson stays."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QMimeData, QPointF, Qt, QUrl
from PySide6.QtGui import QDropEvent
from PySide6.QtTest import QTest

from relviz.gui.editor import user_lessons_folder
from relviz.sky.labels import einstein_ring
from relviz.teaching.lessons import Lesson
from relviz.teaching.questions import NO_BREAK

from test_lesson_panel_questions import sirius_image_pixel

HIP_SIRIUS = 32349
RENDER_SIZE = (96, 72)


@pytest.fixture
def data_folder(tmp_path, monkeypatch):
    """The user's data folder (Qt's AppDataLocation reads $XDG_DATA_HOME) in a temporary folder."""
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    return tmp_path / "data"


def press(qtbot, window, widget, keys: str) -> None:
    """A key sequence typed on a widget of the active window (its shortcuts fire)."""
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=5000)
    widget.setFocus()
    QTest.keySequence(widget, keys)


def fly(window, key: str, value: str) -> None:
    """Type a value into the observer or camera panel's field, as a teacher would."""
    panel = window.observer_panel
    groups = (panel.motion, panel.placement, window.camera_panel.camera)
    control = next(group.controls[key] for group in groups if key in group.controls)
    control.line_edit.setText(value)
    control.line_edit.editingFinished.emit()
    assert window.model.scene.get(key) == float(value)


def ring_angle(window) -> float:
    """The Einstein ring's angle from the hole (relviz.sky.labels, the labels' own code; the observer is
    static, so it is the same all round)."""
    low, high = einstein_ring(window.model.view, window.viewport.width(), window.viewport.height()).angle_deg
    assert high - low < 1e-6
    return low


def test_a_three_step_lesson_built_from_the_window_alone(window, qtbot, tmp_path, data_folder):
    editor = window.editor_panel
    window.editor_action.trigger()
    assert window.editor_dock.isVisible()
    window.lesson_panel.show_lesson("04_amplification", 3)  # Sirius 2° from the line of sight, stars on
    editor.title.setText("")
    QTest.keyClicks(editor.title, "Sirius behind the hole")
    QTest.keyClicks(editor.summary, "Fly in and find Sirius's second image.")
    shown, rendered = [], []

    def add_step(title: str) -> None:
        press(qtbot, window, window.viewport, "Ctrl+Shift+A")
        shown.append(window.model.scene)
        rendered.append(window.viewport.render_image(*RENDER_SIZE))
        QTest.keyClicks(editor.step_title, title)

    fly(window, "observer.r", "40")
    add_step("From afar")
    QTest.keyClicks(editor.text, "The Einstein ring is {ring} from the centre.")
    fly(window, "observer.r", "25")
    add_step("Closer")
    QTest.keyClicks(editor.text, "Closer in, the ring is wider.")
    dialog = editor.ask_number_question()
    dialog.prompt.setText("How far from the centre is the Einstein ring, in degrees?")
    dialog.answer.setText(f"{ring_angle(window):.3f}")
    dialog.tolerance.setText("0.2")
    dialog.unit.setText("°")
    dialog.explain.setText("The ring is where φ∞ = 180°.")
    dialog.accept()
    assert dialog.result() == dialog.DialogCode.Accepted, dialog.error.text()
    fly(window, "camera.fov", "30")
    add_step("Sirius twice")
    QTest.keyClicks(editor.text, "Sirius shows twice: once on each side of the hole.")
    editor.task_button.click()
    second_image = sirius_image_pixel(window, 1)
    QTest.mouseClick(window.viewport.surface, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, second_image)
    qtbot.waitUntil(lambda: editor.dialog is not None and editor.dialog.windowTitle() == "Add a find-it task")
    task = editor.dialog
    assert task.target == {"find": "image", "star": HIP_SIRIUS, "order": 1}
    assert task.prompt.text() == "Click on image 2 of Sirius."
    task.hint.setText("It is on the far side of the hole.")
    task.explain.setText("Light that passed on the other side of the hole.")
    task.accept()
    assert [step.title for step in editor.editor.draft.steps] == ["From afar", "Closer", "Sirius twice"]
    path = tmp_path / "sirius.toml"
    assert editor.save(path) is not None, editor.status.text()

    assert window.open_lesson(path)
    panel = window.lesson_panel
    assert panel.lesson.title == "Sirius behind the hole" and len(panel.lesson.steps) == 3
    lesson = Lesson.load(path)
    for number, step in enumerate(lesson.steps):
        panel.show_step(number)
        assert window.model.scene == shown[number].with_changes(title=lesson.title)
        assert np.array_equal(window.viewport.render_image(*RENDER_SIZE), rendered[number])
    panel.show_step(1)
    box = panel.questions[0]
    box.number.setText(f"{ring_angle(window):.2f}")
    box.check_button.click()
    assert box.outcome.text().startswith("✔"), box.outcome.text()
    panel.show_step(2)
    clicks = []
    window.viewport.clicked.connect(lambda *args: clicks.append(args))
    QTest.mouseClick(window.viewport.surface, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     sirius_image_pixel(window, 1))
    qtbot.waitUntil(lambda: len(clicks) == 1)
    assert panel.tasks[0].found
    assert panel.tasks[0].outcome.text().replace(NO_BREAK, " ").startswith("✔  Found it.")


def test_every_edit_in_the_window_undoes_with_ctrl_z(window, qtbot):
    editor = window.editor_panel
    window.editor_action.trigger()
    editor.add_button.click()
    QTest.keyClicks(editor.step_title, "One")
    editor.add_button.click()
    editor.duplicate_button.click()
    assert [step.title for step in editor.editor.draft.steps] == ["One", "", ""]
    press(qtbot, window, editor.steps, "Ctrl+Z")
    assert editor.steps.count() == 2
    press(qtbot, window, editor.steps, "Ctrl+Z")
    press(qtbot, window, editor.steps, "Ctrl+Z")
    assert [step.title for step in editor.editor.draft.steps] == [""]
    press(qtbot, window, editor.steps, "Ctrl+Shift+Z")
    assert editor.step_title.text() == "One"


def lesson_file(folder, title: str = "Mine") -> str:
    path = folder / "mine.toml"
    path.write_text(f'title = "{title}"\nsummary = "S."\n[[step]]\ntext = "Hello."\n', encoding="utf-8")
    return str(path)


def test_a_bad_lesson_file_says_where_in_one_line_and_the_open_lesson_stays(window, tmp_path):
    window.lesson_panel.show_lesson("00_welcome", 1)
    bad = tmp_path / "bad.toml"
    bad.write_text('title = "Bad"\nsummary = "S."\n[[step]]\ntext = "T."\nset = { "observer.r" = -1.0 }\n',
                   encoding="utf-8")
    assert not window.open_lesson(bad)
    message = window.message.text()
    assert message.startswith(f"{bad}: step 1: set.observer.r:") and "\n" not in message
    assert window.lesson_panel.lesson.name == "00_welcome" and window.lesson_panel.step_index == 1


def test_a_dropped_lesson_file_opens_and_a_dropped_scene_too(window, tmp_path):
    data = QMimeData()
    data.setUrls([QUrl.fromLocalFile(lesson_file(tmp_path))])
    drop = QDropEvent(QPointF(20, 20), Qt.DropAction.CopyAction, data, Qt.MouseButton.NoButton,
                      Qt.KeyboardModifier.NoModifier)
    window.dropEvent(drop)
    assert window.lesson_panel.lesson.title == "Mine"
    scene_path = tmp_path / "scene.toml"
    window.model.scene.with_changes({"observer.r": 7.0}).write_toml(scene_path)
    assert window.open_dropped(scene_path) and window.model.scene.observer.r == 7.0


def test_a_copy_in_my_lessons_is_listed_in_the_chooser(window, data_folder):
    editor = window.editor_panel
    editor.add_view()
    editor.editor.set_lesson(title="Copied lesson", summary="S.")
    editor.editor.set_words(0, text="Hello.")
    lesson = editor.save_copy()
    assert lesson is not None and lesson.path.parent == user_lessons_folder()
    assert user_lessons_folder().name == "lessons" and user_lessons_folder().is_relative_to(data_folder)
    chooser = window.lesson_panel.chooser
    items = [chooser.itemText(index) for index in range(chooser.count())]
    assert items[-2:] == ["My lessons", "copied_lesson"]
    chooser.activated.emit(chooser.count() - 1)
    assert window.lesson_panel.lesson.path == lesson.path and window.lesson_panel.lesson.title == "Copied lesson"
