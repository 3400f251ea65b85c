"""Small faults of issue 26 (fault 11): numbers typed with grouped digits, a numeric answer a lesson
writes as a string, a caption's limit counted in characters a reader counts, and control
characters of a lesson's text kept out of the worksheet's HTML."""

from __future__ import annotations

import numpy as np
import pytest

from relviz.teaching.lessons import CAPTION_MAX_CHARACTERS, Lesson, LessonError, shown_characters
from relviz.teaching.questions import Question, typed_number
from relviz.teaching.worksheet import worksheet_html


def write(tmp_path, step: str):
    path = tmp_path / "lesson.toml"
    path.write_text('title = "t"\nsummary = "s"\n[[step]]\ntext = "x"\n' + step + "\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("typed, decimal_sign, value", [
    ("34 900", ".", 34900.0), ("34\u202f900", ",", 34900.0), ("1 000 000", ".", 1e6),
    ("34,900", ".", 34900.0),  # English groups thousands with commas: not 34.9
    ("34,900", ",", 34.9), ("1,234.5", ".", 1234.5), ("3,5", ".", 3.5), ("−2.5", ".", -2.5),
    ("12 34", ".", None), ("three", ".", None), ("nan", ".", None), ("1e400", ".", None),
])
def test_a_typed_number_reads_grouped_digits_and_the_languages_decimal_sign(typed, decimal_sign, value):
    assert typed_number(typed, decimal_sign) == value


def test_a_distance_typed_with_grouped_digits_is_judged_right():
    question = Question(prompt="How far?", answer=34900.0, explain=("So far.",), tolerance=50.0, unit="km")
    assert question.judge("34 900").right and question.judge("34,900").right
    assert not question.judge("34,900", ",").right  # 34.9 in French
    assert question.judge(34900).right


@pytest.mark.parametrize("key", ["answer", "tolerance"])
def test_a_numeric_answer_or_tolerance_written_as_a_string_is_refused_as_a_choices_is(tmp_path, key):
    values = {"answer": "1.0", "tolerance": "0.5"}
    values[key] = f'"{values[key]}"'
    step = ('[[step.question]]\nprompt = "?"\nexplain = "x"\n'
            + "".join(f"{name} = {value}\n" for name, value in values.items()))
    with pytest.raises(LessonError) as error:
        Lesson.load(write(tmp_path, step))
    assert error.value.field == f"question 1.{key}", str(error.value)
    with pytest.raises(LessonError):  # a choice's answer as a string: refused already
        Lesson.load(write(tmp_path, '[[step.question]]\nprompt = "?"\nchoices = ["a", "b"]\nanswer = "1"\n'
                                    'explain = ["x", "y"]\n'))


def test_the_caption_limit_counts_a_letter_and_its_combining_accent_as_one(tmp_path):
    word = "e\u0301" * 9  # "ééééééééé" written decomposed: 9 letters, 18 code points
    caption = " ".join([word] * 14)  # 139 letters and spaces, 265 code points
    assert shown_characters(caption) == 139 <= CAPTION_MAX_CHARACTERS < len(caption)
    lesson = Lesson.load(write(tmp_path, f'caption = "{caption}"'))
    assert lesson.steps[0].caption == caption
    with pytest.raises(LessonError, match="at most 140 characters .* got 149"):
        Lesson.load(write(tmp_path, f'caption = "{" ".join([word] * 15)}"'))


def test_control_characters_of_a_lessons_text_stay_out_of_the_worksheet(tmp_path):
    path = tmp_path / "controls.toml"
    path.write_text('title = "Bell\\u0007 and null\\u0000"\nsummary = "s\\u001b[31m"\n[[step]]\n'
                    'title = "a\\u0000b"\ntext = "ring\\u0007 the\\u0085 bell"\n', encoding="utf-8")
    lesson = Lesson.load(path)
    assert "\x07" in lesson.steps[0].text

    def render(scenes):
        return [np.full((8, 8, 3), 128, np.uint8) for _ in scenes]

    page = worksheet_html(lesson, answers=True, render=render)
    controls = [c for c in page if (ord(c) < 32 and c not in "\t\n\r") or 0x7F <= ord(c) < 0xA0]
    assert not controls and "ring the bell" in page and "Bell and null" in page
