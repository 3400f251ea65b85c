"""The star images the GPU finds every frame (shaders/stars.glsl) against the numpy reference
(relviz.render.stars.star_sprites): the same images of every order, at the same sub-pixel
positions, with the same 1 + z, f, flux and blob width (read back by transform feedback)."""

import numpy as np
import pytest

from relviz.render import stars
from relviz.render.sky_style import STYLE
from relviz.scene import Scene
from relviz.view import View

W, H = 320, 240
GAMMA_10 = float(np.sqrt(1.0 - 1.0 / 100.0))  # the speed of γ = 10

SCENES = {
    "free fall at r = 20 toward the hole": {
        "observer": {"motion": "free-fall", "r": 20.0, "longitude": 86.4, "latitude": 28.9},
        "camera": {"look": "hole", "fov": 90.0}},
    "static at r = 3, ghost orders, rectilinear": {
        "observer": {"motion": "static", "r": 3.0, "longitude": 266.4, "latitude": -28.9},
        "camera": {"look": "forward", "fov": 120.0, "projection": "rectilinear"}},
    "inside the horizon, r = 1": {
        "observer": {"motion": "free-fall", "r": 1.0, "longitude": 10.0, "latitude": 40.0},
        "camera": {"look": "hole", "fov": 200.0}},
    "maximal extension, r = 1.5": {
        "spacetime": {"extension": "maximal"},
        "observer": {"motion": "free-fall", "r": 1.5, "longitude": 200.0, "latitude": -30.0},
        "camera": {"look": "away", "fov": 180.0}},
    "hyperbolic orbit at γ_∞ = 10, looking along the motion": {
        "observer": {"motion": "hyperbolic", "v_infinity": GAMMA_10, "r_periastron": 6.0, "tau": -2.0},
        "camera": {"look": "forward", "fov": 120.0}},
    "flat space, uniform motion at γ = 10": {
        "spacetime": {"mass": 0.0}, "observer": {"motion": "uniform", "speed": GAMMA_10},
        "camera": {"look": "forward", "fov": 60.0}},
    "aberration off, r = 4 static": {
        "observer": {"motion": "static", "r": 4.0, "longitude": 30.0},
        "effects": {"aberration": False}, "camera": {"look": "hole", "fov": 150.0}},
    "lensing and intensity off, falling at r = 5": {
        "observer": {"motion": "free-fall", "r": 5.0, "longitude": 120.0},
        "effects": {"lensing": False, "intensity": False}, "camera": {"look": "hole", "fov": 150.0}},
}


def _scene(spec, limit=7.0, exposure=1.0):
    spec = {**spec, "sky": {"background": "none", "stars": True, "star_magnitude_limit": limit},
            "render": {"exposure": exposure}}
    return Scene.from_dict(spec)


def _matched(reference, gpu):
    """Indices (into reference, into gpu) of the images both draw, matched by (star, order); and the
    keys each alone has."""
    ref = {key: i for i, key in enumerate(zip(reference.star.tolist(), reference.order.tolist()))}
    got = {key: i for i, key in enumerate(zip(gpu.star.tolist(), gpu.order.tolist()))}
    both = sorted(set(ref) & set(got))
    return (np.array([ref[k] for k in both], dtype=int), np.array([got[k] for k in both], dtype=int),
            set(ref) - set(got), set(got) - set(ref))


def _borderline(sprites, keys, scene):
    """Whether each image (star, order) lies within float32 reach of a cut: its light at FAINTEST
    (±1 %) or its centre on the off-screen margin (±0.05 px)."""
    index = {key: i for i, key in enumerate(zip(sprites.star.tolist(), sprites.order.tolist()))}
    faintest = stars.FAINTEST / scene.render.exposure
    margin = stars.OFF_SCREEN_MARGIN
    out = []
    for key in keys:
        i = index[key]
        x, y = sprites.position[i]
        near_edge = min(abs(x + margin), abs(x - W - margin), abs(y + margin), abs(y - H - margin)) < 0.05
        f = stars.drawn_stars(float(scene.sky.star_magnitude_limit)).flux[key[0]] * sprites.amplification[i]
        if scene.effects.intensity:
            f = f * sprites.one_plus_z[i] ** -4.0
        out.append(near_edge or abs(stars.STAR_GAIN * f / faintest - 1.0) < 0.01)
    return np.array(out, dtype=bool)


@pytest.mark.parametrize("name", list(SCENES))
def test_gpu_star_images_are_the_numpy_reference(make_renderer, name):
    scene = _scene(SCENES[name])
    view = View.from_scene(scene)
    reference = stars.star_sprites(view, W, H)
    gpu = make_renderer(W, H).star_images(view)
    assert len(reference) > 30, "the scene shows stars"
    i, j, only_reference, only_gpu = _matched(reference, gpu)
    # every image the reference draws is drawn, of every order, bar those on a cut within float32
    assert _borderline(reference, only_reference, scene).all(), sorted(only_reference)[:5]
    assert _borderline(gpu, only_gpu, scene).all(), sorted(only_gpu)[:5]
    assert set(np.unique(gpu.order)) == set(np.unique(reference.order))
    assert len(i) >= 0.99 * len(reference)
    offset = np.hypot(*(gpu.position[j] - reference.position[i]).T)
    assert offset.max() < 0.05
    assert gpu.flux[j] == pytest.approx(reference.flux[i], rel=0.01)
    assert gpu.one_plus_z[j] == pytest.approx(reference.one_plus_z[i], rel=0.01)
    assert gpu.amplification[j] == pytest.approx(reference.amplification[i], rel=0.01)
    assert gpu.sigma[j] == pytest.approx(reference.sigma[i], rel=0.01)


def test_ghost_orders_are_found_on_the_gpu(make_renderer):
    """Close to the photon sphere the reference draws orders 0–2 or more; the GPU draws each of them."""
    scene = _scene(SCENES["static at r = 3, ghost orders, rectilinear"], limit=9.0)
    view = View.from_scene(scene)
    reference = stars.star_sprites(view, W, H)
    gpu = make_renderer(W, H).star_images(view)
    assert reference.order.max() >= 2
    for k in range(reference.order.max() + 1):
        assert (gpu.order == k).sum() == pytest.approx((reference.order == k).sum(), rel=0.01, abs=1)


def test_gpu_blob_width_is_the_blob_rule(make_renderer):
    """The shader's σ of each image is blob_sigma of its light in display units, across the faint
    floor, the growth and the cap (a bright exposure puts images on all three)."""
    scene = _scene(SCENES["free fall at r = 20 toward the hole"], limit=6.0, exposure=1000.0)
    gpu = make_renderer(W, H).star_images(View.from_scene(scene))
    energy = gpu.flux.mean(axis=1) * scene.render.exposure * STYLE.display_gain
    expected = stars.blob_sigma(energy)
    assert (expected == stars.SIGMA_MIN).sum() > 10 and (expected == stars.SIGMA_MAX).sum() > 3
    assert ((expected > stars.SIGMA_MIN) & (expected < stars.SIGMA_MAX)).sum() > 10
    assert gpu.sigma == pytest.approx(expected, rel=1e-4)


def test_the_frame_draws_the_gpu_images_as_the_numpy_splat(make_renderer):
    """shaders/stars.glsl's blobs against relviz.render.stars.splat_stars of the same images: the
    same Gaussians, summed."""
    width, height = 96, 72
    scene = Scene.from_dict({"observer": {"motion": "static", "r": 10.0},
                             "sky": {"background": "none", "stars": True, "star_magnitude_limit": 7.0}})
    view = View.from_scene(scene)
    renderer = make_renderer(width, height)
    sprites = renderer.star_images(view)
    assert len(sprites) > 20
    gl = renderer.render_linear(view)
    numpy = stars.splat_stars(sprites, width, height)
    # blobs whose centres lie just off the screen still light its edge (no point culling), and the
    # light adds up the same; a pixel exactly on a blob's 3σ cut may fall either side in float32
    assert gl.sum() == pytest.approx(numpy.sum(), rel=1e-4)
    close = np.isclose(gl, numpy, rtol=1e-4, atol=1e-6 * numpy.max())
    assert close.mean() > 0.999


def test_views_narrower_than_a_degree_draw_the_float64_images(make_renderer):
    """In Fig. 10's 0.05° panels a pixel is 1.8·10⁻⁶ rad, the float32 chain's own error: there the
    frame draws the reference's images as they are, blob for blob the numpy splat."""
    from relviz.figures.builders import figure_10

    width, height = 160, 120
    panel = figure_10((width, height)).panels[0]
    view = View.from_scene(panel.scene.with_changes({"sky.background": "none",
                                                     "render.exposure": panel.stars_exposure}))
    sprites = stars.star_sprites(view, width, height)
    assert len(sprites) > 10 and set(sprites.order) >= {2, 3}  # the ghost images of HD 49359 and others
    gl = make_renderer(width, height).render_linear(view)
    numpy = stars.splat_stars(sprites, width, height)
    assert gl.sum() == pytest.approx(numpy.sum(), rel=1e-4)
    assert np.isclose(gl, numpy, rtol=1e-3, atol=1e-6 * numpy.max()).mean() > 0.999
