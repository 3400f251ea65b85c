"""The third-party notices relviz ships: THIRD_PARTY_NOTICES.md beside this module (the wheel's is
written by packaging/notices.py from the data it carries; the app's is generated when the app is
built, from every distribution it holds). Help ▸ About relviz shows them. No Qt."""

from __future__ import annotations

from pathlib import Path

NOTICES = Path(__file__).resolve().parent / "THIRD_PARTY_NOTICES.md"


def notices_text() -> str:
    """The notices' text, or a line saying where they should have been."""
    try:
        return NOTICES.read_text(encoding="utf-8")
    except OSError as error:
        return f"The third-party notices cannot be read ({NOTICES}: {error.strerror or error})."
