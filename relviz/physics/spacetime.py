"""Schwarzschild geometry, the free-fall reference frame and Lorentz boosts (units G = c = M = 1).

Local frames are orthonormal with spatial basis (e_r, e_t, e_n) — see docs/physics.md. A photon seen
from the unit direction n (pointing to where the light seems to come from) has k = ω (u − n).
"""

from __future__ import annotations

import numpy as np

HORIZON_RADIUS = 2.0
PHOTON_SPHERE_RADIUS = 3.0
CRITICAL_IMPACT_PARAMETER = 3.0 * np.sqrt(3.0)


def schwarzschild_a(r, mass: float = 1.0):
    """A(r) = 1 − 2M/r, the lapse squared of the static observer (paper eq. 18)."""
    return 1.0 - 2.0 * mass / np.asarray(r, dtype=float)


def infall_speed(r, mass: float = 1.0):
    """s(r) = √(2M/r): the reference (Painlevé) observer's speed relative to the static one, and −dr/dτ."""
    return np.sqrt(2.0 * mass / np.asarray(r, dtype=float))


def lorentz_factor(v) -> np.ndarray:
    """γ = 1/√(1 − |v|²) for velocity 3-vectors v (last axis)."""
    v = np.asarray(v, dtype=float)
    return 1.0 / np.sqrt(1.0 - np.sum(v * v, axis=-1))


def aberrate(n, v, gamma=None):
    """Directions and frequencies from a moving observer's frame to the frame it moves in.

    An observer moving with velocity v (|v| < 1) relative to frame F sees light arrive from unit
    directions n. Returns (n_F, ω_F/ω_obs): the same photons' directions in F and the ratio of their
    frequencies, ω_F/ω_obs = γ (1 − v·n) (paper eqs. 61–62 with the roles of the frames swapped;
    ω_F/ω_obs < 1 ahead: blueshift). Written so that γ up to 10^6 keeps full precision:
    1 − v·n = (1 − |v|) + |v| |n − v̂|²/2 and 1 − |v| = 1/(γ²(1 + |v|)); and n_F ∝ γ(n·v̂ − |v|) v̂ + n_⊥
    from d = n ∓ v̂ (the nearer of ±v̂, Sterbenz-exact): n_⊥ = d ± |d|²/2 v̂ and, ahead,
    n·v̂ − |v| = (1 − |v|) − |d|²/2, so that directions within ~1/γ of the motion, which the boost
    spreads over the sky, keep the precision that the rounding of v allows (issue 23 item 5: the
    coefficient (γ − 1)(n·v̂) − γ|v| of n + c v̂ lost 8 times that at γ ≈ 3700). ``gamma``: v's
    Lorentz factor where it is known more precisely than from the rounded v (an orbit's γ from r:
    1 − |v| from the components alone errs by ~εγ² relative), else computed from v.
    """
    n = np.asarray(n, dtype=float)
    v = np.asarray(v, dtype=float)
    speed = np.sqrt(_dot(v, v))
    if np.any(speed >= 1.0):
        raise ValueError(f"v: speed must be < 1 (got {np.max(speed)})")
    if gamma is None:
        gamma = 1.0 / np.sqrt((1.0 - speed) * (1.0 + speed))
    with np.errstate(invalid="ignore", divide="ignore"):
        v_hat = np.where(speed[..., None] > 0, v / np.where(speed > 0, speed, 1.0)[..., None], 0.0)
    along = _dot(n, v_hat)
    one_minus_speed = 1.0 / (gamma * gamma * (1.0 + speed))
    d = n - v_hat
    one_minus_vn = one_minus_speed + speed * 0.5 * _dot(d, d)
    doppler = gamma * one_minus_vn
    ahead = along >= 0.0
    d = np.where(ahead[..., None], d, n + v_hat)
    half_dd = 0.5 * _dot(d, d)
    across = d + np.where(ahead, half_dd, -half_dd)[..., None] * v_hat
    parallel = gamma * np.where(ahead, one_minus_speed - half_dd, along - speed)
    n_f = across + parallel[..., None] * v_hat
    n_f /= np.sqrt(_dot(n_f, n_f))[..., None]
    return n_f, doppler


def _dot(a, b):
    """Dot product over the last axis (einsum: much faster than sum(a*b) for (N, 3) arrays)."""
    return np.einsum("...i,...i->...", a, b)


def compose_velocities(u, v):
    """Velocity of B relative to F, when B moves at v relative to A and A at u relative to F.

    Einstein addition in F's axes (axes of A are F's boosted without rotation):
    w = (u + v/γ_u + γ_u/(1+γ_u) (u·v) u) / (1 + u·v).
    """
    u = np.asarray(u, dtype=float)
    v = np.asarray(v, dtype=float)
    gamma_u = lorentz_factor(u)
    uv = np.sum(u * v, axis=-1)
    w = u + v / gamma_u[..., None] + (gamma_u / (1.0 + gamma_u) * uv)[..., None] * u
    return w / (1.0 + uv)[..., None]
