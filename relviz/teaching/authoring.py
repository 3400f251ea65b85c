"""The lesson being written: a teacher's draft of steps recorded from the window, edited, reordered
and saved as a lesson file (the TOML format of docs/lessons.md), with an undo stack for every edit.

A draft step holds the whole scene it was recorded from (observer, trajectory and time, camera,
effects, sky), its words (title, narration, caption, teacher note), the names it labels, its
questions and find-it tasks (the ``[[step.question]]`` and ``[[step.task]]`` tables) and at most one
animation. Saved, step 1's scene is the lesson's ``[scene]`` (what differs from the scene defaults)
and each later step's ``set`` is what differs from the step before, so loading the file gives every
step the scene it was recorded from. No Qt, no GL: relviz/gui/editor.py only shows and edits it.
"""

from __future__ import annotations

import dataclasses
import re
import tempfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

import tomli_w

from relviz.scene import Scene, flatten_changes
from relviz.teaching.lessons import LEVELS, Animation, Lesson, LessonError, Step
from relviz.teaching.questions import DEFAULT_TOLERANCE_PX, Question, Task, read_questions, read_tasks

LESSON_HEADER = "# relviz lesson (format: docs/lessons.md)\n"
STEP_WORDS = ("title", "caption", "text", "teacher")
MY_LESSONS = "lessons"  # the folder of the user's own lessons, in the platform's data folder
TAU_KEY = "observer.tau"

Table = Mapping[str, Any]


def frozen_table(table: Mapping[str, Any]) -> Table:
    """A question's, task's or animation's table that no one can change: lists become tuples."""
    return MappingProxyType({key: tuple(value) if isinstance(value, list) else value
                             for key, value in table.items()})


def plain_table(table: Table) -> dict[str, Any]:
    """The table as TOML writes it: tuples back to lists."""
    return {key: list(value) if isinstance(value, tuple) else value for key, value in table.items()}


@dataclass(frozen=True)
class DraftStep:
    """One step of the lesson being written (its scene is never changed in place)."""

    scene: Scene
    title: str = ""
    text: str = ""
    caption: str = ""
    teacher: str = ""
    labels: tuple[str, ...] = ()
    divided: str = ""  # what the step's divided view (D) compares: one of EFFECT_ORDER, or none
    questions: tuple[Table, ...] = ()
    tasks: tuple[Table, ...] = ()
    animation: Table | None = None  # {key, from, to, seconds}


@dataclass(frozen=True)
class Draft:
    """A lesson being written: its title, summary and steps."""

    title: str = ""
    summary: str = ""
    level: str = LEVELS[0]  # whom the lesson speaks to (lessons.LEVELS)
    steps: tuple[DraftStep, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        """The lesson file's tables (docs/lessons.md): ``[scene]`` from step 1, then each step's words,
        labels, ``set`` (what changed since the step before), ``animate``, questions and tasks."""
        data: dict[str, Any] = {"title": self.title, "summary": self.summary}
        if self.level != LEVELS[0]:
            data["level"] = self.level
        previous = _flat(Scene())
        for number, step in enumerate(self.steps, start=1):
            flat = _flat(step.scene)
            changes = {key: value for key, value in flat.items() if previous[key] != value}
            if number == 1:
                data["scene"] = _nested(changes)
            previous = flat
            table: dict[str, Any] = {"title": step.title} if step.title else {}
            if step.caption:
                table["caption"] = step.caption
            if step.labels:
                table["labels"] = list(step.labels)
            if step.divided:
                table["divided"] = step.divided
            table["text"] = step.text
            if step.teacher:
                table["teacher"] = step.teacher
            if number > 1 and changes:
                table["set"] = changes
            if step.animation is not None:
                table["animate"] = plain_table(step.animation)
            if step.questions:
                table["question"] = [plain_table(question) for question in step.questions]
            if step.tasks:
                table["task"] = [plain_table(task) for task in step.tasks]
            data.setdefault("step", []).append(table)
        return data

    def to_toml(self) -> str:
        """The lesson file's text (tomli-w; floats by repr, so every scene comes back exactly)."""
        return LESSON_HEADER + tomli_w.dumps(self.to_dict(), multiline_strings=True)

    def lesson(self, path: str | Path) -> Lesson:
        """The lesson this draft saves to ``path``, read back and validated as the window reads any
        lesson file (every placeholder resolved against its step's scene); a LessonError naming ``path``,
        the step and the field when it is not valid."""
        path = Path(path)
        with tempfile.TemporaryDirectory() as folder:
            trial = Path(folder) / path.name
            trial.write_text(self.to_toml(), encoding="utf-8")
            try:
                lesson = Lesson.load(trial)
            except LessonError as error:
                raise LessonError(str(path), error.message, error.step, error.field, error.line) from None
        return dataclasses.replace(lesson, path=path)

    def save(self, path: str | Path) -> Lesson:
        """Validate (:meth:`lesson`), then write the file atomically; the lesson as it will be read."""
        from relviz.outputs import atomic_file

        lesson = self.lesson(path)
        with atomic_file(path) as temporary:
            temporary.write_text(self.to_toml(), encoding="utf-8")
        return lesson

    @classmethod
    def from_lesson(cls, lesson: Lesson) -> Draft:
        """A draft of an existing lesson, to edit it: every step with its scene, words (their
        {placeholders} as written), questions and tasks."""
        return cls(title=lesson.title, summary=lesson.summary, level=lesson.level,
                   steps=tuple(_draft_step(step) for step in lesson.steps))


def _flat(scene: Scene) -> dict[str, Any]:
    """The scene's fields by dotted key, the title left out (a lesson's scenes take the lesson's)."""
    return {key: value for key, value in flatten_changes(scene.to_dict()) if key != "title"}


def _nested(changes: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    tables: dict[str, dict[str, Any]] = {}
    for key, value in changes.items():
        section, _, name = key.partition(".")
        tables.setdefault(section, {})[name] = value
    return tables


def question_table(question: Question) -> Table:
    """A read question as the table that reads back to it."""
    table: dict[str, Any] = {"prompt": question.prompt}
    if question.numeric:
        answer = f"{{{question.answer_placeholder}}}" if question.answer_placeholder else question.answer
        table.update(answer=answer, tolerance=question.tolerance)
        if question.unit:
            table["unit"] = question.unit
        table["explain"] = question.explain[0]
    else:
        table.update(choices=question.choices, answer=question.answer + 1, explain=question.explain)
    if question.predict:
        table["predict"] = True
    return frozen_table(table)


def task_table(task: Task) -> Table:
    """A read find-it task as the table that reads back to it."""
    table: dict[str, Any] = {"prompt": task.prompt, "find": task.find}
    if task.find == "image":
        table["star"] = task.star
    if task.find in ("image", "ring"):
        table["order"] = task.order
    if task.between:
        table["between"] = task.between
    if task.tolerance != DEFAULT_TOLERANCE_PX:
        table["tolerance"] = task.tolerance
    table.update(hint=task.hint, explain=task.explain)
    return frozen_table(table)


def animation_table(animation: Animation) -> Table:
    return frozen_table({"key": animation.key, "from": animation.start, "to": animation.end,
                         "seconds": animation.seconds})


def _draft_step(step: Step) -> DraftStep:
    """A read step as written: its {placeholders} kept (its template), its scene and animation."""
    written = step.template or step
    return DraftStep(scene=step.scene, title=written.title, text=written.text, caption=written.caption,
                     teacher=written.teacher, labels=step.labels, divided=step.divided,
                     questions=tuple(question_table(question) for question in written.questions),
                     tasks=tuple(task_table(task) for task in written.tasks),
                     animation=None if step.animation is None else animation_table(step.animation))


def _checked(kind: str, table: Mapping[str, Any]) -> Table:
    """A question or task table, read as a lesson file's would be (a QuestionError names the field)."""
    (read_questions if kind == "question" else read_tasks)([dict(table)])
    return frozen_table(table)


@dataclass
class LessonEditor:
    """The lesson being written and its history: each edit makes a new Draft, and undo / redo step
    through them. Consecutive edits of the same words of the same step (typing) are one undo."""

    draft: Draft = field(default_factory=Draft)
    listeners: list[Callable[[Draft], None]] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._undo: list[tuple[Draft, Any]] = []
        self._redo: list[Draft] = []

    # -- history ---------------------------------------------------------------------------
    def _edit(self, draft: Draft, merge: Any = None) -> None:
        """Make ``draft`` the lesson; one undo step, or the same as the last edit where ``merge``
        (not None) names the same thing."""
        if draft == self.draft:
            return
        if merge is None or not self._undo or self._undo[-1][1] != merge or self._redo:
            self._undo.append((self.draft, merge))
        self._redo.clear()
        self.draft = draft
        self._tell()

    def _tell(self) -> None:
        for listener in self.listeners:
            listener(self.draft)

    @property
    def can_undo(self) -> bool:
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        return bool(self._redo)

    def undo(self) -> None:
        if self._undo:
            self._redo.append(self.draft)
            self.draft = self._undo.pop()[0]
            self._tell()

    def redo(self) -> None:
        if self._redo:
            self._undo.append((self.draft, None))
            self.draft = self._redo.pop()
            self._tell()

    def open(self, draft: Draft) -> None:
        """Start on another lesson (a new one, or one read from a file): the history is forgotten."""
        self.draft = draft
        self._undo.clear()
        self._redo.clear()
        self._tell()

    # -- the lesson and its steps ----------------------------------------------------------
    def set_lesson(self, **words: str) -> None:
        """The lesson's ``title`` and / or ``summary``."""
        unknown = set(words) - {"title", "summary"}
        if unknown:
            raise KeyError(f"not a lesson's words: {', '.join(sorted(unknown))}")
        self._edit(dataclasses.replace(self.draft, **words), merge=("lesson", tuple(sorted(words))))

    def _steps(self, steps: list[DraftStep], merge: Any = None) -> None:
        self._edit(dataclasses.replace(self.draft, steps=tuple(steps)), merge)

    def _step(self, index: int) -> DraftStep:
        if not 0 <= index < len(self.draft.steps):
            raise IndexError(f"step {index + 1}: the lesson has steps 1 to {len(self.draft.steps)}")
        return self.draft.steps[index]

    def add_step(self, scene: Scene, labels: tuple[str, ...] = (), title: str = "",
                 after: int | None = None) -> int:
        """The scene as a new step after step ``after`` (default: the last); its index."""
        steps = list(self.draft.steps)
        index = len(steps) if after is None else after + 1
        steps.insert(index, DraftStep(scene=scene.with_changes(), title=title, labels=tuple(labels)))
        self._steps(steps)
        return index

    def set_scene(self, index: int, scene: Scene, labels: tuple[str, ...] | None = None) -> None:
        """Step ``index`` shows this scene now (and these labels, when given)."""
        changes: dict[str, Any] = {"scene": scene.with_changes()}
        if labels is not None:
            changes["labels"] = tuple(labels)
        self._replace_step(index, **changes)

    def set_words(self, index: int, **words: str) -> None:
        """A step's title, text (its narration), caption or teacher note."""
        unknown = set(words) - set(STEP_WORDS)
        if unknown:
            raise KeyError(f"not a step's words: {', '.join(sorted(unknown))}")
        self._replace_step(index, merge=("words", index, tuple(sorted(words))), **words)

    def set_labels(self, index: int, labels: tuple[str, ...]) -> None:
        self._replace_step(index, labels=tuple(labels))

    def _replace_step(self, index: int, merge: Any = None, **changes: Any) -> None:
        steps = list(self.draft.steps)
        steps[index] = dataclasses.replace(self._step(index), **changes)
        self._steps(steps, merge)

    def move_step(self, index: int, to: int) -> None:
        """Step ``index`` moved to place ``to`` (both 0-based)."""
        steps = list(self.draft.steps)
        step = self._step(index)
        if not 0 <= to < len(steps):
            raise IndexError(f"place {to + 1}: the lesson has steps 1 to {len(steps)}")
        steps.pop(index)
        steps.insert(to, step)
        self._steps(steps)

    def duplicate_step(self, index: int) -> int:
        """A copy of step ``index`` right after it; the copy's index."""
        steps = list(self.draft.steps)
        steps.insert(index + 1, self._step(index))
        self._steps(steps)
        return index + 1

    def delete_step(self, index: int) -> None:
        steps = list(self.draft.steps)
        self._step(index)
        del steps[index]
        self._steps(steps)

    # -- what a step asks, and its animation -------------------------------------------------
    def add_question(self, index: int, table: Mapping[str, Any]) -> None:
        """A ``[[step.question]]`` table (multiple choice or a number, docs/lessons.md), checked as a
        lesson file's is: a QuestionError naming the field when it is not valid."""
        step = self._step(index)
        self._replace_step(index, questions=step.questions + (_checked("question", table),))

    def add_task(self, index: int, table: Mapping[str, Any]) -> None:
        """A ``[[step.task]]`` table (a find-it task), checked as a lesson file's is."""
        step = self._step(index)
        self._replace_step(index, tasks=step.tasks + (_checked("task", table),))

    def remove_question(self, index: int, number: int) -> None:
        step = self._step(index)
        self._replace_step(index, questions=step.questions[:number] + step.questions[number + 1:])

    def remove_task(self, index: int, number: int) -> None:
        step = self._step(index)
        self._replace_step(index, tasks=step.tasks[:number] + step.tasks[number + 1:])

    def set_animation(self, index: int, key: str, end: float, seconds: float) -> None:
        """Step ``index`` plays ``key`` from its value in the step's scene (e.g. the proper time it
        was recorded at) to ``end`` over ``seconds``; checked at every save as a lesson file's is."""
        step = self._step(index)
        start = step.scene.get(key)
        self._replace_step(index, animation=frozen_table({"key": key, "from": start, "to": end, "seconds": seconds}))

    def clear_animation(self, index: int) -> None:
        self._replace_step(index, animation=None)


def placeholder_offers(scene: Scene, labels: tuple[str, ...] = (), language: str = "en") -> list[tuple[str, str]]:
    """What the editor offers to write into a step's text: each placeholder this scene defines (the
    names of relviz.teaching.check.placeholder_names, images of the objects the step labels) as
    ``("{name}", its value as the student will read it)``, e.g. ``("{ring}", "23.7°")``."""
    from relviz.scene import SceneError
    from relviz.teaching.check import placeholder_names
    from relviz.teaching.placeholders import PlaceholderError, resolve

    offers = []
    for name in placeholder_names(labels):
        try:
            offers.append((f"{{{name}}}", resolve(f"{{{name}}}", scene, language)))
        except (PlaceholderError, SceneError, ValueError, ArithmeticError):  # not defined by this scene
            continue
    return offers


def check_draft(draft: Draft, path: str | Path | None = None):
    """``relviz lessons check`` of the lesson being written, as it would be saved (not rendered: the
    window shows each step): a relviz.teaching.check.Report whose findings name ``path`` (default:
    "the lesson being written"), their line in the file it saves, the step and the field."""
    from relviz.teaching.check import check_lesson

    source = str(path) if path is not None else "the lesson being written"
    with tempfile.TemporaryDirectory() as folder:
        trial = Path(folder) / (Path(path).name if path is not None else "lesson.toml")
        trial.write_text(draft.to_toml(), encoding="utf-8")
        report = check_lesson(trial)
    report.source = source
    report.findings = [dataclasses.replace(finding, source=source) for finding in report.findings]
    if report.lesson is not None:
        report.lesson = dataclasses.replace(report.lesson, path=Path(source))
    return report


def my_lessons_folder(data_folder: str | Path) -> Path:
    """The user's own lessons: ``lessons`` in the application's data folder (the window asks Qt's
    QStandardPaths.AppDataLocation for it: ~/.local/share/relviz on Linux)."""
    return Path(data_folder) / MY_LESSONS


def my_lessons(folder: str | Path) -> list[Path]:
    """The lesson files in the user's lesson folder, by name (none when it does not exist yet)."""
    folder = Path(folder)
    return sorted(folder.glob("*.toml")) if folder.is_dir() else []


def file_name(title: str, folder: str | Path) -> Path:
    """A free file name in ``folder`` for a lesson of this title: its words in lower case joined by
    ``_`` ("The silhouette" → the_silhouette.toml), numbered where taken (the_silhouette_2.toml)."""
    stem = "_".join(re.findall(r"\w+", title.lower())) or "lesson"
    folder = Path(folder)
    path, count = folder / f"{stem}.toml", 1
    while path.exists():
        count += 1
        path = folder / f"{stem}_{count}.toml"
    return path
