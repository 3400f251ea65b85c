"""`relviz lessons --json` and `relviz worksheet`: every lesson, read back by a parser."""

from __future__ import annotations

import base64
import io
import json
from html.parser import HTMLParser

import pytest
from PIL import Image

from relviz.cli import main
from relviz.teaching.lessons import lesson_names, load_lesson

PICTURE = (96, 72)  # small pictures: the test reads them, nobody looks at them


def test_lessons_json_lists_every_step_with_its_questions_and_tasks(capsys):
    assert main(["lessons", "--json"]) == 0
    lessons = json.loads(capsys.readouterr().out)["lessons"]
    assert [entry["name"] for entry in lessons] == lesson_names()
    for entry in lessons:
        lesson = load_lesson(entry["name"])
        assert [step["title"] for step in entry["steps"]] == [step.title for step in lesson.steps]
        assert [step["text"] for step in entry["steps"]] == [step.text for step in lesson.steps]
        for step, record in zip(lesson.steps, entry["steps"]):
            assert [q["prompt"] for q in record["questions"]] == [q.prompt for q in step.questions]
            assert [t["prompt"] for t in record["tasks"]] == [t.prompt for t in step.tasks]
            for question, q in zip(step.questions, record["questions"]):
                if question.numeric:
                    assert (q["answer"], q["tolerance"], q["explanation"]) == (
                        question.answer, question.tolerance, question.explain[0])
                else:  # the answer counts choices from 1, as the lesson file does
                    assert q["choices"][q["answer"] - 1] == q["answer_text"] == question.choices[question.answer]
                    assert len(q["explanations"]) == len(q["choices"])
    assert sum(len(step["questions"]) for entry in lessons for step in entry["steps"]) >= 30
    assert sum(len(step["tasks"]) for entry in lessons for step in entry["steps"]) >= 8


class Page(HTMLParser):
    """What the tests look for in a worksheet: the steps' sections, their pictures, answers, styles."""

    def __init__(self):
        super().__init__()
        self.sections, self.images, self.classes, self.styles, self.open = 0, [], [], [], []
        self.in_style = False

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag not in ("img", "br", "meta"):
            self.open.append(tag)
        if tag == "section" and attrs.get("class") == "step":
            self.sections += 1
        if tag == "img":
            self.images.append((self.sections, attrs["src"], attrs.get("alt", "")))
        self.classes.append(attrs.get("class", ""))
        self.in_style = tag == "style"

    def handle_endtag(self, tag):
        assert self.open and self.open.pop() == tag, f"</{tag}> closes {self.open[-1:] or 'nothing'}"
        self.in_style = False

    def handle_data(self, data):
        if self.in_style:
            self.styles.append(data)


def read_page(path):
    page = Page()
    page.feed(path.read_text(encoding="utf-8"))
    page.close()
    assert not page.open, f"unclosed: {page.open}"
    return page


@pytest.mark.parametrize("name", lesson_names())
def test_the_worksheet_of_every_lesson_with_and_without_answers(offscreen_gl, tmp_path, name, capsys):
    lesson = load_lesson(name)
    pages = {}
    for answers in (False, True):
        path = tmp_path / f"{name}{'-answers' if answers else ''}.html"
        argv = ["worksheet", name, "-o", str(path), "--size", f"{PICTURE[0]}x{PICTURE[1]}"]
        assert main(argv + (["--answers"] if answers else [])) == 0, capsys.readouterr().err
        pages[answers] = page = read_page(path)
        assert page.sections == len(lesson.steps)
        assert [section for section, _, _ in page.images] == list(range(1, len(lesson.steps) + 1))
        for _, source, alt in page.images:  # embedded: the file is self-contained
            assert source.startswith("data:image/jpeg;base64,") and alt
            picture = Image.open(io.BytesIO(base64.b64decode(source.split(",", 1)[1])))
            assert picture.size == PICTURE
        assert any("@media print" in style for style in page.styles)
    asked = sum(len(step.questions) + len(step.tasks) for step in lesson.steps)
    assert pages[False].classes.count("question") + pages[False].classes.count("task") == asked
    assert "answer" not in pages[False].classes and "teacher" not in pages[False].classes
    assert pages[True].classes.count("answer") == asked
    assert pages[True].classes.count("teacher") == sum(bool(step.teacher) for step in lesson.steps)
    predict = [n for n, step in enumerate(lesson.steps, 1) if step.predicting()]
    differ = [n for n, ((_, a, _), (_, b, _)) in enumerate(zip(pages[False].images, pages[True].images), 1) if a != b]
    assert set(differ) <= set(predict)  # only a predict step's picture waits for the answer


def test_a_worksheet_to_a_bad_name_is_one_line_naming_it(tmp_path, capsys):
    assert main(["worksheet", "00_welcome", "-o", str(tmp_path / "sheet.pdf")]) != 0
    error = capsys.readouterr().err.strip()
    assert "worksheet" in error and "sheet.pdf" in error and len(error.splitlines()) == 1
