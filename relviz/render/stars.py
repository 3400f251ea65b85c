"""Every image of every catalogue star the view can show (paper section V), as sprites: the numpy
reference. The renderer finds the same images on the GPU each frame (shaders/stars.glsl, from the
star list and the tables uploaded once); tests/render/test_star_images.py holds the two together.

Where each image is (its order k, look angle ψ and direction in the free-fall frame, then on the
observer's sky) is :mod:`relviz.physics.images`; :func:`relviz.physics.optics.trace` gives its 1 + z
and amplification f. Its bolometric flux is
F = 10^(−0.4 m_bol) · f · (1 + z)^−4 (intensity on), i.e. m_obs = m_bol + 10 log10(1 + z) − 2.5 log10 f
(paper eq. 52 prints 4 log(1 + z) − log f: the factor 2.5 of magnitudes is missing), and its
temperature T★/(1 + z). Orders are kept while the band of look angles they occupy is wider than
half a pixel (MAX_ORDER at most): the scene models only what it can show.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from relviz.sky.catalog import load_star_catalogue
from relviz.colour import blackbody_rgb
from relviz.physics.camera import direction_to_pixel
from relviz.physics.images import (
    angle_from_radial,
    from_observer,
    image_azimuth,
    in_radial_plane,
    seen_velocity,
    to_observer,
)
from relviz.physics.optics import tangential_unit, trace
from relviz.physics.rays import SKY, ray_constants
from relviz.render.sky_style import STYLE
from relviz.view import View

MAX_ORDER = 8
STAR_GAIN = 100.0  # integrated linear light of an m_bol = 0 star at exposure 1 (a display choice: cores
# of the brightest stars saturate, the default limit m = 8 stays visible)
# The blob rule (blob_sigma): a Gaussian of integral E (display units) and width σ, growing with E
SIGMA_MIN = 0.7  # px: faint stars keep this width (moving faint stars do not flicker)
KNEE_PEAK = 0.05  # display x at the centre of a SIGMA_MIN blob where the blob starts to grow
GROWTH = 1.0 / 6.0  # σ ∝ E^GROWTH above the knee, so the centre x ∝ E^(1 − 2 GROWTH)
SIGMA_MAX = 4.0  # px: beyond it the blob stays this size and its core saturates (compact bright stars)
SPRITE_RADIUS_SIGMAS = 3.0
FAINTEST = 5e-3  # integrated light (exposure 1) of an image whose brightest pixel stays under one grey level
OFF_SCREEN_MARGIN = SIGMA_MAX  # px: images centred farther off the screen are dropped before tracing
# Culling before the trace (the cheap bounds must err on the side of keeping an image):
BOUND_MARGIN = 2.0  # the bound STAR_GAIN · flux · (γ(1 + v))⁴ on an image's light is doubled
BAND_SAMPLES = 65  # rays across an order's band where sin ψ / (dφ∞/dψ) is sampled (ends excluded) ...
BAND_PEAK_MARGIN = 1.5  # ... and the sampled maximum raised by half for a peak between the samples
CANDIDATE_SLACK = 1e-6  # on sin² φ★ in order_candidates: a float32 direction's rounding (a star kept
# in excess costs one vertex; its images still meet FAINTEST or are dropped)


@dataclass(frozen=True)
class StarSprites:
    """Star images on screen: positions (px from the top-left corner), integrated linear sRGB, σ (px)."""

    position: np.ndarray  # (N, 2)
    flux: np.ndarray  # (N, 3)
    sigma: np.ndarray  # (N,)
    order: np.ndarray  # (N,) image order
    one_plus_z: np.ndarray
    amplification: np.ndarray
    star: np.ndarray  # (N,) index of the image's star in drawn_stars(limit)

    @classmethod
    def empty(cls) -> "StarSprites":
        z = np.zeros(0)
        return cls(np.zeros((0, 2)), np.zeros((0, 3)), z, z.astype(int), z, z, z.astype(int))

    def __len__(self) -> int:
        return len(self.sigma)


@dataclass(frozen=True)
class DrawnStars:
    """The catalogue's stars brighter than a V limit, in the float64 form every frame uses."""

    directions: np.ndarray  # (N, 3) J2000 unit vectors
    flux: np.ndarray  # 10^(−0.4 m_bol)
    temperature: np.ndarray  # K

    def __len__(self) -> int:
        return len(self.flux)


@functools.lru_cache(maxsize=4)
def drawn_stars(magnitude_limit: float) -> DrawnStars:
    stars = load_star_catalogue().brighter_than(magnitude_limit)
    return DrawnStars(stars.directions.astype(float), 10.0 ** (-0.4 * stars.mbol.astype(float)),
                      stars.temperature.astype(float))


def image_orders(view: View, width: int) -> int:
    """Highest image order worth drawing: its band of look angles spans at least half a pixel."""
    table = view.table
    if table is None:
        return 0
    pixel = np.radians(view.scene.camera.fov) / width
    ends = table.branches[0].look_angles(np.arange(MAX_ORDER + 2) * np.pi)  # order k's band: ends[k : k + 2]
    orders = 0
    for k in range(1, MAX_ORDER + 1):
        band = ends[k:k + 2]
        if not np.all(np.isfinite(band)) or abs(band[1] - band[0]) < 0.5 * pixel:
            break
        orders = k
    return orders


def star_sprites(view: View, width: int, height: int) -> StarSprites:
    """The sprites of all visible images of the catalogue's stars (sky.stars must be on)."""
    scene = view.scene
    if not scene.sky.stars:
        return StarSprites.empty()
    stars = drawn_stars(float(scene.sky.star_magnitude_limit))
    local = stars.directions @ view.to_sky  # sky → local axes (to_sky is orthogonal)
    n_p, index, order = _images_in_free_fall_frame(view, stars, local, width)
    observer = view.observer
    n_obs = to_observer(n_p, seen_velocity(observer, scene.effects.aberration))
    c = scene.camera
    px, py, visible = direction_to_pixel(n_obs @ view.camera_basis, width, height, c.fov, c.projection)
    margin = OFF_SCREEN_MARGIN
    visible &= (px > -margin) & (px < width + margin) & (py > -margin) & (py < height + margin)
    if not visible.any():
        return StarSprites.empty()
    n_obs, index, order, px, py = n_obs[visible], index[visible], order[visible], px[visible], py[visible]
    rays = trace(observer, n_obs, scene.effects, scene.spacetime.extension, view.table)
    one_plus_z = np.asarray(rays.one_plus_z)
    amplification = np.asarray(rays.amplification)
    flux = stars.flux[index] * amplification
    if scene.effects.intensity:
        flux = flux * one_plus_z**-4.0
    temperature = stars.temperature[index] / one_plus_z
    faintest = FAINTEST / scene.render.exposure
    keep = (rays.origin == SKY) & np.isfinite(flux) & (STAR_GAIN * flux > faintest) & (temperature > 0)
    rgb = (STAR_GAIN * flux[keep])[:, None] * blackbody_rgb(temperature[keep])
    sigma = blob_sigma(rgb.mean(axis=1) * scene.render.exposure * STYLE.display_gain)
    return StarSprites(
        position=np.stack([px[keep], py[keep]], axis=1),
        flux=rgb,
        sigma=sigma,
        order=order[keep],
        one_plus_z=one_plus_z[keep],
        amplification=amplification[keep],
        star=index[keep],
    )


def blob_sigma(energy) -> np.ndarray:
    """The width σ (px) of a star image's Gaussian blob from its light E: the blob's integral in the
    display's units (exposure · display gain · linear light, the mean of its three channels), so
    the displayed light x = E exp(−d²/2σ²)/(2πσ²) is proportional to the image's flux.

        σ = clip(SIGMA_MIN (E/E_knee)^GROWTH, SIGMA_MIN, SIGMA_MAX),  E_knee = 2π SIGMA_MIN² KNEE_PEAK

    Below the knee a blob keeps its smallest width and its centre x = E/(2π SIGMA_MIN²) < KNEE_PEAK;
    above it both grow with the flux, the width as E^(1/6) and the centre as E^(2/3), so brighter
    images are larger and their cores saturate toward white (the paper's §V B, SPEC §5); past
    SIGMA_MAX only the centre grows. An m = 0 star at exposure 1 (E = STAR_GAIN · display gain = 6)
    has σ = 1.51 px and x = 1.05 at its centre, Sirius (m = −1.46) 1.87 px.
    """
    knee = 2.0 * np.pi * SIGMA_MIN**2 * KNEE_PEAK
    ratio = np.maximum(np.asarray(energy, dtype=float), 0.0) / knee
    return np.clip(SIGMA_MIN * np.maximum(ratio, 1.0) ** GROWTH, SIGMA_MIN, SIGMA_MAX)


def _images_in_free_fall_frame(view: View, stars, local: np.ndarray, width: int):
    """Directions in the free-fall frame P of every star image worth drawing: (n_P, star index, order).

    Images that could not reach FAINTEST light even with the largest Doppler boost of this
    observer, f · (γ(1 + v))⁴ / E⁴ (E = 1 + s cos ψ, :func:`relviz.physics.rays.ray_constants`),
    are dropped before any further work.
    """
    observer = view.observer
    table = view.table
    if table is None:  # straight lines: the star's direction in the effects frame is its image
        everyone = np.arange(len(local))
        return from_observer(local, observer.effects_frame_velocity), everyone, np.zeros(len(local), dtype=int)
    branch = table.branch(SKY)
    phi_star = angle_from_radial(local)
    across = tangential_unit(local)
    brightest = STAR_GAIN * stars.flux * _largest_boost(observer) * BOUND_MARGIN
    amplify = view.scene.effects.amplification
    faintest = FAINTEST / view.scene.render.exposure
    n_p, index, order = [], [], []
    for k, reach in enumerate(order_bounds(view, image_orders(view, width))):
        candidates = order_candidates(stars.flux, local[:, 0], reach)  # local: unit vectors, x = cos φ★
        psi = branch.look_angles(image_azimuth(phi_star[candidates], k))
        ok = np.isfinite(psi)
        candidates, psi = candidates[ok], psi[ok]
        energy = np.abs(ray_constants(observer.r, psi)[0])
        bound = brightest[candidates] / np.minimum(energy, 1.0) ** 4
        if amplify:
            bound *= table.lookup(psi, np.full(len(psi), SKY))[1]
        bright = bound > faintest
        candidates, psi = candidates[bright], psi[bright]
        n_p.append(in_radial_plane(psi, across[candidates] if k % 2 == 0 else -across[candidates]))
        index.append(candidates)
        order.append(np.full(len(candidates), k))
    return np.concatenate(n_p), np.concatenate(index), np.concatenate(order)


def _largest_boost(observer) -> float:
    """(γ(1 + v))⁴: the largest Doppler gain of flux the observer's motion can give."""
    speed = np.linalg.norm(observer.velocity)
    return float((1.0 + speed) ** 4 / (1.0 - speed * speed) ** 2)


def order_bounds(view: View, orders: int) -> np.ndarray:
    """B_k (k = 0 … orders) with which a star of flux F can have a visible order-k image only where
    F B_k > |sin φ★| (0: no such bound, order 0 or amplification off; the GPU path uses the same B_k,
    shaders/stars.glsl).

    On the image f = sin ψ / (|sin φ★| dφ∞/dψ) (|sin φ∞| = |sin φ★|), bounded by the largest
    sin ψ / (dφ∞/dψ) over the order's band (sampled, raised by BAND_PEAK_MARGIN), the Doppler gain by
    (γ(1 + v))⁴ and 1/E⁴ over the band, so B_k = STAR_GAIN (γ(1 + v))⁴ BOUND_MARGIN reach / min|E|⁴ / faintest.
    """
    bounds = np.zeros(orders + 1)
    table = view.table
    if table is None or orders == 0 or not view.scene.effects.amplification:
        return bounds
    branch = table.branch(SKY)
    targets = np.pi * (np.arange(1, orders + 1)[:, None] + np.linspace(0.0, 1.0, BAND_SAMPLES)[None, 1:-1])
    band = branch.look_angles(targets)  # (orders, BAND_SAMPLES − 2): order_band(branch, k, BAND_SAMPLES) inside
    reach = np.nanmax(np.sin(band) / np.abs(branch.dphi_dpsi(band)), axis=1) * BAND_PEAK_MARGIN
    energy = ray_constants(view.observer.r, band)[0]
    faintest = FAINTEST / view.scene.render.exposure
    bounds[1:] = (STAR_GAIN * _largest_boost(view.observer) * BOUND_MARGIN * reach
                  / np.min(np.abs(energy), axis=1) ** 4 / faintest)
    return bounds


def order_candidates(flux: np.ndarray, cos_phi_star: np.ndarray, reach: float) -> np.ndarray:
    """Indices of the stars that can have a visible image of the order whose bound is ``reach``
    (order_bounds: F B_k > |sin φ★|, as (F B_k)² > 1 − cos² φ★ − CANDIDATE_SLACK); every star where
    B_k = 0. Float32 arrays (the GPU's star list) are compared in float32."""
    if reach <= 0.0:
        return np.arange(len(flux))
    bound = flux * flux.dtype.type(reach)
    return np.flatnonzero(bound * bound > flux.dtype.type(1.0 - CANDIDATE_SLACK) - cos_phi_star * cos_phi_star)


def splat_stars(sprites: StarSprites, width: int, height: int) -> np.ndarray:
    """The sprites as linear light (H, W, 3): the numpy twin of shaders/stars.glsl."""
    image = np.zeros((height, width, 3))
    for (x, y), rgb, sigma in zip(sprites.position, sprites.flux, sprites.sigma):
        reach = SPRITE_RADIUS_SIGMAS * sigma
        x0, x1 = max(int(np.floor(x - reach)), 0), min(int(np.ceil(x + reach)) + 1, width)
        y0, y1 = max(int(np.floor(y - reach)), 0), min(int(np.ceil(y + reach)) + 1, height)
        if x0 >= x1 or y0 >= y1:
            continue
        gy, gx = np.mgrid[y0:y1, x0:x1] + 0.5
        q = ((gx - x) ** 2 + (gy - y) ** 2) / sigma**2
        weight = np.where(q <= SPRITE_RADIUS_SIGMAS**2, np.exp(-0.5 * q) / (2 * np.pi * sigma**2), 0.0)
        image[y0:y1, x0:x1] += weight[..., None] * rgb
    return image
