"""The GL shader against the numpy reference on the hard views of issue 16
(relviz.bench.HARD_VIEWS: next to the photon sphere, inside the horizon, region III's sky,
a static observer at γ ≈ 1400 and a 1° zoom on the edge). Every pixel centre: the same origin (a sky
or none; a ray given the other sky's branch would land radians away), and the sky direction within
0.05 px on the screen (its angle to the reference over the reference's change of sky direction per
pixel, from steps of 1e-4 px)."""

import numpy as np
import pytest

from relviz.bench import HARD_VIEWS, angle_between, hard_view, sky_change_per_pixel, trace_pixels
from relviz.physics.rays import OTHER_SKY, SKY
from relviz.render.precision import choose_precision

W, H = 64, 48


def hard_view_errors(renderer, view):
    """(pixels whose origin differs, largest sky-position error in pixels, pixels from a sky)."""
    py, px = np.mgrid[0:H, 0:W] + 0.5
    reference = trace_pixels(view, px, py, W, H, view.table)
    from_sky = (reference.origin == SKY) | (reference.origin == OTHER_SKY)
    gl = renderer.sky_directions(view)
    gl_from_sky = np.linalg.norm(gl, axis=-1) > 0.5
    both = from_sky & gl_from_sky
    per_pixel = sky_change_per_pixel(view, px, py, W, H, view.table)
    error_px = angle_between(gl[both], (reference.sky_direction @ view.to_sky.T)[both]) / per_pixel[both]
    return int(np.count_nonzero(gl_from_sky != from_sky)), float(error_px.max(initial=0.0)), int(both.sum())


@pytest.mark.parametrize("name", sorted(HARD_VIEWS))
def test_gl_matches_the_numpy_reference_on_hard_views(make_renderer, name):
    differ, error_px, sky_pixels = hard_view_errors(make_renderer(W, H), hard_view(name))
    assert sky_pixels > 0
    assert differ == 0
    assert error_px < 0.05


def test_the_boosted_view_is_traced_in_double_precision():
    """At γ ≈ 1400 (static at r = 2 + 1e-6) the float32 chain errs by ~εγ ≈ 1 px at fov 1°: double."""
    assert choose_precision(hard_view("static r = 2 + 1e-6 away, fov 1°"), 800, 600).sky
    assert not choose_precision(hard_view("free fall r = 1.5 sideways"), 800, 600).sky
