"""The lessons in French: all eleven translated whole (every word a student or teacher reads, the
presenting captions included), the same numbers as the English (written with a decimal comma), the
same scenes and answers; a translation file's errors name their field; the JSON comes in French; the
glossary in French, linked from the French narration, with the English definitions' numbers."""

from __future__ import annotations

import html
import json
import re

import numpy as np
import pytest

from relviz.cli import main
from relviz.teaching.glossary import GLOSSARY, TERMS, glossary_term, narration_html, term_html
from relviz.teaching.lessons import (CAPTION_MAX_CHARACTERS, Lesson, LessonError, languages, lesson_names, load_lesson,
                                     translated)

FRENCH = lesson_names()  # all eleven lessons
NUMBER = {"en": re.compile(r"\d+(?: \d{3})*(?:\.\d+)?"), "fr": re.compile(r"\d+(?: \d{3})*(?:,\d+)?")}
SAME_IN_BOTH = re.compile(r"^[rv] = [\d.,]+ [Mc]$")  # a step title that is a formula ("r = 4 M")
ENGLISH = re.compile(r"\b(?:the|and|of|is|are|you|your|with|from|into|which|this|that|its|light|sky|hole|ring|"
                     r"when|where|what|not|seen|star|stars|step|orbit|falling|behind)\b", re.IGNORECASE)


def words(lesson):
    """(where, text) of every translatable text of a lesson: its title and summary, each step's student
    texts (Step.student_texts) and teacher note."""
    yield "title", lesson.title
    yield "summary", lesson.summary
    for number, step in enumerate(lesson.steps, start=1):
        yield from ((f"step {number} {where}", text) for where, text in step.student_texts())
        if step.teacher:
            yield f"step {number} teacher", step.teacher


def numbers(text, language):
    return sorted(float(n.replace(" ", "").replace(",", ".")) for n in NUMBER[language].findall(text))


@pytest.mark.parametrize("name", FRENCH)
def test_every_lesson_is_french_throughout_with_the_same_numbers(name):
    assert "fr" in languages()
    english, french = load_lesson(name), load_lesson(name, "fr")
    pairs = list(zip(words(english), words(french)))
    assert len(pairs) == len(list(words(english))) == len(list(words(french)))
    untranslated = [where for (where, en), (_, fr) in pairs if en == fr and not SAME_IN_BOTH.match(en)]
    assert not untranslated, untranslated
    english_words = [(where, ENGLISH.findall(fr)) for where, fr in words(french) if ENGLISH.search(fr)]
    assert not english_words, english_words
    drifted = [(where, numbers(en, "en"), numbers(fr, "fr")) for (where, en), (_, fr) in pairs
               if numbers(en, "en") != numbers(fr, "fr")]
    assert not drifted, drifted
    assert [step.scene for step in french.steps] == [step.scene for step in english.steps]
    assert [[q.answer for q in step.questions] for step in french.steps] == \
        [[q.answer for q in step.questions] for step in english.steps]
    assert not any(re.search(r"\d\.\d", text) for _, text in words(french))  # decimal commas


def test_a_lesson_without_a_translation_stays_english_and_an_unknown_language_is_refused(tmp_path, monkeypatch):
    (tmp_path / "toy.toml").write_text('title = "t"\nsummary = "s"\n[[step]]\ntext = "x"\n', encoding="utf-8")
    (tmp_path / "fr").mkdir()
    monkeypatch.setattr("relviz.teaching.lessons.resource_dir", lambda kind: tmp_path)
    english = Lesson.load(tmp_path / "toy.toml")
    assert translated(english, "fr") == english
    monkeypatch.undo()
    with pytest.raises(LessonError) as error:
        load_lesson("00_welcome", "xx")
    assert error.value.field == "language"


BAD = [
    ('[[step]]\ncolour = "bleu"', "colour"),
    ('[[step]]\n[[step.question]]\nchoices = ["a"]', "question 1.choices"),
    ('[[step]]\n[[step.question]]\nanswer = 2', "question 1.answer"),
    ('[[step]]\n[[step.task]]\nhint = ""', "hint"),
]


@pytest.mark.parametrize("table, field", BAD, ids=[field for _, field in BAD])
def test_a_bad_translation_names_its_field(tmp_path, monkeypatch, table, field):
    english = tmp_path / "toy.toml"
    english.write_text('title = "t"\nsummary = "s"\n[[step]]\ntext = "x"\n[[step.question]]\nprompt = "?"\n'
                       'choices = ["a", "b"]\nanswer = 1\nexplain = ["y", "z"]\n[[step.task]]\nprompt = "p"\n'
                       'find = "bluest"\nhint = "h"\nexplain = "e"\n', encoding="utf-8")
    (tmp_path / "fr").mkdir()
    (tmp_path / "fr" / "toy.toml").write_text(table + "\n", encoding="utf-8")
    monkeypatch.setattr("relviz.teaching.lessons.resource_dir", lambda kind: tmp_path)
    with pytest.raises(LessonError) as error:
        translated(Lesson.load(english), "fr")
    assert error.value.step == 1 and error.value.field == field, str(error.value)


def test_a_translated_caption_is_shown_and_one_too_long_is_refused(tmp_path, monkeypatch):
    english = tmp_path / "toy.toml"
    english.write_text('title = "t"\nsummary = "s"\n[[step]]\ntext = "x"\ncaption = "A caption."\n', encoding="utf-8")
    (tmp_path / "fr").mkdir()
    french = tmp_path / "fr" / "toy.toml"
    monkeypatch.setattr("relviz.teaching.lessons.resource_dir", lambda kind: tmp_path)
    french.write_text('[[step]]\ncaption = "Une légende."\n', encoding="utf-8")
    assert translated(Lesson.load(english), "fr").steps[0].caption == "Une légende."
    french.write_text(f'[[step]]\ncaption = "{"é" * (CAPTION_MAX_CHARACTERS + 1)}"\n', encoding="utf-8")
    with pytest.raises(LessonError) as error:
        translated(Lesson.load(english), "fr")
    assert error.value.field == "caption" and f"at most {CAPTION_MAX_CHARACTERS}" in str(error.value)


def test_the_json_in_french(capsys):
    assert main(["lessons", "--json", "--language", "fr"]) == 0
    lessons = json.loads(capsys.readouterr().out)
    assert lessons["language"] == "fr"
    assert lessons["lessons"][0]["steps"][1]["title"] == "L'anneau d'Einstein"


def linked_terms(html_text):
    return re.findall(r'href="glossary:([^"]+)"', html_text)


def test_every_french_glossary_term_is_linked_in_the_french_lessons_once_per_text():
    texts = [step.text for name in lesson_names() for step in load_lesson(name, "fr").steps]
    linked = [linked_terms(narration_html(text, language="fr")) for text in texts]
    assert {term for links in linked for term in links} == {term.name for term in TERMS["fr"].values()}
    assert all(len(links) == len(set(links)) for links in linked)


def test_the_french_glossary_defines_the_same_terms_with_the_same_numbers():
    assert TERMS["fr"].keys() == GLOSSARY.keys()
    drifted = [term for term, entry in TERMS["fr"].items()
               if numbers(entry.definition, "fr") != numbers(GLOSSARY[term], "en")]
    assert not drifted, drifted
    untranslated = [term for term, entry in TERMS["fr"].items() if ENGLISH.search(entry.definition)]
    assert not untranslated, untranslated


def test_french_narration_links_inflected_and_elided_terms_to_their_entry():
    shown = narration_html("Des anneaux d'Einstein, puis l'horizon et les observateurs statiques ; "
                           "un anneau d'Einstein.", language="fr")
    assert linked_terms(shown) == ["anneau d'Einstein", "horizon", "observateur statique"]
    assert "l'<a href=\"glossary:horizon\">horizon</a>" in shown
    assert glossary_term("Sphère des photons", "fr") == "sphère des photons"
    assert glossary_term("photon sphere", "fr") is None and glossary_term("sphère des photons") is None
    assert term_html("anneau d'Einstein", "fr").startswith("<b>anneau d'Einstein</b>\u00a0: L'anneau")
    assert linked_terms(narration_html("the Einstein ring")) == ["Einstein ring"]  # English stays the default
    assert linked_terms(narration_html("Der Einsteinring, the Einstein ring", language="de")) == []


@pytest.mark.parametrize("answers", [False, True], ids=["student", "teacher"])
def test_the_french_worksheet_has_no_english_and_french_colons(answers):
    from relviz.teaching.worksheet import worksheet_html

    lesson = load_lesson("02_light_bending", "fr")
    page = worksheet_html(lesson, answers, lambda scenes: [np.zeros((4, 4, 3), np.uint8)] * len(scenes), "fr")
    text = html.unescape(re.sub(r"<style>.*?</style>|<[^>]+>", " ", page, flags=re.DOTALL))
    assert not ENGLISH.search(text), ENGLISH.findall(text)
    assert "Étape 2\u00a0: La déviation de la lumière" in text
    assert ("Réponse\u00a0: 28,9" in text) == answers  # a decimal comma in the answer too
    assert not re.search(r"[^\u00a0]:", text.replace("data:", "")), re.findall(r".{12}[^\u00a0]:.{12}", text)
