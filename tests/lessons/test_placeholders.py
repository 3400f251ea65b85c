"""Placeholders in lesson text: each number against an independent computation (closed forms, or
mpmath's quadrature of the photon orbit), the reader's way of writing it, and a lesson whose r
changes carrying every number with it into its narration, its question's answer and its worksheet."""

from __future__ import annotations

import json
import math

import mpmath
import numpy as np
import pytest

from relviz.scene import Scene
from relviz.sky.named import sky_objects
from relviz.teaching.lessons import Lesson, LessonError
from relviz.teaching.placeholders import (PLACEHOLDERS, PlaceholderError, number_text, placeholder_names,
                                          quantity, resolve, value)
from relviz.teaching.worksheet import lesson_dict, worksheet_html
from relviz.view import View

NBSP = "\u00a0"


def static_scene(r, **more):
    return Scene.from_dict({"observer": {"motion": "static", "r": r, "longitude": 86.417, "latitude": 29.008},
                            "camera": {"look": "hole", "fov": 120.0}, **more})


def synge(r):
    """The static observer's silhouette radius (deg): sin α = (3√3/r)√(1 − 2/r), α > 90° inside r = 3."""
    alpha = math.degrees(math.asin(3 * math.sqrt(3) / r * math.sqrt(1 - 2 / r)))
    return alpha if r >= 3 else 180.0 - alpha


def swept(b, r):
    """mpmath: the azimuth a photon of impact parameter b sweeps from infinity, round its periastron
    u_p, out to r: ∫ du/√G(u), G = 2u³ − u² + 1/b² = (u_p − u)(−Q(u)), through u = u_p − s² (no
    singularity at u_p)."""
    b, u_obs = mpmath.mpf(b), 1 / mpmath.mpf(r)
    # the smaller positive root of G: G(0) = 1/b² > 0 > G(1/3) = 1/b² − 1/27 for b > 3√3
    u_p = mpmath.findroot(lambda u: 2 * u**3 - u**2 + 1 / b**2, (0, mpmath.mpf(1) / 3), solver="illinois")
    integrand = lambda s: 2 / mpmath.sqrt(-(2 * (u_p - s * s) ** 2 + (2 * u_p - 1) * (u_p - s * s) + 2 * u_p**2 - u_p))
    return mpmath.quad(integrand, [0, mpmath.sqrt(u_p)]) + mpmath.quad(integrand, [0, mpmath.sqrt(u_p - u_obs)])


def static_angle_of_azimuth(r, phi):
    """mpmath: the angle from the hole at which the static observer at r sees the light of sky azimuth
    φ (ring k: φ = kπ), from b with swept(b, r) = φ and sin α = (b/r)√(1 − 2/r) (light that has
    passed its periastron: α < 90°)."""
    b_most = r / mpmath.sqrt(1 - 2 / mpmath.mpf(r))  # seen at 90° from the hole
    b = mpmath.findroot(lambda b: swept(b, r) - phi, (3 * mpmath.sqrt(3) * (1 + 1e-12), b_most * (1 - 1e-12)),
                        solver="illinois")
    return float(mpmath.degrees(mpmath.asin(b / r * mpmath.sqrt(1 - 2 / mpmath.mpf(r)))))


@pytest.mark.parametrize("r", [4.0, 10.0, 30.0])
def test_static_observer_numbers_are_the_closed_forms(r):
    scene = static_scene(r)
    assert value("r", scene) == r
    assert value("silhouette", scene) == pytest.approx(synge(r), abs=1e-9)
    assert value("silhouette.across", scene) == pytest.approx(2 * synge(r), abs=1e-9)
    assert value("edge.from_centre", scene) == pytest.approx(synge(r), abs=1e-7)  # looking at the hole
    for where in ("away", "ahead", "behind"):
        assert value(f"one_plus_z.{where}", scene) == pytest.approx(math.sqrt(1 - 2 / r), rel=1e-12)
    assert value("speed", scene) == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("r", [6.0, 10.0, 30.0])
def test_rings_are_the_quadrature_of_the_photon_orbit(r):
    scene = static_scene(r)
    assert value("ring", scene) == pytest.approx(static_angle_of_azimuth(r, mpmath.pi), abs=1e-8)
    ring_2 = static_angle_of_azimuth(r, 2 * mpmath.pi)
    assert value("ring.2", scene) == pytest.approx(ring_2, abs=1e-8)
    assert value("ring.2.from_edge", scene) == pytest.approx(ring_2 - synge(r), abs=1e-8)


def test_a_star_image_is_where_its_azimuth_says():
    """Sirius's images of order 0 to 2 seen from r = 30 M with Sirius 6° from behind the hole: the
    quadrature at φ∞ = φ★, 2π − φ★ and 2π + φ★."""
    scene = static_scene(30.0).with_changes({"observer.longitude": -78.713, "observer.latitude": 10.716})
    view = View.from_scene(scene)
    local = view.to_sky.T @ sky_objects()["Sirius"].direction
    phi_star = mpmath.atan2(mpmath.hypot(*map(mpmath.mpf, local[1:])), local[0])  # (the catalogue's float32
    # directions are unit vectors to 1e-7: their angle from e_r is read from both parts)
    assert value("image.Sirius.0", scene) == pytest.approx(static_angle_of_azimuth(30.0, phi_star), abs=1e-7)
    assert value("image.Sirius.1", scene) == pytest.approx(
        static_angle_of_azimuth(30.0, 2 * mpmath.pi - phi_star), abs=1e-7)
    assert value("image.Sirius.2", scene) == pytest.approx(
        static_angle_of_azimuth(30.0, 2 * mpmath.pi + phi_star), abs=1e-9)


def test_motion_numbers_are_the_closed_forms():
    fall = Scene.from_dict({"observer": {"motion": "free-fall", "r": 8.0}})
    assert value("speed", fall) == pytest.approx(math.sqrt(2 / 8.0), rel=1e-12)
    circular = Scene.from_dict({"observer": {"motion": "circular", "r": 6.0}})
    assert value("speed", circular) == pytest.approx(1 / math.sqrt(6.0 - 2), rel=1e-12)
    assert value("period", circular) == pytest.approx(2 * math.pi * 6.0 * math.sqrt(6.0 - 3), rel=1e-12)
    assert value("period.far", circular) == pytest.approx(2 * math.pi * 6.0 ** 1.5, rel=1e-12)


def test_numbers_are_written_the_readers_way():
    scene = static_scene(10.0)
    assert quantity("silhouette", scene) == "27.7°" and quantity("silhouette", scene, "fr") == "27,7°"
    assert quantity("r", scene) == f"10{NBSP}M"
    assert quantity("one_plus_z.away:2", scene, "fr") == "0,89"
    assert quantity("ring.2.from_edge:0″", scene) == f"{round(3600 * value('ring.2.from_edge', scene))}″"
    assert number_text(-34912.4, 0) == f"−34{NBSP}912" and number_text(-0.0001, 2) == "0.00"
    assert number_text(2.500, 3, trim=True) == "2.5"


def test_resolve_replaces_every_placeholder_and_keeps_escaped_braces():
    scene = static_scene(10.0)
    text = "Edge {silhouette}, ring {ring:2} at {r}; {{not a placeholder}}."
    assert placeholder_names(text) == ["silhouette", "ring", "r"]
    assert resolve(text, scene) == (f"Edge {quantity('silhouette', scene)}, ring {quantity('ring:2', scene)} "
                                    f"at 10{NBSP}M; {{not a placeholder}}.")


@pytest.mark.parametrize("text, named", [("{rings}", "rings"), ("{period}", "period"), ("{r:2″}", "r:2″"),
                                         ("a lone { brace", "{"), ("{image.Nobody.1}", "image.Nobody.1")])
def test_a_bad_placeholder_is_an_error_naming_it(text, named):
    with pytest.raises(PlaceholderError) as caught:
        resolve(text, static_scene(10.0))
    assert caught.value.name == named and named in str(caught.value)


def test_every_documented_placeholder_is_in_the_docs():
    from relviz.resources import resource_dir

    docs = (resource_dir("lessons").parent / "docs" / "lessons.md").read_text(encoding="utf-8")
    assert all(f"`{{{pattern}}}`" in docs for pattern in PLACEHOLDERS)


LESSON = """\
title = "Placeholders"
summary = "A static observer."
[scene]
observer = {{ motion = "static", r = {r}, longitude = 86.417, latitude = 29.008 }}
camera = {{ look = "hole", fov = 120.0 }}
[[step]]
title = "Edge"
caption = "Edge at {{silhouette}}."
text = "At r = {{r}} the edge is {{silhouette:3}} from the hole, the ring {{ring:3}}; 1 + z = {{one_plus_z.away:4}}."
teacher = "The silhouette spans {{silhouette.across:3}}."
[[step.question]]
prompt = "How far from the hole is the Einstein ring?"
answer = "{{ring:2}}"
tolerance = 0.5
unit = "°"
explain = "The ring is {{ring:2}} from the hole."
"""


def write_lesson(tmp_path, r):
    path = tmp_path / f"lesson_{r:g}.toml"
    path.write_text(LESSON.format(r=r), encoding="utf-8")
    return path


@pytest.mark.parametrize("r", [6.0, 10.0, 25.0])
def test_changing_r_changes_every_number_in_the_lesson(tmp_path, r):
    """Must show 2: the same lesson at three r; the narration, caption, teacher note, the question's
    answer, the JSON and the worksheet all carry the closed forms and the quadrature of that r."""
    lesson = Lesson.load(write_lesson(tmp_path, r))
    step = lesson.steps[0]
    edge, ring = synge(r), static_angle_of_azimuth(r, mpmath.pi)
    blue = math.sqrt(1 - 2 / r)
    text = (f"At r = {r:g}{NBSP}M the edge is {edge:.3f}° from the hole, the ring {ring:.3f}°; "
            f"1 + z = {blue:.4f}.")
    assert step.text == text
    assert step.caption == f"Edge at {edge:.1f}°."
    assert step.teacher == f"The silhouette spans {2 * edge:.3f}°."
    question = step.questions[0]
    assert question.answer == round(ring, 2) and question.explain[0] == f"The ring is {ring:.2f}° from the hole."
    assert question.judge(f"{ring:.1f}").right and not question.judge(f"{ring + 1:.1f}").right
    assert step.template.text.startswith("At r = {r} the edge is {silhouette:3}")  # the editor's copy
    record = lesson_dict(lesson)["steps"][0]
    assert record["text"] == text and record["questions"][0]["answer"] == round(ring, 2)
    page = worksheet_html(lesson, answers=True, render=lambda scenes: [np.zeros((4, 4, 3), np.uint8)] * len(scenes))
    for number in (f"{edge:.3f}°", f"{ring:.3f}°", f"{blue:.4f}", f"{2 * edge:.3f}°", f"{ring:.2f}°"):
        assert number in page.replace(NBSP, " ")


def test_a_placeholder_the_step_cannot_give_names_file_step_and_field(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(LESSON.format(r=10.0).replace("{silhouette.across:3}", "{period}"), encoding="utf-8")
    with pytest.raises(LessonError) as caught:
        Lesson.load(path)
    assert (caught.value.step, caught.value.field) == (1, "teacher") and "{period}" in str(caught.value)
    assert str(path) in str(caught.value)


def test_a_lesson_resolved_in_french_writes_a_decimal_comma(tmp_path):
    from relviz.teaching.lessons import resolved

    step = resolved(Lesson.load(write_lesson(tmp_path, 10.0)), "fr").steps[0]
    assert step.caption == f"Edge at {synge(10.0):.1f}°.".replace(".", ",", 1)
    assert step.questions[0].explain[0] == f"The ring is {round(value('ring', static_scene(10.0)), 2)}° from the hole.".replace(".", ",", 1)
