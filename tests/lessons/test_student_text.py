"""What a student reads in a lesson (titles, summaries, narration, questions, tasks) is plain teaching
text: no underscore, no scene-file key, no note about the paper's typos (those are for the teacher
notes, which are never shown as the student's text)."""

from __future__ import annotations

import re

import pytest

from relviz.teaching.lessons import lesson_names, load_lesson
from relviz.scene import FIELDS

TYPO_NOTE = re.compile(r"\btypos?\b|misprint|garbled|\berrat(?:um|a)\b|\bprinted\b|mistake in the paper", re.IGNORECASE)
KEYS = sorted({key for key in FIELDS} | {key.rsplit(".", 1)[-1] for key in FIELDS if "_" in key})


def student_texts(name):
    """(where, text) of everything of the lesson a student reads: its title, summary and each step's
    student texts (Step.student_texts)."""
    lesson = load_lesson(name)
    yield "title", lesson.title
    yield "summary", lesson.summary
    for number, step in enumerate(lesson.steps, start=1):
        yield from ((f"step {number} {where}", text) for where, text in step.student_texts())


@pytest.mark.parametrize("name", lesson_names())
def test_no_student_text_holds_an_underscore_a_key_or_a_typo_note(name):
    found = []
    for where, text in student_texts(name):
        if "_" in text:
            found.append((where, "underscore"))
        found += [(where, key) for key in KEYS if re.search(rf"(?<![\w.]){re.escape(key)}(?![\w])", text)
                  and ("." in key or "_" in key)]
        found += [(where, match.group()) for match in TYPO_NOTE.finditer(text)]
    assert not found, found


def test_the_moved_notes_are_in_the_teacher_notes():
    """The notes taken out of the narration live on in its teacher notes."""
    assert "spacetime.white_hole_temperature" in load_lesson("10_maximal_extension").steps[1].teacher
    assert "82.1°" in load_lesson("09_radial_plunge").steps[2].teacher
    assert "eq. 85" in load_lesson("08_hyperbolic_flybys").steps[0].teacher
