"""Lessons: TOML files of steps, each a scene with teaching text and at most one animation.

A lesson has a base ``[scene]`` and a list of ``[[step]]`` tables. Each step's scene is the
previous step's scene with the step's ``set`` applied in one batched ``Scene.with_changes``, so a
step changes only what it names; an ``animate`` table moves one numeric key linearly in time while
the step plays, and does not carry over to the next step. The format is in docs/lessons.md.
Every error names the file, the step (counted from 1) and the field. No Qt, no GL.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import numbers
import re
import unicodedata
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any


from relviz.physics.orbits import FAR_FACTOR, OrbitParameterError, far_proper_time
from relviz.teaching.placeholders import PlaceholderError, answer_value, resolve
from relviz.teaching.questions import Question, QuestionError, Task, read_questions, read_tasks
from relviz.teaching.toml_lines import key_lines, line_of
from relviz.resources import resource_dir
from relviz.scene import EFFECT_ORDER, FIELDS, Scene, SceneError, field_spec
from relviz.scene import flatten_changes  # the dotted keys with_changes applies
from relviz.scene import io as scene_io
from relviz.scene.fields import describe, shown

DEFAULT_LESSON = "00_welcome"
"""The lesson the app opens with: the Milky Way behind the hole, seen from r = 10."""
DEFAULT_STEP = 0
"""Index into that lesson's ``steps`` (0-based; messages count steps from 1)."""

TAU_KEY = "observer.tau"
TRAJECTORY_ENDS = ("start", "end")
LESSON_KEYS = ("title", "summary", "level", "scene", "step")
LEVELS = ("university", "school")
"""Whom a lesson speaks to (its ``level``, the first by default): the chooser groups the lessons by it."""
STUDENT_KEYS = ("title", "caption", "text")  # a step's own words a student reads
ASKED_KEYS = {"question": ("prompt", "choices", "explain"), "task": ("prompt", "hint", "explain")}
STEP_KEYS = ("title", "caption", "labels", "divided", "text", "set", "animate")
CAPTION_MAX_CHARACTERS = 140  # one or two lines of the presenting caption at 1024×768


def shown_characters(text: str) -> int:
    """The characters a reader counts: "é" written as e and a combining accent is one, not two."""
    return sum(1 for character in unicodedata.normalize("NFC", text) if not unicodedata.combining(character))
ASKING_KEYS = ("teacher", "question", "task")  # what a step asks of the student: read by _asking
ANIMATE_KEYS = ("key", "from", "to", "seconds")
MAX_ANIMATION_SECONDS = 600.0
"""The longest animation of a step (the shipped ones take 30 s at most): a movie of it at 240 fps is
144 001 frames, and nothing longer can make the window or an export run for hours or run out of memory."""
MAX_STEPS = 50
"""The most steps a lesson has (the shipped ones have 8 at most): every step's scenes are validated when
the lesson is read, and the window reads every lesson of its folder when it starts."""
MAX_LESSON_SECONDS = 1800.0
"""The longest a lesson's animations last in all (the shipped ones: 60 s at most), half a class."""
MAX_TASK_ORDER = 8
"""The highest image or ring order a find-it task may ask for: the renderer draws no image of a higher
order (relviz/render/stars.py MAX_ORDER, held equal by a test), so such a task could never be found."""
MAX_WORD_CHARACTERS = 40
"""The longest word (characters between spaces) of a lesson's text: a longer one cannot wrap and would
widen the lesson panel and the window (the shipped lessons' longest is 32, a scene key in a teacher note)."""
_VALIDATION_SAMPLES = 9   # points of each animation whose scenes are validated at load time
_ORDER_PREFIX = re.compile(r"^(\d+)_")


class LessonError(ValueError):
    """An invalid lesson: names the file (``source``), the line (from 1, or None where no line is at
    fault: an unreadable file), the step (1-based, or None) and the field, in one line."""

    def __init__(self, source: str, message: str, step: int | None = None, field: str = "",
                 line: int | None = None):
        self.source = source
        self.line = line
        self.step = step
        self.field = field
        self.message = message
        where = ([source] + ([f"line {line}"] if line is not None else [])
                 + ([f"step {step}"] if step is not None else []) + ([field] if field else []))
        super().__init__(": ".join(where + [message]))


@dataclass(frozen=True)
class Animation:
    """One numeric scene key moving linearly from ``start`` to ``end`` over ``seconds``."""

    key: str
    start: float
    end: float
    seconds: float

    def value_at(self, t: float) -> float:
        """The key's value t seconds into the animation (t clamped to [0, seconds]); exact at the ends."""
        fraction = min(max(t / self.seconds, 0.0), 1.0)
        value = self.start * (1.0 - fraction) + self.end * fraction
        return min(max(value, min(self.start, self.end)), max(self.start, self.end))


@dataclass(frozen=True)
class Asking:
    """What a step asks of the student, and the note for the teacher (never in the student's text).

    ``before`` is the scene before the step's ``set``: shown while a ``predict`` question waits.
    """

    teacher: str = ""
    questions: tuple[Question, ...] = ()
    tasks: tuple[Task, ...] = ()
    before: Scene | None = None


@dataclass(frozen=True)
class Step:
    """One step of a lesson: its scene (``set`` applied), text, and optional animation.

    ``changes`` holds the dotted keys the step's ``set`` named and their values. ``asking`` holds
    its teacher note, questions and find-it tasks (relviz.teaching.questions).
    """

    title: str
    text: str
    scene: Scene
    animation: Animation | None = None
    changes: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    caption: str = ""  # the short caption shown while presenting (the text stays in the panel)
    labels: tuple[str, ...] = ()  # what the view labels on this step (relviz.sky.named.known_names)
    asking: Asking = field(default_factory=lambda: Asking())
    divided: str = ""  # the effect the step's divided view compares (one of EFFECT_ORDER), or none

    def compared_effect(self) -> str | None:
        """What the step's divided view (D) compares: its ``divided`` key, else the last effect its
        ``set`` switches (on or off), else None (the step says nothing of it)."""
        switched = [key.partition(".")[2] for key in self.changes if key.startswith("effects.")]
        return self.divided or (switched[-1] if switched else None)

    template: Step | None = None  # the step as written, its {placeholders} unresolved (None: this is it)

    @property
    def questions(self) -> tuple[Question, ...]:
        return self.asking.questions

    @property
    def tasks(self) -> tuple[Task, ...]:
        return self.asking.tasks

    @property
    def teacher(self) -> str:
        return self.asking.teacher

    def student_texts(self) -> Iterator[tuple[str, str]]:
        """(field, text) of what the student reads in this step as it stands (its title, caption and
        narration, its questions' prompts, choices and explanations, its tasks' prompts, hints and
        explanations); ``step.template.student_texts()`` gives them as written."""
        for key in STUDENT_KEYS:
            yield key, getattr(self, key)
        for kind, items in (("question", self.questions), ("task", self.tasks)):
            for index, item in enumerate(items, start=1):
                for key in ASKED_KEYS[kind]:
                    texts = getattr(item, key)
                    for text in (texts,) if isinstance(texts, str) else texts:
                        yield f"{kind} {index}.{key}", text

    def predicting(self) -> bool:
        """Whether the step first shows the scene before its ``set`` (a question asks to predict it)."""
        return any(question.predict for question in self.questions)

    def scene_at(self, t: float) -> Scene:
        """A new scene t seconds after the step began (the animation clamped to its ends)."""
        if self.animation is None:
            return copy.deepcopy(self.scene)
        return self.scene.with_changes({self.animation.key: self.animation.value_at(t)})

    def frame_times(self, fps: float) -> list[float]:
        """Seconds into the step of its frames at ``fps`` frames per second, both ends included
        ([0] if still)."""
        if _finite(fps) is None or fps <= 0:
            raise ValueError(f"fps: must be a positive number (got {fps!r})")
        if self.animation is None:
            return [0.0]
        intervals = max(1, math.ceil(self.animation.seconds * fps - 1e-9))
        return [self.animation.seconds * index / intervals for index in range(intervals + 1)]

    def frames(self, fps: float) -> Iterator[Scene]:
        """The step sampled at ``fps`` frames per second, both ends included (one frame if still)."""
        for t in self.frame_times(fps):
            yield self.scene_at(t)


@dataclass(frozen=True)
class Lesson:
    """A lesson: its name (the file stem), title, summary, steps, the file it came from, and its
    level (one of LEVELS: "school" for 14–18-year-olds, without formulas)."""

    name: str
    title: str
    summary: str
    steps: tuple[Step, ...]
    path: Path
    level: str = LEVELS[0]

    @classmethod
    def load(cls, path_or_name: str | Path, resolve: bool = True) -> Lesson:
        """Read and validate a lesson file, or a shipped lesson by name (its file stem); its
        {placeholders} resolved against each step's scene unless ``resolve`` is False (the editor's
        copy, every step its own template)."""
        lesson = _LessonReader(_lesson_path(path_or_name)).read()
        return resolved(lesson) if resolve else lesson


def resolved(lesson: Lesson, language: str = "en", source: str | None = None) -> Lesson:
    """The lesson with each step's {placeholders} replaced by its scene's numbers (in ``language``'s
    way of writing them): the scene at the start of the step ({name@end}: at the end of its
    animation); a numeric answer "{ring}" gets that number. Each step keeps its ``template``; an
    error names ``source`` (default: the lesson's file)."""
    source = source or str(lesson.path)
    try:
        steps = tuple(resolved_step(step.template or step, number, source, language)
                      for number, step in enumerate(lesson.steps, start=1))
    except LessonError as error:  # on the line of the field's key in the file it came from
        raise _on_its_line(error) from None
    return dataclasses.replace(lesson, steps=steps)


def _on_its_line(error: LessonError) -> LessonError:
    """The error with the line of its step's field in its file (``error.source``), where it has none."""
    if error.line is not None:
        return error
    try:
        lines = key_lines(scene_io.read_text(Path(error.source)))
    except (SceneError, OSError):  # the file is gone or unreadable now: the error as it is
        return error
    return LessonError(error.source, error.message, error.step, error.field, line_of(lines, error.step, error.field))


def resolved_step(step: Step, number: int, source: str, language: str = "en") -> Step:
    """One step's texts resolved against its own scene (see :func:`resolved`); a LessonError names the
    file, the step and the field of a placeholder the scene does not define."""
    start = step.scene_at(0.0)
    end = step.scene_at(step.animation.seconds) if step.animation else None
    where = ["text"]

    def text(words: str) -> str:
        return resolve(words, start, language, end)

    def answer(spec: str) -> float:
        return answer_value(spec, start, end)

    def at(field_name: str, make):
        where[0] = field_name
        return make()

    try:
        words = {key: at(key, lambda key=key: text(getattr(step, key))) for key in ("title", "text", "caption")}
        teacher = at("teacher", lambda: text(step.teacher))
        questions = tuple(at(f"question {index}", lambda q=q: q.resolved(text, answer))
                          for index, q in enumerate(step.questions, start=1))
        tasks = tuple(at(f"task {index}", lambda t=t: t.resolved(text))
                      for index, t in enumerate(step.tasks, start=1))
    except PlaceholderError as exc:
        raise LessonError(source, str(exc), number, where[0]) from None
    asking = dataclasses.replace(step.asking, teacher=teacher, questions=questions, tasks=tasks)
    return dataclasses.replace(step, asking=asking, template=step, **words)


def lesson_names() -> list[str]:
    """The shipped lessons' names in teaching order (the files' numeric prefixes, then names)."""
    stems = [path.stem for path in resource_dir("lessons").glob("*.toml")]

    def teaching_order(stem: str) -> tuple[float, str]:
        prefix = _ORDER_PREFIX.match(stem)
        return (int(prefix.group(1)) if prefix else math.inf, stem)

    return sorted(stems, key=teaching_order)


def load_lesson(name: str, language: str = "en") -> Lesson:
    """The shipped lesson of that name, e.g. ``load_lesson("09_radial_plunge")``, its words in
    ``language`` where a translation exists (see :func:`translated`)."""
    lesson = Lesson.load(name)
    return lesson if language == "en" else translated(lesson, language)


TRANSLATED_KEYS = {"lesson": ("title", "summary", "step"),
                   "step": ("title", "caption", "text", "teacher", "question", "task"),
                   "question": ("prompt", "choices", "explain"), "task": ("prompt", "hint", "explain")}


def languages(folder: Path | None = None) -> list[str]:
    """The lessons' languages: English, and each folder of translations in ``folder`` (default: the
    shipped lessons' folder, lessons/), e.g. "fr"."""
    folder = resource_dir("lessons") if folder is None else Path(folder)
    try:
        found = [path.name for path in folder.iterdir() if path.is_dir() and re.fullmatch(r"[a-z]{2}", path.name)]
    except OSError:  # a lesson's folder that cannot be listed has no translations
        found = []
    return ["en"] + sorted(found)


def translation_path(lesson: Lesson, language: str) -> Path:
    """Where a lesson's translation into ``language`` is: beside the lesson's own file, in the folder
    ``language`` (lessons/fr/00_welcome.toml for lessons/00_welcome.toml), never found by its name."""
    return lesson.path.parent / language / lesson.path.name


def translated(lesson: Lesson, language: str) -> Lesson:
    """The lesson with its words (titles, summary, captions, narration, teacher notes, questions' prompts,
    choices and explanations, tasks' prompts, hints and explanations) from its translation beside its
    file (:func:`translation_path`: <folder>/<language>/<file>), matched by position; whatever that
    file leaves out stays in English, and without such a file the lesson is returned as it is (in a
    language relviz has, or one its folder has). Scenes, answers and numbers' values are never translated."""
    if language == "en":
        return lesson
    known = sorted(set(languages() + languages(lesson.path.parent)))
    if language not in known:
        raise LessonError(lesson.name, f"no lessons in {language!r}; there are: {', '.join(known)}",
                          field="language")
    path = translation_path(lesson, language)
    if not path.is_file():
        return lesson
    reader = _LessonReader(path)
    data = reader._parse()
    _known_keys(reader, data, "lesson")
    steps = data.get("step", [])
    if not isinstance(steps, list) or len(steps) > len(lesson.steps):
        raise reader.error(f"expected at most {len(lesson.steps)} [[step]] tables, one per step", where="step")
    words = {key: reader._text(data, key) for key in ("title", "summary") if key in data}
    written = [step.template or step for step in lesson.steps]
    for number, (step, table) in enumerate(zip(lesson.steps, steps), start=1):
        written[number - 1] = _translated_step(reader, step.template or step, table, number)
    result = dataclasses.replace(lesson, steps=tuple(written), **words)
    unresolved = all(step.template is None for step in lesson.steps)
    return result if unresolved else resolved(result, language, source=str(path))


def _known_keys(reader: _LessonReader, table: Any, kind: str, number: int | None = None, where: str = "") -> None:
    if not isinstance(table, dict):
        raise reader.error(f"expected a table, got {describe(table)}", number, where or kind)
    for key in table:
        if key not in TRANSLATED_KEYS[kind]:
            raise reader.error(f"unknown key; known: {', '.join(TRANSLATED_KEYS[kind])}", number,
                               f"{where}.{key}" if where else key)


def _translated_step(reader: _LessonReader, step: Step, table: Any, number: int) -> Step:
    _known_keys(reader, table, "step", number)
    words = {key: reader._text(table, key, number) for key in ("title", "text") if key in table}
    if "caption" in table:
        words["caption"] = reader._caption(table, number)
    asking = step.asking
    if "teacher" in table:
        asking = dataclasses.replace(asking, teacher=reader._text(table, "teacher", number))
    for kind, items in (("question", asking.questions), ("task", asking.tasks)):
        tables = table.get(kind, [])
        if not isinstance(tables, list) or len(tables) > len(items):
            raise reader.error(f"expected at most {len(items)} [[step.{kind}]] tables", number, kind)
        new_items = list(items)
        for index, (item, entry) in enumerate(zip(items, tables), start=1):
            where = f"{kind} {index}"
            _known_keys(reader, entry, kind, number, where)
            changes = {key: reader._text(entry, key, number) for key in ("prompt", "hint") if key in entry}
            for key in ("choices", "explain"):
                if key not in entry:
                    continue
                english = getattr(item, key) if key == "choices" or kind == "question" else (item.explain,)
                given = entry[key] if isinstance(entry[key], list) else [entry[key]]
                if len(given) != len(english) or not all(isinstance(g, str) and g.strip() for g in given):
                    raise reader.error(f"expected {len(english)} non-empty strings, as in English", number,
                                       f"{where}.{key}")
                for text in given:
                    reader._check_words(text, number, f"{where}.{key}")
                changes[key] = tuple(g.strip() for g in given) if kind == "question" else given[0].strip()
            new_items[index - 1] = dataclasses.replace(item, **changes)
        asking = dataclasses.replace(asking, **{f"{kind}s": tuple(new_items)})
    return dataclasses.replace(step, asking=asking, **words)


def _lesson_path(path_or_name: str | Path) -> Path:
    candidate = Path(path_or_name)
    if isinstance(path_or_name, Path) or candidate.suffix or len(candidate.parts) > 1:
        return candidate
    path = resource_dir("lessons") / f"{path_or_name}.toml"
    if not path.is_file() and not path.is_symlink() and not path.exists():  # else the reader says what it is
        raise LessonError(path_or_name, f"no such lesson; shipped: {', '.join(lesson_names())}")
    return path


def far_tau(trajectory, direction: int) -> float:
    """The τ on one side of τ = 0 (direction ±1) where r = FAR_FACTOR × r(0): how "start" and "end"
    of an unbounded orbit are clipped. A motion that stays closer is a ValueError asking for a number."""
    try:
        return far_proper_time(trajectory, direction)
    except OrbitParameterError:
        target = FAR_FACTOR * trajectory.state(0.0).r
        raise ValueError(f"the observer never reaches r = {target:g} (= {FAR_FACTOR:g} × r at τ = 0) "
                         f"on this side: give a number") from None


class _LessonReader:
    """Reads one lesson file; every error it raises names the file, the step and the field."""

    def __init__(self, path: Path):
        self.path = path
        self.source = str(path)

        self.text = ""  # the file's text, once read
        self._lines: dict[str, int] | None = None

    def error(self, message: str, step: int | None = None, where: str = "") -> LessonError:
        """A LessonError at ``step`` and field ``where``, on the line of the file that holds that key
        (relviz.teaching.toml_lines: the nearest key written, e.g. the step's header for one missing)."""
        if self._lines is None:
            self._lines = key_lines(self.text)
        return LessonError(self.source, message, step, where, line_of(self._lines, step, where))

    def read(self) -> Lesson:
        data = self._parse()
        for key in data:
            if key not in LESSON_KEYS:
                raise self.error(f"unknown key; known: {', '.join(LESSON_KEYS)}", where=key)
        title = self._text(data, "title")
        summary = self._text(data, "summary")
        scene = self._base_scene(data.get("scene", {}), title)
        tables = data.get("step")
        if not tables:
            raise self.error("a lesson needs at least one [[step]]", where="step")
        if not isinstance(tables, list) or not all(isinstance(table, dict) for table in tables):
            raise self.error("expected [[step]] tables", where="step")
        if len(tables) > MAX_STEPS:
            raise self.error(f"at most {MAX_STEPS} steps in a lesson, got {len(tables)}", MAX_STEPS + 1)
        steps, seconds = [], 0.0
        for number, table in enumerate(tables, start=1):
            steps.append(self._step(table, number, scene))
            scene = steps[-1].scene
            seconds += steps[-1].animation.seconds if steps[-1].animation else 0.0
            if seconds > MAX_LESSON_SECONDS:
                raise self.error(f"the lesson's animations last {seconds:g} s up to here; at most "
                                 f"{MAX_LESSON_SECONDS:g} s in all", number, "animate.seconds")
        return Lesson(name=self.path.stem, title=title, summary=summary, steps=tuple(steps),
                      path=self.path, level=self._level(data))

    def _level(self, data: Mapping[str, Any]) -> str:
        level = data.get("level", LEVELS[0])
        if level not in LEVELS:
            raise self.error(f"expected one of {', '.join(LEVELS)}, got {describe(level)}", where="level")
        return level

    def _parse(self) -> dict[str, Any]:
        """The file's tables, read and parsed as a scene file is (regular file, size, depth); a syntax
        error on the line tomllib names, a file that is not UTF-8 on the line of its first bad byte."""
        try:
            self.text = scene_io.read_text(self.path)
        except SceneError as exc:
            offset = re.search(r"at offset (\d+)\)$", exc.message)
            line = self.path.read_bytes()[:int(offset.group(1))].count(b"\n") + 1 if offset else None
            raise LessonError(self.source, exc.message, field=exc.field, line=line) from None
        try:
            return scene_io.parse_toml(self.text)
        except SceneError as exc:
            at = re.search(r" \(at line (\d+), column (\d+)\)$", exc.message)
            if at is None:
                raise self.error(exc.message, where=exc.field) from None
            raise LessonError(self.source, f"{exc.message[:at.start()]} (column {at.group(2)})",
                              field=exc.field, line=int(at.group(1))) from None

    def _text(self, table: Mapping[str, Any], key: str, step: int | None = None,
              default: str | None = None, words: bool = True) -> str:
        value = table.get(key, default)
        if value is None:
            raise self.error("missing (a non-empty string)", step, key)
        if not isinstance(value, str) or not value.strip():
            raise self.error(f"expected a non-empty string, got {describe(value)}", step, key)
        if words:
            self._check_words(value, step, key)
        return value.strip()

    def _check_words(self, text: str, step: int | None, where: str) -> None:
        """A LessonError for a word longer than MAX_WORD_CHARACTERS: it could not wrap."""
        longest = max(text.split(), key=len, default="")
        if len(longest) > MAX_WORD_CHARACTERS:
            raise self.error(f"a word of {len(longest)} characters ({longest[:20]!r}…) cannot wrap: at most "
                             f"{MAX_WORD_CHARACTERS}; put spaces in it", step, where)

    def _base_scene(self, table: Any, title: str) -> Scene:
        if not isinstance(table, dict):
            raise self.error(f"expected a table, got {describe(table)}", where="scene")
        try:
            scene = Scene.from_dict({"title": title, **table})
        except SceneError as exc:
            raise self.error(exc.message, where=f"scene.{exc.field}" if exc.field else "scene") from None
        return scene

    def _step(self, table: dict[str, Any], number: int, previous: Scene) -> Step:
        for key in table:
            if key not in STEP_KEYS + ASKING_KEYS:
                raise self.error(f"unknown key; known: {', '.join(STEP_KEYS + ASKING_KEYS)}", number, key)
        title = self._text(table, "title", number, default=f"Step {number}")
        text = self._text(table, "text", number)
        changes = self._changes(table.get("set", {}), number)
        try:
            scene = previous.with_changes(changes)
        except SceneError as exc:
            raise self.error(exc.message, number, f"set.{exc.field}" if exc.field in changes
                             else exc.field) from None
        animation = self._animation(table["animate"], number, scene) if "animate" in table else None
        caption, labels = self._presenting(table, number)
        divided = table.get("divided", "")
        if not isinstance(divided, str) or divided and divided not in EFFECT_ORDER:
            raise self.error(f"expected one of {', '.join(EFFECT_ORDER)}, got {describe(divided)}", number, "divided")
        return Step(title=title, text=text, scene=scene, animation=animation,
                    changes=MappingProxyType(changes), caption=caption, labels=labels,
                    asking=self._asking(table, number, previous), divided=divided)

    def _presenting(self, table: dict[str, Any], number: int) -> tuple[str, tuple[str, ...]]:
        """The step's presenting caption (at most CAPTION_MAX_CHARACTERS; "" if none) and the names it
        labels (each one of relviz.sky.named.known_names())."""
        caption = self._caption(table, number) if "caption" in table else ""
        names = table.get("labels", [])
        if not isinstance(names, list) or not all(isinstance(name, str) for name in names):
            raise self.error(f"expected a list of names, got {describe(names)}", number, "labels")
        from relviz.sky.named import known_names  # the star catalogue, read only for lessons that label

        known = known_names() if names else ()
        for name in names:
            if name not in known:
                raise self.error(f"{name!r} is not a label; known: {', '.join(known)}", number, "labels")
        return caption, tuple(names)

    def _caption(self, table: Mapping[str, Any], number: int) -> str:
        """The step's presenting caption: a non-empty string of at most CAPTION_MAX_CHARACTERS."""
        caption = self._text(table, "caption", number, words=False)
        if shown_characters(caption) > CAPTION_MAX_CHARACTERS:
            raise self.error(f"at most {CAPTION_MAX_CHARACTERS} characters (one or two lines), "
                             f"got {shown_characters(caption)}",
                             number, "caption")
        self._check_words(caption, number, "caption")
        return caption

    def _asking(self, table: dict[str, Any], number: int, previous: Scene) -> Asking:
        """The step's teacher note, questions and tasks (relviz.teaching.questions reads and checks them)."""
        teacher = self._text(table, "teacher", number) if "teacher" in table else ""
        try:
            questions = read_questions(table.get("question", []))
            tasks = read_tasks(table.get("task", []))
        except QuestionError as exc:
            raise self.error(exc.message, number, exc.field) from None
        for index, task in enumerate(tasks, start=1):
            if task.find in ("image", "ring") and task.order > MAX_TASK_ORDER:
                raise self.error(f"expected an order of at most {MAX_TASK_ORDER}, got {task.order}: no image of a "
                                 "higher order is drawn, so the task could never be found", number,
                                 f"task {index}.order")
        self._check_asked_words(questions, tasks, number)
        if any(question.predict for question in questions) and not table.get("set"):
            raise self.error("a predict question needs the step's set: it is applied after the answer",
                             number, "question.predict")
        return Asking(teacher=teacher, questions=questions, tasks=tasks, before=previous)

    def _check_asked_words(self, questions, tasks, number: int) -> None:
        """Every word of the questions' and tasks' texts can wrap (MAX_WORD_CHARACTERS)."""
        for kind, items, keys in (("question", questions, ("prompt", "choices", "explain")),
                                  ("task", tasks, ("prompt", "hint", "explain"))):
            for index, item in enumerate(items, start=1):
                for key in keys:
                    texts = getattr(item, key)
                    for text in (texts,) if isinstance(texts, str) else texts:
                        self._check_words(text, number, f"{kind} {index}.{key}")

    def _changes(self, table: Any, number: int) -> dict[str, Any]:
        if not isinstance(table, dict):
            raise self.error(f"expected a table of dotted keys, got {describe(table)}", number, "set")
        changes = dict(flatten_changes(table))
        for key, value in changes.items():
            try:
                field_spec(key).check(value)
            except SceneError as exc:
                raise self.error(exc.message, number, f"set.{key}") from None
        return changes

    def _animation(self, table: Any, number: int, scene: Scene) -> Animation:
        if not isinstance(table, dict):
            raise self.error(f"expected a table {{ key, from, to, seconds }}, got {describe(table)}",
                             number, "animate")
        for key in table:
            if key not in ANIMATE_KEYS:
                raise self.error(f"unknown key; known: {', '.join(ANIMATE_KEYS)}", number, f"animate.{key}")
        for key in ("key", "to", "seconds"):
            if key not in table:
                raise self.error("missing", number, f"animate.{key}")
        key = table["key"]
        if not isinstance(key, str) or key not in FIELDS or FIELDS[key].type is not float:
            raise self.error(f"{shown(key)} is not a numeric scene key (e.g. observer.r, observer.tau, "
                             "camera.fov: any number field of docs/scene.md)", number, "animate.key")
        seconds = table["seconds"]
        if _finite(seconds) is None or not 0 < seconds <= MAX_ANIMATION_SECONDS:
            raise self.error(f"expected a positive number of at most {MAX_ANIMATION_SECONDS:g} seconds, got "
                             f"{describe(seconds)}", number, "animate.seconds")
        start = self._end_value(table.get("from", scene.get(key)), key, scene, number, "from")
        end = self._end_value(table["to"], key, scene, number, "to")
        animation = Animation(key=key, start=start, end=end, seconds=_finite(seconds))
        for index in range(_VALIDATION_SAMPLES):
            t = animation.seconds * index / (_VALIDATION_SAMPLES - 1)
            try:
                scene.with_changes({key: animation.value_at(t)})
            except SceneError as exc:
                where = {0: "animate.from", _VALIDATION_SAMPLES - 1: "animate.to"}.get(index, "animate")
                message = str(exc) if where != "animate" else f"at {t:g} s: {exc}"
                raise self.error(message, number, where) from None
        return animation

    def _end_value(self, value: Any, key: str, scene: Scene, number: int, side: str) -> float:
        """A number, or for observer.tau "start"/"end": the trajectory's τ range, far ends clipped."""
        where = f"animate.{side}"
        if isinstance(value, str):
            if key != TAU_KEY or value not in TRAJECTORY_ENDS:
                raise self.error(f"expected a number, or \"start\"/\"end\" for {TAU_KEY}, got {value!r}",
                                 number, where)
            trajectory = scene.trajectory()
            if trajectory is None:
                raise self.error(f"{value!r}: a static observer in flat space has no trajectory",
                                 number, where)
            tau = trajectory.tau_min if value == "start" else trajectory.tau_max
            if math.isfinite(tau):
                return float(tau)
            try:
                return far_tau(trajectory, -1 if value == "start" else 1)
            except ValueError as exc:
                raise self.error(f"{value!r} is at τ = {tau}; {exc}", number, where) from None
        if _finite(value) is None:
            raise self.error(f"expected a finite number, got {describe(value)}", number, where)
        return _finite(value)


def _finite(value: Any) -> float | None:
    """The value as a finite float, or None for a non-number, NaN, ±inf or an integer beyond floats."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return None
    try:
        number = float(value)
    except OverflowError:
        return None
    return number if math.isfinite(number) else None
