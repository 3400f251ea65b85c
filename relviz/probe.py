"""One ray, as the readout under the cursor shows it: ``relviz probe`` (SPEC §7)."""

from __future__ import annotations

import json
import math

import numpy as np

from relviz.physics import naive
from relviz.physics.optics import E_R, LocalObserver, image_order, tangential_unit, trace
from relviz.physics.orbits import make_trajectory
from relviz.physics.rays import (ORIGIN_NAMES, OTHER_SKY, SKY, critical_look_angles, five_point_slope, lens_factor,
                                 one_sided_slope, sky_azimuth)

PROBE_OBSERVERS = ("static", "free-fall", "circular")
METHODS = ("exact", "naive")
NAIVE_R_FAR = 1e8  # where the naive method's rays end (naive.trace_ray's r_far): the observer must be within half


def probe_observer(kind: str, r: float) -> LocalObserver:
    """The probed observer at τ = 0: static, falling from rest at infinity, or on a circular orbit."""
    if kind not in PROBE_OBSERVERS:
        raise ValueError(f"observer: expected one of {', '.join(PROBE_OBSERVERS)} (got {kind!r})")
    state = make_trajectory(kind, r=r).state(0.0)
    return LocalObserver(r=state.r, velocity=state.velocity_in_reference_frame())


def viewing_direction(look_deg: float, around_deg: float, motion=None) -> np.ndarray:
    """Unit direction in the observer's axes: `look` from the outward radial axis e_r, `around` it
    from the direction of motion's part across e_r (e_t for radial or no motion), toward e_n."""
    if not np.isfinite(look_deg) or not 0.0 <= look_deg <= 180.0:
        raise ValueError(f"look: must be in [0, 180] degrees (got {look_deg})")
    if not np.isfinite(around_deg):
        raise ValueError(f"around: must be finite (got {around_deg})")
    across = tangential_unit(np.zeros(3) if motion is None else motion)
    normal = np.cross(E_R, across)
    look, around = np.radians(look_deg), np.radians(around_deg)
    return np.cos(look) * E_R + np.sin(look) * (np.cos(around) * across + np.sin(around) * normal)


def probe(kind: str, r: float, look_deg: float, around_deg: float = 0.0,
          extension: str = "collapse", method: str = "exact") -> dict:
    """Where the ray seen at (look, around) comes from and how it arrives: the readout's contract."""
    if method not in METHODS:
        raise ValueError(f"method: expected one of {', '.join(METHODS)} (got {method!r})")
    observer = probe_observer(kind, r)
    if method == "naive" and not observer.r < NAIVE_R_FAR / 2:
        raise ValueError(f"r: the naive method traces rays out to r = {NAIVE_R_FAR:g}: r must be below "
                         f"{NAIVE_R_FAR / 2:g} (got {r:g})")
    direction = viewing_direction(look_deg, around_deg, observer.direction_of_motion)
    rays = trace(observer, direction[None], extension=extension)
    origin, phi_inf, amplification = int(rays.origin[0]), float(rays.phi_inf[0]), float(rays.amplification[0])
    psi = float(rays.psi[0])
    if method == "naive":
        ray = naive.trace_ray(observer.r, psi, extension=extension, r_far=NAIVE_R_FAR)
        origin, phi_inf = ray.origin, ray.phi_inf
        if origin in (SKY, OTHER_SKY):
            amplification *= _naive_lensing_ratio(observer.r, psi, phi_inf, float(rays.phi_inf[0]), extension)
    from_sky = origin in (SKY, OTHER_SKY)
    return {
        "observer": kind,
        "r": observer.r,
        "look_deg": look_deg,
        "around_deg": around_deg,
        "spacetime": extension,
        "method": method,
        "origin": ORIGIN_NAMES[origin],
        "phi_inf_deg": float(np.degrees(phi_inf)) if from_sky else None,
        "image_order": int(image_order(phi_inf)) if from_sky else None,
        "impact_parameter": _finite_or_none(rays.impact_parameter[0]),
        "one_plus_z": _finite_or_none(rays.one_plus_z[0]),
        "one_plus_z_gravitational": _finite_or_none(rays.one_plus_z_grav[0]),
        "one_plus_z_kinetic": float(rays.one_plus_z_kin[0]),
        "amplification": amplification if from_sky else None,
        "look_reference_deg": float(np.degrees(psi)),
        "gamma": observer.gamma_in_effects_frame,
    }


def _naive_lensing_ratio(r, psi, phi_naive, phi_exact, extension="collapse"):
    """Ratio of the naive to the exact lens factor (rays.lens_factor), both slopes by the same
    differences of φ∞, whose points stay on the ray's branch and in [0, π]: a step of 1e-4 rad, or
    an eighth of the distance to the silhouette edge (critical_look_angles) where that is less;
    five points across ψ = 0 on φ∞'s odd extension φ∞(−ψ) = −φ∞(ψ); one-sided within two steps of π."""
    psi_a, psi_b = critical_look_angles(r)
    distance = min(abs(psi - psi_a), abs(psi - psi_b) if r < 2.0 else math.inf)
    h = min(1e-4, distance / 8.0)

    def slope(azimuth):
        if psi + 2.0 * h > math.pi:
            return one_sided_slope(azimuth, psi, -h)
        return five_point_slope(lambda p: math.copysign(1.0, p) * azimuth(abs(p)), psi, h)

    naive_slope = slope(lambda p: naive.trace_ray(r, p, extension=extension, r_far=NAIVE_R_FAR).phi_inf)
    exact_slope = slope(lambda p: float(sky_azimuth(r, p)))
    return float(lens_factor(psi, phi_naive, naive_slope) / lens_factor(psi, phi_exact, exact_slope))


def _finite_or_none(x):
    x = float(x)
    return x if np.isfinite(x) else None


def probe_json(result: dict) -> str:
    """The probe as one JSON object (RFC 8259 has no NaN or infinity): a number without a value is null."""
    return json.dumps({key: None if isinstance(value, float) and not math.isfinite(value) else value
                       for key, value in result.items()}, allow_nan=False)


def format_probe(result: dict) -> str:
    """The probe's answer as aligned text lines."""
    width = max(len(k) for k in result)
    return "\n".join(f"{k:<{width}}  {v}" for k, v in result.items())
