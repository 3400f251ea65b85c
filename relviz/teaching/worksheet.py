"""Lessons for teachers, outside the window: every lesson as JSON (``relviz lessons --json``) and a
printable worksheet of one lesson (``relviz worksheet LESSON -o sheet.html [--answers]``).

The worksheet is one self-contained HTML file: per step its title, narration, one picture rendered
headless from the step's scene (embedded as a data: URL; for a predict question the scene before
the step's switches, so the picture does not give the answer away), the questions with room to
answer and the find-it tasks. The answers, explanations and teacher notes only with ``answers``
(the teacher's copy). A print stylesheet keeps each step on one page where it fits.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from relviz.i18n import QT_TRANSLATE_NOOP, colon, translate, with_decimal_sign
from relviz.teaching.glossary import keep_together
from relviz.teaching.lessons import Lesson, LessonError, Step, lesson_names, load_lesson, translated
from relviz.outputs import atomic_file, check_output
from relviz.teaching.questions import Question, Task, plain_number
from relviz.scene import Scene
from relviz.sky.named import RING, SILHOUETTE, sky_objects

def question_dict(question: Question) -> dict:
    """A question for JSON: its prompt, kind, choices, answer (a choice's number from 1, or the
    number with its tolerance and unit) and explanations (one per choice, or one)."""
    record = {"prompt": question.prompt, "kind": "number" if question.numeric else "choice",
              "predict": question.predict}
    if question.numeric:
        record.update(answer=question.answer, tolerance=question.tolerance, unit=question.unit,
                      explanation=question.explain[0])
    else:
        record.update(choices=list(question.choices), answer=question.answer + 1,
                      answer_text=question.choices[question.answer], explanations=list(question.explain))
    return record


def task_dict(task: Task) -> dict:
    """A find-it task for JSON: what to click, how it is judged, the hint and the explanation."""
    record = {"prompt": task.prompt, "find": task.find, "tolerance_px": task.tolerance, "hint": task.hint,
              "explanation": task.explain}
    if task.find == "image":
        record.update(star_hip=task.star, order=task.order)
    if task.find == "ring":
        record["order"] = task.order
    if task.between:
        record["between"] = list(task.between)
    return record


def lesson_dict(lesson: Lesson) -> dict:
    """A lesson for JSON: its name, title, summary and steps with their text, teacher note,
    questions and tasks."""
    return {
        "name": lesson.name, "title": lesson.title, "summary": lesson.summary,
        "steps": [{"number": number, "title": step.title, "text": step.text, "teacher": step.teacher,
                   "questions": [question_dict(q) for q in step.questions],
                   "tasks": [task_dict(t) for t in step.tasks]}
                  for number, step in enumerate(lesson.steps, start=1)],
    }


def lessons_json(language: str = "en", names: Sequence[str] | None = None) -> str:
    """Every shipped lesson in teaching order (or the lessons or files ``names``) as one JSON document,
    in ``language`` where translated; one that cannot be read is its name and its ``error``."""
    def entry(name: str) -> dict:
        try:
            return lesson_dict(load_lesson(name, language))
        except LessonError as error:
            return {"name": name, "error": str(error)}

    return json.dumps({"language": language, "lessons": [entry(name) for name in names or lesson_names()]},
                      ensure_ascii=False, indent=2)


# -- the worksheet ------------------------------------------------------------------------

WORDS = {  # the worksheet's own words, translated through relviz/gui/translations (relviz.i18n)
    "predict": QT_TRANSLATE_NOOP("Worksheet", "(predict before you look)"),
    "why": QT_TRANSLATE_NOOP("Worksheet", "Why do you think so?"),
    "working": QT_TRANSLATE_NOOP("Worksheet", "How did you find it?"),
    "answer": QT_TRANSLATE_NOOP("Worksheet", "Answer"),
    "right": QT_TRANSLATE_NOOP("Worksheet", "right"),
    "wrong": QT_TRANSLATE_NOOP("Worksheet", "wrong"),
    "find": QT_TRANSLATE_NOOP("Worksheet", "Find it"),
    "mark": QT_TRANSLATE_NOOP("Worksheet",
                              "Mark it on the picture above (in the window, click it: relviz judges the click)."),
    "hint": QT_TRANSLATE_NOOP("Worksheet", "Hint"),
    "before": QT_TRANSLATE_NOOP("Worksheet", "before the step's switches: predict first"),
    "then": QT_TRANSLATE_NOOP("Worksheet", "Now look: the step's view, once you have answered"),
    "view": QT_TRANSLATE_NOOP("Worksheet", "the step's view"),
    "step": QT_TRANSLATE_NOOP("Worksheet", "Step"),
    "teacher": QT_TRANSLATE_NOOP("Worksheet", "Teacher note"),
    "answers": QT_TRANSLATE_NOOP("Worksheet", "teacher's copy, with answers"),
    "sheet": QT_TRANSLATE_NOOP("Worksheet", "worksheet"),
    "name": QT_TRANSLATE_NOOP("Worksheet", "Name"),
    "date": QT_TRANSLATE_NOOP("Worksheet", "Date"),
}
CHARACTERS_PER_LINE = 70  # of handwriting across the page's width, about
MIN_LINES, MAX_LINES = 2, 8


def words(language: str) -> dict[str, str]:
    """The worksheet's words in ``language`` (English where the catalogue has none), and its colon."""
    return {key: translate("Worksheet", text, language) for key, text in WORDS.items()} | {"colon": colon(language)}


STYLE = """
body { font-family: "DejaVu Serif", Georgia, serif; max-width: 46em; margin: 2em auto; line-height: 1.4; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 1.5em; }
figure { margin: 0.5em 0; } figure img { width: 100%; max-width: 480px; display: block; border: 1px solid #999; }
figcaption { font-size: 0.85em; color: #444; }
.question, .task { margin: 0.8em 0; } .prompt { font-weight: bold; }
.lines { margin: 0.3em 0 0.6em; } .line { border-bottom: 1px solid #888; height: 2em; }
.number-answer { margin: 0.4em 0; }
ol.choices { list-style: upper-alpha; } .box { display: inline-block; width: 0.9em; height: 0.9em;
  border: 1px solid #333; margin-right: 0.4em; vertical-align: middle; }
.teacher, .answer { background: #eef4ff; border-left: 3px solid #36c; padding: 0.3em 0.6em; }
.nobreak { white-space: nowrap; }
@media print {
  body { margin: 0; max-width: none; font-size: 11pt; }
  figure, .question, .task, .opening { break-inside: avoid; page-break-inside: avoid; }
  h2 { break-after: avoid; page-break-after: avoid; }
  .teacher, .answer { background: none; border-left: 2px solid #000; }
  a { color: inherit; text-decoration: none; }
}
"""


def _text(text: str) -> str:
    return keep_together(html.escape(text, quote=False)).replace("\n", "<br>")


def picture_data_url(image: np.ndarray) -> str:
    """An (H, W, 3) uint8 image as an embedded JPEG data: URL."""
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image)).save(buffer, format="JPEG", quality=85)
    return "data:image/jpeg;base64," + base64.b64encode(buffer.getvalue()).decode("ascii")


def pictured_scenes(step: Step, answers: bool) -> list[Scene]:
    """The scenes a step's pictures show: while a predict question waits (the student's copy) the
    scene before the step's switches, for the prediction, then the step's own scene, for the rest
    (its text, its other questions, its find-it tasks); else the step's own scene alone, at the start
    of its animation."""
    if step.predicting() and not answers:
        return [step.asking.before, step.scene_at(0.0)]
    return [step.scene_at(0.0)]


def writing_lines(answer_text: str) -> int:
    """The lines of room to write an answer of that length (the model answer: its explanation), in
    MIN_LINES … MAX_LINES."""
    return min(MAX_LINES, max(MIN_LINES, math.ceil(len(answer_text) / CHARACTERS_PER_LINE)))


def _lines(count: int, label: str) -> str:
    return (f'<div class="lines" data-lines="{count}"><p>{label}</p>'
            + '<div class="line"></div>' * count + "</div>")


def _number(value: float, language: str) -> str:
    return with_decimal_sign(plain_number(value), language)


def _question_html(number: int, question: Question, answers: bool, words: dict[str, str], language: str) -> str:
    parts = [f'<div class="question"><p class="prompt">{number}. {_text(question.prompt)}'
             f'{" " + words["predict"] if question.predict else ""}</p>']
    if question.numeric:
        unit = f" {_text(question.unit)}" if question.unit else ""
        parts.append(f'<p class="number-answer">{words["answer"]}{words["colon"]} ____________{unit}</p>')
        if not answers:
            parts.append(_lines(writing_lines(question.explain[0]), words["working"]))
    else:
        items = "".join(f'<li><span class="box"></span>{_text(choice)}</li>' for choice in question.choices)
        parts.append(f'<ol class="choices">{items}</ol>')
        if not answers:
            parts.append(_lines(writing_lines(question.explain[question.answer]), words["why"]))
    if answers:
        if question.numeric:
            answer = question.answer_text(lambda value: _number(value, language))
            parts.append(f'<p class="answer">{words["answer"]}{words["colon"]} {_text(answer)}. '
                         f'{_text(question.explain[0])}</p>')
        else:
            explained = "".join(f"<li>{'<b>' + words['right'] + '</b>' if index == question.answer else words['wrong']}"
                                f"{words['colon']} {_text(text)}</li>" for index, text in enumerate(question.explain))
            parts.append(f'<div class="answer">{words["answer"]}{words["colon"]} {chr(ord("A") + question.answer)}. '
                         f'<ol class="choices">{explained}</ol></div>')
    return "".join(parts) + "</div>"


def _task_html(number: int, task: Task, answers: bool, words: dict[str, str]) -> str:
    parts = [f'<div class="task"><p class="prompt">{words["find"]} {number}{words["colon"]} {_text(task.prompt)}</p>'
             f'<p>{words["mark"]}</p>']
    if answers:
        parts.append(f'<p class="answer">{words["hint"]}{words["colon"]} {_text(task.hint)} '
                     f'{words["answer"]}{words["colon"]} {_text(task.explain)}</p>')
    return "".join(parts) + "</div>"


def _figure(image: np.ndarray, number: int, step: Step, caption: str, words: dict[str, str]) -> str:
    alt = f'{words["step"]} {number}{words["colon"]} {step.title} ({caption})'
    return (f'<figure><img src="{picture_data_url(image)}" alt="{html.escape(alt)}">'
            f'<figcaption>{_text(caption)}</figcaption></figure>')


Render = Callable[[Sequence[Scene]], list[np.ndarray]]
Lighten = Callable[[np.ndarray, Scene, Sequence[str]], np.ndarray]


def worksheet_html(lesson: Lesson, answers: bool, render: Render, language: str = "en",
                   light: Lighten | None = None) -> str:
    """The worksheet as one HTML page; ``render`` turns the steps' scenes into images, and ``light``
    (where given) redraws each for print with the names it labels (relviz.render.printed.light_picture)."""
    said = words(language)
    scenes = [pictured_scenes(step, answers) for step in lesson.steps]
    images = iter(render([scene for step_scenes in scenes for scene in step_scenes]))
    sections = []
    question_number = task_number = 0
    for number, (step, step_scenes) in enumerate(zip(lesson.steps, scenes), start=1):
        pictures = [next(images) for _ in step_scenes]
        if light:
            pictures = [light(image, scene, printed_labels(step, answers))
                        for image, scene in zip(pictures, step_scenes)]
        heading = f'<h2>{said["step"]} {number}{said["colon"]} {_text(step.title)}</h2>'
        waiting = len(pictures) == 2
        predictions = [question for question in step.questions if question.predict and waiting]
        first = _figure(pictures[0], number, step, said["before"] if waiting else said["view"], said)
        body = [f'<section class="step"><div class="opening">{heading}{first}</div>']  # printed: never apart
        if waiting:  # the prediction, with room for it, before the view and the text that give it away
            for question in predictions:
                question_number += 1
                body.append(_question_html(question_number, question, answers, said, language))
            body.append(_figure(pictures[-1], number, step, said["then"], said))
        body.append(f'<p class="narration">{_text(step.text)}</p>')
        for question in step.questions:
            if question not in predictions:
                question_number += 1
                body.append(_question_html(question_number, question, answers, said, language))
        for task in step.tasks:
            task_number += 1
            body.append(_task_html(task_number, task, answers, said))
        if answers and step.teacher:
            body.append(f'<p class="teacher">{said["teacher"]}{said["colon"]} {_text(step.teacher)}</p>')
        sections.append("".join(body) + "</section>")
    copy = said["answers"] if answers else said["sheet"]
    return without_controls(f'<!DOCTYPE html>\n<html lang="{html.escape(language)}"><head><meta charset="utf-8">'
            f"<title>{html.escape(lesson.title)} ({copy})</title><style>{STYLE}</style></head><body>"
            f"<h1>{_text(lesson.title)}</h1><p><i>relviz {copy}.</i> {_text(lesson.summary)}</p>"
            f"<p>{said['name']}{said['colon']} ____________________ &nbsp; {said['date']}{said['colon']} __________</p>"
            + "\n".join(sections) + "</body></html>\n")


CONTROLS = dict.fromkeys([*range(0x00, 0x09), 0x0B, 0x0C, *range(0x0E, 0x20), *range(0x7F, 0xA0)])
"""The control characters HTML forbids (all of C0 but tab, line feed and carriage return; DEL; C1)."""


def without_controls(page: str) -> str:
    """The page without the control characters a lesson's text may hold (NUL, BEL…): a browser shows
    them as boxes or stops reading there."""
    return page.translate(CONTROLS)


# -- pictures for print ---------------------------------------------------------------------

TASK_TARGETS = {"ring": RING, "edge": SILHOUETTE}  # the label that would give a find-it task's answer away
def printed_labels(step: Step, answers: bool) -> tuple[str, ...]:
    """The names a printed picture labels: the step's labels, less (in the student's copy) those that
    answer one of its find-it tasks (item 9 of the window's rule: a task never labels its target)."""
    if answers:
        return step.labels
    hidden = {TASK_TARGETS[task.find] for task in step.tasks if task.find in TASK_TARGETS}
    starred = {task.star for task in step.tasks if task.find == "image"}
    objects = sky_objects()
    return tuple(name for name in step.labels
                 if name not in hidden and getattr(objects.get(name), "hip", None) not in starred)


def write_worksheet(name_or_path: str, output: str | Path, render: Render, answers: bool = False,
                    language: str = "en", light: Lighten | None = None) -> Path:
    """Write the worksheet of a lesson (shipped name or file) to ``output`` (.html), atomically, its
    words in ``language`` where the lesson is translated; ``render`` turns the steps' scenes into
    pictures (the command line's: offscreen OpenGL at the requested size); ``light``: pictures that
    save ink (relviz.render.printed.light_picture)."""
    path = check_output(output, (".html", ".htm"), "worksheet")
    lesson = translated(Lesson.load(name_or_path), language)
    page = worksheet_html(lesson, answers, render, language, light)
    with atomic_file(path) as destination:
        destination.write_text(page, encoding="utf-8")
    return path
