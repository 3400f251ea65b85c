"""Questions and find-it tasks of a lesson step, read from its ``[[step.question]]`` and
``[[step.task]]`` tables, and judged against the answer or against the physics of the shown view.

A question is multiple choice (``choices``, the right one's number ``answer`` counted from 1, and an
``explain`` for every choice: why it is right, or why it is wrong) or a number (``answer``,
``tolerance``, ``unit`` and one ``explain``). ``predict = true`` asks it before the step's ``set``
is applied (predict, then reveal).

A find-it task asks for a click on the view; the click is judged by the rays of the view as shown
(``relviz.physics``: the same trace the cursor readout uses), within ``tolerance`` pixels:
``image`` (the order-k image of a catalogue star, paper section V, :mod:`relviz.physics.images`),
``ring`` (the ring φ∞ = kπ: k = 1 the Einstein ring), ``edge`` (where the rays' origin changes,
e.g. the silhouette's edge), ``bluest`` / ``reddest`` (the pixel of least / greatest 1 + z in the
view). The format is in docs/lessons.md. No Qt, no GL.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass
from typing import Any

import numpy as np

from relviz.sky.catalog import load_star_catalogue
from relviz.physics.camera import direction_to_pixel, pixel_to_direction
from relviz.physics.images import image_directions, seen_velocity, to_observer
from relviz.physics.optics import trace
from relviz.physics.rays import ORIGIN_NAMES, SKY
from relviz.scene.fields import describe
from relviz.teaching.placeholders import PlaceholderError, answer_placeholder, check_placeholder
from relviz.view import View

QUESTION_KEYS = ("prompt", "choices", "answer", "explain", "tolerance", "unit", "predict")
TASK_KEYS = ("prompt", "find", "star", "order", "between", "tolerance", "hint", "explain")
FINDS = ("image", "ring", "edge", "bluest", "reddest")
DEFAULT_TOLERANCE_PX = 12.0
NO_BREAK = "\u00a0"  # between a number and its unit: they never break across lines
RIM_POINTS = 24       # rays on the circle of `tolerance` pixels around a click (ring and edge tasks)
EXTREME_GRID = 97     # rays across the view's width when looking for its least or greatest 1 + z


class QuestionError(ValueError):
    """A bad question or task table: ``field`` names the key (e.g. ``question 2.answer``)."""

    def __init__(self, field: str, message: str):
        self.field = field
        self.message = message
        super().__init__(f"{field}: {message}")


# What a verdict says, before the lesson's explanation or hint ({value}: the number given, {answer}:
# the right one with its unit); the window shows them in its language (relviz/gui/lesson_panel.py).
VERDICT_WORDS = (
    "Choose one of the answers.", "Right.", "Not quite.", "Give a number.", "Give a number in {unit}.",
    "Right: {answer}.", "Not quite: {value} is too high. Try again.", "Not quite: {value} is too low. Try again.",
    "It is not in the view just now: restart the step.", "Found it.", "Not there.",
)


def plain_number(value: float) -> str:
    """A number as the lessons write it (3.1, 0.354): the shortest of ``format(value, "g")``."""
    return f"{value:g}"


@dataclass(frozen=True)
class Verdict:
    """The outcome of an answer or a click: right or not, and what to tell the student: ``words``
    (one of VERDICT_WORDS) filled with ``values``, then the lesson's explanation or hint."""

    right: bool
    words: str
    explanation: str = ""
    values: tuple[tuple[str, float | str], ...] = ()  # {answer} gets ``unit``; strings go in as they are
    unit: str = ""

    def said(self, words: str | None = None, written=plain_number) -> str:
        """The verdict as told: ``words`` (default: the English ones) filled with the values, each
        number ``written`` (e.g. with a decimal comma), then the explanation."""
        filled = (self.words if words is None else words).format(**{
            name: value if isinstance(value, str) else
            with_unit(value, self.unit, written) if name == "answer" else written(value)
            for name, value in self.values})
        return f"{filled} {self.explanation}" if self.explanation else filled

    @property
    def text(self) -> str:
        """The verdict in English (the command line, the worksheets, the tests)."""
        return self.said()


@dataclass(frozen=True)
class Question:
    """A multiple-choice question (``choices`` non-empty, ``answer`` 0-based) or a numeric one."""

    prompt: str
    answer: float | int
    explain: tuple[str, ...]  # one per choice; one for a number
    choices: tuple[str, ...] = ()
    tolerance: float = 0.0
    unit: str = ""
    predict: bool = False
    answer_placeholder: str = ""  # a numeric answer written "{ring}": "ring", its value set per step

    @property
    def numeric(self) -> bool:
        return not self.choices

    def resolved(self, resolve_text, answer_value) -> Question:
        """The question with its words resolved (``resolve_text``: text → text) and a placeholder
        answer given its number (``answer_value``: placeholder → number); as written otherwise."""
        answer = answer_value(self.answer_placeholder) if self.answer_placeholder else self.answer
        return dataclasses.replace(self, prompt=resolve_text(self.prompt), answer=answer,
                                   choices=tuple(resolve_text(c) for c in self.choices),
                                   explain=tuple(resolve_text(e) for e in self.explain))

    def answer_text(self, written=plain_number) -> str:
        """The right answer as the student reads it: the choice, or the number with its unit (the
        numbers ``written`` as given)."""
        if self.numeric:
            return (f"{with_unit(self.answer, self.unit, written)} "
                    f"(±{NO_BREAK}{with_unit(self.tolerance, self.unit, written)})")
        return self.choices[self.answer]

    def judge(self, given: Any) -> Verdict:
        """Judge a choice (0-based index) or a number: right or wrong, and the explanation."""
        if not self.numeric:
            if isinstance(given, bool) or not isinstance(given, int) or not 0 <= given < len(self.choices):
                return Verdict(False, "Choose one of the answers.")
            right = given == self.answer
            return Verdict(right, "Right." if right else "Not quite.", self.explain[given])
        value = _number(given)
        if value is None:
            return Verdict(False, "Give a number in {unit}." if self.unit else "Give a number.",
                           values=(("unit", self.unit),))
        if abs(value - self.answer) <= self.tolerance:
            return Verdict(True, "Right: {answer}.", self.explain[0], (("answer", self.answer),), self.unit)
        return Verdict(False, "Not quite: {value} is too high. Try again." if value > self.answer
                       else "Not quite: {value} is too low. Try again.", values=(("value", value),))


def with_unit(value: float, unit: str, written=plain_number) -> str:
    """A number and its unit that never break apart: "3.1 M" with a no-break space, "19.3°" joined
    (the number ``written`` as given: the lessons' way by default)."""
    if not unit:
        return written(value)
    return f"{written(value)}{NO_BREAK if unit[0].isalnum() else ''}{unit}"


@dataclass(frozen=True)
class Task:
    """Click something in the view, judged by the physics of the view as shown."""

    prompt: str
    find: str  # one of FINDS
    hint: str
    explain: str
    star: int | None = None  # HIP number, for find = "image"
    order: int = 1  # image order (0 direct) for "image", ring k (φ∞ = kπ) for "ring"
    between: tuple[str, ...] = ()  # for "edge": the two origins it separates (any two when empty)
    tolerance: float = DEFAULT_TOLERANCE_PX

    def resolved(self, resolve_text) -> Task:
        """The task with its words resolved (``resolve_text``: text → text)."""
        return dataclasses.replace(self, prompt=resolve_text(self.prompt), hint=resolve_text(self.hint),
                                   explain=resolve_text(self.explain))

    def target(self, view: View, width: int, height: int) -> tuple[float, float] | None:
        """The pixel (x, y) an ``image``, ``bluest`` or ``reddest`` task asks for; None when that
        image is not in the view (``ring`` and ``edge`` are curves: see :meth:`judge`)."""
        if self.find == "image":
            return star_image_pixel(view, self.star, self.order, width, height)
        if self.find in ("bluest", "reddest"):
            return extreme_shift_pixel(view, width, height, least=self.find == "bluest")
        return None

    def judge(self, view: View, x: float, y: float, width: int, height: int) -> Verdict:
        """Is the click at (x, y) of a width × height view within ``tolerance`` pixels of what was
        asked? The hint when not."""
        if self.find in ("ring", "edge"):
            found = self._curve_near(view, x, y, width, height)
        else:
            target = self.target(view, width, height)
            if target is None:
                return Verdict(False, "It is not in the view just now: restart the step.", self.hint)
            found = math.hypot(x - target[0], y - target[1]) <= self.tolerance
        return Verdict(True, "Found it.", self.explain) if found else Verdict(False, "Not there.", self.hint)

    def _curve_near(self, view: View, x: float, y: float, width: int, height: int) -> bool:
        """Does the ring φ∞ = kπ, or the boundary between two origins, pass within ``tolerance`` of
        (x, y)? Rays at the click and on a circle around it: the values on both sides of it."""
        angles = np.linspace(0.0, 2.0 * np.pi, RIM_POINTS, endpoint=False)
        xs = np.concatenate([[x], x + self.tolerance * np.cos(angles)])
        ys = np.concatenate([[y], y + self.tolerance * np.sin(angles)])
        rays = trace_pixels(view, xs, ys, width, height)
        if self.find == "edge":
            origins = {ORIGIN_NAMES[int(origin)] for origin in rays.origin}
            return len(origins) > 1 and (not self.between or set(self.between) <= origins)
        phi = np.asarray(rays.phi_inf)[np.asarray(rays.origin) == SKY]
        return phi.size > 0 and phi.min() <= self.order * np.pi <= phi.max()


def trace_pixels(view: View, xs, ys, width: int, height: int):
    """The rays through pixels (xs, ys) of a width × height view, with the scene's switches."""
    camera = view.scene.camera
    directions = pixel_to_direction(np.asarray(xs, dtype=float), np.asarray(ys, dtype=float), width, height,
                                    camera.fov, camera.projection)
    return trace(view.observer, directions @ view.camera_basis.T, view.scene.effects,
                 view.scene.spacetime.extension, view.table)


def star_image_pixel(view: View, hip: int, order: int, width: int, height: int) -> tuple[float, float] | None:
    """Where the order-k image of the catalogue star HIP is drawn in the view (paper section V:
    φ∞ = kπ + φ★ or (k + 1)π − φ★, relviz.physics.images); None if it is outside the view."""
    catalogue = load_star_catalogue()
    index = np.flatnonzero(catalogue.hip == hip)
    if index.size == 0 or view.table is None:
        return None
    local = view.to_sky.T @ np.asarray(catalogue.directions[index[0]], dtype=float)
    n_p, found = image_directions(view.table.branch(SKY), local, order)
    if not found[0]:
        return None
    seen = to_observer(n_p[0], seen_velocity(view.observer, view.scene.effects.aberration))
    camera = view.scene.camera
    x, y, ahead = direction_to_pixel(seen @ view.camera_basis, width, height, camera.fov, camera.projection)
    x, y = float(x), float(y)
    return (x, y) if bool(ahead) and 0.0 <= x <= width and 0.0 <= y <= height else None


def extreme_shift_pixel(view: View, width: int, height: int, least: bool) -> tuple[float, float] | None:
    """The pixel of the least (bluest) or greatest (reddest) 1 + z among the view's light: a grid of
    rays, then a finer grid around the best one. None where no light arrives at all."""
    step = width / (EXTREME_GRID - 1)
    xs, ys = np.meshgrid(np.arange(0.0, width + 1e-9, step), np.arange(0.0, height + 1e-9, step))
    best = None
    for _ in range(2):
        shift = np.asarray(trace_pixels(view, xs.ravel(), ys.ravel(), width, height).one_plus_z, dtype=float)
        shift = np.where(np.isfinite(shift), shift, np.nan)
        if np.isnan(shift).all():
            return best
        index = int(np.nanargmin(shift) if least else np.nanargmax(shift))
        best = (float(xs.ravel()[index]), float(ys.ravel()[index]))
        fine = np.linspace(-step, step, 11)
        xs, ys = np.meshgrid(np.clip(best[0] + fine, 0, width), np.clip(best[1] + fine, 0, height))
        step = fine[1] - fine[0]
    return best


# -- reading the tables ------------------------------------------------------------------------

def read_questions(tables: Any) -> tuple[Question, ...]:
    """The step's ``question`` tables as Questions; a QuestionError names the bad field."""
    return tuple(_question(table, f"question {number}") for number, table in enumerate(_tables(tables, "question"), 1))


def read_tasks(tables: Any) -> tuple[Task, ...]:
    """The step's ``task`` tables as Tasks; a QuestionError names the bad field."""
    return tuple(_task(table, f"task {number}") for number, table in enumerate(_tables(tables, "task"), 1))


def _tables(tables: Any, name: str) -> list[dict]:
    if not isinstance(tables, list) or not all(isinstance(table, dict) for table in tables):
        raise QuestionError(name, f"expected [[step.{name}]] tables, got {describe(tables)}")
    return tables


def _question(table: dict, where: str) -> Question:
    _known(table, QUESTION_KEYS, where)
    prompt = _string(table, "prompt", where)
    predict = table.get("predict", False)
    if not isinstance(predict, bool):
        raise QuestionError(f"{where}.predict", f"expected true or false, got {describe(predict)}")
    if "choices" in table:
        choices = table["choices"]
        if not isinstance(choices, list) or len(choices) < 2 or not all(_nonempty(c) for c in choices):
            raise QuestionError(f"{where}.choices", f"expected two or more non-empty strings, got {describe(choices)}")
        answer = table.get("answer")
        if isinstance(answer, bool) or not isinstance(answer, int) or not 1 <= answer <= len(choices):
            raise QuestionError(f"{where}.answer", f"expected the right choice's number, 1 to {len(choices)}, "
                                                   f"got {describe(answer)}")
        explain = table.get("explain")
        if not isinstance(explain, list) or len(explain) != len(choices) or not all(_nonempty(e) for e in explain):
            raise QuestionError(f"{where}.explain", f"expected one non-empty explanation per choice "
                                                    f"({len(choices)}), got {describe(explain)}")
        for key in ("tolerance", "unit"):
            if key in table:
                raise QuestionError(f"{where}.{key}", "only for a numeric question (one without choices)")
        return Question(prompt=prompt, answer=answer - 1, explain=tuple(e.strip() for e in explain),
                        choices=tuple(c.strip() for c in choices), predict=predict)
    placeholder = answer_placeholder(table["answer"]) if isinstance(table.get("answer"), str) else None
    answer = math.nan if placeholder else _number(table.get("answer"))
    if answer is None:
        raise QuestionError(f"{where}.answer", f"expected a finite number or one placeholder such as "
                                               f'"{{ring}}" (or give choices), got {describe(table.get("answer"))}')
    if placeholder:
        try:
            check_placeholder(placeholder)
        except PlaceholderError as exc:
            raise QuestionError(f"{where}.answer", str(exc)) from None
    tolerance = _number(table.get("tolerance"))
    if tolerance is None or tolerance <= 0:
        raise QuestionError(f"{where}.tolerance", f"expected a positive number, got {describe(table.get('tolerance'))}")
    unit = table.get("unit", "")
    if not isinstance(unit, str):
        raise QuestionError(f"{where}.unit", f"expected a string, got {describe(unit)}")
    explain = _string(table, "explain", where)
    return Question(prompt=prompt, answer=answer, explain=(explain,), tolerance=tolerance, unit=unit.strip(),
                    predict=predict, answer_placeholder=placeholder or "")


def _task(table: dict, where: str) -> Task:
    _known(table, TASK_KEYS, where)
    prompt, hint, explain = (_string(table, key, where) for key in ("prompt", "hint", "explain"))
    find = table.get("find")
    if find not in FINDS:
        raise QuestionError(f"{where}.find", f"expected one of {', '.join(FINDS)}, got {describe(find)}")
    star = table.get("star")
    if find == "image":
        if isinstance(star, bool) or not isinstance(star, int) or star <= 0:
            raise QuestionError(f"{where}.star", f"expected a star's HIP number, got {describe(star)}")
        if not np.any(load_star_catalogue().hip == star):
            raise QuestionError(f"{where}.star", f"HIP {star} is not in the star catalogue")
    elif star is not None:
        raise QuestionError(f"{where}.star", "only for find = \"image\"")
    order = table.get("order", 1)
    lowest = 0 if find == "image" else 1
    if isinstance(order, bool) or not isinstance(order, int) or order < lowest:
        raise QuestionError(f"{where}.order", f"expected a whole number ≥ {lowest}, got {describe(order)}")
    if "order" in table and find not in ("image", "ring"):
        raise QuestionError(f"{where}.order", "only for find = \"image\" or \"ring\"")
    between = table.get("between", [])
    if (not isinstance(between, list) or (between and len(between) != 2)
            or not all(origin in ORIGIN_NAMES for origin in between)):
        raise QuestionError(f"{where}.between", f"expected two of {', '.join(ORIGIN_NAMES)}, "
                                                f"got {describe(between)}")
    if between and find != "edge":
        raise QuestionError(f"{where}.between", "only for find = \"edge\"")
    tolerance = _number(table.get("tolerance", DEFAULT_TOLERANCE_PX))
    if tolerance is None or tolerance <= 0:
        raise QuestionError(f"{where}.tolerance", f"expected a positive number of pixels, got "
                                                  f"{describe(table.get('tolerance'))}")
    return Task(prompt=prompt, find=find, hint=hint, explain=explain, star=star, order=order,
                between=tuple(between), tolerance=tolerance)


def _known(table: dict, keys: tuple[str, ...], where: str) -> None:
    for key in table:
        if key not in keys:
            raise QuestionError(f"{where}.{key}", f"unknown key; known: {', '.join(keys)}")


def _nonempty(value: Any) -> bool:
    return isinstance(value, str) and bool(value.strip())


def _string(table: dict, key: str, where: str) -> str:
    value = table.get(key)
    if not _nonempty(value):
        raise QuestionError(f"{where}.{key}", f"expected a non-empty string, got {describe(value)}")
    return value.strip()


def _number(value: Any) -> float | None:
    """A finite float, or None for a non-number, a bool, NaN or ±inf (a string is parsed)."""
    if isinstance(value, str):
        try:
            value = float(value.replace("−", "-").replace(",", ".").strip())
        except ValueError:
            return None
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return None
    number = float(value)
    return number if math.isfinite(number) else None
