r"""Which precision the shader traces a view's directions in: float32, or double where float32 would
misplace the silhouette's edge by a visible fraction of a pixel (issue 16).

The shader's direction chain (pixel → n_obs → n_P by the observer's aberration → the look angle and
its offsets to the edges, shaders/sky.glsl) has two float32 errors:

- the aberration's coefficient c = (γ − 1)(n·v̂) − γv, a difference of terms of size γ, rounds by
  ~εγ (ε = 2⁻²⁴); the unnormalised n + c v̂ has length D = γ(1 − v·n) = ω_P/ω_obs, so n_P errs by
  εγ/D, and since the aberration stretches the observer's angles by 1/D, the error on the screen is
  ≈ εγ whatever the direction (tests/render/test_precision.py: within a factor 3 for γ = 1.5–10⁵);
- the look angle in P itself, LOOK_ANGLE_ERROR ≈ 4·10⁻⁶ rad on llvmpipe (its float32 atan, measured
  in docs/bench.md's float32 fallback table), seen on the screen times D.

In pixels of a view `fov` wide and `width` pixels across, D_max the largest D over the view:

.. math:: e_{32} ≈ (ε γ + 4·10^{-6} D_{max}) \, \mathrm{width} / \mathrm{fov}.

The sky pass switches to double (PRECISE_DIRECTIONS) where e₃₂ at REFERENCE_WIDTH exceeds
TOLERANCE_PX, and below FOV_DEG in any case (the paper's zooms on the edge). The star images, whose
float32 vertex stage is within 5·10⁻⁴ px of the float64 reference in views of 1° and more
(tests/render/test_star_images.py), come from that reference below FOV_DEG and where the aberration
term εγ alone exceeds the tolerance.
"""

from __future__ import annotations


import numpy as np

from relviz.physics.camera import pixel_to_direction
from relviz.physics.spacetime import aberrate
from relviz.view import View

FLOAT32_ROUNDOFF = 2.0**-24
LOOK_ANGLE_ERROR = 4e-6  # rad: float32 look angle and edge offsets on llvmpipe (docs/bench.md)
REFERENCE_WIDTH = 800  # px across: the window's view, where the hard views are budgeted (docs/bench.md)
TOLERANCE_PX = 0.05  # the GL–numpy position budget of the hard views (tests/render/test_hard_views.py)
FOV_DEG = 1.0  # narrower views are traced in double whatever the estimate

def float32_error_px(gamma: float, doppler_max: float, fov_deg: float, width: int = REFERENCE_WIDTH) -> float:
    """Expected float32 position error (pixels) of the shader's direction chain (see the module)."""
    return (FLOAT32_ROUNDOFF * gamma + LOOK_ANGLE_ERROR * doppler_max) * width / np.radians(fov_deg)


def view_doppler_range(view: View) -> float:
    """The largest D = ω_P/ω_obs over a 5 × 5 sample of the view's directions (1 for an observer at
    rest in P: the free-fall reference, or aberration off)."""
    camera = view.scene.camera
    if not view.scene.effects.aberration or not np.any(view.observer.velocity):
        return 1.0
    p = np.linspace(0.0, 1.0, 5)
    px, py = np.meshgrid(p, 0.75 * p)
    n_obs = pixel_to_direction(px, py, 1, 0.75, camera.fov, camera.projection) @ view.camera_basis.T
    return float(np.max(aberrate(n_obs, view.observer.velocity)[1]))


def _gamma(scene) -> float:
    """The observer's Lorentz factor relative to the free-fall frame P, from its state alone."""
    trajectory = scene.trajectory()
    if trajectory is None:
        return 1.0
    return trajectory.state(scene.observer.tau).gamma_relative_to_reference()


_last: list = []  # (scene, sky, stars) of the last scene asked about: the frame's call sites share it


def _choices(scene) -> tuple[bool, bool]:
    """(precise sky pass, precise star images) of a scene, see the module; the view's D_max is only
    evaluated where the bound D ≤ γ(1 + v) < 2γ leaves the choice open."""
    if _last and _last[0][0] is scene:
        return _last[0][1], _last[0][2]
    if scene.camera.fov < FOV_DEG:
        sky = stars = True
    else:
        gamma = _gamma(scene)
        stars = float32_error_px(gamma, 0.0, scene.camera.fov) > TOLERANCE_PX
        sky = stars or (float32_error_px(gamma, 2.0 * gamma, scene.camera.fov) > TOLERANCE_PX and
                        float32_error_px(gamma, view_doppler_range(View.from_scene(scene)), scene.camera.fov)
                        > TOLERANCE_PX)
    _last[:] = [(scene, sky, stars)]
    return sky, stars


def precise_directions(scene) -> bool:
    """Whether the sky pass traces this scene's directions in double precision (see the module)."""
    return _choices(scene)[0]


def precise_star_images(scene) -> bool:
    """Whether the star images come from the float64 reference (see the module)."""
    return _choices(scene)[1]
