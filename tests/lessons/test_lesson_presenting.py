"""The presenting keys of a lesson step: ``caption`` (short, every shipped step has one) and
``labels`` (names relviz.sky.named knows); a bad one is a LessonError naming the step and the key."""

from __future__ import annotations

import pytest

from relviz.teaching.lessons import CAPTION_MAX_CHARACTERS, Lesson, LessonError, lesson_names, load_lesson
from relviz.sky.named import known_names

LESSON = """title = "t"
summary = "s"
[[step]]
title = "one"
{extra}
text = "x"
"""


def write(tmp_path, extra: str):
    path = tmp_path / "lesson.toml"
    path.write_text(LESSON.format(extra=extra), encoding="utf-8")
    return path


def test_every_shipped_step_has_a_short_caption_and_known_labels():
    for name in lesson_names():
        for step in load_lesson(name).steps:
            assert 0 < len(step.caption) <= CAPTION_MAX_CHARACTERS, (name, step.title)
            assert set(step.labels) <= set(known_names()), (name, step.title)


def test_a_step_reads_its_caption_and_labels(tmp_path):
    step = Lesson.load(write(tmp_path, 'caption = "c"\nlabels = ["Sirius", "silhouette"]')).steps[0]
    assert step.caption == "c" and step.labels == ("Sirius", "silhouette")


@pytest.mark.parametrize("extra, field, words", [
    ('labels = ["Nowhere"]', "labels", "'Nowhere' is not a label"),
    ('labels = "Sirius"', "labels", "expected a list of names"),
    (f'caption = "{"x" * (CAPTION_MAX_CHARACTERS + 1)}"', "caption", "at most"),
    ("caption = 3", "caption", "expected a non-empty string"),
])
def test_a_bad_caption_or_label_names_the_step_and_the_key(tmp_path, extra, field, words):
    with pytest.raises(LessonError) as error:
        Lesson.load(write(tmp_path, extra))
    assert error.value.step == 1 and error.value.field == field and words in str(error.value)
