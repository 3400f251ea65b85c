"""The school track (issue 24, "A track for schools"): lessons for 14–18-year-olds, in English and
French, with no formula in what the student reads, every number computed from the step's own scene
by a placeholder (none typed by hand), at least two predict-then-reveal questions each, each passing
``relviz lessons check`` without a warning, and what their texts say true of the physics."""

from __future__ import annotations

import re

import pytest

from relviz.teaching import placeholders
from relviz.teaching.check import check_lesson
from relviz.teaching.lessons import lesson_names, load_lesson, translation_path

SCHOOL = [name for name in lesson_names() if load_lesson(name).level == "school"]
LANGUAGES = ("en", "fr")
FORMULA = re.compile(
    r"[=≈<>√ψφγτα-ωΑ-Ω²³^∞]"  # a sign of an equation, a root, a Greek letter, a power, infinity
    r"|1\s?\+\s?z|\b(?:sin|cos|tan|arccos|arcsin|log|exp)\b"  # a shift written as a formula, a function
    r"|\d\s?M\b|\b[rbvLE]\s?[=≈<>]"  # a length in M (a speed "0.50 c" is said in words: c the speed of light)
    r"|ghost image|order \d|impact parameter|geodesic|aberration|photon sphere|look angle"
    r"|image fantôme|paramètre d'impact|géodésique|sphère des photons|angle de visée", re.IGNORECASE)
PLACEHOLDER = re.compile(r"\{[^{}]*\}")


def lesson_texts(lesson, template: bool):
    yield "title", lesson.title
    yield "summary", lesson.summary
    for number, step in enumerate(lesson.steps, start=1):
        for where, text in (step.template or step if template else step).student_texts():
            yield f"step {number} {where}", text


def test_the_track_has_the_five_lessons_the_issue_names():
    assert len(SCHOOL) >= 4
    titles = " / ".join(load_lesson(name).title.lower() for name in SCHOOL)
    for topic in ("black disc", "every star twice", "falling", "orbiting", "speed"):
        assert topic in titles, (topic, titles)
    assert all(load_lesson(name).level == "university" for name in lesson_names() if name not in SCHOOL)


@pytest.mark.parametrize("language", LANGUAGES)
@pytest.mark.parametrize("name", SCHOOL)
def test_no_formula_and_no_number_typed_by_hand_in_what_the_student_reads(name, language):
    lesson = load_lesson(name, language)
    assert language == "en" or translation_path(load_lesson(name), language).is_file()
    formulas = [(where, FORMULA.findall(text)) for where, text in lesson_texts(lesson, False) if FORMULA.search(text)]
    assert not formulas, formulas
    typed = [(where, re.findall(r"\d", PLACEHOLDER.sub("", text))) for where, text in lesson_texts(lesson, True)
             if re.search(r"\d", PLACEHOLDER.sub("", text))]
    assert not typed, typed  # every number is a {placeholder}, computed from the step's scene
    assert any(PLACEHOLDER.search(step.template.text) for step in lesson.steps if step.template)


@pytest.mark.parametrize("name", SCHOOL)
def test_each_asks_at_least_two_predictions_with_an_answer_for_every_choice(name):
    for language in LANGUAGES:
        lesson = load_lesson(name, language)
        predictions = [q for step in lesson.steps for q in step.questions if q.predict]
        assert len(predictions) >= 2, (name, language)
        for question in predictions:  # multiple choice, each wrong choice answered by its misconception
            assert not question.numeric and len(question.explain) == len(question.choices) >= 3
            assert question.prompt.startswith("Predict" if language == "en" else "Prédisez")


@pytest.mark.parametrize("name", SCHOOL)
def test_each_passes_the_lesson_check_without_a_warning(name):
    report = check_lesson(load_lesson(name).path)  # its French translation beside it included
    assert report.lesson is not None and not report.findings, [str(f) for f in report.findings]


def value(name, step_number, placeholder):
    return placeholders.value(placeholder, load_lesson(name).steps[step_number - 1].scene)


def test_what_the_texts_and_the_right_answers_say_is_the_physics():
    # 20: the disc is far bigger than the horizon would look (its angular size without lensing) and grows closer in
    import math

    disc = "20_school_black_disc"
    scene = load_lesson(disc).steps[1].scene
    horizon_across = 2 * math.degrees(math.asin(2.0 / scene.observer.r))  # a sphere of radius 2 M, straight rays
    assert value(disc, 2, "silhouette.across") > 2 * horizon_across
    assert value(disc, 3, "silhouette.across") > value(disc, 2, "silhouette.across")
    assert value(disc, 3, "silhouette.across") == pytest.approx(load_lesson(disc).steps[2].scene.camera.fov, abs=0.5)
    # 21: the two pictures lie on opposite sides of the ring; the copies at the edge get thinner
    stars = "21_school_every_star_twice"
    assert value(stars, 2, "image.LMC.0") > value(stars, 2, "ring") > value(stars, 2, "image.LMC.1")
    assert value(stars, 3, "ring.2.from_edge") > 10 * value(stars, 3, "ring.3.from_edge") > 0
    assert load_lesson(stars).steps[2].scene.camera.fov > 2 * value(stars, 3, "ring.2.from_edge")  # in view
    # 22: the disc grows as you fall, never fills the sky, and is smaller than a static observer's there
    fall = "22_school_falling_in"
    across = [value(fall, n, "silhouette.across") for n in (1, 2, 3)]
    assert across == sorted(across) and across[-1] < 180.0
    static = load_lesson(fall).steps[1].scene.with_changes({"observer.motion": "static"})
    assert across[1] < placeholders.value("silhouette.across", static)
    assert value(fall, 2, "speed") > value(fall, 1, "speed")
    # 23: closer in, much faster; the sky ahead bluer, more so closer in
    orbit = "23_school_orbiting"
    assert value(orbit, 3, "speed") > 2 * value(orbit, 1, "speed")
    assert value(orbit, 3, "one_plus_z.ahead") < value(orbit, 2, "one_plus_z.ahead") < 1.0
    # 24: ahead bluer (waves squeezed), behind redder (stretched)
    speed = "24_school_speed_and_the_sky"
    assert value(speed, 4, "one_plus_z.ahead") < 1.0 < value(speed, 5, "one_plus_z.behind")
