"""The lesson editor in the window (relviz/gui/editor.py): a lesson built from the window alone, saved,
reopened, presented, answered and found; any lesson file opened from the File menu's path, a drop or
the chooser's "My lessons", and a bad one refused in one line while the open lesson stays."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PySide6.QtCore import QMimeData, QPointF, Qt, QUrl
from PySide6.QtGui import QDropEvent
from PySide6.QtTest import QTest

from relviz.gui.editor import user_lessons_folder
from relviz.sky.labels import einstein_ring
from relviz.teaching.check import check_lesson
from relviz.teaching.lessons import Lesson
from relviz.teaching.questions import NO_BREAK

from test_lesson_panel_questions import shown_text, sirius_image_pixel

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


def offer(editor, name: str) -> str:
    """Choose ``name`` in the editor's "Insert a number" menu (as it is about to show); the value it shows."""
    editor.numbers_menu.aboutToShow.emit()
    action = next(action for action in editor.numbers_menu.actions() if action.data() == name)
    action.trigger()
    return action.text().split(name, 1)[1].strip()


def click_view(qtbot, window, point) -> None:
    clicks = []
    window.viewport.clicked.connect(lambda *args: clicks.append(args))
    QTest.mouseClick(window.viewport.surface, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, point)
    qtbot.waitUntil(lambda: len(clicks) == 1)
    window.viewport.clicked.disconnect()
    window.viewport.clicked.connect(window._view_clicked)


def test_a_three_step_lesson_built_from_the_window_alone(window, qtbot, tmp_path, data_folder):
    """Issue 25 must-show 1: fly, add steps, narration with placeholders offered by the editor (a
    number of the scene from the menu, an image's angle by clicking it), a number question whose
    answer is a placeholder, a find-it task by clicking Sirius's second image, checked and saved;
    reopened, presented, answered and found; the file passes the check and renders as shown."""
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
    QTest.keyClicks(editor.text, "The Einstein ring is ")
    ring_far = offer(editor, "{ring}")
    QTest.keyClicks(editor.text, " from the centre.")
    assert editor.text.toPlainText() == "The Einstein ring is {ring} from the centre."
    assert ring_far == f"{ring_angle(window):.1f}°"
    fly(window, "observer.r", "25")
    add_step("Closer")
    QTest.keyClicks(editor.text, "Closer in, the ring is wider.")
    dialog = editor.ask_number_question()
    dialog.prompt.setText("How far from the centre is the Einstein ring, in degrees?")
    ring_index = dialog.offers.findData("{ring}")
    assert dialog.offers.itemText(ring_index) == f"{{ring}}  {ring_angle(window):.1f}°"
    dialog.offers.setCurrentIndex(ring_index)
    dialog.offers.activated.emit(ring_index)
    assert (dialog.answer.text(), dialog.unit.text()) == ("{ring}", "°")
    dialog.tolerance.setText("0.2")
    dialog.explain.setText("The ring is where φ∞ = 180°: {ring} here.")
    dialog.accept()
    assert dialog.result() == dialog.DialogCode.Accepted, dialog.error.text()
    fly(window, "camera.fov", "120")  # wide: the image below the hole in any 4:3 view too
    add_step("Sirius twice")
    QTest.keyClicks(editor.text, "Sirius's second image is ")
    editor.angle_button.click()
    second_image = sirius_image_pixel(window, 1)
    click_view(qtbot, window, second_image)
    QTest.keyClicks(editor.text, " from the centre.")
    assert editor.text.toPlainText() == "Sirius's second image is {image.Sirius.1} from the centre."
    editor.task_button.click()
    QTest.mouseClick(window.viewport.surface, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, second_image)
    qtbot.waitUntil(lambda: editor.dialog is not None and editor.dialog.windowTitle() == "Add a find-it task")
    task = editor.dialog
    assert task.target == {"find": "image", "star": HIP_SIRIUS, "order": 1}
    assert task.prompt.text() == "Click on image 2 of Sirius."
    task.hint.setText("It is on the far side of the hole.")
    task.explain.setText("Light that passed on the other side of the hole.")
    task.accept()
    assert [step.title for step in editor.editor.draft.steps] == ["From afar", "Closer", "Sirius twice"]
    report = editor.check()  # the teacher's check, before saving
    assert report.errors == [] and report.warnings == [], editor.report.toPlainText()
    assert editor.report.toPlainText() == "the lesson being written: 3 steps, 0 errors, 0 warnings"
    path = tmp_path / "sirius.toml"
    assert editor.save(path) is not None, editor.status.text()
    saved = check_lesson(path)
    assert saved.errors == [] and saved.warnings == [], [str(finding) for finding in saved.findings]
    done = subprocess.run([sys.executable, "-m", "relviz", "lessons", "check", str(path), "--size", "32x24"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and done.stderr == "", done.stdout + done.stderr
    assert done.stdout.splitlines() == [f"{path}: 3 steps, 0 errors, 0 warnings, 3 pictures rendered"]

    assert window.open_lesson(path)
    panel = window.lesson_panel
    assert panel.lesson.title == "Sirius behind the hole" and len(panel.lesson.steps) == 3
    lesson = Lesson.load(path)
    for number in range(len(lesson.steps)):
        panel.show_step(number)
        assert window.model.scene == shown[number].with_changes(title=lesson.title)
        assert np.array_equal(window.viewport.render_image(*RENDER_SIZE), rendered[number])
    panel.show_step(0)
    assert shown_text(panel.text) == f"The Einstein ring is {ring_far} from the centre."
    panel.show_step(1)
    question = panel.lesson.steps[1].questions[0]
    assert question.answer == round(ring_angle(window), 1)  # the scene's, rounded as {ring} is written
    box = panel.questions[0]
    box.number.setText(f"{ring_angle(window) + 0.15:.2f}")  # within the tolerance
    box.check_button.click()
    assert box.outcome.text().startswith("✔"), box.outcome.text()
    panel.show_step(2)
    words = shown_text(panel.text)
    assert words.startswith("Sirius's second image is ") and words.endswith("° from the centre.")
    written = float(words.removeprefix("Sirius's second image is ").removesuffix("° from the centre."))
    assert abs(written - sirius_image_angle(window, 1)) <= 0.05 + 1e-9  # written to 0.1°
    click_view(qtbot, window, sirius_image_pixel(window, 1))
    assert panel.tasks[0].found
    assert panel.tasks[0].outcome.text().replace(NO_BREAK, " ").startswith("✔  Found it.")


def sirius_image_angle(window, order: int) -> float:
    """The angle (deg) from where the observer sees the hole's centre to Sirius's image of that order,
    as tests/gui/test_lesson_panel_questions.py finds the image (physics/images.py, aberration as set)."""
    from relviz.physics.images import image_directions, seen_velocity, to_observer
    from relviz.physics.optics import E_R
    from relviz.physics.rays import SKY
    from relviz.sky.catalog import load_star_catalogue

    view = window.model.view
    catalogue = load_star_catalogue()
    local = view.to_sky.T @ catalogue.directions[np.flatnonzero(catalogue.hip == HIP_SIRIUS)[0]]
    n_p, found = image_directions(view.table.branch(SKY), local, order)
    assert found[0]
    velocity = seen_velocity(view.observer, view.scene.effects.aberration)
    seen, centre = to_observer(n_p[0], velocity), to_observer(-E_R, velocity)
    cosine = np.dot(seen, centre) / np.linalg.norm(seen) / np.linalg.norm(centre)
    return float(np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))))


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
    assert message.startswith(f"{bad}: line 5: step 1: set.observer.r:") and "\n" not in message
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


def test_a_task_that_cannot_be_found_never_blocks_the_steps_others(window, qtbot, tmp_path):
    """Issue 26 fault 6: clicks were judged for the first open task only, so one whose target is never
    in the view (here Canopus, far behind the camera) kept the step's other tasks from being found."""
    from relviz.teaching.authoring import LessonEditor

    window.lesson_panel.show_lesson("04_amplification", 3)  # Sirius 2° from the line of sight
    editor = LessonEditor()
    editor.set_lesson(title="Two tasks", summary="S.")
    editor.add_step(window.model.scene)
    editor.set_words(0, text="Find them.")
    canopus = {"prompt": "Click on Canopus.", "find": "image", "star": 30438, "order": 0, "hint": "H.", "explain": "E."}
    editor.add_task(0, canopus)
    editor.add_task(0, {**canopus, "prompt": "Click on Sirius's second image.", "star": HIP_SIRIUS, "order": 1})
    path = tmp_path / "two_tasks.toml"
    editor.draft.save(path)
    assert window.open_lesson(path)
    panel = window.lesson_panel
    first, second = panel.tasks
    assert first.task.target(window.model.view, window.viewport.width(), window.viewport.height()) is None
    clicks = []
    window.viewport.clicked.connect(lambda *args: clicks.append(args))
    QTest.mouseClick(window.viewport.surface, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     sirius_image_pixel(window, 1))
    qtbot.waitUntil(lambda: len(clicks) == 1)
    assert second.found and not first.found
    assert panel.progress.is_found(panel.lesson.name, 0, 1) and not panel.progress.is_found(panel.lesson.name, 0, 0)


def test_a_shipped_lesson_is_adapted_from_the_editor_and_saved_as_a_new_file(window, tmp_path):
    editor = window.editor_panel
    window.lesson_panel.show_lesson("00_welcome", 0)
    editor.adapt_button.click()
    shipped = Lesson.load("00_welcome")
    assert [step.title for step in editor.editor.draft.steps] == [step.title for step in shipped.steps]
    assert editor.path is None  # never saved over relviz's own lesson
    editor.editor.set_words(0, title="My welcome")
    saved = editor.save(tmp_path / "welcome.toml")
    assert saved is not None and saved.steps[0].title == "My welcome"
    assert [step.scene for step in saved.steps] == [step.scene for step in shipped.steps]
    assert Lesson.load("00_welcome").steps[0].title == shipped.steps[0].title
