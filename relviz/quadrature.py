"""High-precision references for tests and the bench: mpmath quadrature, independent of relviz.physics.rays."""

import mpmath


def _to_periastron(e1, e2, e3, upper):
    """∫_{e2 − upper²}^{e2} du/√G with u = e2 − t², which removes the root: √2 dt/√((e2−t²−e1)(e3−e2+t²))."""
    f = lambda t: mpmath.sqrt(2) / mpmath.sqrt((e2 - t * t - e1) * (e3 - e2 + t * t))  # noqa: E731
    width = mpmath.sqrt(e3 - e2)
    pts = [0] + [width * 10**k for k in range(-1, 12) if width * 10**k < upper] + [upper]
    return mpmath.quad(f, pts)


def _polyroots(ascending, **options):
    """mpmath.polyroots of coefficients in ascending powers: mpmath 1.4 takes them so (``asc=True``;
    descending is deprecated there), 1.3 only descending."""
    try:
        return mpmath.polyroots(ascending, asc=True, **options)
    except TypeError:  # mpmath 1.3: no asc
        return mpmath.polyroots(ascending[::-1], **options)


def _real_roots(beta, dps):
    roots = _polyroots([beta, 0, -1, 2], maxsteps=400, extraprec=200)  # 2u³ − u² + β
    tiny = mpmath.mpf(10) ** (-dps + 8)
    return roots, sorted(mpmath.re(z) for z in roots if abs(mpmath.im(z)) < tiny), tiny


def mp_deflection(b, dps=40):
    """Total bending α(b) = 2∫_0^{u_t} du/√G − π of a ray from infinity to infinity."""
    with mpmath.workdps(dps):
        b = mpmath.mpf(b)
        _, (e1, e2, e3), _ = _real_roots(1 / b**2, dps)
        return float(2 * _to_periastron(e1, e2, e3, mpmath.sqrt(e2)) - mpmath.pi)


def mp_azimuth(r, psi, dps=40):
    """φ∞ = ∫ du/√G by tanh–sinh quadrature in factorised form, with breakpoints at near-singular points."""
    with mpmath.workdps(dps):
        return float(_mp_azimuth(r, psi, dps))


def mp_lens_factor(r, psi, dps=40):
    """f = sin ψ / (|sin φ∞| |dφ∞/dψ|), dφ∞/dψ by a central difference of step 10^(−dps/3) in ψ,
    shortened in proportion near the axes (ψ → 0, π), so that the stencil stays on one side of them."""
    with mpmath.workdps(dps):
        psi = mpmath.mpf(psi)
        h = mpmath.mpf(10) ** (-(dps // 3)) * min(1, psi, mpmath.pi - psi)
        slope = (_mp_azimuth(r, psi + h, dps) - _mp_azimuth(r, psi - h, dps)) / (2 * h)
        return float(mpmath.sin(psi) / abs(mpmath.sin(_mp_azimuth(r, psi, dps)) * slope))


def _mp_azimuth(r, psi, dps):
    """φ∞ as an mpf, at the working precision of the caller."""
    r, psi = mpmath.mpf(r), mpmath.mpf(psi)
    s = mpmath.sqrt(2 / r)
    energy, ang, kr = 1 + s * mpmath.cos(psi), r * mpmath.sin(psi), -(s + mpmath.cos(psi))
    beta = energy**2 / ang**2
    u_obs = 1 / r
    roots, real, tiny = _real_roots(beta, dps)
    if len(real) == 3:
        e1, e2, e3 = real
        whole = _to_periastron(e1, e2, e3, mpmath.sqrt(e2))
        part = _to_periastron(e1, e2, e3, mpmath.sqrt(e2 - u_obs))
        return whole + part if kr > 0 else whole - part
    p_q = [z for z in roots if abs(mpmath.im(z)) >= tiny][0]
    p, q = mpmath.re(p_q), abs(mpmath.im(p_q))
    near = [p + sign * q * 10**k for k in range(0, 12) for sign in (-1, 1)] + [p]
    pts = sorted({mpmath.mpf(0), u_obs, *[x for x in near if 0 < x < u_obs]})
    return mpmath.quad(lambda u: 1 / mpmath.sqrt(2 * u**3 - u**2 + beta), pts)
