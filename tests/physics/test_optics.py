"""What each switch changes (SPEC §4), checked on single rays against closed forms."""

import numpy as np
import pytest

from relviz.physics.optics import LocalObserver, trace
from relviz.physics.orbits import make_trajectory
from relviz.physics.rays import HORIZON, SKY, WHITE_HOLE, critical_look_angles
from relviz.physics.spacetime import CRITICAL_IMPACT_PARAMETER as BC
from relviz.physics.spacetime import infall_speed


def observer(motion, **params):
    state = make_trajectory(motion, **params).state(0.0)
    return LocalObserver(state.r, state.velocity_in_reference_frame())


def sphere(n=400, seed=0):
    """Random unit directions, plus the six axis directions (the sky is a narrow cone near r = 2)."""
    v = np.random.default_rng(seed).normal(size=(n, 3))
    return np.vstack([v / np.linalg.norm(v, axis=1, keepdims=True), np.eye(3), -np.eye(3)])


class Switches:
    def __init__(self, **off):
        for name in ("aberration", "doppler", "intensity", "lensing", "gravitational_shift", "amplification"):
            setattr(self, name, off.get(name, False) is not True)


@pytest.mark.parametrize("r", [30.0, 4.0, 3.0, 2.5, 2.0001])
def test_static_observer_sees_the_gravitational_blueshift_everywhere(r):
    """1 + z = √(1 − 2/r) for every ray from the sky (paper eq. 72, Figs. 6–7); no kinetic part."""
    rays = trace(observer("static", r=r), sphere())
    sky = rays.origin == SKY
    assert sky.any() and (~sky).any()
    assert rays.one_plus_z[sky] == pytest.approx(np.sqrt(1 - 2 / r), rel=1e-9)
    assert rays.one_plus_z_kin == pytest.approx(1.0, abs=1e-12)
    off = trace(observer("static", r=r), sphere(), Switches(gravitational_shift=True))
    assert off.one_plus_z[sky] == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("r", [30.0, 6.0, 4.0])
def test_circular_orbit_extreme_shifts(r):
    """Forward/backward 1 + z = √A √((1 ∓ v)/(1 ± v)), v = 1/√(r − 2) (eqs. 79–80; at r = 6: z = −0.529, +0.414)."""
    o = observer("circular", r=r)
    forward = o.direction_of_motion
    rays = trace(o, np.array([forward, -forward]))
    v, a = 1 / np.sqrt(r - 2), 1 - 2 / r
    assert rays.one_plus_z == pytest.approx(np.sqrt(a) * np.sqrt([(1 - v) / (1 + v), (1 + v) / (1 - v)]), rel=1e-12)
    around = trace(o, sphere(2000))
    sky = around.origin == SKY
    assert around.one_plus_z_kin[sky].min() >= np.sqrt((1 - v) / (1 + v)) - 1e-12


def test_free_fall_redshift_looking_away_reaches_two_at_the_horizon():
    """Falling from rest at infinity, light from straight behind has 1 + z = 1 + √(2/r): z = 1 at r = 2."""
    for r in [30.0, 4.0, 2.0, 1.0]:
        rays = trace(observer("free-fall", r=r), np.array([[1.0, 0.0, 0.0]]))
        assert rays.one_plus_z[0] == pytest.approx(1 + np.sqrt(2 / r), rel=1e-14)
        assert rays.origin[0] == SKY


def test_doppler_off_keeps_only_gravity_and_aberration_off_keeps_directions():
    o = observer("circular", r=6.0)
    n = sphere()
    no_doppler = trace(o, n, Switches(doppler=True))
    assert no_doppler.one_plus_z[no_doppler.origin == SKY] == pytest.approx(np.sqrt(2 / 3), rel=1e-12)
    flat_static = trace(o, n, Switches(aberration=True, lensing=True))
    assert flat_static.sky_direction == pytest.approx(n, abs=1e-12)  # directions as the static observer's
    # with aberration off the Doppler factor is that of light from n as seen in the static frame
    w = o.velocity_in_effects_frame
    gamma = 1 / np.sqrt(1 - w @ w)
    assert flat_static.one_plus_z_kin == pytest.approx(1 / (gamma * (1 + n @ w)), rel=1e-12)


def test_lensing_off_draws_no_silhouette_and_amplification_off_is_one():
    o = observer("static", r=3.0)
    n = sphere()
    assert (trace(o, n).origin == HORIZON).any()
    straight = trace(o, n, Switches(lensing=True))
    assert (straight.origin == SKY).all()
    assert straight.amplification == pytest.approx(1.0)  # a static observer: no aberration either
    assert (trace(o, n, Switches(amplification=True)).amplification == 1.0).all()


def test_maximal_extension_changes_only_past_horizon_rays():
    o = observer("static", r=5.0)
    n = sphere()
    collapse, maximal = trace(o, n, extension="collapse"), trace(o, n, extension="maximal")
    assert set(np.unique(maximal.origin[collapse.origin == HORIZON])) == {WHITE_HOLE}
    sky = collapse.origin == SKY
    assert maximal.phi_inf[sky] == pytest.approx(collapse.phi_inf[sky])


@pytest.mark.parametrize("r", [30.0, 3.0, 2.5])
def test_silhouette_of_a_static_observer_is_synge(r):
    """Bisect the look angle (from the hole) where the origin changes: Synge's sin α = 3√3 √A / r."""
    o = observer("static", r=r)
    lo, hi = 0.0, np.pi  # angle from the hole direction: black at lo, sky at hi
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        n = np.array([[-np.cos(mid), np.sin(mid), 0.0]])
        lo, hi = (mid, hi) if trace(o, n).origin[0] != SKY else (lo, mid)
    sin_alpha = min(BC * np.sqrt(1 - 2 / r) / r, 1.0)
    synge = np.arcsin(sin_alpha) if r >= 3 else np.pi - np.arcsin(sin_alpha)
    assert lo == pytest.approx(synge, abs=1e-12)


def test_free_fall_silhouette_is_the_aberrated_synge_silhouette():
    """The falling observer moves inward at s relative to the static one: cos δ_ff = (cos δ_s + s)/(1 + s cos δ_s)."""
    for r in [30.0, 6.0, 3.5]:
        sin_s = BC * np.sqrt(1 - 2 / r) / r
        cos_s = np.sqrt(1 - sin_s**2) if r > 3 else -np.sqrt(1 - sin_s**2)
        s = infall_speed(r)
        cos_ff = (cos_s + s) / (1 + s * cos_s)
        psi_a, _ = critical_look_angles(r)
        assert np.cos(np.pi - psi_a) == pytest.approx(cos_ff, abs=1e-12)


def test_uniform_motion_in_flat_space_is_special_relativity():
    """Flat space: φ∞ is the aberrated angle (eq. 65) and 1 + z = γ(1 − v cos α′) (eq. 66)."""
    v = 0.9
    o = LocalObserver(10.0, np.array([0.0, v, 0.0]), mass=0.0)
    alpha = np.linspace(0.01, np.pi - 0.01, 11)
    n = np.stack([np.sin(alpha), np.cos(alpha), 0 * alpha], -1)  # α′ from the motion e_t
    rays = trace(o, n)
    gamma = 1 / np.sqrt(1 - v * v)
    cos_source = rays.sky_direction[:, 1]
    assert cos_source == pytest.approx((np.cos(alpha) - v) / (1 - v * np.cos(alpha)), abs=1e-13)
    assert rays.one_plus_z == pytest.approx(gamma * (1 - v * np.cos(alpha)), rel=1e-13)
    assert (rays.origin == SKY).all()


def test_no_nan_reaches_a_ray_quantity_that_is_drawn():
    """Hard cases of SPEC §8: every sky ray has finite φ∞, 1 + z and f."""
    cases = [observer("static", r=3.0), observer("static", r=2.0001), observer("free-fall", r=2.0),
             observer("free-fall", r=2e-3), observer("circular", r=3.0001),
             LocalObserver(1e3, np.array([0.0, np.sqrt(1 - 1e-6), 0.0]))]
    for o in cases:
        for extension in ("collapse", "maximal"):
            rays = trace(o, sphere(3000, seed=5), extension=extension)
            from_sky = np.isin(rays.origin, [0, 1])
            for quantity in (rays.phi_inf, rays.one_plus_z, rays.amplification):
                assert np.isfinite(np.asarray(quantity)[from_sky]).all()


@pytest.mark.parametrize("v", [0.3, 0.5, 0.9])
def test_blueshifted_cap_boundaries_eqs_67_68(v):
    """Light is blueshifted for cos α′ > γv/(γ + 1) (eq. 67), i.e. cos α > −γv/(γ + 1) on the sky
    (the extracted eq. 68 reads −γ/(γ + 1): the factor v is missing)."""
    gamma = 1 / np.sqrt(1 - v * v)
    o = LocalObserver(10.0, np.array([0.0, v, 0.0]), mass=0.0)
    edge = gamma * v / (gamma + 1)
    alpha_obs = np.arccos(edge)
    n = np.array([[np.sin(alpha_obs), np.cos(alpha_obs), 0.0]])
    rays = trace(o, n)
    assert rays.one_plus_z[0] == pytest.approx(1.0, abs=1e-12)
    assert rays.sky_direction[0, 1] == pytest.approx(-gamma * v / (gamma + 1), abs=1e-12)
    inside = trace(o, np.array([[np.sin(alpha_obs - 0.01), np.cos(alpha_obs - 0.01), 0.0]]))
    assert inside.one_plus_z[0] < 1.0


def test_probe_at_the_far_critical_ray():
    """Issue 11 item 12: `relviz probe --observer static --r 6 --look 45` looks along ψ_b (b = 3√3
    on the far branch): φ∞ = 55.89° (the quadrature's), the direct image, a finite amplification."""
    from relviz.probe import probe
    from relviz.quadrature import mp_azimuth

    result = probe("static", 6.0, 45.0)
    assert result["origin"] == "sky" and result["image_order"] == 0
    assert result["phi_inf_deg"] == pytest.approx(np.degrees(mp_azimuth(6.0, np.radians(result["look_reference_deg"]))),
                                                  abs=1e-9)
    assert 0 < result["amplification"] < 1


def test_psi_p_at_gamma_3700_is_as_precise_as_the_rounding_of_v_allows():
    """Issue 23 item 5: the circular orbit at r = 3 + 2.2e-7 (γ ≈ 3700 relative to the free-fall
    frame P), rays from within 1e-7 rad of the motion to straight behind. The boost spreads the
    directions within ~1/γ of the motion, where the silhouette's edges are seen, over P's sky, so ψ_P
    there is conditioned by v's rounding: by the change of ψ_P when a component of the exact v moves
    by half its ulp (cond). ψ_P from View (γ from r, aberrate's n_⊥ and n·v̂ − |v| from n − v̂)
    against 50 digits of the exact orbit: within 4 cond on every ray, and the typical ray 100 times
    better (1 − |v| from r, not from v's components: measured 2.8 and 0.0014 cond; the old chain
    7.8 and 1.2)."""
    import mpmath as mp

    from relviz.physics.spacetime import aberrate
    from relviz.scene import Scene
    from relviz.view import View

    mp.mp.dps = 50
    r = 3.0 + 2.2e-7
    observer = View.from_scene(Scene.from_dict({"observer": {"motion": "circular", "r": r}})).observer
    v = observer.velocity
    exact_r = mp.mpf(r)
    energy, a = (exact_r - 2) / mp.sqrt(exact_r * (exact_r - 3)), 1 - 2 / exact_r
    gamma = energy / a  # u^r = 0: γ = E/A and v = (s E/A, L/r, 0)/γ
    exact_v = [mp.sqrt(2 / exact_r) * energy / a / gamma, exact_r / mp.sqrt(exact_r - 3) / exact_r / gamma, mp.mpf(0)]
    assert float(gamma) == pytest.approx(3692.7, rel=1e-4)

    def psi_p(n, v):
        n = [mp.mpf(float(x)) for x in n]
        n_length, speed = mp.sqrt(sum(x * x for x in n)), mp.sqrt(sum(x * x for x in v))
        n, v_hat = [x / n_length for x in n], [x / speed for x in v]
        g, along = 1 / mp.sqrt(1 - speed * speed), sum(x * y for x, y in zip(n, v_hat))
        m = [x + ((g - 1) * along - g * speed) * y for x, y in zip(n, v_hat)]
        return mp.atan2(mp.sqrt(m[1] ** 2 + m[2] ** 2), m[0])

    rng = np.random.default_rng(5)
    theta = np.geomspace(1e-7, np.pi, 120)
    around = rng.uniform(0.0, 2.0 * np.pi, theta.size)
    v_hat = v / np.linalg.norm(v)
    e1 = np.cross(v_hat, [0.0, 0.0, 1.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(v_hat, e1)
    n = (np.cos(theta)[:, None] * v_hat + (np.sin(theta) * np.cos(around))[:, None] * e1
         + (np.sin(theta) * np.sin(around))[:, None] * e2)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    n_p = aberrate(n, v, observer.gamma)[0]
    psi = np.arctan2(np.linalg.norm(n_p[:, 1:], axis=-1), n_p[:, 0])
    assert np.array_equal(psi, trace(observer, n).psi)  # what the renderer's reference traces
    ratios = []
    for ray, value in zip(n, psi):
        exact = psi_p(ray, exact_v)
        cond = max(abs(float(psi_p(ray, [x + sign * mp.mpf(float(np.spacing(float(x)))) / 2 if k == i else x
                                          for k, x in enumerate(exact_v)]) - exact))
                   for i in range(2) for sign in (1, -1))
        ratios.append(abs(float(value - exact)) / max(cond, float(np.spacing(float(exact)))))
    assert max(ratios) < 4.0
    assert np.median(ratios) < 0.01
