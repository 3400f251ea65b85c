"""Observers and trajectories: closed forms, conservation laws and independent integrations."""

import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq

from relviz.physics.orbits import (
    R_MIN, CircularOrbit, GeodesicOrbit, HyperbolicOrbit, ObserverState, OrbitParameterError,
    ParabolicOrbit, RadialFreeFall, RadialFreeFallFromRest, StaticObserver, UniformMotion,
    effective_potential, hyperbolic_threshold_speed, make_trajectory)

ODE = dict(method="DOP853", rtol=1e-12, atol=1e-14)


def finite_window(trajectory, half_width=60.0, n=801):
    """Proper times covering the trajectory's range (or ±half_width of it), ends included."""
    lo = max(trajectory.tau_min, -half_width)
    hi = min(trajectory.tau_max, half_width)
    taus = np.linspace(lo, hi, n)
    if trajectory.tau_min > -math.inf:   # past-horizon end of a geodesic: γ_ref → ∞ there
        taus = taus[taus > trajectory.tau_min + 1e-3]
    return taus


def radial_cubic(energy, ang):
    """r³ (dr/dτ)² = (E² − 1) r³ + 2 r² − L² r + 2 L² as polynomial coefficients (highest first)."""
    return np.array([energy ** 2 - 1.0, 2.0, -ang ** 2, 2.0 * ang ** 2])


def proper_time_to_turning_point(energy, ang, r_from, r_turn, azimuth=False):
    """∫ dr / √(E² − A (1 + L²/r²)) from r_from to the simple root r_turn (quad, algebraic weight);
    with azimuth, ∫ (L/r²) dr / √(…), the φ swept."""
    quotient, _ = np.polydiv(radial_cubic(energy, ang), np.array([-1.0, r_turn]))   # ÷ (r_turn − r)
    lo, hi = sorted((r_from, r_turn))

    def smooth_part(r):
        return (ang / r ** 2 if azimuth else 1.0) * r ** 1.5 / math.sqrt(abs(np.polyval(quotient, r)))

    weight = (0.0, -0.5) if r_turn > r_from else (-0.5, 0.0)
    return quad(smooth_part, lo, hi, weight="alg", wvar=weight, epsabs=0, epsrel=1e-13, limit=200)[0]


def proper_time_between(energy, ang, r_a, r_b):
    """∫ dr / √(E² − A (1 + L²/r²)) between two radii with no turning point between (quad)."""
    def integrand(r):
        return r ** 1.5 / math.sqrt(np.polyval(radial_cubic(energy, ang), r))
    lo, hi = sorted((r_a, r_b))
    return quad(integrand, lo, hi, epsabs=0, epsrel=1e-13, limit=200)[0]


def every_motion():
    """One trajectory of each motion, including ones that cross the horizon and near-extremal ones."""
    return [
        StaticObserver(10.0), StaticObserver(2.0 + 1e-6), StaticObserver(1.0, mass=0.0),
        RadialFreeFall(10.0), RadialFreeFall(2.0), RadialFreeFall(2.0 + 1e-12), RadialFreeFall(1.0),
        RadialFreeFallFromRest(10.0), RadialFreeFallFromRest(2.0 + 1e-6),
        CircularOrbit(3.0 + 1e-6), CircularOrbit(6.0), CircularOrbit(30.0),
        ParabolicOrbit(4.0 + 1e-6), ParabolicOrbit(10.0),
        HyperbolicOrbit(3.5, 0.48), HyperbolicOrbit(6.0, 0.9),
        GeodesicOrbit(1.2, 3.0, 2.0), GeodesicOrbit(0.5, 1.0, 2.0), GeodesicOrbit(5.0, -20.0, 2.0),
        GeodesicOrbit(0.97, 3.9, 10.0), GeodesicOrbit(0.95, 3.0, 10.0, "out"),
        GeodesicOrbit(1.0, 2.0, 2.0 - 1e-9), GeodesicOrbit(1.0, 2.0, 2.001, "out"),
        UniformMotion(0.0), UniformMotion(0.999999),
    ]


@pytest.mark.parametrize("trajectory", every_motion(), ids=lambda t: type(t).__name__)
def test_normalisation_gamma_squared_times_one_minus_v_squared_is_one(trajectory):
    """γ_ref² (1 − |v_ref|²) = 1 along every motion, at r = 2 exactly and on both sides of it."""
    s = trajectory.sample(finite_window(trajectory))
    gamma, v = s["gamma_ref"], s["v_ref"]
    assert np.all(np.isfinite(gamma)) and np.all(np.isfinite(v))
    speed2 = np.sum(v * v, axis=-1)
    assert np.all(speed2 < 1.0)
    rounding = 4 * np.finfo(float).eps * gamma ** 2   # 1 − |v|² is known to ~ε; γ ~ 10^4 at R_MIN
    assert np.all(np.abs(gamma ** 2 * (1.0 - speed2) - 1.0) <= 1e-9 + rounding)


@pytest.mark.parametrize("state", [
    RadialFreeFall(2.0).state(0.0),
    GeodesicOrbit(1.2, 3.0, 2.0).state(0.0),
    GeodesicOrbit(0.3, 0.0, 2.0).state(0.0),
    RadialFreeFallFromRest(10.0).state(
        math.sqrt(10.0 ** 3 / 8) * (math.acos(4 / 10 - 1) + math.sin(math.acos(4 / 10 - 1)))),
])
def test_states_at_the_horizon_are_regular(state):
    """At r = 2 (exactly or to rounding) the infalling forms give a finite γ and |v| < 1."""
    assert state.r == pytest.approx(2.0, abs=1e-12)
    v = state.velocity_in_reference_frame()
    gamma = state.gamma_relative_to_reference()
    assert math.isfinite(gamma) and np.linalg.norm(v) < 1
    assert gamma ** 2 * (1 - v @ v) == pytest.approx(1.0, abs=1e-10)


def test_reference_velocity_equals_tetrad_projection():
    """γ = u·T, v_R = −u·R/γ, v_T = −u·Φ/γ with the Painlevé tetrad, in and outside the horizon."""
    rng = np.random.default_rng(1)
    for r in [1.3, 1.9, 2.5, 7.0, 40.0]:
        a, s = 1 - 2 / r, math.sqrt(2 / r)
        metric = np.diag([a, -1 / a, -r * r])   # (t, r, φ) block at θ = π/2
        tetrad_t = np.array([1 / a, -s, 0.0])
        tetrad_r = np.array([-s / a, 1.0, 0.0])
        tetrad_phi = np.array([0.0, 0.0, 1 / r])
        for _ in range(20):
            ang = rng.normal(0, 5)
            if r > 2:   # future directed: u_t > 0 outside; inside u^r < 0 and u_t has either sign
                ur = rng.normal(0, 3)
                ut = math.sqrt(ur * ur + a * (1 + ang ** 2 / r ** 2))
            else:
                ut = rng.normal(0, 3)
                ur = -math.sqrt(ut * ut - a * (1 + ang ** 2 / r ** 2))
            u = np.array([ut / a, ur, ang / r ** 2])
            gamma = u @ metric @ tetrad_t
            v = np.array([-(u @ metric @ tetrad_r), -(u @ metric @ tetrad_phi), 0.0]) / gamma
            state = ObserverState(0.0, r, 0.0, ur, ut, ang, 1.0)
            assert state.gamma_relative_to_reference() == pytest.approx(gamma, rel=1e-12)
            np.testing.assert_allclose(state.velocity_in_reference_frame(), v, rtol=1e-11, atol=1e-13)


def boost_along_r(w):
    """Lorentz boost (t, x, y, z) into a frame moving at speed w along +x."""
    g = 1 / math.sqrt(1 - w * w)
    boost = np.eye(4)
    boost[:2, :2] = [[g, -g * w], [-g * w, g]]
    return boost


def test_static_observer_moves_outward_at_s_in_the_reference_frame():
    """The static observer's velocity relative to the free-fall reference is (√(2/r), 0, 0)."""
    for r in [2.0 + 1e-6, 3.0, 10.0, 1e4]:
        v = StaticObserver(r).state(0.0).velocity_in_reference_frame()
        np.testing.assert_allclose(v, [math.sqrt(2 / r), 0, 0], rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("state", [
    CircularOrbit(6.0).state(1.0), CircularOrbit(3.2).state(0.0),
    ParabolicOrbit(4.5).state(-7.0), ParabolicOrbit(4.5).state(3.0),
    HyperbolicOrbit(3.5, 0.6).state(-2.0), GeodesicOrbit(0.95, 3.0, 10.0, "out").state(0.5),
    GeodesicOrbit(2.0, -4.0, 2.3).state(0.0), RadialFreeFallFromRest(30.0).state(50.0),
    StaticObserver(5.0).state(0.0),
], ids=repr)
def test_velocity_relative_to_static_is_the_boost_of_the_reference_velocity(state):
    """Relative-velocity consistency: boosting γ(1, v_ref) by the static observer's (s outward)
    gives γ_stat (1, v_stat) computed directly from the Schwarzschild components."""
    s = math.sqrt(2 / state.r)
    v_ref = state.velocity_in_reference_frame()
    four_velocity = state.gamma_relative_to_reference() * np.concatenate([[1.0], v_ref])
    in_static = boost_along_r(s) @ four_velocity
    np.testing.assert_allclose(state.velocity_relative_to_static(), in_static[1:] / in_static[0],
                               rtol=1e-10, atol=1e-12)
    assert in_static[0] == pytest.approx(state.ut_cov / math.sqrt(1 - 2 / state.r), rel=1e-10)


def test_radial_infall_closed_form_matches_integration():
    """r(τ) = (r^{3/2} − (3/2)√2 τ)^{2/3} against solve_ivp of d²r/dτ² = −1/r², through r = 2."""
    fall = RadialFreeFall(10.0)
    taus = np.linspace(0, fall.tau_max * 0.999, 200)
    sol = solve_ivp(lambda t, y: [y[1], -1 / y[0] ** 2], (0, taus[-1]), [10.0, -math.sqrt(0.2)],
                    t_eval=taus, **ODE)
    s = fall.sample(taus)
    np.testing.assert_allclose(s["r"], sol.y[0], rtol=1e-8)
    np.testing.assert_allclose(s["ur"], sol.y[1], rtol=1e-8)
    assert s["r"][-1] < 0.2 < 2 < s["r"][0]
    np.testing.assert_allclose(s["v_ref"], 0.0, atol=1e-12)   # it is the reference observer
    assert fall.state(fall.tau_max).r == pytest.approx(R_MIN, rel=1e-9)


def test_cycloid_matches_integration_from_rest():
    """The cycloid r = (r0/2)(1 + cos η), τ = √(r0³/8)(η + sin η) against solve_ivp from rest."""
    r0 = 12.0
    fall = RadialFreeFallFromRest(r0)
    start = fall.state(0.0)
    assert (start.r, start.ur, start.ut_cov) == pytest.approx((r0, 0.0, math.sqrt(1 - 2 / r0)), abs=1e-15)
    taus = np.linspace(0, fall.tau_max * 0.999, 200)
    sol = solve_ivp(lambda t, y: [y[1], -1 / y[0] ** 2], (0, taus[-1]), [r0, 0.0], t_eval=taus, **ODE)
    s = fall.sample(taus)
    np.testing.assert_allclose(s["r"], sol.y[0], rtol=1e-8)
    np.testing.assert_allclose(s["ur"], sol.y[1], rtol=1e-7, atol=1e-12)
    assert fall.state(fall.tau_max).r == pytest.approx(R_MIN, rel=1e-6)
    # proper time to fall from rest to r = 0 is π √(r0³/8) (the cycloid's half period)
    assert fall.tau_max == pytest.approx(math.pi * math.sqrt(r0 ** 3 / 8), rel=1e-4)


@pytest.mark.parametrize("trajectory", [
    ParabolicOrbit(4.0 + 1e-3), ParabolicOrbit(7.0), HyperbolicOrbit(3.3, 0.75),
    GeodesicOrbit(0.97, 3.9, 10.0), GeodesicOrbit(0.95, 3.0, 10.0, "out"), GeodesicOrbit(1.1, 4.5, 30.0),
], ids=lambda t: type(t).__name__)
def test_energy_and_angular_momentum_are_conserved(trajectory):
    """(dr/dτ)² + A (1 + L²/r²) = E² along the integration, and r² dφ/dτ = L (finite differences)."""
    taus = finite_window(trajectory, half_width=300.0, n=3001)
    s = trajectory.sample(taus)
    outside = s["r"] > 0.05   # the first integral loses digits as (dr/dτ)² ~ 1/r³ near r = 0
    first_integral = s["ur"] ** 2 + effective_potential(s["r"], trajectory.L)
    np.testing.assert_allclose(first_integral[outside], trajectory.ut_cov ** 2, rtol=1e-9)
    h = 1e-4
    mid = s["tau"][outside][(s["tau"][outside] - h > trajectory.tau_min + 1e-3)
                            & (s["tau"][outside] + h < trajectory.tau_max)]
    phi_rate = (trajectory.sample(mid + h)["phi"] - trajectory.sample(mid - h)["phi"]) / (2 * h)
    np.testing.assert_allclose(trajectory.sample(mid)["r"] ** 2 * phi_rate, trajectory.L, rtol=1e-6)


@pytest.mark.parametrize("r", [3.1, 4.0, 6.0, 30.0])
def test_circular_orbit_speed_and_rates(r):
    """Speed 1/√(r − 2) relative to static (paper eq. 79); dφ/dτ = r^{-3/2}/√(1 − 3/r) (eq. 78);
    dφ/dt = u^φ/u^t is Kepler's √(1/r³) exactly."""
    orbit = CircularOrbit(r)
    state = orbit.state(3.0)
    np.testing.assert_allclose(state.velocity_relative_to_static(), [0, 1 / math.sqrt(r - 2), 0], atol=1e-14)
    phi_rate = orbit.state(5.0).phi / 5.0
    assert phi_rate == pytest.approx(r ** -1.5 / math.sqrt(1 - 3 / r), rel=1e-13)
    u_t_contravariant = state.ut_cov / (1 - 2 / r)
    assert phi_rate / u_t_contravariant == pytest.approx(r ** -1.5, rel=1e-13)
    # it is a geodesic: at the extremum of the effective potential, with E² = V
    assert orbit.ut_cov ** 2 == pytest.approx(float(effective_potential(r, orbit.L)), rel=1e-13)


def test_circular_orbit_speeds_quoted_in_the_paper():
    """Paper text after eq. 79: v ≈ 0.189 at r = 30 and v = 0.5 at r = 6."""
    assert CircularOrbit(6.0).state(0).velocity_relative_to_static()[1] == pytest.approx(0.5, rel=1e-14)
    assert CircularOrbit(30.0).state(0).velocity_relative_to_static()[1] == pytest.approx(0.189, abs=5e-4)


@pytest.mark.parametrize("r_p", [4.0 + 1e-4, 4.5, 10.0, 100.0])
def test_parabolic_periastron_and_speed(r_p):
    """Periastron from L by paper eq. 81 and v_per = √(2/r_p) relative to static (eq. 82)."""
    orbit = ParabolicOrbit(r_p)
    at_periastron = orbit.state(0.0)
    assert (at_periastron.r, at_periastron.ur, at_periastron.phi, orbit.ut_cov) == (r_p, 0.0, 0.0, 1.0)
    eq_81 = 1 / (1 / 4 - math.sqrt(1 / 16 - 1 / orbit.L ** 2))
    assert eq_81 == pytest.approx(r_p, rel=1e-9)
    np.testing.assert_allclose(at_periastron.velocity_relative_to_static(), [0, math.sqrt(2 / r_p), 0],
                               rtol=1e-12, atol=1e-15)
    taus = np.linspace(0.5, 200, 50)
    ahead, behind = orbit.sample(taus), orbit.sample(-taus)
    assert np.all(ahead["r"] > r_p) and np.all(ahead["ur"] > 0)
    np.testing.assert_allclose(behind["r"], ahead["r"], rtol=1e-14)   # time symmetry about periastron
    np.testing.assert_allclose(behind["phi"], -ahead["phi"], rtol=1e-14)


@pytest.mark.parametrize("r_p", [4.0 + 1e-3, 4.2, 6.0, 1e3])
def test_parabolic_azimuth_swept_matches_quadrature(r_p):
    """φ(τ) − φ(0) = ∫ L dr / (r² √(E² − A(1 + L²/r²))) from r_p to r(τ) (quad in u = 1/r, with
    the 1/√(u_p − u) end singularity as an algebraic weight); the sweep from infinity exceeds π
    (the Newtonian parabola) and tends to π as r_p → ∞."""
    orbit = ParabolicOrbit(r_p)
    ang, u_p = orbit.L, 1 / r_p
    cubic_in_u = np.array([2 * ang ** 2, -ang ** 2, 2.0, 0.0])   # (dr/dτ)² = P(u), E = 1
    smooth, _ = np.polydiv(cubic_in_u, np.array([-1.0, u_p]))    # P(u) / (u_p − u)

    def swept(u_from):
        return quad(lambda u: ang / math.sqrt(np.polyval(smooth, u)), u_from, u_p, weight="alg",
                    wvar=(0.0, -0.5), epsabs=0, epsrel=1e-13, limit=200)[0]

    for tau in np.array([0.05, 1.0, 30.0, 3e3]) * r_p ** 1.5:   # in units of the orbital time
        state = orbit.state(tau)
        assert state.phi == pytest.approx(swept(1 / state.r), rel=1e-9)
    smooth_without_u, _ = np.polydiv(smooth, np.array([1.0, 0.0]))   # E = 1: P(u) has the root u = 0
    total = quad(lambda u: ang / math.sqrt(np.polyval(smooth_without_u, u)), 0, u_p, weight="alg",
                 wvar=(-0.5, -0.5), epsabs=0, epsrel=1e-12)[0]
    assert total > math.pi
    if r_p > 100:
        assert total == pytest.approx(math.pi, rel=20 / r_p)


def binet_fate(energy, ang, u_start=1e-4):
    """Independent capture test from the orbit equation d²u/dφ² = 1/L² − u + 3u² (u = 1/r):
    returns ("captured", None) if u reaches 1/2, else ("scattered", r at periastron)."""
    du = math.sqrt(energy ** 2 - (1 - 2 * u_start) * (1 + ang ** 2 * u_start ** 2)) / ang   # (du/dφ)² = P/L²

    def periastron(_phi, y):
        return y[1]
    periastron.terminal, periastron.direction = True, -1

    def horizon(_phi, y):
        return y[0] - 0.5
    horizon.terminal = True
    sol = solve_ivp(lambda phi, y: [y[1], 1 / ang ** 2 - y[0] + 3 * y[0] ** 2], (0, 500), [u_start, du],
                    events=(periastron, horizon), **ODE)
    if sol.t_events[1].size:
        return "captured", None
    return "scattered", 1 / sol.y_events[0][0][0]


@pytest.mark.parametrize("ang", [4.2, 4.6, 5.5])
def test_hyperbolic_threshold_matches_numerical_capture_boundary(ang):
    """Threshold speed for a periastron r_p: √(4 − r_p)/(r_p − 2) (eq. 85 read with the root over the numerator).

    For fixed L, bisect v∞ between scattering and capture by integrating the Binet orbit
    equation in from far away; the critical orbit whirls at the unstable circular radius, the
    smallest periastron of that v∞. The closed form at the numerically found periastron gives
    back the critical v∞; the other reading of the extracted eq. 85, √((4 − r_p)/(r_p − 2)), does not (0.577
    instead of the prose's √2/3 = 0.4714 at r_p = 3.5). Derivation: r_p turns an orbit from
    infinity iff V'(r_p) ≤ 0, i.e. L² ≥ r_p²/(r_p − 3); with L² = r_p²(E²/A − 1) this is
    E² ≥ (r_p − 2)²/(r_p (r_p − 3)), so v∞² = 1 − 1/E² ≥ (4 − r_p)/(r_p − 2)².
    """
    lo, hi = 1e-6, 0.99
    for _ in range(48):
        mid = 0.5 * (lo + hi)
        fate, _ = binet_fate(1 / math.sqrt(1 - mid * mid), ang)
        lo, hi = (mid, hi) if fate == "scattered" else (lo, mid)
    _, r_min_periastron = binet_fate(1 / math.sqrt(1 - lo * lo), ang)
    assert 3 < r_min_periastron < 4
    assert hyperbolic_threshold_speed(r_min_periastron) == pytest.approx(lo, rel=1e-5)
    extracted_eq_85 = math.sqrt((4 - r_min_periastron) / (r_min_periastron - 2))
    assert abs(extracted_eq_85 - lo) > 0.05


def test_hyperbolic_threshold_agrees_with_paper_prose_and_eq_84():
    """√2/3 at r_p = 3.5 and 0.862 at 3.1 (paper text); eq. 84 √((e² − 1)/8), r_p = 2(3 + e)/(1 + e)."""
    assert hyperbolic_threshold_speed(3.5) == pytest.approx(math.sqrt(2) / 3, rel=1e-14)
    assert hyperbolic_threshold_speed(3.1) == pytest.approx(0.862, abs=5e-4)
    for e in [1.0, 1.5, 2.0, 2.9]:
        assert hyperbolic_threshold_speed(2 * (3 + e) / (1 + e)) == pytest.approx(
            math.sqrt((e * e - 1) / 8), abs=1e-14)
    assert hyperbolic_threshold_speed(4.0) == 0.0 == hyperbolic_threshold_speed(9.0)


@pytest.mark.parametrize("r_p", [3.05, 3.5, 3.9])
def test_hyperbolic_orbit_turns_at_periastron_just_above_threshold(r_p):
    """Just above the threshold r_p is a genuine periastron: r(τ) ≥ r_p both ways, whirling
    longer than the parabolic sweep; just below, the error names v_infinity and the threshold."""
    threshold = hyperbolic_threshold_speed(r_p)
    orbit = HyperbolicOrbit(r_p, threshold + 1e-6)
    taus = np.linspace(1e-3, 300, 600)
    assert orbit.state(0.0).r == r_p and orbit.state(0.0).ur == 0.0
    assert np.all(orbit.sample(taus)["r"] > r_p) and np.all(orbit.sample(-taus)["r"] > r_p)
    far = orbit.sample(np.array([1e6]))
    assert far["phi"][0] > 2 * math.pi and far["r"][0] > 1e4
    with pytest.raises(OrbitParameterError) as caught:
        HyperbolicOrbit(r_p, threshold - 1e-6)
    assert caught.value.field == "v_infinity"
    assert f"{threshold:.6f}" in str(caught.value)


def test_hyperbolic_speed_at_infinity_relative_to_static():
    """Far from the hole the speed relative to static observers tends to v∞."""
    orbit = HyperbolicOrbit(8.0, 0.3)
    far = orbit.state(1e7)
    assert np.linalg.norm(far.velocity_relative_to_static()) == pytest.approx(0.3, rel=1e-4)


def test_geodesic_plunge_and_past_horizon_times_match_quadrature():
    """tau_max (reaching R_MIN) and tau_min (leaving the past horizon) against ∫ dr/√(dr/dτ)²."""
    plunge = GeodesicOrbit(1.05, 3.0, 15.0, "in")
    assert plunge.tau_max == pytest.approx(proper_time_between(1.05, 3.0, R_MIN, 15.0), rel=1e-9)
    assert plunge.tau_min == -math.inf   # it came in from infinity (E > 1, no turning point outside)
    energy, ang, r0 = 0.95, 3.0, 10.0
    bounce = GeodesicOrbit(energy, ang, r0, "out")
    r_turn = max(np.roots(radial_cubic(energy, ang)).real)
    up = proper_time_to_turning_point(energy, ang, r0, r_turn)
    down = proper_time_to_turning_point(energy, ang, R_MIN, r_turn)
    assert bounce.tau_max == pytest.approx(up + down, rel=1e-9)
    assert bounce.tau_min == pytest.approx(-proper_time_between(energy, ang, 2.0, r0), rel=1e-9)
    assert bounce.state(up).ur == pytest.approx(0.0, abs=1e-6)
    assert bounce.state(up).r == pytest.approx(r_turn, rel=1e-10)
    with pytest.raises(OrbitParameterError):
        bounce.state(bounce.tau_min)
    assert GeodesicOrbit(0.97, 3.9, 10.0).tau_min == -math.inf    # bound, precessing orbit
    assert GeodesicOrbit(0.97, 3.9, 10.0).tau_max == math.inf


def test_geodesic_started_on_a_parabolic_orbit_reproduces_it():
    """A geodesic from the parabolic orbit's state at τ = −5 reaches its periastron at τ = 5."""
    parabola = ParabolicOrbit(4.3)
    start = parabola.state(-5.0)
    geodesic = GeodesicOrbit(1.0, parabola.L, start.r, "in")
    taus = np.linspace(-40, 40, 81)
    on_parabola, on_geodesic = parabola.sample(taus), geodesic.sample(taus + 5.0)
    np.testing.assert_allclose(on_geodesic["r"], on_parabola["r"], rtol=1e-8)
    np.testing.assert_allclose(on_geodesic["phi"] + start.phi, on_parabola["phi"], atol=1e-8)


def test_time_reversed_geodesic_is_the_past():
    """The orbit (E, L, r, out) at τ is (E, −L, r, in) at −τ with u^r and φ reversed."""
    forward, reversed_ = GeodesicOrbit(1.1, 5.0, 30.0, "out"), GeodesicOrbit(1.1, -5.0, 30.0, "in")
    assert reversed_.tau_max == math.inf and forward.tau_min == -math.inf
    taus = np.linspace(-80, 80, 161)
    a, b = forward.sample(taus), reversed_.sample(-taus)
    np.testing.assert_allclose(a["r"], b["r"], rtol=1e-12)
    np.testing.assert_allclose(a["ur"], -b["ur"], rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(a["phi"], b["phi"], rtol=1e-10, atol=1e-12)


def test_uniform_motion_in_flat_space():
    """v_ref = (0, v, 0), γ = 1/√(1 − v²); mass 0: the reference frame is the static frame."""
    state = make_trajectory("uniform", speed=0.6).state(3.0)
    np.testing.assert_allclose(state.velocity_in_reference_frame(), [0, 0.6, 0], atol=1e-15)
    np.testing.assert_allclose(state.velocity_relative_to_static(), [0, 0.6, 0], atol=1e-15)
    assert state.gamma_relative_to_reference() == pytest.approx(1.25, rel=1e-14)
    assert state.region == "I" and state.mass == 0.0


def test_regions_and_no_static_frame_inside_the_horizon():
    """Region II at r ≤ 2 (where velocity_relative_to_static raises), region I outside."""
    fall = RadialFreeFall(3.0)
    inside = fall.state(fall.tau_max / 2)
    assert fall.state(0.0).region == "I" and inside.region == "II" and inside.r < 2
    with pytest.raises(ValueError, match="horizon"):
        inside.velocity_relative_to_static()
    assert StaticObserver(1.0, mass=0.0).state(0.0).region == "I"


def test_factory_builds_every_motion_with_the_scene_parameters():
    """make_trajectory takes the scene's keys for each motion and returns a trajectory at τ = 0."""
    cases = {
        "static": dict(r=10.0), "free-fall": dict(r=10.0), "free-fall-from": dict(r0=20.0),
        "circular": dict(r=10.0), "parabolic": dict(r_periastron=6.0),
        "hyperbolic": dict(r_periastron=6.0, v_infinity=0.5),
        "geodesic": dict(energy=1.0, angular_momentum=0.0, r=10.0, direction="in"),
        "uniform": dict(speed=0.0),
    }
    for motion, params in cases.items():
        trajectory = make_trajectory(motion, **params)
        assert trajectory.tau_min <= 0.0 <= trajectory.tau_max
        assert isinstance(trajectory.state(0.0), ObserverState)


@pytest.mark.parametrize("motion, params, field", [
    ("orbiting", dict(r=3.0), "motion"),
    ("static", dict(r=2.0), "r"),
    ("static", dict(r=float("nan")), "r"),
    ("static", dict(r="10"), "r"),
    ("static", dict(r=10.0, mass=2.0), "mass"),
    ("static", dict(), "r"),
    ("static", dict(r=10.0, speed=0.5), "speed"),
    ("free-fall", dict(r=R_MIN), "r"),
    ("free-fall", dict(r=10.0, mass=0.0), "mass"),
    ("free-fall-from", dict(r0=2.0), "r0"),
    ("circular", dict(r=3.0), "r"),
    ("parabolic", dict(r_periastron=4.0), "r_periastron"),
    ("hyperbolic", dict(r_periastron=3.0, v_infinity=0.9), "r_periastron"),
    ("hyperbolic", dict(r_periastron=3.5, v_infinity=0.47), "v_infinity"),
    ("hyperbolic", dict(r_periastron=6.0, v_infinity=1.0), "v_infinity"),
    ("hyperbolic", dict(r_periastron=6.0, v_infinity=0.0), "v_infinity"),
    ("geodesic", dict(energy=0.9, angular_momentum=4.0, r=10.0), "energy"),
    ("geodesic", dict(energy=-1.0, angular_momentum=0.0, r=10.0), "energy"),
    ("geodesic", dict(energy=1.0, angular_momentum=0.0, r=1.0, direction="out"), "direction"),
    ("geodesic", dict(energy=1.0, angular_momentum=0.0, r=10.0, direction="up"), "direction"),
    ("geodesic", dict(energy=1.0, angular_momentum=float("inf"), r=10.0), "angular_momentum"),
    ("geodesic", dict(energy=1.0, angular_momentum=0.0), "r"),
    ("uniform", dict(speed=1.0), "speed"),
    ("uniform", dict(speed=0.5, mass=1.0), "mass"),
])
def test_each_parameter_error_names_its_field(motion, params, field):
    """Bad input raises OrbitParameterError whose .field (and message prefix) names the parameter."""
    with pytest.raises(OrbitParameterError) as caught:
        make_trajectory(motion, **params)
    assert caught.value.field == field
    assert str(caught.value).startswith(f"{field}: ")


@pytest.mark.parametrize("motion, params, field", [
    # issue 11 item 2: OverflowError tracebacks (r ** 1.5, energy ** 2) on numbers the docs allowed
    ("free-fall", dict(r=1e300), "r"),
    ("free-fall-from", dict(r0=1e200), "r0"),
    ("circular", dict(r=1e200), "r"),
    ("geodesic", dict(energy=1e200, angular_momentum=0.0, r=10.0), "energy"),
    ("geodesic", dict(energy=1.0, angular_momentum=10 ** 400, r=10.0), "angular_momentum"),
    ("static", dict(r=10 ** 400), "r"),
    # issue 11 item 1: a periastron far beyond anything integrable hung in solve_ivp
    ("hyperbolic", dict(r_periastron=1e200, v_infinity=0.5), "r_periastron"),
    ("hyperbolic", dict(r_periastron=1e308, v_infinity=0.5), "r_periastron"),
    ("parabolic", dict(r_periastron=1e308), "r_periastron"),
    # issue 11 item 4: |v| rounded to 1 (a velocity error that named nothing)
    ("geodesic", dict(energy=1e10, angular_momentum=0.0, r=10.0), "energy"),
    ("hyperbolic", dict(r_periastron=6.0, v_infinity=0.9999999999999999), "v_infinity"),
    ("uniform", dict(speed=0.9999999999999999), "speed"),
])
def test_out_of_range_parameters_name_their_field(motion, params, field):
    with pytest.raises(OrbitParameterError) as caught:
        make_trajectory(motion, **params)
    assert caught.value.field == field


def test_documented_extremes_give_finite_states():
    """The largest documented radii, energies and |τ| (docs/physics.md) give finite states."""
    from relviz.physics.orbits import ENERGY_MAX, R_MAX, STATIC_R_MAX, TAU_LIMIT

    for trajectory in [StaticObserver(STATIC_R_MAX), RadialFreeFall(R_MAX), RadialFreeFallFromRest(R_MAX),
                       CircularOrbit(R_MAX), ParabolicOrbit(R_MAX), HyperbolicOrbit(R_MAX, 0.5),
                       GeodesicOrbit(ENERGY_MAX, 0.0, 10.0), GeodesicOrbit(1.0, 0.0, R_MAX)]:
        for tau in (max(trajectory.tau_min, -TAU_LIMIT), 0.0, min(trajectory.tau_max, TAU_LIMIT)):
            state = trajectory.state(tau)
            assert all(math.isfinite(x) for x in (state.r, state.phi, state.ur))
            assert np.all(np.isfinite(state.velocity_in_reference_frame()))


def test_bound_geodesic_folds_by_its_radial_period():
    """Issue 11 item 1: E = 0.97, L = 4 from r = 10 took 19 s at τ = 1e6 and > 400 s at 1e7. The
    orbit is periodic in r with period T = 2∫ dr/√(E² − V) and φ advances by Δφ = 2∫ (L/r²) dr/√(E² − V)
    per period (quadrature between the turning points): the state at τ is the state at τ − kT,
    integrated independently here, with φ + kΔφ."""
    energy, ang, r0 = 0.97, 4.0, 10.0
    _, r_peri, r_apo = sorted(np.roots(radial_cubic(energy, ang)).real)
    period = 2 * (proper_time_to_turning_point(energy, ang, r0, r_apo)
                  + proper_time_to_turning_point(energy, ang, r0, r_peri))
    sweep = 2 * (proper_time_to_turning_point(energy, ang, r0, r_apo, azimuth=True)
                 + proper_time_to_turning_point(energy, ang, r0, r_peri, azimuth=True))
    orbit = GeodesicOrbit(energy, ang, r0)
    ur0 = orbit.state(0.0).ur
    assert ur0 < 0

    def rhs(_t, y):
        r, ur, _ = y
        return [ur, -1 / r**2 + ang**2 / r**3 - 3 * ang**2 / r**4, ang / r**2]

    for tau in [0.3 * period, 2.5 * period, 1e6, 1e7, -1e7]:
        turns = math.floor(tau / period)
        rest = tau - turns * period
        y = solve_ivp(rhs, (0.0, rest), [r0, ur0, 0.0], **ODE).y[:, -1]
        state = orbit.state(tau)
        # the integrated period is good to ~2e-13 T (rtol 1e-12): after k periods the phase is off by
        # ~2e-13 |τ|, times |u^r| ≲ 0.2 in r and dφ/dτ ≲ 0.1 in φ
        slack = 1e-8 + 1e-13 * abs(tau)
        assert state.r == pytest.approx(y[0], abs=slack)
        assert state.phi == pytest.approx(y[2] + turns * sweep, abs=slack)


def radius_band_at_tau_max(orbit, energy, ang):
    """The largest r that τ_max's resolution leaves possible for r(τ_max), whose target is R_MIN.

    The plunge to R_MIN runs on its own clock from its r = 2 crossing (within π M), where scipy's
    event root is found to 2ε π (brentq stops within half its rtol = 4ε); τ_max is that clock's end
    plus the crossing's time, rounded, and state(τ_max) takes the clock back by a subtraction: each
    costs half an ulp of τ_max. Over Δτ = ulp(τ_max) + 2επ the orbit moves from R_MIN to the r with
    ∫_{R_MIN}^{r} dτ = Δτ; below R_MIN it could only reach 0.
    """
    resolution = math.ulp(orbit.tau_max) + 2 * np.finfo(float).eps * math.pi
    return brentq(lambda r: proper_time_between(energy, ang, R_MIN, r) - resolution, R_MIN, 2.0)


def test_orbits_that_climb_far_before_they_fall_reach_r_min():
    """Issue 11 item 4: E in [0.99999999, 1) at r = 10, L = 0 ("an orbit predicted to fall in did
    not"), a plunge from r = 1e8 and a capture from r = 1e5 ("Required step size …"): their times
    to R_MIN against closed forms and quadrature."""
    energy = 0.99999999
    orbit = GeodesicOrbit(energy, 0.0, 10.0, "out")
    # radial, E < 1: the cycloid from rest at r_a = 2/(1 − E²), τ = √(r_a³/8) (η + sin η) down to
    # r = r_a cos²(η/2). The apex is ill-conditioned: the integration's energy error (~1e-13 relative,
    # rtol 1e-12) moves r_a by 1e-13/(1 − E²) and τ by 1.5 times that
    apex = 2 / ((1 - energy) * (1 + energy))

    def from_apex(r):
        eta = 2 * math.acos(math.sqrt(r / apex))
        return math.sqrt(apex**3 / 8) * (eta + math.sin(eta))

    assert orbit.tau_max == pytest.approx(from_apex(10.0) + from_apex(R_MIN), rel=1.5e-12 / (1 - energy**2))
    # τ_max ≈ 1.1e12 has ulp 1.2e-4 M, over which the plunge at dr/dτ ≈ √(2/r) spans r ≈ 0 … 4e-3
    r_far = radius_band_at_tau_max(orbit, energy, 0.0)
    assert r_far == pytest.approx((R_MIN**1.5 + 1.5 * math.sqrt(2) * math.ulp(orbit.tau_max)) ** (2 / 3), rel=1e-2)
    assert 0.0 < orbit.state(orbit.tau_max).r <= r_far
    plunge = GeodesicOrbit(1.0, 0.0, 1e8)
    assert plunge.tau_max == pytest.approx((1e8**1.5 - R_MIN**1.5) / (1.5 * math.sqrt(2)), rel=1e-9)
    capture = GeodesicOrbit(1.0, 3.9, 1e5)
    assert capture.tau_max == pytest.approx(proper_time_between(1.0, 3.9, R_MIN, 1e5), rel=1e-9)
    # r(τ_max) is conditioned by τ_max's resolution (radius_band_at_tau_max): τ ≈ 1.5e7 has ulp
    # 1.9e-9 M, and at r ~ R_MIN this orbit falls at dr/dτ ≈ √(2L²/r³) ≈ 1.7e5, so the band is
    # R_MIN … 1.27 R_MIN (issue 23 item 6: 1.0617 R_MIN was measured, against a 2 % tolerance)
    r_far = radius_band_at_tau_max(capture, 1.0, 3.9)
    assert r_far == pytest.approx((R_MIN**2.5 + 2.5 * math.sqrt(2) * 3.9 * math.ulp(capture.tau_max)) ** 0.4, rel=1e-2)
    assert 0.0 < capture.state(capture.tau_max).r <= r_far


def test_unbound_orbits_far_out_in_time():
    """Issue 11 item 1/4: parabolic or hyperbolic τ = 1e20 ("`y` must contain only finite values"),
    free fall at τ = −1e308 ("r: must be > 0 (got inf)"): |τ| beyond TAU_LIMIT is refused naming tau;
    up to it, a hyperbolic orbit recedes at dr/dτ → √(E² − 1) = γ∞ v∞."""
    from relviz.physics.orbits import TAU_LIMIT

    hyperbolic = HyperbolicOrbit(10.0, 0.5)
    for tau in (TAU_LIMIT, -TAU_LIMIT):
        state = hyperbolic.state(tau)
        assert state.ur == pytest.approx(math.copysign(0.5 / math.sqrt(0.75), tau), rel=1e-6)
        assert state.r / abs(tau) == pytest.approx(0.5 / math.sqrt(0.75), rel=1e-3)
    for trajectory, tau in [(hyperbolic, 1e20), (ParabolicOrbit(10.0), 1e20), (RadialFreeFall(10.0), -1e308)]:
        with pytest.raises(OrbitParameterError) as caught:
            trajectory.state(tau)
        assert caught.value.field == "tau"


def test_states_too_close_to_the_horizon_to_represent_are_refused():
    """A static observer 1e-15 above the horizon has γ_ref = 1/√A ≈ 4e7: |v| = 1 in doubles."""
    with pytest.raises(OrbitParameterError) as caught:
        StaticObserver(2.0 + 4e-15).state(0.0)
    assert caught.value.field == "r"
    outgoing = GeodesicOrbit(1.0, 0.0, 2.5, "out")
    with pytest.raises(OrbitParameterError) as caught:
        outgoing.state(np.nextafter(outgoing.tau_min, 0.0))
    assert caught.value.field == "tau"


def test_proper_time_outside_the_range_names_tau():
    """States exist only in [tau_min, tau_max]: free fall ends at R_MIN, fall from rest starts at 0."""
    for trajectory, tau in [(RadialFreeFall(10.0), 1e3), (RadialFreeFallFromRest(10.0), -1.0),
                            (CircularOrbit(8.0), float("nan"))]:
        with pytest.raises(OrbitParameterError) as caught:
            trajectory.state(tau)
        assert caught.value.field == "tau"


def test_tau_at_radius_matches_the_closed_form_of_free_fall():
    """Falling from rest at infinity, τ(r0 → r1) = (r0^{3/2} − r1^{3/2}) / ((3/2)√2)."""
    from relviz.physics.orbits import OrbitParameterError, make_trajectory, tau_at_radius

    fall = make_trajectory("free-fall", r=30.0)
    for r1 in (10.0, 2.0, 0.01):
        expected = (30.0**1.5 - r1**1.5) / (1.5 * np.sqrt(2.0))
        assert tau_at_radius(fall, r1, direction=+1) == pytest.approx(expected, rel=1e-10)
    # before τ = 0 the fall came in from farther out: the same formula with r1 > r0
    assert tau_at_radius(fall, 100.0, direction=-1) == pytest.approx(-(100.0**1.5 - 30.0**1.5) / (1.5 * np.sqrt(2.0)),
                                                                       rel=1e-10)
    with pytest.raises(OrbitParameterError, match="^radius:"):
        tau_at_radius(make_trajectory("circular", r=8.0), 20.0)


def test_proper_time_span_of_each_kind_of_motion():
    """Issue 12 item 1: one τ span for the slider, the plots and lessons: none where τ changes
    nothing; an open end where r = FAR_FACTOR r(0) (closed form for free fall); bound motions
    ±BOUND_SPAN_TURNS Kepler periods; the excluded past-horizon end moved just inside."""
    from relviz.physics.orbits import BOUND_SPAN_TURNS, FAR_FACTOR, proper_time_span

    assert proper_time_span(StaticObserver(10.0)) is None
    assert proper_time_span(UniformMotion(0.5)) is None
    fall = RadialFreeFall(10.0)
    low, high = proper_time_span(fall)
    assert low == pytest.approx(-((FAR_FACTOR * 10.0) ** 1.5 - 10.0 ** 1.5) / (1.5 * math.sqrt(2.0)), rel=1e-10)
    assert high == fall.tau_max
    kepler = 2 * math.pi * 8.0 ** 1.5
    span = BOUND_SPAN_TURNS * kepler
    assert proper_time_span(CircularOrbit(8.0)) == pytest.approx((-span, span))
    outgoing = GeodesicOrbit(1.0, 0.0, 2.5, "out")
    low, high = proper_time_span(outgoing)
    assert outgoing.tau_min < low < outgoing.tau_min + 1e-5 and high == pytest.approx(far_tau(outgoing, 25.0))
    assert math.isfinite(outgoing.state(low).velocity_in_reference_frame()[0])


def far_tau(trajectory, radius):
    return brentq(lambda tau: trajectory.state(tau).r - radius, 0.0, 1e4)


def test_parabolic_sweep_closed_form_matches_the_integrated_orbit():
    """φ swept from r_far to the periastron (elliptic closed form) against the integrated orbit."""
    from relviz.physics.orbits import parabolic_sweep_from, tau_at_radius

    orbit = ParabolicOrbit(6.0)
    for r_far in (40.0, 1000.0):
        tau = tau_at_radius(orbit, r_far, direction=-1)
        assert -orbit.state(tau).phi == pytest.approx(math.radians(parabolic_sweep_from(6.0, r_far)), abs=1e-9)


@pytest.mark.parametrize("energy", [0.01, 1e-4])
def test_small_energy_inside_the_horizon_came_out_of_the_past_horizon(energy):
    """Traced back from r = 1.001, a geodesic with E ≪ 1 leaves the horizon, turns at
    r_t = 2/(1 − E²) (a step can jump over that excursion) and came out of the past horizon:
    tau_min against quadrature up to r_t and back down to 2 (it was an integration failure). It
    crosses r = 2 at |u^r| = E, so the integrated r's error (~1e-12 × r) moves that time by ~2e-12/E."""
    orbit = GeodesicOrbit(energy, 0.0, 1.001)
    r_turn = 2 / ((1 - energy) * (1 + energy))
    expected = (proper_time_to_turning_point(energy, 0.0, 1.001, r_turn)
                + proper_time_to_turning_point(energy, 0.0, 2.0, r_turn))
    assert -orbit.tau_min == pytest.approx(expected, rel=1e-9, abs=4e-12 / energy)
