"""The shader's precision choice (relviz.render.precision): the aberration's part of its float32
error estimate, εγ, against the float32 aberration evaluated in numpy (the shader's formula,
shaders/physics.glsl aberrate, rounded to float32 at each step) over directions from 1e-3/γ to π off
the motion; the estimate in pixels; the choice for a few views."""

import numpy as np
import pytest

from relviz.physics.spacetime import aberrate
from relviz.render.precision import ABERRATION_ERROR, FLOAT32_ROUNDOFF, choose_precision, float32_error_px
from relviz.scene import Scene
from relviz.view import View

F32 = np.float32


def aberrate_float32(n, speed, gamma):
    """physics.glsl's aberrate along v̂ = e_r, every operation in float32 (1 − |v| passed exactly)."""
    n = n.astype(F32)
    v_hat = np.array([1.0, 0.0, 0.0], dtype=F32)
    along = n @ v_hat
    ahead = along >= 0
    d = np.where(ahead[:, None], n - v_hat, n + v_hat)
    half_dd = F32(0.5) * np.sum(d * d, axis=-1, dtype=F32)
    across = d + np.where(ahead, half_dd, -half_dd)[:, None] * v_hat
    one_minus_speed = F32(1.0 / (gamma * gamma * (1.0 + speed)))
    parallel = F32(gamma) * np.where(ahead, one_minus_speed - half_dd, along - F32(speed))
    m = (across + parallel[:, None] * v_hat).astype(F32)
    return m / np.linalg.norm(m, axis=-1, keepdims=True)


@pytest.mark.parametrize("gamma", [1.5, 10.0, 100.0, 1414.0, 1e4, 1e5])
def test_float32_error_estimate_against_the_float32_chain(gamma):
    """The largest error, as an angle in the observer's frame (the P-frame error times D, since
    the aberration stretches the observer's angles by 1/D), is under 4ε whatever γ: n_⊥ and
    γ(n·v̂ − v) from n ∓ v̂ carry only the inputs' rounding (measured 2.1–2.5 ε; the old coefficient
    (γ − 1)(n·v̂) − γv rounded by 0.5–2 εγ), well under the rule's bound ABERRATION_ERROR γ."""
    rng = np.random.default_rng(7)
    speed = np.sqrt((1.0 - 1.0 / gamma) * (1.0 + 1.0 / gamma))
    theta = np.geomspace(1e-3 / gamma, np.pi, 4000)
    around = rng.uniform(0.0, 2.0 * np.pi, theta.size)
    n = np.stack([np.cos(theta), np.sin(theta) * np.cos(around), np.sin(theta) * np.sin(around)], axis=-1)
    n = n.astype(F32).astype(float)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)  # the same input for both
    exact, doppler = aberrate(n, np.array([speed, 0.0, 0.0]))
    rounded = aberrate_float32(n, speed, gamma).astype(float)
    error = np.arctan2(np.linalg.norm(np.cross(rounded, exact), axis=-1), np.sum(rounded * exact, axis=-1))
    assert np.max(error * doppler) < min(4 * FLOAT32_ROUNDOFF, ABERRATION_ERROR * gamma)


def test_float32_error_in_pixels_scales_with_the_field():
    """e₃₂ = (2ε γ + 4e-6 D_max) width/fov: γ ≈ 1414 looking ahead at fov 1° and 800 px ≈ 8 px; an
    unboosted 90° view ≈ 2e-3 px; and the docs' float32 fallback table: 0.11 px at 0.9° on 400 px."""
    expected = 2 * FLOAT32_ROUNDOFF * 1414.2 * 800 / np.radians(1.0)
    assert float32_error_px(1414.2, 0.0, 1.0, 800) == pytest.approx(expected)
    assert float32_error_px(1.0, 1.0, 90.0, 800) < 3e-3
    assert float32_error_px(1.0, 1.0, 0.9, width=400) == pytest.approx(0.11, rel=0.1)


@pytest.mark.parametrize("observer, camera, sky, stars", [
    ({"motion": "static", "r": 2.0 + 1e-6}, {"look": "away", "fov": 1.0}, True, True),  # γ ≈ 1414: the view
    ({"motion": "static", "r": 2.0 + 1e-6}, {"look": "away", "fov": 90.0}, True, True),  # D ≈ 600; 2εγ alone 0.086 px
    ({"motion": "static", "r": 2.0001}, {"look": "away", "fov": 20.0}, True, False),  # γ ≈ 141: 2εγ 0.039 px + D
    ({"motion": "static", "r": 2.001}, {"look": "away", "fov": 20.0}, False, False),  # γ ≈ 45, D ≤ 1.3
    ({"motion": "free-fall", "r": 20.0}, {"look": "hole", "fov": 90.0}, False, False),  # the bench's view
    ({"motion": "free-fall", "r": 20.0}, {"look": "hole", "fov": 2.0}, True, False),  # 0.09 px at 800 px
    ({"motion": "free-fall", "r": 20.0}, {"look": "hole", "fov": 0.5}, True, True),  # a zoom
])
def test_precision_of_views(observer, camera, sky, stars):
    precision = choose_precision(View.from_scene(Scene.from_dict({"observer": observer, "camera": camera})), 800, 600)
    assert (precision.sky, precision.stars) == (sky, stars)


def test_the_rule_budgets_for_the_width_rendered():
    """e₃₂ grows with the width: a free-fall view at 5° is float32 in an 800-px window (0.037 px) and
    double in a 3840-px figure (0.18 px), and its aspect sets where D_max is sampled."""
    view = View.from_scene(Scene.from_dict({"observer": {"motion": "free-fall", "r": 20.0}, "camera": {"fov": 5.0}}))
    assert not choose_precision(view, 800, 600).sky
    assert choose_precision(view, 3840, 2160).sky
    assert float32_error_px(1.0, 1.0, 5.0, 3840) == pytest.approx(4.8 * float32_error_px(1.0, 1.0, 5.0, 800))


def test_a_forced_precision_overrides_the_estimate_in_the_sky_program():
    """The bench's GL rows trace a view in each precision, whatever the estimate would choose."""
    from relviz.render.passes import sky_defines

    deep = Scene.from_dict({"observer": {"motion": "static", "r": 2.0 + 1e-6}, "camera": {"look": "away", "fov": 1.0}})
    wide = Scene.from_dict({"observer": {"motion": "static", "r": 10.0}, "camera": {"fov": 90.0}})
    assert choose_precision(View.from_scene(deep), 800, 600).sky
    assert not choose_precision(View.from_scene(wide), 800, 600).sky
    for scene in (deep, wide):
        assert "PRECISE_DIRECTIONS" not in sky_defines(scene, precise=False)
        assert "PRECISE_DIRECTIONS" in sky_defines(scene, precise=True)
        assert "PRECISE_DIRECTIONS" not in sky_defines(scene, fp64=False, precise=True)  # no doubles to use
