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
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from relviz.teaching.glossary import keep_together
from relviz.teaching.lessons import Lesson, LessonError, Step, lesson_names, load_lesson, translated
from relviz.outputs import atomic_file, check_output
from relviz.teaching.questions import Question, Task
from relviz.scene import Scene

WORDS = {  # the worksheet's own words, by language (a lesson's words come from its translation)
    "en": {"predict": " (predict before you look)", "answer": "Answer", "right": "right", "wrong": "wrong",
           "find": "Find it", "mark": "Mark it on the picture (in the window, click it: relviz judges the click).",
           "hint": "Hint", "before": "before the step's switches: predict first", "view": "the step's view",
           "step": "Step", "teacher": "Teacher note", "answers": "teacher's copy, with answers",
           "sheet": "worksheet", "name": "Name", "date": "Date", "decimal": ".", "colon": ":"},
    "fr": {"predict": " (prédisez avant de regarder)", "answer": "Réponse", "right": "juste", "wrong": "faux",
           "find": "À trouver", "mark": "Marquez-le sur l'image (dans la fenêtre, cliquez dessus\u00a0: relviz juge le clic).",
           "hint": "Indice", "before": "avant les changements de l'étape\u00a0: prédisez d'abord", "view": "la vue de l'étape",
           "step": "Étape", "teacher": "Note pour l'enseignant", "answers": "exemplaire de l'enseignant, avec les réponses",
           "sheet": "fiche d'exercices", "name": "Nom", "date": "Date", "decimal": ",", "colon": "\u00a0:"},
}
FIND_WORDS = {"image": "a star's image", "ring": "a ring", "edge": "an edge", "bluest": "the bluest light",
              "reddest": "the reddest light"}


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

STYLE = """
body { font-family: "DejaVu Serif", Georgia, serif; max-width: 46em; margin: 2em auto; line-height: 1.4; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 1.5em; }
figure { margin: 0.5em 0; } figure img { width: 100%; max-width: 480px; display: block; }
figcaption { font-size: 0.85em; color: #444; }
.question, .task { margin: 0.8em 0; } .prompt { font-weight: bold; }
.answer-space { border-bottom: 1px solid #888; height: 2.2em; margin: 0.3em 0; }
ol.choices { list-style: upper-alpha; } .box { display: inline-block; width: 0.9em; height: 0.9em;
  border: 1px solid #333; margin-right: 0.4em; vertical-align: middle; }
.teacher, .answer { background: #eef4ff; border-left: 3px solid #36c; padding: 0.3em 0.6em; }
.nobreak { white-space: nowrap; }
@media print {
  body { margin: 0; max-width: none; font-size: 11pt; }
  section.step { break-inside: avoid; page-break-inside: avoid; }
  section.step + section.step { break-before: auto; }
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


def pictured_scene(step: Step, answers: bool) -> Scene:
    """The scene a step's picture shows: before the step's switches while a predict question waits
    (the student's copy), else the step's own scene at the start of its animation."""
    if step.predicting() and not answers:
        return step.asking.before
    return step.scene_at(0.0)


def _question_html(number: int, question: Question, answers: bool, words: dict[str, str]) -> str:
    parts = [f'<div class="question"><p class="prompt">{number}. {_text(question.prompt)}'
             f'{words["predict"] if question.predict else ""}</p>']
    if question.numeric:
        unit = f" {_text(question.unit)}" if question.unit else ""
        parts.append(f'<div class="answer-space"></div><p>{words["answer"]}{words["colon"]}{unit and " ______" + unit}</p>')
    else:
        items = "".join(f'<li><span class="box"></span>{_text(choice)}</li>' for choice in question.choices)
        parts.append(f'<ol class="choices">{items}</ol>')
    if answers:
        if question.numeric:
            answer = question.answer_text().replace(".", words["decimal"])  # numbers as a person there reads them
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


def worksheet_html(lesson: Lesson, answers: bool, render: Callable[[Sequence[Scene]], list[np.ndarray]],
                   language: str = "en") -> str:
    """The worksheet as one HTML page; ``render`` turns the steps' scenes into images."""
    words = WORDS.get(language, WORDS["en"])
    images = render([pictured_scene(step, answers) for step in lesson.steps])
    sections = []
    question_number = task_number = 0
    for number, (step, image) in enumerate(zip(lesson.steps, images), start=1):
        waiting = step.predicting() and not answers
        caption = words["before"] if waiting else words["view"]
        body = [f'<section class="step"><h2>{words["step"]} {number}{words["colon"]} {_text(step.title)}</h2>',
                f'<figure><img src="{picture_data_url(image)}" alt="{words["step"]} {number}{words["colon"]} {html.escape(step.title)}">'
                f'<figcaption>{caption}</figcaption></figure>']
        # a prediction is asked before the text that gives it away (in the student's copy)
        predictions = [question for question in step.questions if question.predict and waiting]
        for question in predictions:
            question_number += 1
            body.append(_question_html(question_number, question, answers, words))
        body.append(f"<p>{_text(step.text)}</p>")
        for question in step.questions:
            if question not in predictions:
                question_number += 1
                body.append(_question_html(question_number, question, answers, words))
        for task in step.tasks:
            task_number += 1
            body.append(_task_html(task_number, task, answers, words))
        if answers and step.teacher:
            body.append(f'<p class="teacher">{words["teacher"]}{words["colon"]} {_text(step.teacher)}</p>')
        sections.append("".join(body) + "</section>")
    copy = words["answers"] if answers else words["sheet"]
    return (f'<!DOCTYPE html>\n<html lang="{html.escape(language)}"><head><meta charset="utf-8">'
            f"<title>{html.escape(lesson.title)} ({copy})</title><style>{STYLE}</style></head><body>"
            f"<h1>{_text(lesson.title)}</h1><p><i>relviz {copy}.</i> {_text(lesson.summary)}</p>"
            f"<p>{words['name']}{words['colon']} ____________________ &nbsp; {words['date']}{words['colon']} __________</p>"
            + "\n".join(sections) + "</body></html>\n")


def write_worksheet(name_or_path: str, output: str | Path, render: Callable[[Sequence[Scene]], list[np.ndarray]],
                    answers: bool = False, language: str = "en") -> Path:
    """Write the worksheet of a lesson (shipped name or file) to ``output`` (.html), atomically, its
    words in ``language`` where the lesson is translated; ``render`` turns the steps' scenes into
    pictures (the command line's: offscreen OpenGL at the requested size)."""
    path = check_output(output, (".html", ".htm"), "worksheet")
    lesson = translated(Lesson.load(name_or_path), language)
    page = worksheet_html(lesson, answers, render, language)
    with atomic_file(path) as destination:
        destination.write_text(page, encoding="utf-8")
    return path
