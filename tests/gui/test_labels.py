"""Labels (L) where the renderer draws what they name, and the readout's angles as the narration
quotes them (issue 17).

The star labels come from relviz.sky.labels (relviz.physics.images, the aberration and the projection);
the blobs from the GL renderer: each labelled image, ghosts included, must be the brightest spot
within 1.5 px of its label. The readout's angles from the view's centre and from the hole, read at
the silhouette's edge (where the rays' origin changes), at the Einstein ring (where φ∞ = 180°) and at
a labelled star, must give the numbers the steps' narration states, to its rounding."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from relviz.gui.readout import probe_pixel
from relviz.sky.labels import einstein_ring, view_labels
from relviz.sky.named import sky_objects
from relviz.teaching.lessons import load_lesson
from relviz.render.stars import drawn_stars, star_sprites
from relviz.view import View

SIZE = (640, 480)
PROBE_SIZE = (4096, 3072)  # a pixel is 0.02° of a 90° view: finer than the narration's rounding


def step(name: str, number: int):
    return load_lesson(name).steps[number - 1]


def brightest_near(image, x, y, reach=3.0):
    """Position (px, pixel centres) and level of the brightest pixel within `reach` of (x, y), and
    the median level of the ring 6–10 px around it (as tests/lessons/test_figures.py reads marks)."""
    level = image.astype(float).mean(axis=-1)
    gy, gx = np.mgrid[0:level.shape[0], 0:level.shape[1]] + 0.5
    distance = np.hypot(gx - x, gy - y)
    j = np.unravel_index(np.argmax(np.where(distance <= reach, level, -1.0)), level.shape)
    return (gx[j], gy[j]), level[j], float(np.median(level[(distance >= 6) & (distance <= 10)]))


@pytest.mark.parametrize("lesson, number, names", [
    ("04_amplification", 4, None),  # Sirius 2° from the line of sight: two images and a ghost
    ("05_multiple_images", 1, None),  # HIP 32548 behind the hole: three images, the southern sky
    ("09_radial_plunge", 1, None),  # falling at 0.26 c: aberration moves every image
])
def test_each_labelled_star_image_sits_on_its_rendered_blob(window, lesson, number, names):
    """Every star label is at one of the renderer's star images of that star and order (the numpy
    reference the GPU is held to, relviz.render.stars), and, where no comparable image lies within
    5 px, the GL frame's brightest pixel near it is within 1.5 px and stands out."""
    # the stars alone, on black: where they are does not depend on what lies behind them (lesson 04's
    # grey sky and its amplification map, white on the ring the images sit on, would hide them)
    scene = step(lesson, number).scene.with_changes({"render.amplification_map": False, "sky.background": "none"})
    view = View.from_scene(scene)
    image = window.viewport.render_image(*SIZE, scene)
    sprites = star_sprites(view, *SIZE)
    stars = drawn_stars(float(scene.sky.star_magnitude_limit))
    found = [label for label in view_labels(view, *SIZE, names).images if label.hip is not None]
    checked_in_frame = []
    for label in found:
        star = np.argmin(np.linalg.norm(stars.directions - sky_objects()[label.name].direction, axis=1))
        mine = np.flatnonzero((sprites.star == star) & (sprites.order == label.order))
        if not len(mine):
            continue  # too faint to draw
        position, light = sprites.position[mine[0]], sprites.flux[mine[0]].mean()
        assert np.hypot(*(position - (label.x, label.y))) < 1e-6, label.text
        distance = np.hypot(*(sprites.position - position).T)
        if np.any((distance > 0) & (distance < 5) & (sprites.flux.mean(axis=1) > light / 4)):
            continue  # blended with a neighbour in the frame
        (bx, by), peak, around = brightest_near(image, label.x, label.y)
        assert math.hypot(bx - label.x, by - label.y) <= 1.5, label.text
        assert peak > around + 20, label.text
        checked_in_frame.append(label)
    assert any(label.order > 0 for label in checked_in_frame), "no ghost image checked in the frame"


def quoted(name: str, number: int, phrase: str) -> float:
    """The number the step's text states in ``phrase`` (its {} is the number)."""
    text = " ".join(step(name, number).text.split())
    pattern = re.escape(phrase).replace(r"\{\}", r"(-?\d+(?:\.\d+)?)")
    found = re.search(pattern, text)
    assert found, f"{name} step {number}: {phrase!r} not in the text"
    return float(found.group(1))


def decimals(value: float) -> int:
    return len(repr(value).partition(".")[2].rstrip("0")) if "." in repr(value) else 0


def read(view: View, x: float, y: float):
    return probe_pixel(view, x, y, *PROBE_SIZE)


def edge_readout(view: View, toward=(1.0, 0.0)):
    """The readout of the first ray from the centre along a screen direction (x right, y down) that
    comes from the sky or the other side of the silhouette: its edge, within a probing pixel."""
    width, height = PROBE_SIZE
    first = read(view, width / 2, height / 2).origin
    for step_px in range(1, width // 2):
        readout = read(view, width / 2 + toward[0] * step_px, height / 2 + toward[1] * step_px)
        if readout.origin != first:
            return readout
    raise AssertionError("no edge along that line")


def ring_readout(view: View):
    """The readout at the top of the Einstein ring curve the labels draw."""
    ring = einstein_ring(view, *PROBE_SIZE)
    points = ring.points[np.isfinite(ring.points).all(axis=1)]
    x, y = points[np.argmin(points[:, 1])]
    return read(view, x, y)


def star_readout(view: View, name: str, order: int):
    label = next(label for label in view_labels(view, *PROBE_SIZE, (name,)).images if label.order == order)
    return read(view, label.x, label.y)


# (lesson, step, phrase with the quoted angle, the readout there, which of its angles)
CASES = [
    ("00_welcome", 1, "its edge, {}° from the centre", edge_readout, "from_centre_deg"),
    ("00_welcome", 2, "as a ring {}° from the centre", ring_readout, "from_centre_deg"),
    ("02_light_bending", 2, "(Synge), α = {}°", edge_readout, "from_hole_deg"),
    ("02_light_bending", 2, "Einstein ring, {}° from the centre", ring_readout, "from_centre_deg"),
    ("03_gravitational_blueshift", 1, "its edge is {}° from the centre", edge_readout, "from_centre_deg"),
    ("04_amplification", 4, "{}° above the centre", lambda view: star_readout(view, "Sirius", 0), "from_centre_deg"),
    ("04_amplification", 4, "and {}° below it", lambda view: star_readout(view, "Sirius", 1),
     "from_centre_deg"),
    ("05_multiple_images", 1, "Einstein ring ({}° from the centre)", ring_readout, "from_centre_deg"),
]


@pytest.mark.parametrize("lesson, number, phrase, where, angle", CASES,
                         ids=[f"{case[0]}-{case[1]}-{case[2]}" for case in CASES])
def test_the_readouts_angle_is_the_one_the_narration_quotes(lesson, number, phrase, where, angle):
    stated = quoted(lesson, number, phrase)
    view = View.from_scene(step(lesson, number).scene)
    readout = where(view)
    pixel = view.scene.camera.fov / PROBE_SIZE[0]
    assert abs(getattr(readout, angle) - stated) <= 0.5 * 10 ** -decimals(stated) + pixel, readout.text()
    if where is ring_readout:  # the ray really comes from the point behind the hole
        assert readout.phi_inf_deg == pytest.approx(180.0, abs=0.5)
