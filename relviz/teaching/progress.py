"""A student's progress through the lessons: per lesson, the steps seen, the questions answered
right, the find-it tasks found and the step last shown (to resume there). Kept as one JSON text, which
the window stores in its settings (QSettings: the platform's config folder). No Qt."""

from __future__ import annotations

import json
from dataclasses import dataclass, field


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

    def resume_step(self, name: str) -> int:
        """The step to open a lesson at: where the student left it (0 if never opened)."""
        return self.lessons[name].last_step if name in self.lessons else 0

    def to_json(self) -> str:
        return json.dumps({name: {"steps": sorted(p.steps), "questions": sorted(p.questions),
                                  "tasks": sorted(p.tasks), "last_step": p.last_step}
                           for name, p in self.lessons.items()}, sort_keys=True)

    @classmethod
    def from_json(cls, text: str | None) -> Progress:
        """The progress stored as JSON; anything unreadable (an old or hand-edited file) is no progress."""
        try:
            data = json.loads(text or "{}")
            return cls({str(name): LessonProgress(steps={int(s) for s in entry["steps"]},
                                                  questions={str(q) for q in entry["questions"]},
                                                  tasks={str(t) for t in entry["tasks"]},
                                                  last_step=int(entry["last_step"]))
                        for name, entry in data.items()})
        except (ValueError, TypeError, KeyError, AttributeError):
            return cls()
