"""The lesson panel asks: questions answered wrong then right, a prediction that holds the step back,
find-it clicks on the view judged by the physics, progress kept across a restart of the window, the
teacher notes apart from the student's text, the glossary, and names for every control."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPoint, Qt
from PySide6.QtGui import QTextDocument
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QAbstractButton, QComboBox, QLineEdit

from relviz.sky.catalog import load_star_catalogue
from relviz.teaching.lessons import Lesson
from relviz.physics.camera import direction_to_pixel
from relviz.physics.images import image_directions, seen_velocity, to_observer
from relviz.physics.rays import SKY
from relviz.teaching.glossary import WORD_JOINER, keep_together
from relviz.teaching.questions import NO_BREAK

from gui_helpers import destroy_now
from test_layout import sized_window, walk_panels  # noqa: F401 (sized_window is a fixture)


def shown_text(label, spaces: bool = True) -> str:
    """What a rich-text label shows, as plain text (no-break spaces as spaces, or kept: the raw text)."""
    document = QTextDocument()
    document.setHtml(label.text())
    return document.toPlainText() if spaces else document.toRawText()


def outcome(box) -> str:
    return box.outcome.text().replace(NO_BREAK, " ").replace(WORD_JOINER, "")


def test_a_number_and_a_choice_answered_wrong_then_right(window):
    panel = window.lesson_panel
    panel.show_lesson("06_circular_orbits", 0)
    box = panel.questions[0]
    box.number.setText("0.5")
    box.check_button.click()
    assert outcome(box) == "✘  Not quite: 0.5 is too high. Try again."
    box.number.setText("0.354")
    QTest.keyClick(box.number, Qt.Key.Key_Return)
    assert outcome(box).startswith("✔  Right: 0.354 c. v = 1/√(r − 2)")
    panel.show_step(3 - 1)
    assert panel.questions[0].number.text() == ""  # a new step, new boxes
    panel.show_lesson("02_light_bending", 3)
    choice = panel.questions[0]
    choice.choices.button(2).click()
    choice.check_button.click()
    assert outcome(choice) == "✘  Not quite. " + choice.question.explain[2]
    choice.choices.button(0).click()
    choice.check_button.click()
    assert outcome(choice) == "✔  Right. " + choice.question.explain[0]


def test_a_prediction_holds_the_switch_and_the_text_until_it_is_answered(window):
    panel = window.lesson_panel
    panel.show_lesson("01_special_relativity", 4)  # "Doppler colour": predict, then Doppler on
    step = panel.lesson.steps[4]
    assert panel.waiting and not window.model.scene.effects.doppler
    assert "Predict first" in shown_text(panel.text) and "Doppler shift" not in shown_text(panel.text)
    panel.questions[0].choices.button(1).click()  # "behind you": wrong
    panel.questions[0].check_button.click()
    assert outcome(panel.questions[0]).startswith("✘  Not quite. Behind you light has to catch up")
    assert window.model.scene == step.scene and shown_text(panel.text) == step.text.replace("  ", " ")
    panel.restart_button.click()  # a wrong prediction is asked again
    assert panel.waiting and not window.model.scene.effects.doppler
    panel.questions[0].choices.button(0).click()
    panel.questions[0].check_button.click()
    panel.restart_button.click()  # answered right: the step now opens as it is
    assert not panel.waiting and window.model.scene.effects.doppler


def test_presenting_asks_a_prediction_first_then_reveals_on_the_next_key(window):
    """While presenting the class votes: the step opens on its question (answered before or not),
    and the next step key shows the answer (the step's switches and caption) before moving on."""
    panel = window.lesson_panel
    window.set_presenting(True, full_screen=False)
    panel.show_lesson("01_special_relativity", 4)
    assert panel.waiting and not window.model.scene.effects.doppler
    assert keep_together(panel.prediction().prompt) in window.view_area.caption.text()
    window.next_step()
    assert not panel.waiting and window.model.scene.effects.doppler and panel.step_index == 4
    assert panel.caption()[1] == panel.lesson.steps[4].text
    window.next_step()
    assert panel.step_index == 5
    window.set_presenting(False)
    panel.show_step(4)
    assert panel.waiting and not window.model.scene.effects.doppler


def sirius_image_pixel(window, order):
    """Where physics/images.py puts Sirius's image of that order in the window's view."""
    view = window.model.view
    catalogue = load_star_catalogue()
    local = view.to_sky.T @ catalogue.directions[np.flatnonzero(catalogue.hip == 32349)[0]]
    n_p, found = image_directions(view.table.branch(SKY), local, order)
    assert found[0]
    seen = to_observer(n_p[0], seen_velocity(view.observer, view.scene.effects.aberration))
    camera = view.scene.camera
    width, height = window.viewport.width(), window.viewport.height()
    x, y, _ = direction_to_pixel(seen @ view.camera_basis, width, height, camera.fov, camera.projection)
    return QPoint(round(float(x)), round(float(y)))


def test_find_it_clicks_on_the_view_are_judged_by_the_physics(window, qtbot):
    panel = window.lesson_panel
    panel.show_lesson("04_amplification", 3)  # Sirius 2° from the line of sight
    first, second = panel.tasks
    assert first.task.order == 1 and second.task.order == 0
    true_place = sirius_image_pixel(window, 1)
    wrong_place = sirius_image_pixel(window, 0)  # the other image: not the one asked for
    clicks = []
    window.viewport.clicked.connect(lambda *args: clicks.append(args))
    nowhere = QPoint(5, 5)  # the corner: neither image
    QTest.mouseClick(window.viewport.surface, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, nowhere)
    qtbot.waitUntil(lambda: len(clicks) == 1)
    assert outcome(first) == "✘  Not there. " + first.task.hint and not first.found  # a miss: said on the first
    assert not second.outcome.isVisible()
    QTest.mouseClick(window.viewport.surface, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, wrong_place)
    qtbot.waitUntil(lambda: len(clicks) == 2)
    assert outcome(second).startswith("✔  Found it.") and second.found  # the first open task does not block it
    assert not first.found
    QTest.mouseClick(window.viewport.surface, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, true_place)
    qtbot.waitUntil(lambda: len(clicks) == 3)
    assert outcome(first) == "✔  Found it. " + first.task.explain.replace(NO_BREAK, " ") and first.found
    assert window.model.scene == panel.lesson.steps[3].scene  # clicks do not turn the view


def test_progress_survives_a_restart_of_the_window(qtbot, light_scene, settings_folder, monkeypatch):
    from PySide6.QtWidgets import QMessageBox

    from relviz.gui.window import MainWindow

    first = MainWindow(light_scene)
    first.lesson_panel.show_lesson("06_circular_orbits", 0)
    first.lesson_panel.questions[0].number.setText("0.354")
    first.lesson_panel.questions[0].check_button.click()
    first.lesson_panel.show_step(2)
    destroy_now(first)
    assert any(settings_folder.rglob("*.ini"))  # written to the config folder given

    second = MainWindow(light_scene)
    panel = second.lesson_panel
    index = panel.names.index("06_circular_orbits")
    panel.chooser.activated.emit(index)  # choosing the lesson resumes where it was left
    assert panel.step_index == 2
    panel.show_step(0)
    assert outcome(panel.questions[0]).startswith("✔  Answered before: 0.354 c")
    assert "questions 1 of 3" in panel.done_label.text() and "steps seen 2 of 5" in panel.done_label.text()
    asked = []  # reset asks first (it forgets every lesson): No keeps the progress, Yes forgets it
    for answer in (QMessageBox.StandardButton.No, QMessageBox.StandardButton.Yes):
        monkeypatch.setattr(QMessageBox, "question", lambda *args, answer=answer: asked.append(args) or answer)
        panel.reset_action.trigger()
        forgotten = answer == QMessageBox.StandardButton.Yes
        assert panel.questions[0].outcome.isHidden() == forgotten
        assert ("questions 0 of 3" if forgotten else "questions 1 of 3") in panel.done_label.text()
    assert len(asked) == 2
    destroy_now(second)


def test_teacher_notes_show_only_in_the_teacher_view(window):
    panel = window.lesson_panel
    panel.show_lesson("09_radial_plunge", 2)
    note = panel.lesson.steps[2].teacher
    assert "82.1°" in note and not panel.teacher.isVisible()
    assert "82.1" not in shown_text(panel.text) and "82.1" not in panel.caption()[1]
    panel.teacher_action.trigger()
    assert panel.teacher.isVisible() and note in panel.teacher.text() and panel.teacher_note() == note


def test_the_narration_is_plain_text_with_glossary_links(window, monkeypatch, tmp_path):
    panel = window.lesson_panel
    path = tmp_path / "plain.toml"
    path.write_text('title = "t"\nsummary = "s"\n[[step]]\ntext = "If r<b and b>3 M, the <i>photon sphere</i> & '
                    'the Einstein ring: 1 + z = 0.5."\n', encoding="utf-8")
    lesson = Lesson.load(path)
    monkeypatch.setattr("relviz.gui.lesson_panel.shipped_lesson", lambda name: lesson)
    panel.show_lesson(panel.names[0])
    assert shown_text(panel.text) == "If r<b and b>3 M, the <i>photon sphere</i> & the Einstein ring: 1 + z = 0.5."
    assert 'href="glossary:Einstein ring"' in panel.text.text() and 'href="glossary:1 + z"' in panel.text.text()
    assert "1\u00a0+\u00a0z\u00a0=\u00a00.5" in shown_text(panel.text, spaces=False)  # never broken across lines
    assert "3\u00a0M" in shown_text(panel.text, spaces=False)
    panel.text.linkActivated.emit("glossary:Einstein ring")
    assert panel.term.isVisible() and shown_text(panel.term).startswith("Einstein ring: The ring in which")


def test_a_numeric_questions_unit_is_plain_text(qapp, tmp_path):
    """The unit was a rich-text QLabel: an <img> of a local file from a lesson drew in the panel."""
    from PySide6.QtWidgets import QLabel

    from relviz.gui.lesson_panel import QuestionBox
    from relviz.teaching.questions import Question

    unit = f'<img src="{tmp_path / "local.png"}"><b>km</b>'
    box = QuestionBox(1, Question(prompt="How far?", answer=1.0, explain=("So far.",), tolerance=0.1, unit=unit),
                      False)
    shown = [label for label in box.findChildren(QLabel) if label.text() == unit]
    assert len(shown) == 1 and shown[0].textFormat() == Qt.TextFormat.PlainText
    destroy_now(box)


def test_every_control_of_the_lesson_panel_has_a_name_and_takes_the_keyboard(window):
    panel = window.lesson_panel
    panel.show_lesson("04_amplification", 4)  # a step with choices
    controls = panel.findChildren(QAbstractButton) + panel.findChildren(QLineEdit) + panel.findChildren(QComboBox)
    assert len(controls) >= 10
    for control in controls:
        assert control.accessibleName(), control
        assert control.focusPolicy() & Qt.FocusPolicy.TabFocus, control.accessibleName()
    assert panel.restart_button.accessibleName() == "Restart this step from its start"


def test_the_lessons_in_french(window):
    panel = window.lesson_panel
    panel.ask_predictions = False
    panel.show_lesson("02_light_bending", 1)
    panel.set_language("fr")
    assert panel.chooser.itemText(0) == "Bienvenue : un trou noir devant la Voie lactée"
    assert panel.step_title.text().endswith("La déviation de la lumière") and panel.step_index == 1
    assert shown_text(panel.text).startswith("La lumière suit maintenant")
    assert 'href="glossary:silhouette"' in panel.text.text()
    panel.text.linkActivated.emit("glossary:silhouette")
    assert panel.term.isVisibleTo(panel) and panel.term.text().startswith("<b>silhouette</b>\u00a0: Les directions")
    assert panel.questions[1].prompt.text().startswith("Question 2. De quelle distance")
    panel.questions[1].number.setText("28,9")  # a decimal comma is read as the number it is
    panel.questions[1].check_button.click()
    assert outcome(panel.questions[1]).startswith("✔")
    panel.show_lesson("09_radial_plunge", 0)  # every lesson is translated
    assert shown_text(panel.text).startswith("Vous tombez radialement")
    panel.set_language("en")
    assert panel.chooser.itemText(0).startswith("Welcome")


@pytest.mark.parametrize("language, lessons", [("en", 11), ("fr", 11)])
def test_the_lessons_and_their_questions_fit_the_panel_at_1024x768(sized_window, language, lessons):
    """Every step, in English and in French, its narration whole without scrolling and no word
    wider than the panel (as tests/gui/test_layout.py asks of the English); its questions tab,
    raised, cuts no text either."""
    from PySide6.QtWidgets import QApplication, QDockWidget

    window = sized_window(1024, 768)
    next(dock for dock in window.findChildren(QDockWidget) if dock.windowTitle() == "Lesson").raise_()
    panel = window.lesson_panel
    panel.ask_predictions = False  # the narration itself, not the "predict first" line
    panel.set_language(language)
    area = panel.text.parentWidget()
    problems = []
    for name in panel.names[:lessons]:
        for index in range(len(panel._lesson(name).steps)):
            panel.show_lesson(name, index)
            QApplication.processEvents()
            if panel.text.heightForWidth(area.width()) > area.height() or \
                    panel.text.minimumSizeHint().width() > area.width():
                problems.append(f"{name} step {index + 1}: the narration does not fit")
            if panel.questions or panel.tasks:
                panel.tabs.setCurrentIndex(1)
                QApplication.processEvents()
                problems += [f"{name} step {index + 1}: {problem}" for problem in walk_panels(window)
                             if problem.startswith("Lesson")]
    assert problems == []


def test_an_unknown_language_is_one_line_naming_the_option():
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-m", "relviz", "gui", "--language", "xx"], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 2 and done.stderr.strip().splitlines() == [
        "relviz gui: error: --language: relviz has no 'xx'; it has: en, fr"]
