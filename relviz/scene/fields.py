"""Scene fields: :class:`FieldSpec` (dotted key, type, default, range or choices, unit, doc), its
conversion and range checks, and :class:`SceneError`, which names the field at fault."""

from __future__ import annotations

import dataclasses
import math
import numbers
from typing import Any

from relviz.i18n import QT_TRANSLATE_NOOP


class SceneError(ValueError):
    """An invalid scene; ``field`` is the dotted key at fault ("" for a whole document)."""

    def __init__(self, field: str, message: str, source: str | None = None):
        self.field = field
        self.message = message
        self.source = source
        super().__init__(": ".join(part for part in (source, field, message) if part))

    def with_source(self, source: str) -> SceneError:
        """The same error, naming the file (or other document) it came from."""
        return SceneError(self.field, self.message, source)


REFUSALS = (  # the refusals a person meets in the window, as templates the catalogue translates (relviz.i18n.refusal)
    QT_TRANSLATE_NOOP("SceneError", "must be in {allowed} (got {value})"),
    QT_TRANSLATE_NOOP("SceneError", "must be a finite number (got {value})"),
    QT_TRANSLATE_NOOP("SceneError", "expected a number, got {value}"),
    QT_TRANSLATE_NOOP("SceneError", "expected an integer, got {value}"),
    QT_TRANSLATE_NOOP("SceneError", "expected true or false, got {value}"),
    QT_TRANSLATE_NOOP("SceneError", "{value} is not one of {allowed}"),
    # relviz.physics.orbits's refusals of an observer, which the scene passes on
    QT_TRANSLATE_NOOP("SceneError", "a static observer needs r > {horizon}: nothing stays at rest on or inside "
                                    "the horizon (got {value})"),
    QT_TRANSLATE_NOOP("SceneError", "must be > 2: nothing can be at rest on or inside the horizon (got {value})"),
    QT_TRANSLATE_NOOP("SceneError", "circular orbits need r > 3 (timelike only outside the photon sphere; "
                                    "stable for r ≥ 6) (got {value})"),
    QT_TRANSLATE_NOOP("SceneError", "must be > 3: no orbit from infinity turns at r ≤ 3 (got {value})"),
    QT_TRANSLATE_NOOP("SceneError", "must lie in (0, 1) (got {value})"),
    QT_TRANSLATE_NOOP("SceneError", "must satisfy 0 ≤ v < 1 (got {value})"),
    QT_TRANSLATE_NOOP("SceneError", "must be > 0 (got {value})"),
)


@dataclasses.dataclass(frozen=True)
class FieldSpec:
    """One scene field: its dotted key, type, default, allowed values, unit and meaning."""

    key: str
    type: type
    default: Any
    doc: str
    unit: str = ""
    choices: tuple[str, ...] | None = None
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def allowed(self) -> str:
        """The allowed values in words: a choice list, an interval, or "true, false"."""
        if self.choices:
            return ", ".join(self.choices)
        if self.type is bool:
            return "true, false"
        if self.type is str:
            return "any text"
        if self.low is None and self.high is None:
            return "any finite number"
        low = "-∞" if self.low is None else f"{self.low:g}"
        high = "∞" if self.high is None else f"{self.high:g}"
        opening = "(" if self.low is None or self.low_open else "["
        closing = ")" if self.high is None or self.high_open else "]"
        return f"{opening}{low}, {high}{closing}"

    def error(self, message: str) -> SceneError:
        """A SceneError naming this field."""
        return SceneError(self.key, message)

    def check(self, value: Any) -> Any:
        """``value`` converted to the field's type (an int for a float field becomes a float).

        Raises SceneError for a wrong type, NaN or infinity, a value out of range or not a choice.
        """
        if self.type is bool:
            if not isinstance(value, bool):
                raise self.error(f"expected true or false, got {describe(value)}")
            return value
        if self.type is str:
            if not isinstance(value, str):
                raise self.error(f"expected a string, got {describe(value)}")
            if self.choices and value not in self.choices:
                raise self.error(f"{shown(value)} is not one of {self.allowed()}")
            return value
        expected = self._number_words()
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise self.error(f"expected {expected}, got {describe(value)}")
        if self.type is int:
            if not isinstance(value, numbers.Integral):
                raise self.error(f"expected {expected}, got {describe(value)}")
            number = int(value)
        else:
            try:
                number = float(value)
            except OverflowError:  # an integer beyond the largest float
                raise self.error(f"must be a finite number (got {shown(value)})") from None
            if not math.isfinite(number):
                raise self.error(f"must be a finite number (got {number!r})")
        if not self._in_range(number):
            raise self.error(f"must be in {self.allowed()} (got {shown(number)})")
        return number

    def convert(self, value: Any) -> Any:
        """Like :meth:`check`, but a string for a number or boolean field is parsed first."""
        if isinstance(value, str) and self.type is not str:
            value = self._parse_text(value)
        return self.check(value)

    def _parse_text(self, text: str) -> Any:
        word = text.strip().lower()
        if self.type is bool:
            if word in _TRUE_WORDS:
                return True
            if word in _FALSE_WORDS:
                return False
            raise self.error(f"expected true or false, got {shown(text)}")
        try:
            return self.type(word)
        except ValueError:  # also an integer over Python's 4300-digit limit
            raise self.error(f"expected {self._number_words()}, got {shown(text)}") from None

    def _number_words(self) -> str:
        return "an integer" if self.type is int else "a number"

    def _in_range(self, value: float) -> bool:
        if self.low is not None and (value < self.low or self.low_open and value == self.low):
            return False
        return self.high is None or not (value > self.high or self.high_open and value == self.high)


_TRUE_WORDS = ("true", "yes", "on", "1")
_FALSE_WORDS = ("false", "no", "off", "0")


def shown(value: Any) -> str:
    """A repr of at most 40 characters (a huge integer by its number of digits)."""
    if isinstance(value, int) and value.bit_length() > 128:
        return f"an integer of {len(str(abs(value))) if value.bit_length() < 14000 else 'over 4300'} digits"
    try:
        text = repr(value)
    except (RecursionError, ValueError):
        return "a value nested too deeply to show"
    return text if len(text) <= 40 else text[:37] + "..."


def describe(value: Any) -> str:
    """The type and a short repr of a value, for "expected ..., got ..." messages."""
    return f"{type(value).__name__} {shown(value)}"


def param(default: Any, doc: str, **constraints: Any) -> Any:
    """A dataclass field whose metadata holds the FieldSpec parts (doc, unit, choices, range)."""
    return dataclasses.field(default=default, metadata={"spec": {"doc": doc, **constraints}})


def choice(default: str, choices: tuple[str, ...], doc: str) -> Any:
    return param(default, doc, choices=choices)

