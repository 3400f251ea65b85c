"""The lesson progress in the window's settings (issue 26 faults 2, 3, 9, 11): a corrupted setting is
no progress and one warning naming the file; a resume step out of range opens a step that exists;
two windows with one settings file keep both windows' progress; a settings file that cannot be
written is said once."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QSettings

from relviz.teaching.progress import MAX_PROGRESS_CHARS, Progress

from gui_helpers import destroy_now


def make_panel(light_scene):
    from relviz.gui.lesson_panel import LessonPanel
    from relviz.gui.model import SceneModel
    from relviz.gui.player import Player

    model = SceneModel(light_scene)
    return LessonPanel(model, Player(model))


def seen(name: str, *steps: int) -> Progress:
    progress = Progress()
    for step in steps:
        progress.seen(name, step)
    return progress


NESTED = "[" * 100_000 + "]" * 100_000
CORRUPTED = {
    "a step of 1e400": '{"00_welcome": {"steps": [1e400], "questions": [], "tasks": [], "last_step": 0}}',
    "a last step of 1e400": '{"00_welcome": {"steps": [0], "questions": [], "tasks": [], "last_step": 1e400}}',
    "an array nested 100 000 deep": NESTED,
    "16 MB": seen("00_welcome", 1).to_json()[:-1] + ', "x": "' + "x" * 16_000_000 + '"}',
    "a step that is text": '{"00_welcome": {"steps": ["1"], "questions": [], "tasks": [], "last_step": 0}}',
}


@pytest.mark.parametrize("what", CORRUPTED)
def test_a_corrupted_progress_is_no_progress_and_one_warning_naming_the_file(qapp, light_scene, capsys, what):
    from relviz.gui.lesson_panel import PROGRESS_KEY

    QSettings().setValue(PROGRESS_KEY, CORRUPTED[what])
    QSettings().sync()
    panel = make_panel(light_scene)
    assert panel.progress == Progress()
    panel.show_lesson(panel.names[0], 1)
    panel.show_step(0)
    warnings = capsys.readouterr().err.strip().splitlines()
    assert len(warnings) == 1 and QSettings().fileName() in warnings[0] and "cannot be read" in warnings[0]
    assert Progress.parse(QSettings().value(PROGRESS_KEY)) == seen(panel.names[0], 1, 0)  # saved anew
    destroy_now(panel)


def test_a_progress_stored_as_bytes_is_no_progress(qapp, light_scene, capsys):
    """`@ByteArray(\\xff\\xfe)`, as a hand edit or another program may leave it: Qt reads it as bytes."""
    from pathlib import Path

    path = QSettings().fileName()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="latin-1") as file:
        file.write("[lessons]\nprogress=@ByteArray(\\xff\\xfe)\n")
    panel = make_panel(light_scene)
    assert panel.progress == Progress()
    warnings = capsys.readouterr().err.strip().splitlines()
    assert len(warnings) == 1 and path in warnings[0] and "not text" in warnings[0]
    destroy_now(panel)


def test_a_progress_longer_than_the_limit_is_refused_before_it_is_parsed():
    with pytest.raises(ValueError, match="characters long"):
        Progress.parse(" " * (MAX_PROGRESS_CHARS + 1))
    assert Progress.parse(" " * 10 + seen("a", 2).to_json()) == seen("a", 2)


def test_a_negative_resume_step_opens_the_first_step_and_the_panel_stays_consistent(qapp, light_scene):
    from relviz.gui.lesson_panel import PROGRESS_KEY

    panel = make_panel(light_scene)
    longest = max(range(len(panel.names)), key=lambda i: len(panel._lesson(panel.names[i]).steps))
    other = next(i for i in range(len(panel.names)) if i != longest)
    stored = Progress.parse(seen(panel.names[other], 0).to_json().replace('"last_step": 0', '"last_step": -3'))
    assert stored.resume_step(panel.names[other]) == 0
    QSettings().setValue(PROGRESS_KEY, stored.to_json().replace('"last_step": 0', '"last_step": -3'))
    destroy_now(panel)
    panel = make_panel(light_scene)
    last = len(panel._lesson(panel.names[longest]).steps) - 1
    panel.show_lesson(panel.names[longest], last)
    panel.chooser.activated.emit(other)
    assert panel.chooser.currentIndex() == other and panel.lesson.name == panel.names[other]
    assert panel.step_index == 0 and panel.step_title.text()
    panel.teacher_note()  # the window's P, F5 and Esc read the step shown: IndexError before
    panel.caption()
    panel.toggle_animation()
    destroy_now(panel)


def test_two_windows_with_one_settings_file_keep_both_progresses(qapp, light_scene):
    from relviz.gui.lesson_panel import PROGRESS_KEY

    first, second = make_panel(light_scene), make_panel(light_scene)
    a, b = first.names[0], first.names[1]
    first.show_lesson(a, 0)
    first.show_step(1)
    second.show_lesson(b, 0)  # saved last: the first window's steps were lost
    stored = Progress.parse(QSettings().value(PROGRESS_KEY))
    assert stored.lessons[a].steps == {0, 1} and stored.lessons[b].steps == {0}
    assert stored.resume_step(a) == 1
    destroy_now(first)
    destroy_now(second)
    third = make_panel(light_scene)
    assert third.progress.lessons[a].steps == {0, 1} and third.progress.lessons[b].steps == {0}
    destroy_now(third)


def test_a_settings_file_that_cannot_be_written_is_said_once(qapp, light_scene, capsys, tmp_path):
    from pathlib import Path

    Path(QSettings().fileName()).mkdir(parents=True)  # a folder where the file should be: no write succeeds
    panel = make_panel(light_scene)
    panel.show_lesson(panel.names[0], 0)
    panel.show_step(1)
    panel.show_step(0)
    warnings = capsys.readouterr().err.strip().splitlines()
    assert len(warnings) == 1 and "cannot be saved" in warnings[0] and QSettings().fileName() in warnings[0]
    assert panel.progress.lessons[panel.names[0]].steps == {0, 1}  # kept while the window is open
    destroy_now(panel)


def test_the_settings_are_where_the_docs_say_and_an_older_relvizs_are_carried_over(qapp):
    """docs/lessons.md: ~/.config/relviz/relviz.conf; relviz 0.1.0 wrote ~/.config/Unknown Organization/."""
    from pathlib import Path

    from relviz.gui.app import name_settings
    from relviz.gui.lesson_panel import PROGRESS_KEY

    organisation, application = qapp.organizationName(), qapp.applicationName()
    try:
        qapp.setOrganizationName("")
        qapp.setApplicationName("relviz")
        QSettings().setValue(PROGRESS_KEY, seen("00_welcome", 2).to_json())
        QSettings().sync()
        old = Path(QSettings().fileName())
        assert old.parent.name == "Unknown Organization"
        name_settings(qapp)
        new = Path(QSettings().fileName())
        assert new.parent.name == "relviz" and new.stem == "relviz"
        assert Progress.parse(QSettings().value(PROGRESS_KEY)) == seen("00_welcome", 2)
        QSettings().setValue(PROGRESS_KEY, Progress().to_json())
        name_settings(qapp)  # once: the new settings are not overwritten again
        assert Progress.parse(QSettings().value(PROGRESS_KEY)) == Progress()
    finally:
        qapp.setOrganizationName(organisation)
        qapp.setApplicationName(application)
