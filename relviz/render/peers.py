"""The two real-time peers of relviz's sky, re-implemented from their published descriptions as GL
programs beside relviz's own (issue 23; no code of theirs is used):

- the per-pixel integrator (oseiskar/black-hole, its physics notes): the photon orbit equation
  u'' + u = 3u² integrated in every pixel with a fixed number of steps over two turns
  (shaders/peer_integrator.glsl, leapfrog steps in φ), measured at 40, 100 and 200 steps (its shader's
  MAX_REVOLUTIONS is 2; its README notes that its low step counts bend the rays a little too much);
- the precomputed deflection texture (Bruneton, arXiv:2010.08735, "Real-time high-quality rendering of
  non-rotating black holes"): the deflection Δ(e, u) of rays from infinity in a 512 × 512 float
  texture at the paper's non-linear coordinates, read with bilinear filtering
  (shaders/peer_textures.glsl; the texture from ``deflection_texture``). The paper's second texture,
  the inverse radius U(e, φ), finds where a ray meets the accretion disc; relviz's scenes have no
  disc, so only the deflection is read here.

Both start, as their authors' renderers do, from the static observer's frame (the camera's Lorentz
transformation to it, ``to_static``, one float32 matrix product per pixel; relviz's projections are
given them), so they cannot express an observer inside the horizon
(no static frame, and their ray starts at u < 1/2), the maximal extension (no white hole, no region
III), nor flat spacetime, lensing or aberration switched off: ``cannot_express`` says which.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import moderngl
import numpy as np

from relviz.physics.camera import _plane_scale
from relviz.physics.spacetime import lorentz_factor
from relviz.physics.table import EDGE_DISTANCE, LINEAR_SCALE
from relviz.view import View

MU = 4.0 / 27.0
"""Bruneton's critical e² (units r_s = 1): the maximum of u²(1 − u), at the photon sphere u = 2/3."""
DEFLECTION_TEXTURE_SIZE = 512  # the paper's 512 × 512 RG32F (its second channel, the time, is not used here)
SUBSTEPS = 32  # Gauss–Legendre panels per texel in deflection_texture (its error ≪ the bilinear reading's)
INTEGRATOR_TURNS = 2.0  # oseiskar's MAX_REVOLUTIONS


@dataclass(frozen=True)
class Peer:
    """One peer method at one setting: its shader and #defines."""

    name: str
    setting: str
    shader: str
    defines: tuple[tuple[str, object], ...] = ()


def integrator(steps: int) -> Peer:
    return Peer("per-pixel integrator (oseiskar)", f"{steps} steps", "peer_integrator.glsl",
                (("STEPS", int(steps)), ("MAX_TURNS", INTEGRATOR_TURNS)))


TEXTURES = Peer("deflection texture (Bruneton)", f"{DEFLECTION_TEXTURE_SIZE}² texture", "peer_textures.glsl")
INTEGRATOR_STEPS = (40, 100, 200)  # fixed step counts of the order a real-time integrator affords
PEERS = tuple(integrator(steps) for steps in INTEGRATOR_STEPS) + (TEXTURES,)


def cannot_express(view: View) -> str | None:
    """Why the peers cannot draw this view (None: they can)."""
    scene = view.scene
    if view.observer.flat or not scene.effects.lensing:
        return "flat or lensing off: no black hole to draw"
    if view.observer.r <= 2.0:
        return "inside the horizon: no static frame to start the ray from"
    if scene.spacetime.extension == "maximal":
        return "maximal extension: no white hole, no region III"
    if not scene.effects.aberration:
        return "aberration off: their camera is always Lorentz-transformed"
    return None


def apsis(e2):
    """Bruneton's u_a, the apsis of a ray from infinity with e² < μ: 1/3 + 2/3 sin(asin(2e²/μ − 1)/3)."""
    return 1.0 / 3.0 + 2.0 / 3.0 * np.sin(np.arcsin(np.clip(2.0 * e2 / MU - 1.0, -1.0, 1.0)) / 3.0)


def texel_e2(x):
    """e² at unit-range texture coordinate x (the inverse of the paper's appendix A mapping)."""
    x = np.asarray(x, dtype=float)
    g = -np.expm1(-50.0 * (x - 0.5) ** 2)  # 1 − e^(−50 (x − ½)²)
    with np.errstate(divide="ignore"):
        return np.where(x < 0.5, MU * g, MU / g)


@lru_cache(maxsize=1)
def deflection_texture(size: int = DEFLECTION_TEXTURE_SIZE, substeps: int = SUBSTEPS) -> np.ndarray:
    """Δ(e, u) = φ(u) − atan2(u, u̇) of a ray from infinity (φ = 0, u = 0) on its way in, (size, size)
    float32 rows y (u), columns x (e) at the unit-range coordinates i/(size − 1) of the paper's mapping:
    y = 1 − √(1 − u/u_a) for e² < μ (y = 1: the apsis), y = (√(2/3) ± √|u − 2/3|)/(√(2/3) + √(1/3))
    otherwise. φ(u) = ∫₀ᵘ du/√(e² − u²(1 − u)) by 3-point Gauss–Legendre on `substeps` panels per
    texel in y, written so that its integrand has no singularity: with a = u_a, u = a(1 − s²),
    dφ/dy = 2√a/√(a + u − a² − au − u²); above μ, e² − u²(1 − u) = (e² − μ) + (u − 2/3)²(u + 1/3).
    (The paper integrates the orbit equation by Euler steps of 10⁻⁵; this quadrature is closer to
    exact, so that the texture's error is its reading's.)"""
    e2 = texel_e2(np.arange(size) / (size - 1.0))
    columns = [_deflection_columns(block[:, None], size, substeps) for block in np.array_split(e2, size // 16)]
    return np.concatenate(columns).T.astype("f4")  # rows y, columns x


def _deflection_columns(e2, size: int, substeps: int) -> np.ndarray:
    """deflection_texture's columns of these e² (shape (n, 1)): (n, size)."""
    nodes, weights = np.polynomial.legendre.leggauss(3)
    panels = (size - 1) * substeps
    y = ((np.arange(panels)[:, None] + 0.5 * (nodes + 1.0)[None, :]) / panels).ravel()[None, :]
    bound = e2 < MU
    a = np.where(bound, apsis(np.minimum(e2, MU)), 1.0)
    c = np.sqrt(2.0 / 3.0) + np.sqrt(1.0 / 3.0)

    def radius(y):
        """u(y), u̇ = √(e² − u²(1 − u)) and dφ/dy for every column."""
        s = 1.0 - y
        u_bound = a * (1.0 - s * s)
        k = np.maximum(a + u_bound - a * a - a * u_bound - u_bound * u_bound, 1e-300)
        w = y * c - np.sqrt(2.0 / 3.0)
        u_free = 2.0 / 3.0 + np.sign(w) * w * w
        gap = np.where(bound, 1.0, e2 - MU) + w**4 * (u_free + 1.0 / 3.0)
        return (np.where(bound, u_bound, u_free), np.where(bound, np.sqrt(a * k) * s, np.sqrt(gap)),
                np.where(bound, 2.0 * np.sqrt(a / k), 2.0 * np.abs(w) * c / np.sqrt(gap)))

    panel_integrals = (radius(y)[2].reshape(len(e2), panels, 3) @ weights) * (0.5 / panels)
    phi = np.concatenate([np.zeros((len(e2), 1)), np.cumsum(panel_integrals, axis=1)], axis=1)[:, ::substeps]
    u, u_dot, _ = radius(np.arange(size)[None, :] / (size - 1.0))
    return phi - np.arctan2(u, u_dot)


def boost(v) -> np.ndarray:
    """The 4 × 4 Lorentz transformation of (t, x, y, z) from a frame moving at velocity v (|v| < 1) to
    the frame it moves in: t = γ(t' + v·x'), x = x' + (γ − 1)(v̂·x')v̂ + γ v t'. γ − 1 is taken as
    γ²v²/(γ + 1), without cancellation for small v."""
    v = np.asarray(v, dtype=float)
    v2 = float(v @ v)
    gamma = float(lorentz_factor(v))
    out = np.eye(4)
    out[0, 0] = gamma
    out[0, 1:] = out[1:, 0] = gamma * v
    out[1:, 1:] += (gamma * gamma / (gamma + 1.0)) * np.outer(v, v) if v2 > 0 else 0.0
    return out


def to_static(view: View) -> np.ndarray:
    """The observer's frame → the static frame E, in float64: B(−u_E) B(v) (the observer moves at v in
    the free-fall frame P, P at −u_E in E); the identity for a static observer, to rounding."""
    observer = view.observer
    return boost(-observer.effects_frame_velocity) @ boost(observer.velocity)


class PeerRenderer:
    """The peers' programs in a relviz Renderer's context, drawing into its float target."""

    def __init__(self, renderer):
        self.renderer = renderer
        self._texture = None

    def sky_directions(self, view: View, peer: Peer) -> np.ndarray:
        """(H, W, 4): each pixel centre's sky direction (sky axes) and 1 + z, 0 where the peer sees the
        horizon; as relviz.render.gl.Renderer.sky_directions, top row first."""
        renderer = self.renderer
        width, height = renderer.width, renderer.height
        with renderer.ctx:
            sr = renderer.scene_renderer
            program = sr.program(peer.shader, {"LINEAR_SCALE": float(LINEAR_SCALE),
                                               "EDGE_DISTANCE": float(EDGE_DISTANCE), **dict(peer.defines),
                                               **({"STEREOGRAPHIC": True} if view.scene.camera.projection
                                                  == "stereographic" else {})})
            target, framebuffer = sr.linear_target(width, height)
            framebuffer.use()
            sr.ctx.disable(moderngl.BLEND)
            self._set_uniforms(program, view, width, height)
            if peer.shader == TEXTURES.shader:
                self._deflection().use(4)
                program["u_deflection"] = 4
            sr.draw_fullscreen(program)
            data = np.frombuffer(target.read(), dtype="f4").reshape(height, width, 4)
        return data[::-1].astype(float)

    def _deflection(self):
        if self._texture is None:
            table = deflection_texture()
            self._texture = self.renderer.ctx.texture(table.shape[::-1], 1, table.tobytes(), dtype="f4")
            self._texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
            self._texture.repeat_x = self._texture.repeat_y = False
        return self._texture

    @staticmethod
    def _set_uniforms(program, view: View, width: int, height: int) -> None:
        observer = view.observer
        camera = view.scene.camera
        values = {"u_camera": tuple(view.camera_basis.T.ravel()), "u_to_sky": tuple(view.to_sky.T.ravel()),
                  "u_size": (float(width), float(height)), "u_r": float(observer.r),
                  "u_plane_scale": _plane_scale(camera.fov, camera.projection) / (width / 2.0),
                  "u_to_static": tuple(to_static(view).T.ravel()),
                  "u_lapse": float(np.sqrt((observer.r - 2.0) / observer.r))}  # r − 2: exact
        for name, value in values.items():
            if name in program:
                program[name] = value
