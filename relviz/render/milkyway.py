"""The Milky Way background: per-texel black bodies (T, flux) of the shipped panorama."""

from __future__ import annotations

import functools

import numpy as np

from relviz.sky.catalog import equirect_uv, load_milky_way

MILKY_WAY_RADIANCE = 8.0  # bolometric radiance of a texel of unit flux: the panorama's brightness scale


@functools.cache
def milky_way_texels() -> np.ndarray:
    """(H, W, 2) float32: temperature and bolometric radiance of each texel (row 0 = north)."""
    sky = load_milky_way()
    return np.stack([sky.temperature, MILKY_WAY_RADIANCE * sky.flux], axis=-1).astype(np.float32)


def sample_milky_way(directions: np.ndarray):
    """(T, I) at sky directions, bilinear in the texels with longitude wrapped (GL_REPEAT in u)."""
    texels = milky_way_texels()
    h, w = texels.shape[:2]
    uv = equirect_uv(directions)
    x = uv[..., 0] * w - 0.5
    y = np.clip(uv[..., 1] * h - 0.5, 0.0, h - 1.0)
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = (x - x0)[..., None], (y - y0)[..., None]
    x0 %= w
    x1, y1 = (x0 + 1) % w, np.minimum(y0 + 1, h - 1)
    value = ((1 - fx) * (1 - fy) * texels[y0, x0] + fx * (1 - fy) * texels[y0, x1]
             + (1 - fx) * fy * texels[y1, x0] + fx * fy * texels[y1, x1])
    return value[..., 0], value[..., 1]
