"""relviz's words in the reader's language, outside the window: one catalogue for everything.

The window's words, the worksheet's, the command line's and the scene's refusals are all written in
English in the source and translated through the same file Qt's QTranslator loads for the window:
``relviz/gui/translations/relviz_<lang>.ts`` (its source text, context and translation; read here
with xml.etree, so this module imports no Qt). A lesson's own words stay in ``lessons/<lang>/``.

A message that quotes values (a refusal naming the number typed) is translated by its template: the
catalogue's source text with ``{name}`` holes, matched against the English message, each hole's
text carried into the translation (:func:`translate_message`). Numbers a person reads are written
by :func:`number`, with the language's decimal sign.
"""

from __future__ import annotations

import locale
import os
import re
import xml.etree.ElementTree as ElementTree
from collections.abc import Mapping
from functools import cache
from pathlib import Path

TRANSLATIONS = Path(__file__).resolve().parent / "gui" / "translations"
SOURCE_LANGUAGE = "en"
DECIMAL_SIGNS = {"en": ".", "fr": ","}  # the languages relviz speaks; a new one adds its sign here
COLONS = {"fr": "\u00a0:"}  # French sets a no-break space before a colon


def languages() -> list[str]:
    """The languages relviz speaks: English and each relviz_<lang>.ts in relviz/gui/translations/."""
    return [SOURCE_LANGUAGE] + sorted(path.stem.removeprefix("relviz_") for path in TRANSLATIONS.glob("relviz_*.ts"))


class LanguageError(ValueError):
    """A language relviz does not speak; the message lists those it does."""

    def __init__(self, language: str, available: list[str]):
        super().__init__(f"language: no {language!r}; relviz speaks {', '.join(available)}")


def checked_language(language: str, available: list[str] | None = None) -> str:
    """``language`` (e.g. "fr", "fr_FR", "FR") as one of ``available`` (default: :func:`languages`),
    or a LanguageError listing them."""
    available = languages() if available is None else available
    code = language.replace("-", "_").split("_")[0].split(".")[0].lower()
    if code not in available:
        raise LanguageError(language, available)
    return code


def system_language(environ: Mapping[str, str] = os.environ, available: list[str] | None = None) -> str:
    """The system's language where relviz speaks it, else English: LANGUAGE (a colon-separated list),
    LC_ALL, LC_MESSAGES, LANG, in POSIX order, else the platform's default locale."""
    available = languages() if available is None else available
    names = environ.get("LANGUAGE", "").split(":") + [environ.get(key, "") for key in ("LC_ALL", "LC_MESSAGES", "LANG")]
    first = next((name for name in names if name), "")
    if not first:
        first = locale.getlocale()[0] or ""
    if first in ("C", "POSIX") or first.startswith(("C.", "POSIX.")):
        return SOURCE_LANGUAGE
    try:
        return checked_language(first, available) if first else SOURCE_LANGUAGE
    except LanguageError:
        return SOURCE_LANGUAGE


@cache
def catalogue(language: str) -> Mapping[tuple[str, str], str]:
    """(context, English text) → translation, from relviz_<language>.ts (unfinished and obsolete
    entries left out: they stay English). English, and a language relviz does not speak (a C
    locale), have an empty catalogue."""
    path = TRANSLATIONS / f"relviz_{language}.ts"
    if language == SOURCE_LANGUAGE or not path.is_file():
        return {}
    entries = {}
    for context in ElementTree.parse(path).getroot().iter("context"):
        name = context.findtext("name", "")
        for message in context.iter("message"):
            translation = message.find("translation")
            if translation is None or translation.get("type") in ("unfinished", "obsolete", "vanished"):
                continue
            if translation.text:
                entries[(name, message.findtext("source", ""))] = translation.text
    return entries


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 (the name Qt's lupdate looks for)
    """``text`` as it is: marks it for the catalogue (``python -m relviz.gui.i18n update`` gathers it
    into the .ts under ``context``); :func:`translate` gives it in a language."""
    return text


def translate(context: str, text: str, language: str) -> str:
    """``text`` in ``language`` (the .ts entry of that context), or as it is where none exists."""
    return catalogue(language).get((context, text), text)


def number(value: float, spec: str, language: str) -> str:
    """``format(value, spec)`` with the decimal sign of ``language`` (19.3 → "19,3" in French)."""
    return with_decimal_sign(format(value, spec), language)


def with_decimal_sign(text: str, language: str) -> str:
    """Numbers written with a point, in ``language``'s decimal sign ("19.3" → "19,3" in French)."""
    sign = DECIMAL_SIGNS.get(language, ".")
    return re.sub(r"(?<=\d)\.(?=\d)", sign, text) if sign != "." else text


def colon(language: str) -> str:
    """The colon as ``language`` sets it ("\u00a0:" in French)."""
    return COLONS.get(language, ":")


_HOLE = re.compile(r"\{(\w+)\}")


@cache
def _templates(language: str, context: str) -> tuple[tuple[re.Pattern, str], ...]:
    """The context's entries that have {name} holes, as (English pattern, translation), longest first."""
    found = []
    for (entry_context, source), translation in catalogue(language).items():
        if entry_context != context or not _HOLE.search(source):
            continue
        pattern, last = [], 0
        for hole in _HOLE.finditer(source):
            pattern += [re.escape(source[last:hole.start()]), f"(?P<{hole.group(1)}>.+?)"]
            last = hole.end()
        pattern.append(re.escape(source[last:]))
        found.append((re.compile("".join(pattern) + r"\Z", re.DOTALL), translation))
    return tuple(sorted(found, key=lambda item: -len(item[0].pattern)))


def translate_message(context: str, message: str, language: str) -> str:
    """An English message that quotes values (``"must be in (2, ∞) (got 1.5)"``) in ``language``:
    the catalogue's entry whose {holes} match it, the holes' text carried over (numbers in the
    language's decimal sign). A message no entry matches stays English."""
    exact = translate(context, message, language)
    if exact != message:
        return exact
    for pattern, translation in _templates(language, context):
        match = pattern.match(message)
        if match:
            values = {name: _written(text, language) for name, text in match.groupdict().items()}
            return translation.format(**values)
    return message


_INTERVAL = re.compile(r"([\[(])([^,\[\]()]+), ([^,\[\]()]+)([\])])")


def _written(text: str, language: str) -> str:
    """A quoted value in ``language``: decimal sign, and where that sign is a comma, intervals as
    French writes them ("[0.5, 3)" → "[0,5 ; 3[")."""
    if DECIMAL_SIGNS.get(language, ".") == ",":
        def french(m: re.Match) -> str:
            return f"{'[' if m[1] == '[' else ']'}{m[2]}\u00a0; {m[3]}{']' if m[4] == ']' else '['}"

        text = _INTERVAL.sub(french, text)
    return with_decimal_sign(text, language)


def refusal(field: str, message: str, language: str) -> str:
    """A scene refusal (relviz.scene.SceneError's field and message) as one line in ``language``."""
    text = translate_message("SceneError", message, language)
    return f"{field}{colon(language)} {text}" if field else text
