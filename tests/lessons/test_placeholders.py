"""Placeholders in lesson text: each number against an independent computation (closed forms, or
mpmath's quadrature of the photon orbit), the reader's way of writing it, and a lesson whose r
changes carrying every number with it into its narration, its question's answer and its worksheet."""

from __future__ import annotations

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

    def integrand(s):
        return 2 / mpmath.sqrt(-(2 * (u_p - s * s) ** 2 + (2 * u_p - 1) * (u_p - s * s) + 2 * u_p**2 - u_p))

    return mpmath.quad(integrand, [0, mpmath.sqrt(u_p)]) + mpmath.quad(integrand, [0, mpmath.sqrt(u_p - u_obs)])


def impact_of_azimuth(r, phi):
    """mpmath: the impact parameter b of the light a static observer at r receives from sky azimuth φ:
    swept(b, r) = φ, for light that has passed its periastron (seen less than 90° from the hole)."""
    b_most = r / mpmath.sqrt(1 - 2 / mpmath.mpf(r))  # seen at 90° from the hole
    return mpmath.findroot(lambda b: swept(b, r) - phi, (3 * mpmath.sqrt(3) * (1 + 1e-12), b_most * (1 - 1e-12)),
                           solver="illinois")


def static_angle_of_azimuth(r, phi):
    """mpmath: the angle from the hole at which the static observer at r sees the light of sky azimuth
    φ (ring k: φ = kπ): sin α = (b/r)√(1 − 2/r) with b = impact_of_azimuth(r, φ)."""
    b = impact_of_azimuth(r, phi)
    return float(mpmath.degrees(mpmath.asin(b / r * mpmath.sqrt(1 - 2 / mpmath.mpf(r)))))


def static_amplification(r, phi_sky, phi):
    """mpmath: the amplification f = dΩ_seen/dΩ_sky = sin α |dα| / (sin φ★ |dφ★|) of the image at sky
    azimuth φ of a point φ★ from e_r (|dφ★| = |dφ|): dα/dφ = (dα/db)/(dφ/db), dα/db = √(1 − 2/r)/(r cos α)."""
    r = mpmath.mpf(r)
    b = impact_of_azimuth(r, phi)
    alpha = mpmath.asin(b / r * mpmath.sqrt(1 - 2 / r))
    dalpha_db = mpmath.sqrt(1 - 2 / r) / (r * mpmath.cos(alpha))
    dphi_db = mpmath.diff(lambda b_: swept(b_, r), b)
    return float(abs(mpmath.sin(alpha) * dalpha_db / dphi_db / mpmath.sin(phi_sky)))


@pytest.mark.parametrize("r", [4.0, 10.0, 30.0])
def test_static_observer_numbers_are_the_closed_forms(r):
    scene = static_scene(r)
    assert value("r", scene) == r
    assert value("silhouette", scene) == pytest.approx(synge(r), abs=1e-9)
    assert value("silhouette.across", scene) == pytest.approx(2 * synge(r), abs=1e-9)
    assert value("edge.from_centre", scene) == pytest.approx(synge(r), abs=1e-7)  # looking at the hole
    for where in ("away", "ahead", "behind"):
        assert value(f"one_plus_z.{where}", scene) == pytest.approx(math.sqrt(1 - 2 / r), rel=1e-12)
        assert value(f"z.{where}", scene) == pytest.approx(math.sqrt(1 - 2 / r) - 1, rel=1e-11)
        assert value(f"intensity.{where}", scene) == pytest.approx((1 - 2 / r) ** -2, rel=1e-12)
    assert value("fov", scene) == 120.0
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


def test_a_star_image_is_as_bright_as_the_quadrature_says():
    """The same images' amplification f (the solid-angle ratio from mpmath's quadrature and its
    derivative in b), their distance from the edge, and their magnitude against the star seen from
    far away, −2.5 log₁₀(f (1 − 2/r)⁻²) with the static observer's blueshift (only f when the
    intensity effect is off)."""
    scene = static_scene(30.0).with_changes({"observer.longitude": -78.713, "observer.latitude": 10.716})
    local = View.from_scene(scene).to_sky.T @ sky_objects()["Sirius"].direction
    phi_star = mpmath.atan2(mpmath.hypot(*map(mpmath.mpf, local[1:])), local[0])
    for order, phi in ((0, phi_star), (1, 2 * mpmath.pi - phi_star), (2, 2 * mpmath.pi + phi_star)):
        f = static_amplification(30.0, phi_star, phi)
        assert value(f"image.Sirius.{order}.f", scene) == pytest.approx(f, rel=1e-6)
        assert value(f"image.Sirius.{order}.from_edge", scene) == pytest.approx(
            static_angle_of_azimuth(30.0, phi) - synge(30.0), abs=1e-7)
        magnitude = -2.5 * math.log10(f * (1 - 2 / 30.0) ** -2)
        assert value(f"image.Sirius.{order}.mag", scene) == pytest.approx(magnitude, abs=1e-5)
        dim = scene.with_changes({"effects.intensity": False})
        assert value(f"image.Sirius.{order}.mag", dim) == pytest.approx(-2.5 * math.log10(f), abs=1e-5)


def test_orbit_settings_are_the_scenes_and_only_where_the_orbit_has_them():
    flyby = Scene.from_dict({"observer": {"motion": "hyperbolic", "r_periastron": 3.5, "v_infinity": 0.472,
                                          "tau": -80.0}})
    assert value("periastron", flyby) == 3.5 and value("v_infinity", flyby) == 0.472
    assert quantity("periastron", flyby) == f"3.5{NBSP}M" and quantity("v_infinity", flyby) == f"0.472{NBSP}c"
    with pytest.raises(PlaceholderError, match="parabolic or hyperbolic"):
        value("periastron", static_scene(10.0))
    with pytest.raises(PlaceholderError, match="hyperbolic"):
        value("v_infinity", Scene.from_dict({"observer": {"motion": "parabolic", "r_periastron": 4.5}}))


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
teacher = "The silhouette spans {{silhouette.across:3}}; the sky {{intensity.away:2}} times brighter (z = {{z.away}})."
[[step.question]]
prompt = "How far from the hole is the Einstein ring?"
answer = "{{ring:2}}"
tolerance = 0.5
unit = "°"
explain = "The ring is {{ring:2}} from the hole."
"""


def blank_pictures(scenes):
    return [np.zeros((4, 4, 3), np.uint8)] * len(scenes)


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
    brighter, z = f"{(1 - 2 / r) ** -2:.2f}", f"{blue - 1:.3f}".replace("-", "\u2212")
    assert step.teacher == f"The silhouette spans {2 * edge:.3f}°; the sky {brighter} times brighter (z = {z})."
    question = step.questions[0]
    assert question.answer == round(ring, 2) and question.explain[0] == f"The ring is {ring:.2f}° from the hole."
    assert question.judge(f"{ring:.1f}").right and not question.judge(f"{ring + 1:.1f}").right
    assert step.template.text.startswith("At r = {r} the edge is {silhouette:3}")  # the editor's copy
    record = lesson_dict(lesson)["steps"][0]
    assert record["text"] == text and record["questions"][0]["answer"] == round(ring, 2)
    page = worksheet_html(lesson, answers=True, render=blank_pictures)
    numbers = (f"{edge:.3f}°", f"{ring:.3f}°", f"{blue:.4f}", f"{2 * edge:.3f}°", f"{ring:.2f}°", brighter, z)
    for number in numbers:
        assert number in page.replace(NBSP, " ")
    # and none of them is what the same lesson says at another r: every number moved with r
    other = Lesson.load(write_lesson(tmp_path, 2 * r))
    other_page = worksheet_html(other, answers=True, render=blank_pictures)
    assert not [number for number in numbers if number in other_page.replace(NBSP, " ")]
    assert other.steps[0].questions[0].answer != question.answer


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
    ring = round(value("ring", static_scene(10.0)), 2)
    assert step.questions[0].explain[0] == f"The ring is {ring}° from the hole.".replace(".", ",", 1)
