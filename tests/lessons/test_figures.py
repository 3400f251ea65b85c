"""The paper's figures: each sidecar's key numbers against closed forms and quadratures computed
here, and ``relviz figures --only`` writing PNG + sidecar at a tiny size."""

import json
import math
import warnings

import numpy as np
import pytest
from PIL import Image
from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq

from relviz.cli import main
from relviz.figures import FIGURES, build_figure
from relviz.scene import Scene

SQRT27 = 3.0 * math.sqrt(3.0)


@pytest.fixture(scope="module")
def numbers():
    """Every figure's sidecar numbers (no rendering), through JSON as written."""
    return {n: json.loads(json.dumps(build_figure(n, (64, 48)).sidecar()))["numbers"] for n in FIGURES}


def free_fall_edge(r):
    """Look angle of the free-falling observer's silhouette edge, where b = r sin ψ/(1 + s cos ψ) = 3√3.

    Squared, (r² + 27 s²) c² + 54 s c + 27 − r² = 0 in c = cos ψ (roots with E = 1 + s c > 0). Outside
    r = 3 the edge is the larger ψ (between the two, rays turn at a periastron and come from the sky);
    inside, the smaller (beyond it, rays come from the horizon)."""
    s = math.sqrt(2.0 / r)
    roots = np.roots([r * r + 27.0 * s * s, 54.0 * s, 27.0 - r * r]).real
    valid = [c for c in roots if -1.0 <= c <= 1.0 and 1.0 + s * c > 1e-12]
    return math.acos(min(valid) if r > 3.0 else max(valid))


def synge(r):
    """A static observer's silhouette radius: sin α = 3√3 √(1 − 2/r)/r, beyond 90° inside r = 3."""
    alpha = math.asin(min(1.0, SQRT27 * math.sqrt(1.0 - 2.0 / r) / r))
    return alpha if r >= 3.0 else math.pi - alpha


def static_sky_azimuth(r, alpha):
    """φ∞ by quadrature of the ray a static observer at r sees at α < 90° from the hole: it moves
    outward after its periastron u_t, so φ∞ = 2∫_0^{u_t} du/√G − ∫_0^{1/r} du/√G, G = 2u³ − u² + 1/b²,
    b = r sin α/√(1 − 2/r). With G = (u − u_t) Q(u) and u = u_t − x², the first is ∫ 2 dx/√(−Q)."""
    b = r * math.sin(alpha) / math.sqrt(1.0 - 2.0 / r)
    g = lambda u: 2.0 * u**3 - u * u + 1.0 / b**2  # noqa: E731
    u_t = brentq(g, 0.0, 1.0 / 3.0, xtol=1e-17, rtol=1e-15)
    q = lambda u: 2.0 * u * u + (2.0 * u_t - 1.0) * u + 2.0 * u_t * u_t - u_t  # noqa: E731
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IntegrationWarning)
        inner = quad(lambda x: 2.0 / math.sqrt(-q(u_t - x * x)), 0.0, math.sqrt(u_t), limit=500,
                     epsabs=1e-14, epsrel=1e-13)[0]
        seen = quad(lambda u: 1.0 / math.sqrt(g(u)), 0.0, 1.0 / r, epsabs=1e-14, epsrel=1e-13)[0]
    return 2.0 * inner - seen


def static_ring(r, phi_inf):
    """Angle from the hole of the ring where a static observer at r sees sky azimuth φ∞."""
    edge = synge(r)
    return brentq(lambda a: static_sky_azimuth(r, a) - phi_inf, edge * (1 + 1e-13), math.pi / 2, xtol=1e-16)


def parabolic_sweep(r_p, r_far):
    """Azimuth (deg) an E = 1 orbit sweeps from r_far to periastron: ∫ du/√P, P = 2u³ − u² + 2u/L²,
    L² = 2r_p²/(r_p − 2), u_p = 1/r_p a root. With u = u_p − x², P = (u_p − x²) x² (1 − 4u_p + 2x²)."""
    u_p = 1.0 / r_p
    upper = math.sqrt(u_p - (0.0 if math.isinf(r_far) else 1.0 / r_far))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IntegrationWarning)
        sweep = quad(lambda x: 2.0 / math.sqrt((u_p - x * x) * (1.0 - 4.0 * u_p + 2.0 * x * x)), 0.0, upper,
                     limit=500, epsabs=1e-13, epsrel=1e-13)[0]
    return math.degrees(sweep)


def deg(x):
    return math.degrees(x)


# -- the numbers ---------------------------------------------------------------------------------

def test_fig1_silhouette_radius_of_the_free_falling_observer(numbers):
    assert numbers[1]["silhouette_angular_radius_deg"] == pytest.approx(deg(math.pi - free_fall_edge(30.0)),
                                                                        abs=1e-9)


def test_fig2_aberration_of_the_view_edges_and_the_poles(numbers):
    n = numbers[2]
    expected = [2 * deg(math.acos((math.cos(math.pi / 4) - v) / (1 - v * math.cos(math.pi / 4)))) for v in n["speeds"]]
    assert n["sky_between_vertical_edges_deg"] == pytest.approx(expected, abs=1e-9)
    assert [round(x, 1) for x in expected] == [90.0, 117.8, 158.6, 244.1]  # the paper's caption
    assert n["poles_separation_at_fastest_deg"] == pytest.approx(2 * deg(math.acos(0.9)), abs=1e-9)


@pytest.mark.parametrize("figure", [3, 4, 5])
def test_figs3_to_5_shifts_at_half_the_speed_of_light(numbers, figure):
    n = numbers[figure]
    v = n["speed"]
    assert n["one_plus_z_front"] == pytest.approx(math.sqrt((1 - v) / (1 + v)), rel=1e-12)
    assert n["one_plus_z_rear"] == pytest.approx(math.sqrt((1 + v) / (1 - v)), rel=1e-12)
    assert n["one_plus_z_side"] == pytest.approx(1 / math.sqrt(1 - v * v), rel=1e-12)  # looking at 90°: γ
    assert n["intensity_factor_front"] == pytest.approx(9.0, rel=1e-12)
    assert n["intensity_factor_rear"] == pytest.approx(1 / 9.0, rel=1e-12)
    c = math.cos(math.pi / 4)
    assert n["sky_across_front_view_deg"] == pytest.approx(2 * deg(math.acos((c - v) / (1 - v * c))), abs=1e-9)
    rear_edge = deg(math.acos((-c - v) / (1 + v * c)))  # the rear view's edges look 135° from the motion
    assert n["sky_across_rear_view_deg"] == pytest.approx(2 * (180 - rear_edge), abs=1e-9)


def test_fig6_blueshift_synge_radius_and_einstein_ring(numbers):
    n = numbers[6]
    assert n["z"] == pytest.approx(math.sqrt(1 - 2 / 30) - 1, abs=1e-14)
    assert round(n["z"], 4) == -0.0339  # the paper's caption
    assert n["silhouette_angular_radius_deg"] == pytest.approx(deg(synge(30.0)), abs=1e-10)
    assert n["einstein_ring_deg"] == pytest.approx(deg(static_ring(30.0, math.pi)), rel=1e-8)


def test_fig7_blueshift_and_silhouettes_of_static_observers_down_to_2_5(numbers):
    n = numbers[7]
    assert n["z"] == pytest.approx([math.sqrt(1 - 2 / r) - 1 for r in n["r"]], abs=1e-14)
    assert [round(z, 3) for z in n["z"]] == [-0.293, -0.423, -0.553]  # the paper's caption
    assert n["silhouette_angular_radius_deg"] == pytest.approx([deg(synge(r)) for r in n["r"]], abs=1e-9)
    assert n["silhouette_diameter_deg"][1] == pytest.approx(180.0, abs=1e-9)  # half the sky at r = 3


def test_fig8_the_two_amplified_rings(numbers):
    n = numbers[8]
    assert n["einstein_ring_deg"] == pytest.approx(deg(static_ring(30.0, math.pi)), rel=1e-8)
    assert n["second_ring_deg"] == pytest.approx(deg(static_ring(30.0, 2 * math.pi)), rel=1e-10)


def test_fig9_the_star_behind_the_hole_is_imaged_on_both_sides_of_the_ring(numbers):
    n = numbers[9]
    assert n["star_from_behind_the_hole_deg"] < 0.5
    outside, inside = n["image_from_hole_deg"]
    assert outside > n["einstein_ring_deg"] > inside
    assert min(n["image_amplification"]) > 10.0


def test_fig10_ghost_images_lie_next_to_the_third_ring(numbers):
    """Images 3 and 4 have φ∞ = 3π ∓ β: about 37″ outside the edge, where the 3π ring is."""
    ring = deg(static_ring(30.0, 3 * math.pi)) - deg(synge(30.0))
    assert numbers[10]["image_outside_edge_arcsec"] == pytest.approx([ring * 3600] * 2, rel=0.03)


def test_fig11_ring_radii_by_quadrature_and_their_ratio_e_to_the_minus_pi(numbers):
    n = numbers[11]
    edge = synge(30.0)
    for k in range(4):
        expected = (static_ring(30.0, (k + 1) * math.pi) - edge) * 180 * 3600 / math.pi
        assert n["ring_outside_edge_arcsec"][k] == pytest.approx(expected, rel=1e-7)
    assert n["ring_ratio_to_previous"][-3:] == pytest.approx([math.exp(-math.pi)] * 3, rel=1e-4)
    assert n["float32_look_angle_ulp_arcsec"] > n["image_order_band_arcsec"]["5"] / 4


def test_fig12_circular_orbit_speeds_and_shifts(numbers):
    n = numbers[12]
    assert n["speed_relative_to_static"] == pytest.approx([1 / math.sqrt(r - 2) for r in n["r"]], rel=1e-12)
    assert round(n["speed_relative_to_static"][0], 3) == 0.189
    assert n["z_front_at_6"] == pytest.approx(math.sqrt(2) / 3 - 1, abs=1e-12)
    assert n["z_rear_at_6"] == pytest.approx(math.sqrt(2) - 1, abs=1e-12)


def test_fig13_zoom_whirl_speeds_and_the_azimuth_swept(numbers):
    n = numbers[13]
    r_p = n["r_periastron"]
    v_per = math.sqrt(2 / r_p)
    assert n["speed_relative_to_static"][1] == pytest.approx(v_per, rel=1e-10)
    assert n["distant_observer_speed_at_periastron"] == pytest.approx(v_per * math.sqrt(1 - 2 / r_p), rel=1e-10)
    assert n["far_r"] == pytest.approx(40.0, rel=1e-9)
    assert n["azimuth_swept_deg"] == pytest.approx(parabolic_sweep(r_p, n["far_r"]), abs=1e-6)
    for far, sweep in n["azimuth_swept_from_r_deg"].items():
        assert sweep == pytest.approx(parabolic_sweep(r_p, float(far)), abs=1e-6)
    assert parabolic_sweep(n["periastron_for_831_deg_from_infinity"], math.inf) == pytest.approx(831.0, abs=1e-4)


@pytest.mark.parametrize("figure, r_p", [(14, 3.5), (15, 3.1)])
def test_figs14_15_hyperbolic_threshold_and_periastron_speed(numbers, figure, r_p):
    n = numbers[figure]
    threshold = math.sqrt(4 - r_p) / (r_p - 2)
    assert n["threshold_v_infinity"] == pytest.approx(threshold, rel=1e-14)
    assert threshold < n["v_infinity"] <= threshold + 1e-3
    energy2 = 1 / (1 - n["v_infinity"] ** 2)  # at periastron v = √(1 − A/E²) relative to static
    assert n["speed_relative_to_static"][1] == pytest.approx(math.sqrt(1 - (1 - 2 / r_p) / energy2), rel=1e-9)
    assert n["far_tau"] == pytest.approx(numbers[13]["far_tau"])


def test_fig16_plunge_silhouette_and_redshift(numbers):
    n = numbers[16]
    assert n["silhouette_diameter_at_horizon_deg"] == pytest.approx(2 * deg(math.acos(23 / 31)), abs=1e-9)
    assert round(n["silhouette_diameter_at_horizon_deg"], 1) == 84.2  # not the paper's 82.1
    assert n["silhouette_diameter_deg"] == pytest.approx([2 * deg(math.pi - free_fall_edge(r)) for r in n["r"]],
                                                         abs=1e-8)
    toward_zero = list(n["silhouette_diameter_toward_r0_deg"].values())
    assert toward_zero == sorted(toward_zero) and 179.99 < toward_zero[-1] < 180.0
    assert n["max_one_plus_z_at_horizon"] == pytest.approx(1 + math.sqrt(2 / 2), abs=1e-12)


# -- the marks and what the panels show ----------------------------------------------------------

MARK_PANEL_SIZE = (320, 240)


@pytest.fixture(scope="module")
def render(offscreen_gl):
    """render(scene, (w, h)) → sRGB8 with the GL renderer (one context at a time)."""
    from relviz.figures.output import SizedRenderer

    draw = SizedRenderer()
    yield draw
    draw.close()


@pytest.fixture(scope="module")
def marked():
    """Figs. 9, 10, 12 and 14 at the test's panel size, their marks keyed by label."""
    figures = {n: build_figure(n, MARK_PANEL_SIZE) for n in (9, 10, 12, 14)}
    return figures, {n: {m["label"]: m for m in f.sidecar()["marks"]} for n, f in figures.items()}


def brightest_near(image, x, y, reach=3):
    """Position (px, pixel centres) and level of the brightest pixel within `reach` of (x, y), and
    the median level of the ring 6–10 px around it."""
    level = image.astype(float).mean(axis=-1)
    h, w = level.shape
    gy, gx = np.mgrid[0:h, 0:w] + 0.5
    d = np.hypot(gx - x, gy - y)
    near = np.where(d <= reach, level, -1.0)
    j = np.unravel_index(np.argmax(near), near.shape)
    ring = level[(d >= 6) & (d <= 10)]
    return (gx[j], gy[j]), level[j], float(np.median(ring))


@pytest.mark.parametrize("number", [9, 10, 12, 14])
def test_each_star_mark_sits_on_its_rendered_blob(number, marked, render):
    """Every marked star image is where the renderer draws a blob: the brightest pixel within 3 px
    of the mark is within 1.5 px of it and stands out from the sky around it."""
    from relviz.figures.output import render_panel

    figures, _ = marked
    figure = figures[number]
    size = figure.view_size or MARK_PANEL_SIZE
    images = [render_panel(panel, render, size) for panel in figure.panels]
    stars = [m for m in figure.marks if "hip" in m]
    assert stars
    for mark in stars:
        x, y = mark["x"] * size[0], mark["y"] * size[1]
        (bx, by), peak, around = brightest_near(images[mark["panel"]], x, y)
        assert math.hypot(bx - x, by - y) <= 1.5, mark["label"]
        assert peak > around + 25, mark["label"]


def test_fig9_marks_are_placed_as_the_caption_says(marked, numbers):
    """α and β Cen and γ Cru in the upper left quadrant, the SMC in the lower left, α Car on the
    right; Sirius only by its image inside the Einstein ring; HD 49359's two images on the ring."""
    figures, marks = marked
    m = marks[9]
    for star in ("alpha Cen", "beta Cen", "gamma Cru"):
        assert m[star]["x"] < 0.5 and m[star]["y"] < 0.5, star
    assert m["SMC"]["x"] < 0.5 < m["SMC"]["y"]
    assert m["alpha Car"]["x"] > 0.75
    assert "Sirius" not in m and "Sirius (image 2)" in m
    # on the screen (stereographic, 90° across): the ring at angle a from the centre is at
    # tan(a/2)/tan(22.5°) half-widths; the ring's radius from the test's quadrature
    ring = math.tan(static_ring(30.0, math.pi) / 2) / math.tan(math.radians(22.5)) / 2
    radius = lambda mark: math.hypot(mark["x"] - 0.5, mark["y"] - 0.5)  # noqa: E731 (square view)
    assert radius(m["Sirius (image 2)"]) < ring
    for label in ("HD 49359", "HD 49359 (image 2)"):
        assert radius(m[label]) == pytest.approx(ring, rel=0.02)
    for star in ("alpha Cen", "beta Cen", "gamma Cru", "alpha Car"):
        assert radius(m[star]) > ring > radius(m[f"{star} (image 2)"])


def test_fig12_orion_lower_left_taurus_bottom_centre_ursa_major_upper_right(marked):
    _, marks = marked
    m = marks[12]
    for star in ("Betelgeuse (Ori)", "Bellatrix (Ori)", "Alnilam (Ori)"):
        assert m[star]["panel"] == 0 and m[star]["x"] < 0.5 < m[star]["y"], star
    for star in ("Aldebaran (Tau)", "Elnath (Tau)"):
        assert m[star]["panel"] == 0 and 1 / 3 < m[star]["x"] < 2 / 3 and m[star]["y"] > 2 / 3, star
    for star in ("Dubhe (UMa)", "Merak (UMa)", "Alioth (UMa)", "Mizar (UMa)", "Alkaid (UMa)"):
        assert m[star]["panel"] == 1 and m[star]["x"] > 0.5 > m[star]["y"], star


def test_fig14_the_hole_is_below_the_brightest_central_star(marked):
    """"barely visible (below the brightest central, orange star)": in the far view the brightest
    star image in the central third is the marked one (Betelgeuse), straight above the hole."""
    from relviz.figures.geometry import screen_fractions, shown
    from relviz.physics.optics import E_R
    from relviz.render.stars import star_sprites
    from relviz.view import View

    figures, marks = marked
    view = View.from_scene(figures[14].panels[0].scene)
    x, y, _ = screen_fractions(view, shown(view, -E_R), MARK_PANEL_SIZE)
    star = marks[14]["Betelgeuse"]
    assert abs(star["x"] - x[0]) < 0.02 and 0.05 < y[0] - star["y"] < 0.25
    sprites = star_sprites(view, *MARK_PANEL_SIZE)
    at = sprites.position / MARK_PANEL_SIZE
    central = np.flatnonzero(np.all(np.abs(at - 0.5) < 1 / 6, axis=1))
    brightest = central[np.argmax(sprites.flux[central].sum(axis=1))]
    assert at[brightest] == pytest.approx([star["x"], star["y"]], abs=1e-4)  # marks keep 5 decimals


def test_fig11_third_view_shows_the_first_ghost_of_the_disc_as_a_large_band(render):
    """Fig. 11's caption: "In the 3rd view, one sees the first ghost image as a large band". The
    order-1 image of the Galactic equator crosses the 3rd view's middle, between the rings φ∞ = 2π
    and π (the test's quadrature: it is an image of order 1), and the rendered view is brightest
    there above the ring 2π: a band over 5 % of the height at half its peak, the sky above it dark."""
    from relviz.figures.builders import galactic
    from relviz.figures.geometry import angle_between, images_of, screen_fractions, shown
    from relviz.physics.optics import E_R
    from relviz.view import View

    figure = build_figure(11, MARK_PANEL_SIZE)
    w, h = MARK_PANEL_SIZE
    third = figure.panels[2].scene
    view = View.from_scene(third)
    plane = np.array([galactic(longitude, 0.0) for longitude in np.arange(0.0, 360.0, 0.01)])
    ghosts = images_of(view, plane, 1)
    x, y, inside = screen_fractions(view, ghosts, MARK_PANEL_SIZE)
    middle = inside & (np.abs(x - 0.5) < 0.02)
    assert middle.any()
    band_row = float(np.mean(y[middle])) * h
    from_hole = deg(float(np.mean(angle_between(ghosts[middle], shown(view, -E_R)))))
    assert deg(static_ring(30.0, 2 * math.pi)) < from_hole < deg(static_ring(30.0, math.pi))
    # the ring 2π's row: the band's rows are above it (its distance outside the edge, scaled by the view)
    edge_row = 0.75 * h  # the zooms put the edge a quarter of the height below the centre
    ring_row = edge_row - ((static_ring(30.0, 2 * math.pi) - synge(30.0))
                           / math.radians(figure.numbers["fov_deg"][2]) * w)
    profile = render(third, MARK_PANEL_SIZE).astype(float).mean(axis=-1)[:, w // 4: 3 * w // 4].mean(axis=1)
    order_1 = profile[: int(ring_row)]
    bright = np.flatnonzero(order_1 > order_1.max() / 2)
    assert abs(bright.mean() + 0.5 - band_row) < 0.03 * h
    assert bright.size > 0.05 * h and np.all(np.diff(bright) == 1)
    assert order_1[: int(0.15 * h)].mean() < 0.1 * order_1.max()


@pytest.mark.parametrize("roll", [0.0, 90.0, -37.0])
def test_aimed_views_look_where_they_are_aimed_whatever_the_roll(roll):
    from relviz.figures.geometry import aimed
    from relviz.view import View

    base = Scene.from_dict({"observer": {"motion": "static", "r": 30.0}, "camera": {"look": "hole", "roll": roll}})
    target = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    view = View.from_scene(aimed(base, target))
    assert view.camera_basis[:, 2] == pytest.approx(target, abs=1e-12)
    assert view.scene.camera.roll == roll


def test_fig8_zoom_resolves_the_second_amplification_region(render, numbers):
    """Across the ring φ∞ = 2π (the zoom's centre, the ring seen from the upper left), the
    checkerboard times f is brightest at the ring, a band several pixels wide, and far dimmer 8″
    away on either side: a region, not a one-pixel line."""
    figure = build_figure(8, MARK_PANEL_SIZE)
    zoom = figure.panels[2].scene
    size = (160, 160)
    level = render(zoom, size).astype(float).mean(axis=-1)
    field = figure.numbers["second_ring_field_arcsec"]
    # the ring crosses the centre along 45°: sample the profile across it along the 135° diagonal
    steps = np.arange(-70, 71)
    profile = level[80 - steps, 80 - steps]  # from the lower right (the edge's side) to the upper left
    arcsec = steps * math.sqrt(2) * field / size[0]
    top = profile.max()
    assert abs(arcsec[np.argmax(profile)]) < 0.5
    bright = arcsec[profile > (top + profile.min()) / 2]
    assert bright.max() - bright.min() > 6 * math.sqrt(2) * field / size[0]  # wider than 6 pixel steps
    assert profile[np.abs(arcsec) > 8].max() < 0.5 * top


# -- the command -----------------------------------------------------------------------------------

def test_figures_command_writes_png_and_sidecar(tmp_path, capsys, offscreen_gl):
    assert main(["figures", "--only", "1,2,9,16", "--size", "64x48", "--out", str(tmp_path)]) == 0
    for number in (1, 2, 9, 16):
        sidecar = json.loads((tmp_path / f"fig{number:02d}.json").read_text())
        assert sidecar["figure"] == number and sidecar["numbers"]
        with Image.open(tmp_path / f"fig{number:02d}.png") as image:
            assert image.width >= 64 and image.height >= 48
            assert json.loads(image.text["relviz-figure"]) == sidecar
        for panel in sidecar["panels"]:
            assert Scene.from_dict(panel["scene"]).to_dict() == panel["scene"]
    assert len(json.loads((tmp_path / "fig02.json").read_text())["panels"]) == 4
    assert "fig16.png" in capsys.readouterr().out
    # Fig. 9 is drawn at twice the size: the figures after it are the same as drawn alone
    alone = tmp_path / "alone"
    assert main(["figures", "--only", "16", "--size", "64x48", "--out", str(alone)]) == 0
    assert np.array_equal(np.asarray(Image.open(alone / "fig16.png")), np.asarray(Image.open(tmp_path / "fig16.png")))


@pytest.mark.parametrize("argv, named", [
    (["figures", "--only", "17"], "only"),
    (["figures", "--only", "two"], "only"),
    (["figures", "--size", "64by48"], "size"),
])
def test_bad_figures_arguments_are_one_line_naming_the_argument(argv, named, capsys, tmp_path):
    assert main(argv + ["--out", str(tmp_path)]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and f"{named}:" in error[0]


# -- what the panels show as their captions say ----------------------------------------------------

def silhouette_edge_rows(view, size, columns):
    """Screen rows (px) where the static observer's silhouette edge crosses the given columns (px):
    the circle of Synge radius round the hole −e_r (the test's own closed form), projected."""
    from relviz.figures.geometry import screen_fractions
    from relviz.physics.optics import E_R

    alpha = synge(view.observer.r)
    hole = -E_R
    a = np.array([0.0, 1.0, 0.0])  # two unit vectors across −e_r = (−1, 0, 0)
    b = np.cross(hole, a)
    t = np.linspace(0.0, 2 * np.pi, 200001)
    rim = math.cos(alpha) * hole + math.sin(alpha) * (np.cos(t)[:, None] * a + np.sin(t)[:, None] * b)
    x, y, inside = screen_fractions(view, rim, size)
    x, y = x[inside] * size[0], y[inside] * size[1]
    order = np.argsort(x)
    return np.interp(columns, x[order], y[order])


def test_fig7_silhouette_edge_convex_at_4_straight_at_3_concave_at_2_5(render):
    """Fig. 7's caption: at r = 3 "the silhouette spreads over a half sphere"; below it "no longer
    looks convex, but concave". Seen 90° from the hole (below the view), the edge's middle is higher
    than its sides at r = 4 (the black region bulges up, convex), level at r = 3 and lower at 2.5;
    the rendered edge (the first black row from the top in each column) follows the closed form."""
    from relviz.view import View

    figure = build_figure(7, MARK_PANEL_SIZE)
    h = MARK_PANEL_SIZE[1]
    columns = np.array([60, 160, 260]) + 0.5  # pixel centres
    sagittas = []
    for panel in figure.panels:
        view = View.from_scene(panel.scene)
        rows = silhouette_edge_rows(view, MARK_PANEL_SIZE, columns)
        sagittas.append(np.mean(rows[[0, 2]]) - rows[1])  # > 0: the middle is higher (smaller y)
        level = render(panel.scene, MARK_PANEL_SIZE).astype(float).max(axis=-1)
        for column, row in zip(columns.astype(int), rows):
            black = np.flatnonzero(level[:, column] < 8)
            assert black.size and abs(black[0] - row) <= 1.5, (panel.label, column)
    assert sagittas[0] > 0.02 * h
    assert abs(sagittas[1]) < 1e-6 * h
    assert sagittas[2] < -0.02 * h
    assert figure.numbers["edge_shape"] == ["convex", "straight", "concave"]


@pytest.mark.parametrize("number", [9, 10, 11, 12, 14, 15])
def test_every_mark_is_labelled_inside_its_panel_clear_of_the_others(number):
    """At the figures' own size every circled object has its label, the label's box lies inside
    the panel and covers no other label, no circle and not the panel's corner tag."""
    from relviz.figures.builders import DEFAULT_PANEL_SIZE
    from relviz.figures.output import _overlap, mark_style, place_labels, tag_box

    figure = build_figure(number)
    size, text_height = figure.view_size or DEFAULT_PANEL_SIZE, DEFAULT_PANEL_SIZE[1]
    radius = mark_style(text_height)[0]
    for index, panel in enumerate(figure.panels):
        marks = [m for m in figure.marks if m["panel"] == index]
        tag = tag_box(panel.label, text_height)
        boxes = place_labels(marks, size, text_height, [tag])
        assert len(boxes) == len(marks)
        circles = [(m["x"] * size[0] - radius, m["y"] * size[1] - radius, m["x"] * size[0] + radius,
                    m["y"] * size[1] + radius) for m in marks]
        for i, box in enumerate(boxes):
            assert 0 <= box[0] < box[2] <= size[0] and 0 <= box[1] < box[3] <= size[1], marks[i]["label"]
            others = boxes[:i] + boxes[i + 1:] + circles + [tag]
            assert all(_overlap(box, other) == 0 for other in others), marks[i]["label"]


def test_titles_keep_each_number_with_its_unit():
    """No figure title, wrapped to its figure's width, leaves a lone word or a unit (M, c) at the
    start of a line (Fig. 12's "… 30 M and 6 / M")."""
    from relviz.figures.output import title_lines

    for number in FIGURES:
        lines = title_lines(build_figure(number))
        assert all(len(line.split()) > 1 for line in lines), (number, lines)
        assert not any(line.split()[0].rstrip(",.") in ("M", "c") for line in lines[1:]), (number, lines)


def test_fig10_is_rolled_as_fig9_the_ghosts_on_the_level_segment_of_the_first_two_images():
    """Fig. 10's caption: the two ghosts "lie within the segment joining the previous two images",
    which Fig. 9 (rolled 90°) draws level through the hole. Each zoom keeps that roll: seen from the
    panel's centre (its ghost), HD 49359's first two images and the hole lie level, left or right."""
    from relviz.figures.builders import HIP_BEHIND_HOLE, _behind_the_hole
    from relviz.figures.geometry import shown
    from relviz.physics.optics import E_R
    from relviz.view import View

    figure = build_figure(10, MARK_PANEL_SIZE)
    for panel in figure.panels:
        view = View.from_scene(panel.scene)
        assert panel.scene.camera.roll == build_figure(9, MARK_PANEL_SIZE).panels[0].scene.camera.roll
        _, images = _behind_the_hole(view, (0, 1))
        for direction in [*images, shown(view, -E_R)]:
            right, up, _ = view.camera_basis.T @ direction
            assert abs(up) < 1e-3 * abs(right), (panel.label, right, up)
    assert figure.marks[0]["label"] == "HD 49359 (image 3)" and HIP_BEHIND_HOLE == figure.marks[0]["hip"]


def test_fig9_outlines_the_lmc_as_the_lensed_u_shaped_arcs_it_is_drawn_as(marked, render):
    """Fig. 9's caption: "the Large Magellanic cloud being the very large U-shaped structure above
    and below the black hole silhouette". Both LMC images are outlined (the images of a 5° disc
    round its centre), each an arc round the hole (the view's centre): more than 45° of position
    angle, its length along the ring over three times its radial width; the rendered sky inside each
    outline is brighter (median) than the ring of the same radii outside it, by a fifth."""
    from matplotlib.path import Path

    from relviz.figures.output import render_panel

    figures, marks = marked
    figure = figures[9]
    w, h = figure.view_size
    level = render_panel(figure.panels[0], render, (w, h)).astype(float).mean(axis=-1)
    gy, gx = np.mgrid[0:h, 0:w] + 0.5
    radius = np.hypot(gx - w / 2, gy - h / 2)
    above = []
    for label in ("LMC", "LMC (image 2)"):
        rim = np.array(marks[9][label]["outline"]) * (w, h)
        r = np.hypot(rim[:, 0] - w / 2, rim[:, 1] - h / 2)
        angles = np.unwrap(np.arctan2(h / 2 - rim[:, 1], rim[:, 0] - w / 2))
        assert math.degrees(np.ptp(angles)) > 45.0, label
        assert np.ptp(angles) * r.mean() > 3 * np.ptp(r), label
        inside = Path(rim).contains_points(np.c_[gx.ravel(), gy.ravel()]).reshape(h, w)
        ring = (radius >= r.min()) & (radius <= r.max()) & ~inside
        assert np.median(level[inside]) > 1.2 * np.median(level[ring]), label
        above.append(marks[9][label]["y"] < 0.5)
    assert sorted(above) == [False, True]  # one image below the hole, one above


def test_fig14_far_silhouette_is_drawn_as_wide_as_its_sidecar_says(marked, render):
    """Fig. 14's caption has the hole "barely visible"; here it is plainly drawn (docs/figures.md says
    why): along the row through the hole's image the rendered black run is as wide as the sidecar's
    far_silhouette_width_fraction (the aberrated edge projected), within 2 px, and Fig. 15's is
    under 1 % of the width (its hole is "invisible")."""
    from relviz.figures.geometry import screen_fractions, shown
    from relviz.physics.optics import E_R
    from relviz.view import View

    figures, _ = marked
    figure = figures[14]
    w, h = MARK_PANEL_SIZE
    view = View.from_scene(figure.panels[0].scene)
    x, y, _ = screen_fractions(view, shown(view, -E_R), MARK_PANEL_SIZE)
    row = render(figure.panels[0].scene, MARK_PANEL_SIZE).astype(float).max(axis=-1)[int(y[0] * h)]
    column = int(x[0] * w)
    dark = row < 12
    left = column - np.argmin(dark[column::-1])
    right = column + np.argmin(dark[column:])
    assert dark[column]
    assert abs((right - left) - figure.numbers["far_silhouette_width_fraction"] * w) <= 2.0
    assert build_figure(15, MARK_PANEL_SIZE).numbers["far_silhouette_width_fraction"] < 0.01
