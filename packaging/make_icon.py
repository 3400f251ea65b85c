"""Draw relviz's icon and write it in the forms the app and the desktops want.

    python packaging/make_icon.py

The icon: a black hole's shadow (a black disc) edged by its thin bright photon ring, on a round
patch of deep blue sky whose faint stars are lensed by the hole (a point lens: each pixel shows the
sky at β = θ (1 − θ_E²/θ²), so the stars near the Einstein ring are drawn out into arcs and each
has a second image inside it). Drawn with numpy and Pillow, each size on its own (the 16 and 32 px
ones with a ring at least a pixel wide and no stars, legible in a task bar), 4× supersampled.

Writes, all committed (small; run this again after a change of the drawing):
    packaging/relviz.png          512 px
    packaging/relviz.ico          16, 24, 32, 48, 64, 128 and 256 px (the Windows app: relviz.spec)
    packaging/relviz.icns         32 to 1024 px (the macOS app: relviz.spec)
    packaging/relviz.desktop      the freedesktop entry (Linux: Icon=relviz finds relviz.png)
    relviz/gui/icons/relviz.png   256 px, package data: the window's icon (relviz.gui.app)

Provenance: drawn by this script, the relviz developers' own work, under relviz's licence (MIT,
LICENSE); no outside image, font or data goes in.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from PIL import Image

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
WINDOW_ICON = ROOT / "relviz" / "gui" / "icons" / "relviz.png"
ICO_SIZES = (16, 24, 32, 48, 64, 128, 256)
ICNS_SIZES = (32, 64, 128, 256, 512, 1024)

SHADOW = 0.40  # radii, as fractions of the icon's half-width
EINSTEIN = 0.53
PATCH = 0.955
RING = np.array([1.00, 0.93, 0.80])  # the ring's core: warm white
GLOW = np.array([1.00, 0.62, 0.25])  # its halo: gold
SKY_EDGE = np.array([0.004, 0.006, 0.022])
SKY_CENTRE = np.array([0.022, 0.030, 0.085])
RIM = np.array([0.32, 0.40, 0.70])

DESKTOP = """\
[Desktop Entry]
Type=Application
Version=1.5
Name=relviz
GenericName=Black hole visualiser
GenericName[fr]=Visualiseur de trou noir
Comment=See what an observer really sees near a Schwarzschild black hole
Comment[fr]=Voir ce que voit vraiment un observateur près d'un trou noir de Schwarzschild
Exec=relviz gui
Icon=relviz
Terminal=false
Categories=Education;Science;Physics;
Keywords=relativity;black hole;Schwarzschild;astronomy;physics;
Keywords[fr]=relativité;trou noir;Schwarzschild;astronomie;physique;
"""


def smoothstep(edge0, edge1, x):
    t = np.clip((x - edge0) / (edge1 - edge0), 0.0, 1.0)
    return t * t * (3 - 2 * t)


def star_sky(resolution: int, extent: float, star_sigma: float) -> np.ndarray:
    """The unlensed sky (β plane, ±extent): faint stars of a fixed seed, RGB in linear light."""
    rng = np.random.default_rng(1511_06025)
    sky = np.zeros((resolution, resolution, 3))
    count = 260
    positions = rng.uniform(-extent, extent, (count, 2))
    brightness = 0.25 + 0.75 * rng.random(count) ** 4  # mostly faint, a few bright
    tints = np.array([[0.75, 0.85, 1.0], [1.0, 1.0, 1.0], [1.0, 0.88, 0.70]])[rng.integers(0, 3, count)]
    scale = (resolution - 1) / (2 * extent)
    sigma = max(star_sigma * scale, 0.7)
    reach = int(np.ceil(3 * sigma))
    for (bx, by), level, tint in zip(positions, brightness, tints):
        cx, cy = (bx + extent) * scale, (by + extent) * scale
        x0, y0 = int(cx) - reach, int(cy) - reach
        xs = np.arange(max(x0, 0), min(x0 + 2 * reach + 2, resolution))
        ys = np.arange(max(y0, 0), min(y0 + 2 * reach + 2, resolution))
        if not len(xs) or not len(ys):
            continue
        spot = np.exp(-((xs[None, :] - cx) ** 2 + (ys[:, None] - cy) ** 2) / (2 * sigma**2))
        sky[ys[0]:ys[-1] + 1, xs[0]:xs[-1] + 1] += level * spot[..., None] * tint
    return sky


def draw(size: int, supersample: int = 4) -> Image.Image:
    """The icon at ``size`` × ``size`` pixels (RGBA)."""
    from scipy.ndimage import map_coordinates

    n = size * supersample
    half = size / 2
    pixel = 1 / half  # one output pixel, in icon radii
    coords = (np.arange(n) + 0.5) / n * 2 - 1
    x, y = np.meshgrid(coords, -coords)
    r = np.hypot(x, y)

    # The sky: a radial gradient, and (from 48 px) its stars seen through the lens.
    colour = SKY_EDGE + (SKY_CENTRE - SKY_EDGE) * np.exp(-((r / 0.75) ** 2))[..., None]
    if size >= 48:
        extent = 1.6
        sky = star_sky(1024, extent, star_sigma=0.7 * pixel)
        safe = np.maximum(r, 1e-6)
        factor = 1 - EINSTEIN**2 / safe**2
        bx, by = x * factor, y * factor
        scale = (1024 - 1) / (2 * extent)
        rows, cols = (extent - by) * scale, (bx + extent) * scale
        lensed = np.stack([map_coordinates(sky[..., k][::-1], [rows, cols], order=1, mode="constant")
                           for k in range(3)], axis=-1)
        # Faint, and fading towards the patch's edge (the eye goes to the ring).
        colour = colour + 1.1 * lensed * (1 - smoothstep(0.70, PATCH, r))[..., None]

    # The shadow: black, its edge a pixel's width of antialiasing.
    colour = colour * smoothstep(SHADOW - 0.5 * pixel, SHADOW + 0.5 * pixel, r)[..., None]

    # The photon ring on the shadow's edge: a bright core at least a pixel wide, a gold halo outside.
    width = max(0.022, 0.75 * pixel)
    core = np.exp(-0.5 * ((r - SHADOW - 0.3 * width) / (0.5 * width)) ** 2)
    halo_width = max(0.055, 1.4 * pixel)
    halo = np.exp(-np.maximum(r - SHADOW, 0) / halo_width) * smoothstep(SHADOW - width, SHADOW + width, r)
    colour = colour + 0.6 * halo[..., None] * GLOW + 1.15 * core[..., None] * RING

    # A faint rim, so that the patch stands out on a dark panel.
    rim_width = max(0.012, 0.5 * pixel)
    colour = colour + 0.16 * np.exp(-0.5 * ((r - PATCH + rim_width) / rim_width) ** 2)[..., None] * RIM
    alpha = 1 - smoothstep(PATCH - 0.5 * pixel, PATCH + 0.5 * pixel, r)

    # Linear light → sRGB, then the supersampled pixels averaged (premultiplied) into one.
    srgb = np.where(colour <= 0.0031308, 12.92 * colour, 1.055 * np.clip(colour, 0.0031308, None) ** (1 / 2.4) - 0.055)
    srgb = np.clip(srgb, 0, 1)
    premultiplied = np.concatenate([srgb * alpha[..., None], alpha[..., None]], axis=-1)
    blocks = premultiplied.reshape(size, supersample, size, supersample, 4).mean(axis=(1, 3))
    a = blocks[..., 3:]
    rgb = np.where(a > 0, blocks[..., :3] / np.maximum(a, 1e-9), 0)
    out = np.concatenate([rgb, a], axis=-1)
    return Image.fromarray(np.round(out * 255).astype(np.uint8), "RGBA")


def write_all() -> list[Path]:
    """Draw every size and write the files the docstring lists; the paths written."""
    drawn = {size: draw(size) for size in sorted({*ICO_SIZES, *ICNS_SIZES})}
    written = [HERE / "relviz.png", HERE / "relviz.ico", HERE / "relviz.icns", HERE / "relviz.desktop", WINDOW_ICON]
    drawn[512].save(written[0], optimize=True)
    drawn[256].save(written[1], sizes=[(s, s) for s in ICO_SIZES],
                    append_images=[drawn[s] for s in ICO_SIZES if s != 256])
    drawn[1024].save(written[2], append_images=[drawn[s] for s in ICNS_SIZES if s != 1024])
    written[3].write_text(DESKTOP, encoding="utf-8")
    drawn[256].save(written[4], optimize=True)
    return written


if __name__ == "__main__":
    for path in write_all():
        print(f"{path.relative_to(ROOT)}: {path.stat().st_size / 1024:.0f} KiB")
    sys.exit(0)
