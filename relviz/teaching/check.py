"""``relviz lessons check FILE…``: a lesson file checked as the window would use it, for the teacher
who wrote it (the editor shows the same report).

A check loads the lesson (every placeholder resolved against its step's scene) and each translation
beside it, validates the scene of every step at every frame of its animation (CHECK_FPS frames a
second) as the window would build its view, looks for every find-it task's target in the step's view
(CHECK_VIEW pixels, at the step's start, its end and between), renders each step small through the
renderer the caller passes (none: not rendered; no OpenGL: said, not failed), and warns about a
number written by hand beside a physical quantity in the student's text ("27.7°", "1 + z = 2",
"r = 6 M"), naming the placeholder that gives it for the step's scene where one does. Every
finding is one line naming the file, the line, the step and the field. No Qt, no GL: the renderer
is passed in.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from relviz.physics.rays import ORIGIN_NAMES, SKY
from relviz.scene import Scene, SceneError
from relviz.scene import io as scene_io
from relviz.teaching import placeholders
from relviz.teaching.lessons import Lesson, LessonError, Step, languages, translated, translation_path
from relviz.teaching.questions import Task, trace_pixels
from relviz.teaching.toml_lines import key_lines, line_of
from relviz.view import View

CHECK_FPS = 4.0
"""Frames a second at which an animation's scenes are validated and their views built (loading
validates 9 of each animation's scenes; a scene costs a few milliseconds, its deflection table)."""
CHECK_VIEW = (800, 600)
"""The view, in pixels, in which a find-it task's target must appear (the window's 4:3 view)."""
TASK_SAMPLES = 5
"""Times of an animated step (its ends included) at which a task's target is looked for."""
CURVE_GRID = (41, 31)
"""Rays across and down the view where a ring or an edge is looked for."""
RENDER_SIZE = (160, 120)
"""The size at which ``relviz lessons check`` renders each step."""

Renderer = Callable[[Sequence[Scene]], list[np.ndarray]]

_NUMBER = r"(?P<number>\d+(?:[.,]\d+)?)"
HAND_WRITTEN = re.compile(  # a number beside a physical quantity: an angle, a length or time in M, a speed in c, 1 + z
    rf"(?<![\w.,]){_NUMBER}\s?(?P<unit>°|′|″|M(?![\w'’])|c(?![\w'’]))"
    rf"|(?P<shift>1\s?\+\s?z\s?[=≈]\s?){_NUMBER.replace('number', 'shifted')}(?![\d°′″])"
    rf"|(?P<radius>\br\s?[=≈]\s?){_NUMBER.replace('number', 'radius_number')}(?![\d.,]|\s?M\b)")
_PLACEHOLDER_SPAN = re.compile(r"\{\{|\}\}|\{[^{}]*\}")
ANGLE_UNITS = {"°": 1.0, "′": 1.0 / 60.0, "″": 1.0 / 3600.0}  # each in degrees


@dataclass(frozen=True)
class Finding:
    """One line of a check's report: an error (the lesson cannot be used as it is) or a warning."""

    source: str
    line: int | None
    step: int | None
    field: str
    message: str
    error: bool = True

    def __str__(self) -> str:
        where = ([self.source] + ([f"line {self.line}"] if self.line is not None else [])
                 + ([f"step {self.step}"] if self.step is not None else []) + ([self.field] if self.field else []))
        return ": ".join(where + ["error" if self.error else "warning", self.message])

    @classmethod
    def of(cls, error: LessonError) -> Finding:
        return cls(error.source, error.line, error.step, error.field, error.message)


@dataclass
class Report:
    """What checking one lesson file found, and how many of its steps were rendered."""

    source: str
    findings: list[Finding] = field(default_factory=list)
    lesson: Lesson | None = None
    rendered: int = 0
    render_note: str = ""  # why the steps were not rendered ("" when they were, or none was asked)

    @property
    def errors(self) -> list[Finding]:
        return [finding for finding in self.findings if finding.error]

    @property
    def warnings(self) -> list[Finding]:
        return [finding for finding in self.findings if not finding.error]

    def summary(self) -> str:
        """One line: the file, its errors and warnings, and what was rendered."""
        steps = f"{len(self.lesson.steps)} steps" if self.lesson else "not loaded"
        rendered = (f", {self.rendered} pictures rendered" if self.rendered else
                    f", not rendered: {self.render_note}" if self.render_note else "")
        return (f"{self.source}: {steps}, {_count(len(self.errors), 'error')}, "
                f"{_count(len(self.warnings), 'warning')}{rendered}")


def _count(number: int, noun: str) -> str:
    return f"{number} {noun}{'' if number == 1 else 's'}"


def check_lesson(path: str | Path, render: Renderer | None = None, fps: float = CHECK_FPS) -> Report:
    """Check the lesson file at ``path`` (module docstring); ``render`` turns scenes into pictures
    (a RuntimeError from it, e.g. no OpenGL, is said in the report and not an error). A translation
    table (<folder>/<language>/<file> beside <folder>/<file>) is checked with the lesson it translates."""
    translated_lesson = lesson_of_translation(Path(path))
    if translated_lesson is not None:
        return check_lesson(translated_lesson, render, fps)
    report = Report(str(path))
    try:
        lesson = Lesson.load(Path(path))
    except LessonError as error:
        report.findings.append(Finding.of(error))
        return report
    report.lesson = lesson
    text = scene_io.read_text(lesson.path)
    located = _Locator(str(lesson.path), text)
    versions = {"en": lesson}
    for language in languages(lesson.path.parent)[1:]:
        if translation_path(lesson, language).is_file():
            try:
                versions[language] = translated(lesson, language)
            except LessonError as error:
                report.findings.append(Finding.of(error))
    for number, step in enumerate(lesson.steps, start=1):
        report.findings += _scene_findings(step, number, fps, located)
        report.findings += _task_findings(step, number, located)
    values: dict[int, dict[str, tuple[float, str]]] = {}  # per step: what its placeholders give
    for language, version in versions.items():
        here = located if language == "en" else _Locator(str(translation_path(lesson, language)),
                                                          scene_io.read_text(translation_path(lesson, language)))
        report.findings += _hand_written_numbers(version, here, values)
    if render is not None:
        _render(lesson, render, report, located)
    return report


def lesson_of_translation(path: Path) -> Path | None:
    """The lesson file that ``path`` translates, where ``path`` is a translation table: a file in a
    language's folder (lessons.languages) beside a lesson of the same name; else None."""
    lesson = path.parent.parent / path.name
    if path.parent.name in languages(path.parent.parent)[1:] and lesson.is_file():
        return lesson
    return None


class _Locator:
    """The lines of one file's keys, and of a phrase within a key's text."""

    def __init__(self, source: str, text: str):
        self.source = source
        self.text = text
        self.lines = key_lines(text)
        self.starts = [0] + [match.end() for match in re.finditer("\n", text)]

    def line(self, step: int | None, where: str) -> int:
        return line_of(self.lines, step, where)

    def phrase_line(self, step: int | None, where: str, phrase: str) -> int:
        """The line of ``phrase`` at or after the key's line (a narration spans lines), else the key's."""
        line = self.line(step, where)
        found = self.text.find(phrase, self.starts[min(line, len(self.starts)) - 1])
        return line if found < 0 else self.text.count("\n", 0, found) + 1

    def finding(self, step: int | None, where: str, message: str, error: bool = True, phrase: str = "") -> Finding:
        line = self.phrase_line(step, where, phrase) if phrase else self.line(step, where)
        return Finding(self.source, line, step, where, message, error)


def _scene_findings(step: Step, number: int, fps: float, located: _Locator) -> list[Finding]:
    """Every scene the step shows, as the window builds its view: its start (and the scene before
    its set while a predict question waits), and each frame of its animation at ``fps``."""
    times = step.frame_times(fps)
    scenes = [(0.0, step.asking.before)] if step.predicting() and step.asking.before is not None else []
    for t in times:
        try:
            scenes.append((t, step.scene_at(t)))
        except (SceneError, ValueError, ArithmeticError) as error:
            return [located.finding(number, "animate", f"at {t:g} s: {error}")]
    for t, scene in scenes:
        try:
            View.from_scene(scene)
        except (SceneError, ValueError, ArithmeticError) as error:
            where = "animate" if step.animation is not None else "set"
            return [located.finding(number, where, f"at {t:g} s the view cannot be built: {error}")]
    return []


def _task_findings(step: Step, number: int, located: _Locator) -> list[Finding]:
    """A find-it task whose target is in the step's view at none of TASK_SAMPLES times: it could
    never be found."""
    if not step.tasks:
        return []
    seconds = step.animation.seconds if step.animation is not None else 0.0
    times = sorted({seconds * index / (TASK_SAMPLES - 1) for index in range(TASK_SAMPLES)})
    views = [View.from_scene(step.scene_at(t)) for t in times]
    findings = []
    for index, task in enumerate(step.tasks, start=1):
        if not any(_in_view(task, view) for view in views):
            width, height = CHECK_VIEW
            findings.append(located.finding(number, f"task {index}.find",
                                            f"{_target_words(task)} is not in the step's {width}×{height} view at "
                                            f"any time: the task could never be found"))
    return findings


def _in_view(task: Task, view: View) -> bool:
    """Whether what the task asks for is somewhere in the view (CHECK_VIEW pixels)."""
    width, height = CHECK_VIEW
    if task.find not in ("ring", "edge"):
        return task.target(view, width, height) is not None
    xs, ys = np.meshgrid(np.linspace(0.0, width, CURVE_GRID[0]), np.linspace(0.0, height, CURVE_GRID[1]))
    rays = trace_pixels(view, xs.ravel(), ys.ravel(), width, height)
    origin = np.asarray(rays.origin)
    if task.find == "edge":
        seen = {ORIGIN_NAMES[int(value)] for value in np.unique(origin)}
        return len(seen) > 1 and (not task.between or set(task.between) <= seen)
    phi = np.asarray(rays.phi_inf, dtype=float)[origin == SKY]
    return phi.size > 0 and np.nanmin(phi) <= task.order * math.pi <= np.nanmax(phi)


def _target_words(task: Task) -> str:
    if task.find == "image":
        return f"the order-{task.order} image of HIP {task.star}"
    if task.find == "ring":
        return f"the ring φ∞ = {task.order}π"
    return {"edge": "an edge between " + " and ".join(task.between) if task.between else "an edge",
            "bluest": "light of a least 1 + z", "reddest": "light of a greatest 1 + z"}[task.find]


# -- numbers written by hand ------------------------------------------------------------------------

@dataclass(frozen=True)
class HandWritten:
    """A number beside a physical quantity in a text: as written, its value in the placeholder's
    unit (degrees, M, c, none), that unit, and half its last written digit in that unit (the
    rounding it was written with: 0.05″ for "2.6″")."""

    written: str
    value: float
    unit: str
    half_digit: float

    @property
    def computed(self) -> bool:
        """Written with decimals: a number someone computed, not a round setting or definition."""
        return re.search(r"\d[.,]\d", self.written) is not None


def hand_written(text: str) -> Iterator[HandWritten]:
    """The numbers of a text written beside a physical quantity (HAND_WRITTEN), outside placeholders."""
    bare = _PLACEHOLDER_SPAN.sub(lambda match: " " * len(match.group(0)), text)
    for match in HAND_WRITTEN.finditer(bare):
        number = match.group("number") or match.group("shifted") or match.group("radius_number")
        unit = match.group("unit") or ("" if match.group("shift") else "M")
        decimals = len(number.replace(",", ".").partition(".")[2])
        scale = ANGLE_UNITS.get(unit, 1.0)
        yield HandWritten(match.group(0).strip(), float(number.replace(",", ".")) * scale,
                          "°" if unit in ANGLE_UNITS else unit, 0.5 * 10.0 ** -decimals * scale)


def candidate_names(step: Step) -> list[str]:
    """The placeholders a step's text could use (:func:`placeholder_names` of its labels)."""
    return placeholder_names(step.labels)


def placeholder_names(labels: Sequence[str] = ()) -> list[str]:
    """The placeholders a step labelling ``labels`` could use: every name without a part to fill, the
    rings 1–2, 1 + z in each direction, and each labelled sky object's images of order 0–3."""
    from relviz.sky.named import sky_objects

    names = [name for name in placeholders.PLACEHOLDERS if "<" not in name]
    names += [f"ring.{k}" for k in (1, 2)] + [f"ring.{k}.from_edge" for k in (1, 2, 3)]
    names += [f"one_plus_z.{where}" for where in ("centre", "ahead", "behind", "away")]
    objects = sky_objects() if labels else {}
    names += [f"image.{label}.{k}" for label in labels if label in objects for k in range(4)]
    return names


def placeholder_values(scene: Scene, names: Sequence[str]) -> dict[str, tuple[float, str]]:
    """Each name this scene defines → (its value, its unit)."""
    values = {}
    for name in names:
        pattern = next((key for key, entry in placeholders.PLACEHOLDERS.items()
                        if key == name or entry.regex.match(name)), None)
        try:
            values[name] = (placeholders.value(name, scene), placeholders.PLACEHOLDERS[pattern].unit)
        except (placeholders.PlaceholderError, SceneError, ValueError, ArithmeticError):
            continue
    return values


def _step_values(step: Step) -> dict[str, tuple[float, str]]:
    """What the step's placeholders give at its start, and as {name@end} at the end of its animation."""
    names = candidate_names(step)
    values = placeholder_values(step.scene_at(0.0), names)
    if step.animation is not None:
        end = placeholder_values(step.scene_at(step.animation.seconds), names)
        values.update({f"{name}@end": value for name, value in end.items()})
    return values


def giving(number: HandWritten, values: dict[str, tuple[float, str]]) -> list[str]:
    """The placeholders whose value, rounded as the number is written, is that number."""
    return [name for name, (value, unit) in values.items()
            if unit == number.unit and abs(value - number.value) <= number.half_digit * (1.0 + 1e-9)]


def _hand_written_numbers(lesson: Lesson, located: _Locator,
                          values: dict[int, dict[str, tuple[float, str]]]) -> list[Finding]:
    """A warning for each number written by hand beside a physical quantity in a student's text that
    a placeholder gives for the step's scene, and for each one written with decimals (a computed
    number) that none gives: stale, or a number of the scene without its placeholder. A whole number
    no placeholder gives (90°, 3 M) is taken as a setting or a definition. ``values`` caches each
    step's placeholder values (the translations' steps have the English scenes)."""
    findings = []
    for number, step in enumerate(lesson.steps, start=1):
        for where, text in (step.template or step).student_texts():  # as written
            for found in hand_written(text):
                if number not in values:
                    values[number] = _step_values(step)
                names = giving(found, values[number])
                if names:
                    advice = f"{' or '.join('{' + name + '}' for name in names)} gives it for this step's scene"
                elif found.computed:
                    advice = "no placeholder gives it for this step's scene: is it stale, or a number of the scene?"
                else:
                    continue
                findings.append(located.finding(number, where, f"{found.written!r} is written by hand: {advice}",
                                                error=False, phrase=found.written))
    return findings


# -- pictures ---------------------------------------------------------------------------------------

def _render(lesson: Lesson, render: Renderer, report: Report, located: _Locator) -> None:
    """Each step's scene at its start, and at its end where it moves, through ``render``."""
    scenes, steps = [], []
    for number, step in enumerate(lesson.steps, start=1):
        scenes.append(step.scene_at(0.0))
        steps.append(number)
        if step.animation is not None:
            scenes.append(step.scene_at(step.animation.seconds))
            steps.append(number)
    try:
        pictures = render(scenes)
    except RuntimeError as error:  # no OpenGL here: said, not an error of the lesson
        report.render_note = str(error).splitlines()[0] if str(error) else type(error).__name__
        return
    except (SceneError, ValueError, ArithmeticError) as error:
        report.findings.append(located.finding(None, "", f"a step cannot be rendered: {error}"))
        return
    for number, picture in zip(steps, pictures):
        if picture.size and not np.any(picture != picture.flat[0]):
            report.findings.append(located.finding(number, "", "its picture is one flat colour: is that meant?",
                                                   error=False))
    report.rendered = len(pictures)
