r"""Which precision the shader traces a view's directions in: float32, or double where float32 would
misplace the silhouette's edge by a visible fraction of a pixel (issue 16).

The shader's direction chain (pixel → n_obs → n_P by the observer's aberration → the look angle and
its offsets to the edges, shaders/sky.glsl) has two float32 errors:

- the aberration (physics.glsl aberrate): its old coefficient c = (γ − 1)(n·v̂) − γv of n + c v̂
  rounded by ~εγ (ε = 2⁻²⁴), and as n + c v̂ has length D = γ(1 − v·n) = ω_P/ω_obs and the
  aberration stretches the observer's angles by 1/D, that was ≈ εγ on the screen whatever the
  direction (0.5–2 εγ; 1.3 εγ on llvmpipe at γ = 125). It now takes n_P's parts n_⊥ and
  γ(n·v̂ − v) from n ∓ v̂ (as relviz.physics.spacetime.aberrate), which carry only the rounding of
  its float32 inputs: ≤ 2.5 ε on the screen for γ = 1.5–10⁵ (tests/render/test_precision.py),
  0.00019 px where the old one erred by 0.035 (tests/render/test_every_pixel.py, γ = 125, 1°,
  64 px). The rule still budgets ABERRATION_ERROR γ = 2εγ for it, a bound that holds with room
  (views with large γ keep the double path); lowering it to the new constant is a change of the
  rule to be measured on the bench's hard views;
- the look angle in P itself, LOOK_ANGLE_ERROR ≈ 4·10⁻⁶ rad on llvmpipe (its float32 atan, measured
  in docs/bench.md's float32 fallback table), seen on the screen times D.

In pixels of a view `fov` wide and `width` pixels across (the width actually rendered: a 3840-px
figure has 4.8 times the error of an 800-px window), D_max the largest D over the view:

.. math:: e_{32} = (2 ε γ + 4·10^{-6} D_{max}) \, \mathrm{width} / \mathrm{fov}.

The rest of the float32 chain — φ∞ from the table, the sky direction cos φ∞ e_r + sin φ∞ t̂ — errs
by a few ε on the sky, which the sky's stretch dφ∞/dψ ≥ 1 does not enlarge on the screen, so the
look angle's term bounds it (tests/render/test_every_pixel.py holds the measured float32 error of
every pixel under e₃₂).

The sky pass switches to double (PRECISE_DIRECTIONS) where e₃₂ exceeds TOLERANCE_PX, and below
FOV_DEG in any case (the paper's zooms on the edge); the double chain is double from the pixel to
the sky direction (shaders/sky.glsl). The star images, whose float32 vertex stage is within 5·10⁻⁴ px
of the float64 reference in views of 1° and more (tests/render/test_star_images.py), come from that
reference below FOV_DEG and where the aberration term εγ alone exceeds the tolerance.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from relviz.physics.camera import pixel_to_direction
from relviz.physics.spacetime import aberrate
from relviz.view import View

FLOAT32_ROUNDOFF = 2.0**-24
ABERRATION_ERROR = 2.0 * FLOAT32_ROUNDOFF  # rad per unit γ: the float32 aberration's largest error (see the module)
LOOK_ANGLE_ERROR = 4e-6  # rad: float32 look angle and edge offsets on llvmpipe (docs/bench.md)
TOLERANCE_PX = 0.05  # the GL–numpy position budget (tests/render/test_every_pixel.py)
FOV_DEG = 1.0  # narrower views are traced in double whatever the estimate


def float32_error_px(gamma: float, doppler_max: float, fov_deg: float, width: int) -> float:
    """Bound on the float32 position error (pixels) of the shader's direction chain (see the module)."""
    return (ABERRATION_ERROR * gamma + LOOK_ANGLE_ERROR * doppler_max) * width / np.radians(fov_deg)


def view_doppler_range(view: View, width: int, height: int) -> float:
    """The largest D = ω_P/ω_obs over a 5 × 5 sample of the view's directions, corners included (1
    for an observer at rest in P: the free-fall reference, or aberration off)."""
    camera = view.scene.camera
    if not view.scene.effects.aberration or not np.any(view.observer.velocity):
        return 1.0
    px, py = np.meshgrid(np.linspace(0.0, width, 5), np.linspace(0.0, height, 5))
    n_obs = pixel_to_direction(px, py, width, height, camera.fov, camera.projection) @ view.camera_basis.T
    return float(np.max(aberrate(n_obs, view.observer.velocity)[1]))


@dataclass(frozen=True)
class Precision:
    """How one frame of a view is traced: the sky pass in double (``sky``), the star images from the
    float64 reference (``stars``)."""

    sky: bool
    stars: bool


def choose_precision(view: View, width: int, height: int) -> Precision:
    """The precision of a view rendered width × height (see the module); the view's D_max is only
    evaluated where the bound D ≤ γ(1 + v) < 2γ leaves the choice open."""
    fov = view.scene.camera.fov
    if fov < FOV_DEG:
        return Precision(sky=True, stars=True)
    gamma = 1.0 if view.state is None else view.state.gamma_relative_to_reference()
    stars = float32_error_px(gamma, 0.0, fov, width) > TOLERANCE_PX
    sky = stars or (float32_error_px(gamma, 2.0 * gamma, fov, width) > TOLERANCE_PX and
                    float32_error_px(gamma, view_doppler_range(view, width, height), fov, width) > TOLERANCE_PX)
    return Precision(sky=sky, stars=stars)
