r"""Exact null rays seen by the free-fall reference observer: origin and sky azimuth φ∞.

A ray seen at look angle ψ (0 = away from the hole) by the reference observer at r has, per unit
observed frequency, E = 1 + s cos ψ, L = r sin ψ and k^r = −(s + cos ψ), s = √(2/r) (docs/physics.md).
Traced back it sweeps the azimuth

.. math:: φ_∞ = \int du/\sqrt{G(u)},\quad G(u) = 2u^3 − u^2 + β,\quad β = 1/b^2 = E^2/L^2,

from u = 1/r to u = 0, through a periastron root of G when it has one. G has one real root
(b < 3√3) or three (b > 3√3); the integrals are incomplete elliptic integrals of the first kind,
evaluated with Carlson's R_F (scipy.special.elliprf) in forms that keep full precision as b → 3√3,
where φ∞ diverges logarithmically (Legendre reductions: Byrd & Friedman 1971, 233.00 and 239.00).
"""

from __future__ import annotations

import numpy as np
from scipy.special import elliprf

from relviz.physics.spacetime import CRITICAL_IMPACT_PARAMETER

SKY, OTHER_SKY, WHITE_HOLE, HORIZON = 0, 1, 2, 3
ORIGIN_NAMES = ("sky", "other-sky", "white-hole", "horizon")
EXTENSIONS = ("collapse", "maximal")
ON_AXIS = 1e-6  # |sin ψ| below which lens_factor takes its on-axis limit (the table's interpolated φ∞)
NEAR_AXIS = 1e-2  # largest |u²(2u − 1)|/β along a ray for which sky_azimuth integrates by Gauss–Legendre
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(10)


def ray_constants(r, psi, direction=None):
    """(E, L, k^r) per unit frequency of the ray the reference observer at r sees at look angle ψ.

    ``direction``, the unit vector n_P the look angle was measured from (optics.trace), gives
    cos ψ = n_P·e_r and sin ψ = |n_P − (n_P·e_r) e_r| without the round trip through ψ.
    E = 1 + s cos ψ is summed as (1 − s) + s (1 + cos ψ) toward the hole (cos ψ < 0), with
    1 − s = (r − 2)/(r (1 + s)) and 1 + cos ψ = sin²ψ/(1 − cos ψ): near r = 2 and ψ = π it keeps
    the precision the rounding of r and ψ allows instead of subtracting two numbers close to 1.
    """
    r = np.asarray(r, dtype=float)
    s = np.sqrt(2.0 / r)
    if direction is None:
        psi = np.asarray(psi, dtype=float)
        cos_psi, sin_psi = np.cos(psi), np.sin(psi)
    else:
        cos_psi, sin_psi = direction[..., 0], np.linalg.norm(direction[..., 1:], axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        toward = (r - 2.0) / (r * (1.0 + s)) + s * sin_psi * sin_psi / (1.0 - cos_psi)
    return np.where(cos_psi < 0.0, toward, 1.0 + s * cos_psi), r * sin_psi, -(s + cos_psi)


def critical_look_angles(r):
    """The two look angles where b² = 27 for the reference observer at r: (ψ_a, ψ_b).

    With c = cos ψ, 27E² − L² = (r² + 27s²)(c − c_a)(c − c_b), whose roots are
    c_{a,b} = (−27s ∓ (r − 3)√(r(r + 6)))/(r² + 27s²) (discriminant r(r − 3)²(r + 6)); they coincide
    at r = 3. ψ_a is the silhouette edge of our sky (rays from it have ψ < ψ_a); ψ_b is, inside the
    horizon, the edge of region III's sky (its rays have ψ > ψ_b), and elsewhere the other root.
    In angle form r sin ψ = ±3√3 (1 + s cos ψ) reads ρ sin(ψ ∓ χ) = ±3√3 with ρ = √(r² + 27s²) and
    tan χ = 3√3 s/r. Since ρ² − 27 = (r − 3)²(r + 6)/r, the angle whose sine is 3√3/ρ is
    atan2(3√3, d) with d = (3 − r)√((r + 6)/r): no arcsin of a number near 1, so both edges keep full
    precision as r → 3 (where arcsin loses half the digits), and one formula holds on both sides.
    ψ_b inside the horizon is π − region_three_width(r).
    """
    r = np.asarray(r, dtype=float)
    s = np.sqrt(2.0 / r)
    chi = np.arctan2(CRITICAL_IMPACT_PARAMETER * s, r)
    d = (3.0 - r) * np.sqrt((r + 6.0) / r)
    psi_a = chi + np.arctan2(CRITICAL_IMPACT_PARAMETER, d)
    with np.errstate(invalid="ignore"):
        inside = np.pi - region_three_width(np.minimum(r, 2.0))
    psi_b = np.where(r >= 2.0, chi + np.arctan2(CRITICAL_IMPACT_PARAMETER, -d), inside)
    return psi_a, psi_b


def region_three_width(r):
    """π − ψ_b inside the horizon (r < 2): the angular radius of region III's sky around the hole.

    It is χ − arc with tan χ = 3√3 s/r, tan arc = 3√3/d (critical_look_angles), i.e. the atan2 of
    3√3 (s d − r) against r d + 27 s, and s d − r = −(r − 2)(r³ + 54)/(r ((3 − r)√(2(r + 6)) + r²))
    without the cancellation as r → 2, where the width vanishes as ≈ 0.65 (2 − r).
    """
    r = np.asarray(r, dtype=float)
    s = np.sqrt(2.0 / r)
    d = (3.0 - r) * np.sqrt((r + 6.0) / r)
    across = (2.0 - r) * (r**3 + 54.0) / (r * ((3.0 - r) * np.sqrt(2.0 * (r + 6.0)) + r * r))
    return np.arctan2(CRITICAL_IMPACT_PARAMETER * across, r * d + 27.0 * s)


def criticality(r, psi):
    """27E² − L² (> 0: b < 3√3), factored so it keeps its relative precision near the edges.

    cos ψ − cos ψ_k = −2 sin((ψ + ψ_k)/2) sin((ψ − ψ_k)/2) for both roots of critical_look_angles.
    """
    r = np.asarray(r, dtype=float)
    psi = np.asarray(psi, dtype=float)
    psi_a, psi_b = critical_look_angles(r)
    factors = [np.sin((psi + k) / 2.0) * np.sin((psi - k) / 2.0) for k in (psi_a, psi_b)]
    return 4.0 * (r * r + 54.0 / r) * factors[0] * factors[1]


def ray_origin(r, psi, extension: str = "collapse"):
    """Origin code (SKY, OTHER_SKY, WHITE_HOLE, HORIZON) of each ray seen by the reference observer.

    The appendix's conditions (docs/physics.md: the sign of k^r and of b − 3√3, and inside the
    horizon the sign of E) carve the look angles into intervals bounded by the critical angles:
    our sky is ψ < ψ_a at every r, region III's sky is ψ > ψ_b inside the horizon, the rest comes
    from the past horizon (tests/physics/test_rays.py checks this against the conditions themselves).
    Past-horizon rays are WHITE_HOLE in the maximal extension and HORIZON (the collapsed star's
    surface) otherwise; region-III rays exist only in the maximal extension.
    """
    if extension not in EXTENSIONS:
        raise ValueError(f"extension: expected one of {EXTENSIONS} (got {extension!r})")
    r, psi = np.broadcast_arrays(np.asarray(r, dtype=float), np.asarray(psi, dtype=float))
    psi_a, psi_b = critical_look_angles(r)
    maximal = extension == "maximal"
    origin = np.full(r.shape, WHITE_HOLE if maximal else HORIZON, dtype=np.int8)
    origin[(r < 2.0) & (psi > psi_b)] = OTHER_SKY if maximal else HORIZON
    origin[psi < psi_a] = SKY
    return origin


def _legendre_f(sin2, cos2, one_minus_m_sin2):
    """F(φ|m) = sin φ R_F(cos²φ, 1 − m sin²φ, 1) for φ ∈ [0, π/2], from its three ingredients."""
    return np.sqrt(sin2) * elliprf(cos2, one_minus_m_sin2, 1.0)


def _phi_one_real_root(u_obs, excess):
    """∫_0^{u_obs} du/√G when β > 1/27: G = 2(u − e1)((u − p)² + q²), one real root e1 < 0.

    Byrd & Friedman 239.00: with d = u − e1 and A² = (p − e1)² + q², ∫_{e1}^{u} = F(φ|m)/√(2A),
    cos φ = (A − d)/(A + d), m = ½ + (p − e1)/(2A). The depressed cubic t³ − t/12 + β/2 − 1/108
    (u = t + 1/6) has the real root t0 = −cosh(χ/3)/3, χ = 2 arsinh√(27β − 1), so that
    p − e1 = cosh(χ/3)/2 and q² = sinh²(χ/3)/12, precise as β → 1/27 (``excess`` = 27β − 1 > 0).
    """
    third = 2.0 * np.arcsinh(np.sqrt(excess)) / 3.0
    e1 = (0.5 - np.cosh(third)) / 3.0
    p_minus_e1 = np.cosh(third) / 2.0
    q2 = np.sinh(third) ** 2 / 12.0
    a = np.sqrt(p_minus_e1**2 + q2)
    one_minus_m = q2 / (2.0 * a * (a + p_minus_e1))
    complete = elliprf(0.0, one_minus_m, 1.0)  # K(m)

    def from_root(u):
        d = u - e1
        cos_phi = (a - d) / (a + d)
        sin2 = 4.0 * a * d / (a + d) ** 2
        cos2 = cos_phi * cos_phi
        f = _legendre_f(sin2, cos2, cos2 + one_minus_m * sin2)
        f = np.where(cos_phi < 0.0, 2.0 * complete - f, f)
        return f / np.sqrt(2.0 * a)

    return from_root(u_obs) - from_root(np.zeros_like(u_obs))


def _phi_three_real_roots(u_obs, deficit, kr, ang, beta27):
    """φ∞ when β < 1/27: G = 2(u − e1)(e2 − u)(e3 − u), e1 < 0 < e2 < 1/3 < e3, u_obs ≤ e2.

    Byrd & Friedman 233.00: ∫_{e1}^{u} = √(2/(e3 − e1)) F(φ|m), sin²φ = (u − e1)/(e2 − e1),
    m = (e2 − e1)/(e3 − e1). Trigonometric roots e_k = 1/6 + cos(θ0 − 2πk/3)/3 with
    θ0 = (2/3) arcsin√(27β) = π/3 − 2w/3, w = arcsin√(1 − 27β): θ0 from ``beta27`` = 27β keeps
    precision far from the hole, w from ``deficit`` = 1 − 27β > 0 near b = 3√3. The observer's
    distance to the periastron root comes from G(u_obs) = (k^r/L)², so rays near their periastron
    keep full precision. A ray through the
    periastron e2 (k^r > 0) sweeps 2∫_0^{e2} − ∫_0^{u_obs}.
    """
    far = beta27 < 0.5  # each form where it is precise (27β and 1 − 27β are rounded independently)
    w = np.arcsin(np.sqrt(np.where(far, 1.0, deficit)))
    theta0 = np.where(far, 2.0 * np.arcsin(np.sqrt(np.where(far, beta27, 0.0))) / 3.0, np.pi / 3.0 - 2.0 * w / 3.0)
    # 1/6 + cos(θ0 ∓ 2π/3)/3 written as products, free of cancellation when θ0 is small
    e1 = -2.0 / 3.0 * np.sin(theta0 / 2.0) * np.sin(theta0 / 2.0 + 2.0 * np.pi / 3.0)
    e2 = 2.0 / 3.0 * np.sin(theta0 / 2.0) * np.sin(2.0 * np.pi / 3.0 - theta0 / 2.0)
    e21 = np.sin(theta0) / np.sqrt(3.0)
    e31 = np.sin(theta0 + np.pi / 3.0) / np.sqrt(3.0)
    e32 = np.where(far, np.cos(theta0 + np.pi / 6.0), np.sin(2.0 * w / 3.0)) / np.sqrt(3.0)
    scale = np.sqrt(2.0 / e31)

    def from_root(above_e1, below_e2):
        """∫_{e1}^{u} du/√G for u at distances (u − e1, e2 − u)."""
        return scale * _legendre_f(above_e1 / e21, below_e2 / e21, (below_e2 + e32) / e31)

    start = from_root(-e1, e2)
    above_e1 = u_obs - e1
    # G(u_obs) = 2 (u_obs − e1) gap (e32 + gap) = (k^r/L)², solved for gap = e2 − u_obs ≥ 0
    k = kr * kr / (2.0 * ang * ang * above_e1)
    gap = 2.0 * k / (e32 + np.sqrt(e32 * e32 + 4.0 * k))
    direct = from_root(above_e1, gap) - start
    complete = scale * elliprf(0.0, e32 / e31, 1.0) - start
    return np.where(kr > 0.0, 2.0 * complete - direct, direct)


def _phi_near_axis(u_obs, energy, ang):
    """φ∞ = ∫_0^{u_obs} du/√(β + u²(2u − 1)) for rays close to an axis (|u²(2u − 1)| < NEAR_AXIS β on the way).

    There the integrand is analytic far beyond the interval (its branch points lie ≥ 10 u_obs away),
    so 10-point Gauss–Legendre is exact to rounding; written with 1/√β = |L/E| (L = r sin ψ) it keeps
    the relative precision of φ∞ ≈ sin ψ/|E| down to ψ → 0 (and region III's ψ → π), where the
    elliptic forms subtract two nearly equal integrals.
    """
    ratio = np.abs(ang / energy)  # 1/√β
    u = 0.5 * u_obs[..., None] * (1.0 + _GAUSS_NODES)
    integrand = 1.0 / np.sqrt(1.0 + (ratio[..., None] * u) ** 2 * (2.0 * u - 1.0))
    return 0.5 * u_obs * ratio * (integrand @ _GAUSS_WEIGHTS)


def sky_azimuth(r, psi):
    """Exact sky azimuth φ∞ (rad) of the rays the reference observer at r sees at look angles ψ.

    φ∞ is the position angle of the ray's origin on the celestial sphere of the universe it comes
    from (ours, or region III's for E < 0), counted from the observer's angular position toward the
    side it looks at; nan for rays from the past horizon. Flat-space limit: φ∞ → ψ.
    """
    r_arr, psi_arr = np.broadcast_arrays(np.asarray(r, dtype=float), np.asarray(psi, dtype=float))
    energy, ang, kr = ray_constants(r_arr, psi_arr)
    origin = ray_origin(r_arr, psi_arr, "maximal")
    from_a_sky = (origin == SKY) | (origin == OTHER_SKY)
    u_obs = 1.0 / r_arr
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        beta = energy * energy / (ang * ang)
        excess = criticality(r_arr, psi_arr) / (ang * ang)  # 27β − 1
        radial = from_a_sky & (ang == 0.0)
        # rays that sweep u ∈ [0, u_obs] only (no periastron), where |u²(2u − 1)| peaks at u_obs or
        # at u = 1/3 (1/27)
        bend = np.maximum(u_obs * u_obs * np.abs(2.0 * u_obs - 1.0), np.where(u_obs > 1.0 / 3.0, 1.0 / 27.0, 0.0))
        direct = (kr <= 0.0) | (excess > 0.0)
        near_axis = from_a_sky & ~radial & direct & (bend < NEAR_AXIS * beta)
        one_root = from_a_sky & ~radial & ~near_axis & (excess > 0.0)
        three_roots = from_a_sky & ~radial & ~near_axis & (excess <= 0.0)  # b = 3√3 exactly: the far branch's ψ_b
        phi = np.full(r_arr.shape, np.nan)
        phi[radial] = 0.0
        if np.any(near_axis):
            phi[near_axis] = _phi_near_axis(u_obs[near_axis], energy[near_axis], ang[near_axis])
        if np.any(one_root):
            phi[one_root] = _phi_one_real_root(u_obs[one_root], excess[one_root])
        if np.any(three_roots):
            phi[three_roots] = _phi_three_real_roots(
                u_obs[three_roots], -excess[three_roots], kr[three_roots], ang[three_roots],
                27.0 * beta[three_roots],
            )
    return phi if phi.ndim else float(phi)


def lens_factor(psi, phi_inf, dphi_dpsi, on_axis: float = ON_AXIS):
    """The lens factor f = dΩ_ref/dΩ_sky = sin ψ / (|sin φ∞| |dφ∞/dψ|) of rays at look angles ψ.

    f is the amplification of a point source seen along that ray (f = μ, the lens magnification); it
    is infinite on Einstein rings (sin φ∞ = 0), where optics.trace caps the amplification. On the
    axis (sin ψ → 0 with φ∞ → 0: the far end of a sky branch) the ratio tends to 1/(dφ∞/dψ)², taken
    where |sin ψ| < on_axis (ON_AXIS for an interpolated φ∞; the exact φ∞ keeps its relative
    precision near the axis, so the exact path takes the limit only on the axis itself).
    """
    psi, phi, slope = (np.asarray(x, dtype=float) for x in (psi, phi_inf, dphi_dpsi))
    sin_psi = np.sin(psi)
    with np.errstate(divide="ignore", invalid="ignore"):
        value = sin_psi / (np.abs(np.sin(phi)) * np.abs(slope))
        axis = (np.abs(sin_psi) < on_axis) & (np.abs(phi) < np.pi / 2)
        return np.where(axis, 1.0 / (slope * slope), value)


def five_point_slope(fn, x, h):
    """dfn/dx ≈ (8 (fn(x + h) − fn(x − h)) − fn(x + 2h) + fn(x − 2h)) / (12 h), error O(h⁴ fn⁽⁵⁾)."""
    return (8.0 * (fn(x + h) - fn(x - h)) - fn(x + 2.0 * h) + fn(x - 2.0 * h)) / (12.0 * h)


def one_sided_slope(fn, x, h):
    """dfn/dx ≈ (−25 fn(x) + 48 fn(x + h) − 36 fn(x + 2h) + 16 fn(x + 3h) − 3 fn(x + 4h)) / (12 h),
    from one side of x (h < 0: below it), error O(h⁴ fn⁽⁵⁾)."""
    f0, f1, f2, f3, f4 = (fn(x + k * h) for k in range(5))
    return (-25.0 * f0 + 48.0 * f1 - 36.0 * f2 + 16.0 * f3 - 3.0 * f4) / (12.0 * h)


def deflection_angle(b):
    """Total bending α(b) = 2∫_0^{u_t} du/√G − π of a ray from infinity to infinity (b > 3√3).

    Weak field: α = 4/b + 15π/(4b²) + …; strong field (Bozza 2002):
    α = −ln(b/b_c − 1) + ln(216(7 − 4√3)) − π + O(b − b_c).
    """
    b = np.asarray(b, dtype=float)
    if np.any(b <= CRITICAL_IMPACT_PARAMETER):
        raise ValueError(f"b: the ray must pass the photon sphere, b > 3√3 (got {np.min(b)})")
    deficit = (b - CRITICAL_IMPACT_PARAMETER) * (b + CRITICAL_IMPACT_PARAMETER) / (b * b)
    zero = np.zeros_like(b)
    # an observer at u = 0 on an outgoing ray (k^r > 0) sees the whole path through the periastron
    return _phi_three_real_roots(zero, deficit, np.ones_like(b), b, 27.0 / (b * b)) - np.pi
