"""The school track's readout (relviz.teaching.school): the ray under the cursor said without a
formula, from the rays the window traces (relviz.gui.readout.probe_pixel), in English and French."""

from __future__ import annotations

import re

import pytest

from relviz.gui.readout import probe_pixel
from relviz.teaching.lessons import load_lesson
from relviz.teaching.school import school_readout
from relviz.view import View

SIZE = (800, 600)
FORMULA = re.compile(r"[=√ψφγ]|1 \+ z|\bf\b|order")


def probe(name, step, x, y):
    return probe_pixel(View.from_scene(load_lesson(name).steps[step - 1].scene), x, y, *SIZE)


def column(name, step):
    """The rays up the view's centre column, from its middle to its top."""
    view = View.from_scene(load_lesson(name).steps[step - 1].scene)
    return [probe_pixel(view, SIZE[0] / 2, y, *SIZE) for y in range(SIZE[1] // 2, -1, -2)]


def test_the_way_round_the_hole_is_the_image_order_in_words():
    """Lesson 21 step 3 (zoomed onto the disc's top edge): up the centre column, the black disc, the
    light that went once and a half around it (order 3), once (order 2), then round its far side (order 1)."""
    rays = column("21_school_every_star_twice", 3)
    orders = [ray.image_order for ray in rays]
    assert list(dict.fromkeys(orders)) == [-1, 3, 2, 1]  # outward from the disc, each band once
    words = {ray.image_order: school_readout(ray) for ray in rays}
    assert words[-1].startswith("No light reaches you from here: this is the black disc")
    assert words[3].startswith("This light went 1.5 times around the hole")
    assert words[2].startswith("This light went once around the hole")
    assert words[1].startswith("This light went round the far side of the hole")
    # a static observer: the sky's light is blueshifted by falling in (1 + z = √(1 − 2/r) < 1)
    assert "bluer: it gained energy falling toward the hole" in words[1]
    french = school_readout(next(ray for ray in rays if ray.image_order == 2), "fr")
    assert french.startswith("Cette lumière a fait une fois le tour du trou") and "plus bleue" in french
    for ray in rays[::10]:
        for language in ("en", "fr"):
            assert not FORMULA.search(school_readout(ray, language)), school_readout(ray, language)


@pytest.mark.parametrize("step, words, french", [
    (4, "this light is bluer: you move toward it", "cette lumière est plus bleue\u00a0: vous allez vers elle"),
    (5, "this light is redder: you move away from it", "cette lumière est plus rouge\u00a0: vous vous éloignez d'elle"),
])
def test_a_moving_observer_hears_why_the_light_is_bluer_or_redder(step, words, french):
    """Lesson 24 (flat spacetime, 0.9 c): ahead bluer because you move toward it, behind redder."""
    ray = probe("24_school_speed_and_the_sky", step, SIZE[0] / 2, SIZE[1] / 2)
    assert (ray.one_plus_z < 1.0) == (step == 4)
    text = school_readout(ray)
    assert text.startswith("No black hole here: this light came straight to you") and words in text
    assert french in school_readout(ray, "fr")


def test_many_turns_and_an_unchanged_colour_are_said_too():
    from types import SimpleNamespace

    ray = SimpleNamespace(origin="sky", image_order=5, one_plus_z=1.004, one_plus_z_grav=1.0, one_plus_z_kin=1.004,
                          amplification=1.0, flat=False, from_hole_deg=3.26)
    assert school_readout(ray) == "This light went 2.5 times around the hole   ·   this light keeps its colour" \
                                  "   ·   3.3° from the hole"
    assert "2,5 fois le tour du trou" in school_readout(ray, "fr") and "à 3,3° du trou" in school_readout(ray, "fr")
