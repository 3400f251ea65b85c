"""The narration as shown (escaped plain text, kept together, glossary links) and the progress record."""

from __future__ import annotations

import re

from relviz.teaching.glossary import GLOSSARY, NO_BREAK, WORD_JOINER, glossary_term, keep_together, narration_html
from relviz.teaching.lessons import lesson_names, load_lesson
from relviz.teaching.progress import Progress


def test_the_narration_is_escaped_before_links_are_added():
    shown = narration_html("r<b and b>3 & <a href=x>the Einstein ring</a>")
    assert shown.startswith("r&lt;b and b&gt;3 &amp; &lt;a href=x&gt;the ")
    assert shown.count("<a ") == 1 and '<a href="glossary:Einstein ring">Einstein ring</a>' in shown


def test_formulas_numbers_and_units_are_kept_on_one_line():
    kept = keep_together("1 + z = 0.092 at 0.954 c, 3.1 M and 10 000 K; r = 2 M; 14 000 times brighter, "
                         "sin α = 3√3 √(1 − 2/r)/r (the edge)")
    for whole in ("1 + z = 0.092", "0.954 c", "3.1 M", "10 000 K", "r = 2 M", "14 000 times", "(1 − 2/r)"):
        assert whole.replace(" ", NO_BREAK).replace("/", "/" + WORD_JOINER) in kept, whole
    assert "K; r" in kept and "(the edge)" in kept  # between them, and in words, lines may still break
    assert keep_together("large de 19,3° : son bord ; « oui » ?") == \
        "large de 19,3°\u00a0: son bord\u00a0; «\u00a0oui\u00a0»\u00a0?"


def test_every_glossary_term_is_linked_in_some_lesson_and_links_once_per_text():
    texts = [step.text for name in lesson_names() for step in load_lesson(name).steps]
    linked = {term for text in texts for term in re.findall(r'href="glossary:([^"]+)"', narration_html(text))}
    assert linked == set(GLOSSARY)
    for text in texts:
        links = re.findall(r'href="glossary:([^"]+)"', narration_html(text))
        assert len(links) == len(set(links))
    assert glossary_term("Einstein rings") == "Einstein ring" and glossary_term("1\u00a0+\u00a0z") == "1 + z"


def test_progress_round_trips_and_unreadable_progress_is_none():
    progress = Progress()
    progress.seen("06_circular_orbits", 2)
    progress.answered("06_circular_orbits", 0, 0)
    progress.found("04_amplification", 3, 1)
    again = Progress.from_json(progress.to_json())
    assert again == progress and again.resume_step("06_circular_orbits") == 2
    assert again.is_answered("06_circular_orbits", 0, 0) and again.is_found("04_amplification", 3, 1)
    assert not again.is_found("04_amplification", 3, 0) and again.resume_step("00_welcome") == 0
    for bad in ("", "[1, 2]", '{"x": 3}', "{not json", '{"x": {"steps": "ab"}}'):
        assert Progress.from_json(bad) == Progress()
