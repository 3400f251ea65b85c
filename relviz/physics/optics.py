"""What the observer sees along each viewing direction, with every effect switchable (SPEC §4).

Three frames meet at the observer's event (docs/physics.md, "Effects"):
  - the observer's own frame (its axes are the reference axes boosted by its velocity v);
  - the *effects frame* E the switches are defined against: the static observer for r > 2,
    the free-fall reference inside the horizon (and in flat space);
  - the free-fall reference P, where the deflection table lives. E moves at u_E = (s, 0, 0) in P
    outside the horizon, u_E = 0 inside.
A ray seen from n_obs is followed n_obs → n_E (aberration) → n_P → ψ → φ∞ (lensing) → sky.
The frequency shift splits exactly as 1 + z = (1 + z_grav)(1 + z_kin), with
1 + z_grav = ω_∞/ω_E (= √A outside) and 1 + z_kin = ω_E/ω_obs.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from relviz.physics.rays import (
    HORIZON,
    OTHER_SKY,
    SKY,
    WHITE_HOLE,
    critical_look_angles,
    five_point_slope,
    one_sided_slope,
    lens_factor,
    ray_constants,
    ray_origin,
    sky_azimuth,
)
from relviz.physics.spacetime import aberrate, compose_velocities, infall_speed, lorentz_factor
from relviz.physics.table import DeflectionTable

EFFECTS = ("aberration", "doppler", "intensity", "lensing", "gravitational_shift", "amplification")
AMPLIFICATION_CAP = 1e4
"""The one cap on a ray's amplification dΩ_obs/dΩ_sky (kinematic × lens factor): the lens factor is
infinite on Einstein rings, and a point source there is drawn bright, never infinite. 1e4 is well above
the lens factor of regular rays — its on-axis value, largest for the observer deepest in, is 2.1e3 at
orbits.R_MIN — so the cap cuts the rings' divergence (within ~1e-4 of a ring's relative width) and
kinematic gains above 1e4 (γ ≳ 50 looking ahead); the shader applies the same constant."""


def effect_switches(effects=None) -> dict[str, bool]:
    """The six switches of SPEC §4 from any object with those boolean attributes (None: all on)."""
    return {name: True if effects is None else bool(getattr(effects, name)) for name in EFFECTS}


@dataclass(frozen=True)
class LocalObserver:
    """An observer at radius r moving with velocity v relative to the local free-fall reference.

    Axes are the local (e_r, e_t, e_n); mass 0 is flat spacetime (then r only sets nothing).
    """

    r: float
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    mass: float = 1.0
    gamma: float | None = None  # v's Lorentz factor where known better than from v (orbits.ObserverState)

    def __post_init__(self):
        if not (np.isfinite(self.r) and self.r > 0):
            raise ValueError(f"r: must be > 0 (got {self.r})")
        v = np.asarray(self.velocity, dtype=float)
        if v.shape != (3,) or not np.all(np.isfinite(v)) or np.dot(v, v) >= 1.0:
            raise ValueError(f"velocity: must be a finite 3-vector of speed < 1 (got {self.velocity})")
        object.__setattr__(self, "velocity", v)
        from_v = float(lorentz_factor(v))
        if self.gamma is None:
            object.__setattr__(self, "gamma", from_v)
        elif not (np.isfinite(self.gamma) and abs(from_v / self.gamma - 1.0) <= 1e-12 * (1.0 + from_v**2)):
            # 1 − |v| from v's rounded components errs by ~εγ² relative, γ with it
            raise ValueError(f"gamma: must be the Lorentz factor of velocity, {from_v} (got {self.gamma})")

    @property
    def flat(self) -> bool:
        return self.mass == 0.0

    @property
    def effects_frame_velocity(self) -> np.ndarray:
        """u_E: the static observer's velocity in the reference frame (s outward) for r > 2, else 0."""
        if self.flat or self.r <= 2.0:
            return np.zeros(3)
        return np.array([float(infall_speed(self.r)), 0.0, 0.0])

    @property
    def velocity_in_effects_frame(self) -> np.ndarray:
        """The observer's velocity measured in the effects frame: w = (−u_E) ⊕ v."""
        return compose_velocities(-self.effects_frame_velocity, self.velocity)

    @property
    def gamma_in_effects_frame(self) -> float:
        return float(lorentz_factor(self.velocity_in_effects_frame))

    @property
    def direction_of_motion(self) -> np.ndarray | None:
        """Unit direction, in the observer's own axes, of its motion relative to the effects frame.

        The observer's axes are the reference axes boosted by v (paper §II), which differ from the
        effects frame's boosted by w by a Wigner rotation; so this is minus the direction in which the
        observer sees the effects frame move, (−v) ⊕ u_E. None when at rest in the effects frame.
        """
        seen = compose_velocities(-self.velocity, self.effects_frame_velocity)
        speed = np.linalg.norm(seen)
        return None if speed < 1e-12 else -seen / speed


@dataclass(frozen=True)
class Rays:
    """Per-direction results of :func:`trace`; arrays share the directions' leading shape."""

    origin: np.ndarray  # SKY, OTHER_SKY, WHITE_HOLE or HORIZON
    psi: np.ndarray  # look angle in the reference frame (rad)
    phi_inf: np.ndarray  # sky azimuth (rad); nan unless from a sky
    sky_direction: np.ndarray  # (…, 3) local unit vector on that sky's sphere (n_P off the skies)
    one_plus_z_grav: np.ndarray
    one_plus_z_kin: np.ndarray
    one_plus_z: np.ndarray  # the product of the parts that are switched on
    amplification: np.ndarray  # f = dΩ_obs/dΩ_sky (1 when switched off), capped
    impact_parameter: np.ndarray  # |L/E| (M)

    @property
    def image_order(self) -> np.ndarray:
        """0 for the direct image, k for the k-th ghost: k π < φ∞ ≤ (k + 1) π; −1 off the skies."""
        return image_order(self.phi_inf)


def image_order(phi_inf):
    """Image order of rays of sky azimuth φ∞: k where kπ < φ∞ ≤ (k + 1)π (0 for φ∞ = 0); −1 for nan."""
    phi = np.asarray(phi_inf, dtype=float)
    order = np.maximum(np.ceil(np.nan_to_num(phi) / np.pi) - 1, 0)
    return np.where(np.isfinite(phi), order, -1).astype(int)


E_R = np.array([1.0, 0.0, 0.0])


def tangential_unit(n):
    """Unit vector of n's component orthogonal to e_r (e_t where n is radial)."""
    t = np.array(n, dtype=float, copy=True)
    t[..., 0] = 0.0
    norm = np.linalg.norm(t, axis=-1, keepdims=True)
    radial = norm[..., 0] < 1e-300
    t = np.where(radial[..., None], np.array([0.0, 1.0, 0.0]), t / np.where(norm > 0, norm, 1.0))
    return t


def _look_angle(n):
    """Angle between n and e_r, precise near 0 and π (atan2 of the tangential and radial parts)."""
    return np.arctan2(np.linalg.norm(n[..., 1:], axis=-1), n[..., 0])


def trace(observer: LocalObserver, directions, effects=None, extension: str = "collapse",
          table: DeflectionTable | None = None) -> Rays:
    """Follow the rays seen from unit `directions` (observer's local axes) back to where they come from.

    ``effects`` has the six boolean switches (e.g. a scene's Effects; None: all on). ``table``,
    built for observer.r, makes the lensing fast; without it φ∞ and f are evaluated exactly.
    """
    on = effect_switches(effects)
    n_obs = np.asarray(directions, dtype=float)
    u_e = observer.effects_frame_velocity
    if on["aberration"]:
        n_p, omega_p_over_obs = aberrate(n_obs, observer.velocity, observer.gamma)
        n_e, omega_e_over_p = aberrate(n_p, -u_e)  # E moves at u_E in P, so P at −u_E in E
        kin = omega_e_over_p * omega_p_over_obs
        solid_angle_kin = kin * kin  # dΩ_obs/dΩ_E = (ω_E/ω_obs)²
    else:
        n_e = n_obs  # the observer's directions are taken as the effects frame's
        n_p, omega_p_over_e = aberrate(n_e, u_e)
        omega_e_over_p = 1.0 / omega_p_over_e
        w = observer.velocity_in_effects_frame
        kin = 1.0 / (lorentz_factor(w) * (1.0 + n_e @ w))  # ω_E/ω_obs for light from n_E in E
        solid_angle_kin = np.ones_like(kin)
    psi = _look_angle(n_p)
    shape = psi.shape
    if observer.flat:
        energy, ang = np.ones(shape), observer.r * np.sin(psi)
    else:
        energy, ang, _ = ray_constants(observer.r, psi, direction=n_p)

    if observer.flat or not on["lensing"]:
        origin = np.full(shape, SKY, dtype=np.int8)
        phi_inf = _look_angle(n_e)
        sky_direction = n_e
        solid_angle_lens = np.ones(shape)
    else:
        origin = ray_origin(observer.r, psi, extension)
        if table is None:
            phi_inf = np.where((origin == SKY) | (origin == OTHER_SKY), sky_azimuth(observer.r, psi), np.nan)
            # the five-point f costs four more φ∞ per ray: only where it is shown
            f_lens = _exact_lensing_amplification(observer.r, psi, phi_inf) if on["amplification"] else np.ones(shape)
        else:
            phi_inf, f_lens = table.lookup(psi, origin)  # region III rays are HORIZON in a collapse
        bent = np.cos(phi_inf)[..., None] * E_R + np.sin(phi_inf)[..., None] * tangential_unit(n_p)
        sky_direction = np.where(np.isfinite(phi_inf)[..., None], bent, n_p)
        solid_angle_lens = f_lens / (omega_e_over_p * omega_e_over_p)  # dΩ_E/dΩ_P · dΩ_P/dΩ_sky

    # 1 + z_grav = ω_∞/ω_E = |E| ω_P/ω_E: √A outside for sky rays. White-hole light is a black body
    # of fixed temperature in the reference frame (docs/physics.md), so it has no gravitational part.
    grav = np.abs(energy) / omega_e_over_p
    grav = np.where(origin == WHITE_HOLE, 1.0 / omega_e_over_p, grav)
    grav = np.where(origin == HORIZON, np.inf, grav)
    one_plus_z = (grav if on["gravitational_shift"] else 1.0) * (kin if on["doppler"] else 1.0)
    amplification = np.minimum(solid_angle_kin * solid_angle_lens, AMPLIFICATION_CAP) if on["amplification"] else 1.0
    with np.errstate(divide="ignore"):
        impact = np.abs(ang / energy)
    return Rays(
        origin=origin,
        psi=psi,
        phi_inf=phi_inf,
        sky_direction=np.broadcast_to(sky_direction, shape + (3,)),
        one_plus_z_grav=grav,
        one_plus_z_kin=np.broadcast_to(kin, shape),
        one_plus_z=np.broadcast_to(one_plus_z, shape),
        amplification=np.broadcast_to(amplification, shape),
        impact_parameter=impact,
    )


def _exact_lensing_amplification(r, psi, phi_inf):
    """rays.lens_factor from five-point differences of the exact φ∞ (no table).

    The step h shrinks near the silhouette edges (h ≤ ε/250, truncation ~ 4 (h/ε)⁴), a whole number
    of float spacings of ψ so that the stencil's points are exact (a narrow branch's steps are a few
    hundred spacings: rounded, they erred by spacing/h). Near our sky's axis the central stencil
    samples φ∞'s odd extension φ∞(−ψ) = −φ∞(ψ) and keeps its O(h⁴) error across ψ = 0; region III's
    axis ψ = π is not a float (fl(π) = π − 1.2e-16, a large part of a step in the branch just inside
    the horizon), so within 2h of it the stencil is one-sided, away from the axis. The ratio
    sin ψ/sin φ∞ is exact near the axes, the limit 1/(dφ∞/dψ)² is taken only on them.
    """
    psi = np.asarray(psi, dtype=float)
    psi_a, psi_b = critical_look_angles(r)
    edges = np.stack([psi_a, np.where(r < 2.0, psi_b, np.nan)])  # ψ_b bounds a sky only inside
    distance = np.nanmin(np.abs(psi[None] - edges.reshape((2,) + (1,) * psi.ndim)), axis=0)
    step = np.minimum(1e-4, 0.004 * distance)
    spacing = np.spacing(np.abs(psi) + 4.0 * step)
    h = spacing * np.maximum(np.round(step / spacing), 1.0)  # ψ ± k h are floats

    def odd_azimuth(p):
        return np.sign(p) * sky_azimuth(r, np.abs(p))

    near_pi = psi + 2.0 * h > np.pi
    slope = np.where(near_pi, one_sided_slope(lambda p: sky_azimuth(r, p), psi, -h),
                     five_point_slope(odd_azimuth, psi, h))
    f = lens_factor(psi, phi_inf, slope, on_axis=1e-300)
    # a branch a few float spacings wide (region III within ~1e-14 of r = 2) holds no stencil: its
    # rays are all near the axis, where f → E² (φ∞ = sin ψ/|E| + O(ψ³))
    unresolved = 4.0 * h > distance
    f = np.where(unresolved, ray_constants(r, psi)[0] ** 2, f)
    return np.where(np.isfinite(phi_inf), f, np.nan)
