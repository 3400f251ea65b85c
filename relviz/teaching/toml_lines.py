"""Where a key of a TOML document is written: its line, for the errors of a lesson file (tomllib
gives line numbers only for syntax errors, none for the keys of a document it parsed).

:func:`key_lines` reads a document that tomllib has already accepted and maps each key's path to
the line its key is written on. A path is dotted, with the index of an element of an array (of
tables, or an inline array) written ``#i``: ``step.#2.set.observer.r`` is the key ``observer.r``
of the third ``[[step]]``'s ``set`` (written ``set = { "observer.r" = 1 }``, ``[step.set]`` with
``observer.r = 1``, or nested, ``set = { observer = { r = 1 } }``: all three give that path).
No Qt, no GL.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

_PUNCTUATION = "[]{}=,."
_BARE = re.compile(r"[^\s\[\]{}=,.#\"']+")
_STRING_ENDS = {'"""': re.compile(r'(?:[^"\\]|\\.|"(?!""))*"""("{0,2})', re.S),
                "'''": re.compile(r"(?:[^']|'(?!''))*'''('{0,2})", re.S),
                '"': re.compile(r'(?:[^"\\\n]|\\.)*"'), "'": re.compile(r"[^'\n]*'")}


@dataclass(frozen=True)
class _Token:
    kind: str   # a punctuation character, "string", "bare" or "newline"
    text: str   # a key's name (a string's content, unescaped only as far as keys need)
    line: int


def _tokens(text: str) -> list[_Token]:
    """The document's tokens with their lines (comments and blanks dropped; strings whole)."""
    tokens, line, at = [], 1, 0
    while at < len(text):
        char = text[at]
        if char in " \t\r\ufeff":
            at += 1
        elif char == "#":
            end = text.find("\n", at)
            at = len(text) if end < 0 else end
        elif char == "\n":
            tokens.append(_Token("newline", "", line))
            line, at = line + 1, at + 1
        elif char in "\"'":
            quote = text[at:at + 3] if text[at:at + 3] in _STRING_ENDS else char
            match = _STRING_ENDS[quote].match(text, at + len(quote))
            end = match.end() if match else len(text)
            body = text[at + len(quote):end - len(quote)] if match else text[at + len(quote):]
            tokens.append(_Token("string", body.replace('\\"', '"').replace("\\\\", "\\"), line))
            line, at = line + text.count("\n", at, end), end
        elif char in _PUNCTUATION:
            tokens.append(_Token(char, char, line))
            at += 1
        else:
            match = _BARE.match(text, at)
            end = match.end() if match else at + 1
            tokens.append(_Token("bare", text[at:end], line))
            at = end
    return tokens


class _Reader:
    """A reader of a valid document's tokens that records the line of every key path."""

    def __init__(self, text: str):
        self.tokens = _tokens(text)
        self.at = 0
        self.lines: dict[str, int] = {}
        self.arrays: dict[tuple, int] = {}  # an array of tables' path → the index of its last element

    def peek(self, offset: int = 0) -> _Token | None:
        index = self.at + offset
        return self.tokens[index] if index < len(self.tokens) else None

    def take(self) -> _Token:
        token = self.tokens[self.at]
        self.at += 1
        return token

    def record(self, path: tuple, line: int) -> None:
        self.lines.setdefault(".".join(f"#{part}" if isinstance(part, int) else part for part in path), line)

    def skip_newlines(self) -> None:
        while self.peek() is not None and self.peek().kind == "newline":
            self.at += 1

    def key(self) -> tuple[list[str], int]:
        """A dotted key: its parts and the line it starts on."""
        first = self.take()
        parts = [first.text]
        while self.peek() is not None and self.peek().kind == "." and self.peek(1) is not None:
            self.at += 1
            parts.append(self.take().text)
        return parts, first.line

    def resolve(self, parts: list[str]) -> tuple:
        """A header's parts as a path: each array of tables on the way at its last element."""
        path: tuple = ()
        for part in parts:
            path += (part,)
            if path in self.arrays:
                path += (self.arrays[path],)
        return path

    def document(self) -> dict[str, int]:
        table: tuple = ()
        while self.peek() is not None:
            token = self.peek()
            if token.kind == "newline":
                self.at += 1
            elif token.kind == "[":
                table = self.header()
            else:
                self.assignment(table)
        return self.lines

    def header(self) -> tuple:
        line = self.take().line
        array = self.peek() is not None and self.peek().kind == "["
        if array:
            self.at += 1
        parts, _ = self.key()
        self.at += 2 if array else 1  # the closing brackets
        if not array:
            path = self.resolve(parts)
        else:
            parent = self.resolve(parts[:-1]) + (parts[-1],)
            index = self.arrays.get(parent, -1) + 1
            self.arrays[parent] = index
            path = parent + (index,)
        self.record(path, line)
        return path

    def assignment(self, table: tuple) -> None:
        parts, line = self.key()
        path = table + tuple(parts)
        for end in range(len(table) + 1, len(path) + 1):
            self.record(path[:end], line)
        self.at += 1  # "="
        self.value(path)

    def value(self, path: tuple) -> None:
        token = self.take()
        if token.kind == "{":
            while self.peek() is not None and self.peek().kind != "}":
                if self.peek().kind == ",":
                    self.at += 1
                    continue
                self.assignment(path)
            self.at += 1
        elif token.kind == "[":
            index = 0
            self.skip_newlines()
            while self.peek() is not None and self.peek().kind != "]":
                if self.peek().kind == ",":
                    self.at += 1
                else:
                    self.record(path + (index,), self.peek().line)
                    self.value(path + (index,))
                    index += 1
                self.skip_newlines()
            self.at += 1
        else:  # a scalar: one string, or bare words and dots (1.5, 1979-05-27 07:32:00)
            while self.peek() is not None and self.peek().kind in ("bare", "."):
                self.at += 1


def key_lines(text: str) -> dict[str, int]:
    """Each key path of a TOML document that tomllib accepts → the line (from 1) its key is on; a
    header's path → the header's line. The first place wins where a path is written twice."""
    try:
        return _Reader(text).document()
    except IndexError:  # not a document tomllib accepts: what was read so far
        return {}


QUESTION_OR_TASK = re.compile(r"\b(question|task) (\d+)\b")
STEP_KEYS_OF_A_TABLE = ("title", "caption", "labels", "text", "set", "animate", "teacher", "question", "task")


def field_path(step: int | None, field: str) -> list[str]:
    """The paths, best first, of where a lesson error of ``step`` (from 1, or None) and ``field``
    ("set.observer.r", "question 2.answer", "scene.camera.fov", "") lies: the field's own key, then
    for a scene field a step did not set its ``set``, then the tables around it, up to the step."""
    prefix = f"step.#{step - 1}" if step is not None else ""
    field = QUESTION_OR_TASK.sub(lambda match: f"{match.group(1)}.#{int(match.group(2)) - 1}", field)
    parts = [part for part in field.split(".") if part]
    candidates = []
    if step is not None and parts and parts[0] not in STEP_KEYS_OF_A_TABLE:  # a rule between scene fields
        candidates.append(".".join([prefix, "set", *parts]))
    for end in range(len(parts), 0, -1):
        candidates.append(".".join(([prefix] if prefix else []) + parts[:end]))
    if step is not None:
        candidates += [".".join([prefix, "set"]), prefix]
    return candidates


def line_of(lines: dict[str, int], step: int | None, field: str) -> int:
    """The line of a lesson error's field (:func:`field_path`): that of the nearest path written,
    else line 1 (a key missing from the top-level table)."""
    for path in field_path(step, field):
        if path in lines:
            return lines[path]
    return 1
