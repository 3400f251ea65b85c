"""A student's progress through the lessons: per lesson, the steps seen, the questions answered
right, the find-it tasks found and the step last shown (to resume there). Kept as one JSON text, which
the window stores in its settings (QSettings: the platform's config folder). No Qt."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

MAX_PROGRESS_CHARS = 1_000_000
"""The longest stored progress read: every shipped lesson seen whole is ~3 kB, so a megabyte is a few
hundred lessons' worth; a longer one (hand-edited, or grown without bound) is refused, not parsed at
every step change."""
MAX_STEP = 100_000
"""Step numbers in a stored progress lie in [0, MAX_STEP): lessons are bounded far below that."""


@dataclass
class LessonProgress:
    """One lesson's progress; steps count from 0, questions and tasks are "step.index" (from 0)."""

    steps: set[int] = field(default_factory=set)
    questions: set[str] = field(default_factory=set)
    tasks: set[str] = field(default_factory=set)
    last_step: int = 0


@dataclass
class Progress:
    """Every lesson's progress, by lesson name."""

    lessons: dict[str, LessonProgress] = field(default_factory=dict)

    def of(self, name: str) -> LessonProgress:
        return self.lessons.setdefault(name, LessonProgress())

    def seen(self, name: str, step: int) -> None:
        lesson = self.of(name)
        lesson.steps.add(step)
        lesson.last_step = step

    def answered(self, name: str, step: int, question: int) -> None:
        self.of(name).questions.add(f"{step}.{question}")

    def found(self, name: str, step: int, task: int) -> None:
        self.of(name).tasks.add(f"{step}.{task}")

    def is_answered(self, name: str, step: int, question: int) -> bool:
        return name in self.lessons and f"{step}.{question}" in self.lessons[name].questions

    def is_found(self, name: str, step: int, task: int) -> bool:
        return name in self.lessons and f"{step}.{task}" in self.lessons[name].tasks

    def resume_step(self, name: str, steps: int | None = None) -> int:
        """The step to open a lesson at: where the student left it (0 if never opened), within
        [0, steps) where the lesson's number of steps is given."""
        step = max(self.lessons[name].last_step, 0) if name in self.lessons else 0
        return min(step, steps - 1) if steps else step

    def merged(self, other: Progress) -> Progress:
        """This progress and ``other``'s (another window's, saved to the same settings): steps,
        questions and tasks of both; the step to resume at is this one's where it has the lesson."""
        lessons = {}
        for name in self.lessons.keys() | other.lessons.keys():
            mine, theirs = self.lessons.get(name), other.lessons.get(name)
            if mine is None or theirs is None:
                one = mine or theirs
                lessons[name] = LessonProgress(set(one.steps), set(one.questions), set(one.tasks), one.last_step)
            else:
                lessons[name] = LessonProgress(mine.steps | theirs.steps, mine.questions | theirs.questions,
                                               mine.tasks | theirs.tasks, mine.last_step)
        return Progress(lessons)

    def to_json(self) -> str:
        return json.dumps({name: {"steps": sorted(p.steps), "questions": sorted(p.questions),
                                  "tasks": sorted(p.tasks), "last_step": p.last_step}
                           for name, p in self.lessons.items()}, sort_keys=True)

    @classmethod
    def from_json(cls, text: str | None) -> Progress:
        """The progress stored as JSON; anything unreadable (an old or hand-edited file) is no progress."""
        try:
            return cls.parse(text)
        except ValueError:
            return cls()

    @classmethod
    def parse(cls, text: object) -> Progress:
        """The progress stored as JSON ("" or None: none); ValueError saying why where it cannot be
        read (not text, too long, not JSON, nested too deep, a step that is not a whole number in
        [0, MAX_STEP), a missing field)."""
        if text is None or text == "":
            return cls()
        if not isinstance(text, str):
            raise ValueError(f"the progress is not text but {type(text).__name__}")
        if len(text) > MAX_PROGRESS_CHARS:
            raise ValueError(f"the progress is {len(text)} characters long, more than {MAX_PROGRESS_CHARS}")
        try:
            data = json.loads(text)
        except RecursionError:
            raise ValueError("the progress is nested too deep") from None
        except ValueError as error:
            raise ValueError(f"the progress is not JSON: {error}") from None
        if not isinstance(data, dict):
            raise ValueError("the progress is not a JSON object")
        lessons = {}
        for name, entry in data.items():
            if not isinstance(entry, dict):
                raise ValueError(f"lesson {name!r}: not a JSON object")
            try:
                lessons[name] = LessonProgress(
                    steps={_step(s, name, "steps") for s in _list(entry["steps"], name, "steps")},
                    questions={_item(q, name, "questions") for q in _list(entry["questions"], name, "questions")},
                    tasks={_item(t, name, "tasks") for t in _list(entry["tasks"], name, "tasks")},
                    last_step=_last_step(entry["last_step"], name))
            except KeyError as error:
                raise ValueError(f"lesson {name!r}: no {error.args[0]}") from None
        return cls(lessons)


def _list(value: object, lesson: str, field_name: str) -> list:
    if not isinstance(value, list):
        raise ValueError(f"lesson {lesson!r}: {field_name} is not a list")
    return value


def _step(value: object, lesson: str, field_name: str) -> int:
    """A step number: a whole number in [0, MAX_STEP) (1e400, -3, 2.5, true and "4" are not)."""
    if isinstance(value, float) and math.isfinite(value) and value.is_integer():
        value = int(value)
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < MAX_STEP:
        raise ValueError(f"lesson {lesson!r}: {field_name} holds {str(value)[:40]!r}, "
                         f"not a step number in [0, {MAX_STEP})")
    return value


def _last_step(value: object, lesson: str) -> int:
    """The step to resume at: a whole number, clamped to [0, MAX_STEP) (a hand-edited -3 opens the
    first step); 1e400, 2.5, true and "4" are not read."""
    if isinstance(value, int) and not isinstance(value, bool):
        return min(max(value, 0), MAX_STEP - 1)
    return _step(value, lesson, "last_step")


def _item(value: object, lesson: str, field_name: str) -> str:
    """A question or task: "step.index" ("3.0")."""
    if not isinstance(value, str) or len(value) > 20:
        raise ValueError(f"lesson {lesson!r}: {field_name} holds {str(value)[:40]!r}, not \"step.index\"")
    return value
