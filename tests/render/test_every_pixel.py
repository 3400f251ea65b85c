"""The GL shader against the numpy reference on every pixel of a sweep of views (issue 23, must-show 1):
observers (static, free fall, circular, a fast geodesic, inside the horizon, the maximal extension)
× look (hole, away, sideways, forward, oblique pitch and yaw) × fov (120° … 0.01°).

At every pixel centre: the same origin (a sky or none) except in the edges' own rounding band (pixels
whose reference origin changes within TOLERANCE_PX of the centre), and the sky direction within
TOLERANCE_PX on the screen (its angle to the reference over the reference's change of sky direction
per pixel) on the path relviz.render.precision chooses for the size rendered. The double path is held
to that on every view, and the float32 path to its bound e₃₂ (float32_error_px) on every view."""

import numpy as np
import pytest

from relviz.bench import angle_between, sky_change_per_pixel, trace_pixels
from relviz.physics.rays import OTHER_SKY, SKY
from relviz.render.numpy_renderer import render_image
from relviz.render.precision import TOLERANCE_PX, choose_precision, float32_error_px, view_doppler_range
from relviz.scene import Scene
from relviz.view import View

W, H = 64, 48

OBSERVERS = {
    "static": dict(observer={"motion": "static", "r": 30.0}),
    "free fall": dict(observer={"motion": "free-fall", "r": 20.0}),
    "circular": dict(observer={"motion": "circular", "r": 6.0}),
    "fast geodesic": dict(observer={"motion": "geodesic", "energy": 150.0, "angular_momentum": 0.0, "r": 50.0,
                                    "direction": "in"}),  # γ ≈ 125 relative to the free-fall frame
    "inside the horizon": dict(observer={"motion": "free-fall", "r": 0.5}),
    "maximal extension": dict(observer={"motion": "free-fall", "r": 1.5}, spacetime={"extension": "maximal"}),
}
LOOKS = {"hole": {"look": "hole"}, "away": {"look": "away"}, "sideways": {"look": "right"},
         "forward": {"look": "forward"}, "oblique": {"look": "away", "pitch": 2.5, "yaw": 2.5}}
FOVS = (120.0, 30.0, 3.7, 3.0, 1.0, 0.1, 0.01)


def _from_sky(origin):
    return (origin == SKY) | (origin == OTHER_SKY)


def every_pixel_errors(renderer, view, precise=None):
    """(pixels whose origin differs outside the edges' rounding band, pixels whose origin differs,
    largest sky-position error in pixels) of the shader's sky directions (``precise`` as
    SceneRenderer.sky_directions) against optics.trace at every pixel centre."""
    width, height = renderer.width, renderer.height
    py, px = np.mgrid[0:height, 0:width] + 0.5
    reference = trace_pixels(view, px, py, width, height, view.table)
    band = np.zeros(px.shape, dtype=bool)
    for angle in np.arange(8) * np.pi / 4:
        nearby = trace_pixels(view, px + TOLERANCE_PX * np.cos(angle), py + TOLERANCE_PX * np.sin(angle),
                              width, height, view.table)
        band |= nearby.origin != reference.origin
    from_sky = _from_sky(reference.origin)
    gl = renderer.sky_directions(view, precise)
    gl_from_sky = np.linalg.norm(gl, axis=-1) > 0.5
    both = from_sky & gl_from_sky
    per_pixel = sky_change_per_pixel(view, px, py, width, height, view.table)
    error_px = angle_between(gl[both], (reference.sky_direction @ view.to_sky.T)[both]) / per_pixel[both]
    differ = gl_from_sky != from_sky
    return int(np.count_nonzero(differ & ~band)), int(np.count_nonzero(differ)), float(error_px.max(initial=0.0))


def float32_bound_px(view, width, height):
    """e₃₂ of the view (relviz.render.precision)."""
    gamma = 1.0 if view.state is None else view.state.gamma_relative_to_reference()
    return float32_error_px(gamma, view_doppler_range(view, width, height), view.scene.camera.fov, width)


@pytest.mark.parametrize("observer", sorted(OBSERVERS))
def test_every_pixel_of_the_sweep_is_the_references(make_renderer, observer):
    renderer = make_renderer(W, H)
    failures = []
    for look, camera in LOOKS.items():
        for fov in FOVS:
            view = View.from_scene(Scene.from_dict({**OBSERVERS[observer], "camera": {**camera, "fov": fov}}))
            chosen = choose_precision(view, W, H).sky
            bound = float32_bound_px(view, W, H)
            results = {precise: every_pixel_errors(renderer, view, precise) for precise in (False, True)}
            for precise, (outside_band, _, error_px) in results.items():
                limit = TOLERANCE_PX if precise else bound
                if outside_band or error_px > limit or (precise == chosen and error_px > TOLERANCE_PX):
                    failures.append(f"{look} fov {fov}° {'double' if precise else 'float32'}"
                                    f"{' (chosen)' if precise == chosen else ''}: {outside_band} pixels of "
                                    f"another origin off the edges, {error_px:.3g} px (limit {limit:.3g})")
    assert not failures, "\n".join(failures)


def gl_and_numpy_images(make_renderer, tables, width, height):
    view = View.from_scene(Scene.from_dict({**tables, "render": {"supersample": 1}}))
    gl = make_renderer(width, height).render_view(view).astype(int)
    reference = render_image(view, width, height).astype(int)
    return view, np.abs(gl - reference).max(axis=-1), reference


@pytest.mark.parametrize("tables", [
    # issue 23 item 1: looking away on the double path, ψ_P within 29° of straight out (the old chain
    # folded |δ_e − δ| > π/2 back and drew another part of the sky on every pixel)
    dict(observer={"motion": "free-fall", "r": 1000.0}, camera={"look": "away", "pitch": 2.5, "yaw": 2.5, "fov": 3.0}),
    # a fast observer looking ahead, sent to double at 800 px (3 % of its pixels were wrong)
    dict(observer={"motion": "geodesic", "energy": 150.0, "r": 50.0, "direction": "in"},
         camera={"look": "forward", "fov": 90.0}),
], ids=["free fall r=1000 away 3°", "E=150 r=50 forward 90°"])
def test_the_double_path_draws_the_numpy_image(make_renderer, tables):
    """800 px across (where the rule picks double), a strip 40 px high: every pixel within 3 levels of
    the numpy renderer's (float64) image (measured: 1; the old chain: 74 on every pixel of the first,
    > 20 on 8 % of the second)."""
    view, diff, _ = gl_and_numpy_images(make_renderer, tables, 800, 40)
    assert choose_precision(view, 800, 40).sky
    assert diff.max() <= 3


def _centre_lon_lat(tables, width, height):
    view = View.from_scene(Scene.from_dict(tables))
    d = trace_pixels(view, np.array([width / 2]), np.array([height / 2]), width, height, view.table).sky_direction
    d = (d @ view.to_sky.T)[0]
    return np.degrees([np.arctan2(d[1], d[0]), np.arcsin(d[2])])


def aimed_at(tables, lon_lat, width, height):
    """The scene turned (yaw, pitch) so that the frame's centre sees sky longitude and latitude lon_lat (deg)."""
    camera = dict(tables["camera"])

    def centre(yaw, pitch):
        return _centre_lon_lat({**tables, "camera": {**camera, "yaw": yaw, "pitch": pitch}}, width, height)

    angles = np.array([camera.get("yaw", 0.0), camera.get("pitch", 0.0)])
    for _ in range(8):  # Newton's method, the Jacobian from steps of 1e-6°
        here = centre(*angles)
        jacobian = np.column_stack([(centre(*(angles + step)) - here) / 1e-6 for step in np.eye(2) * 1e-6])
        angles = angles - np.linalg.solve(jacobian, here - np.asarray(lon_lat))
    return {**tables, "camera": {**camera, "yaw": float(angles[0]), "pitch": float(angles[1])}}


@pytest.mark.parametrize("fov", [0.01, 0.001])
@pytest.mark.parametrize("observer", [{"motion": "static", "r": 30.0}, {"motion": "free-fall", "r": 1000.0}],
                         ids=["static r=30", "free fall r=1000"])
def test_deep_zooms_draw_the_checkers_edges_where_the_numpy_image_has_them(make_renderer, observer, fov):
    """A corner of the checkerboard (lon 5°, lat 10°) in a 0.01° and a 0.001° view, looking away
    (800 × 40 px: 2e-7 and 2e-8 rad a pixel): the double path's pattern from the double sky direction
    (sky.glsl checker_coverage_d) within 3 levels of the numpy image on every pixel. Its float32
    longitude (ulp 4e-6 squares) put the edges pixels off and made the filter's footprint noise
    (up to 106 levels on 70 % of the pixels)."""
    width, height = 800, 40
    tables = aimed_at({"observer": observer, "camera": {"look": "away", "yaw": 5.0, "pitch": 10.0, "fov": fov}},
                      (5.0, 10.0 + fov / 100), width, height)
    view, diff, reference = gl_and_numpy_images(make_renderer, tables, width, height)
    assert choose_precision(view, width, height).sky
    light = reference.max(axis=-1) > reference.max() - 10
    assert 0.1 < light.mean() < 0.9  # both squares' colours in the frame: the corner is there
    assert diff.max() <= 3
