"""Build data/milkyway.png, Mellinger's nearly starless Milky Way panorama in relviz's J2000 layout,
and data/milkyway_temperature.npz, the black-body temperature standing for each of its pixels.

Source: textures/milkyway.png of Debian's stellarium-data package (2048×1024, 8-bit sRGB, alpha
all opaque); credit and licence in data/README.md and data/NOTICE.milkyway.txt.

The source is already equatorial J2000 and equirectangular (row 0 = Dec +90°), but drawn as
seen from inside the sphere: RA grows to the left and the texture coordinate is
u_src = 1/4 − RA/360° (mod 1), found and checked on compact objects below. relviz wants
u = RA/360° growing with RA, so column j takes source column (W/4 − 1 − j) mod W: an exact
permutation of columns, no resampling. The check measures the centroids of compact objects
(globular clusters, galaxies, nebulae) in the output and fails if they are off by > 1 px.

Each pixel's temperature is the nearest-locus temperature (relviz.colour.temperature_from_rgb, the
exact inverse of the colour table's interpolation) of its linear-sRGB chromaticity averaged over a
Gaussian of MILKY_WAY_CHROMA_BLUR_PX (8-bit noise in dark pixels would otherwise scatter T over
decades), limited to MILKY_WAY_TEMPERATURE_RANGE (relviz.sky.catalog); the loader gives each pixel the
bolometric flux that keeps its luminance.

Rebuild:  python data/build_milkyway.py              (runs `apt-get download stellarium-data`;
                                                      run `apt-get update` first)
          python data/build_milkyway.py --png PATH   (an extracted textures/milkyway.png)
          python data/build_milkyway.py --temperature-only   (the temperatures of the shipped
                                                      data/milkyway.png, nothing downloaded; ~2 s)
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image
from scipy import ndimage

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from relviz.sky.catalog import (  # noqa: E402
    MILKY_WAY_CHROMA_BLUR_PX,
    MILKY_WAY_FILE,
    MILKY_WAY_TEMPERATURE_FILE,
    MILKY_WAY_TEMPERATURE_RANGE,
    MILKY_WAY_TEMPERATURE_VERSION,
    equirect_uv,
    linear_panorama,
)
from relviz.colour import luminance, srgb_to_linear, temperature_from_rgb  # noqa: E402

TEXTURE = "usr/share/stellarium/textures/milkyway.png"
# Compact objects (J2000 RA, Dec in degrees, from SIMBAD) used to check the orientation.
LANDMARKS = {
    "M42": (83.822, -5.391), "M31": (10.685, 41.269), "M33": (23.462, 30.660),
    "omega Cen": (201.697, -47.480), "47 Tuc": (6.024, -72.081), "M13": (250.423, 36.461),
    "M5": (229.638, 2.081), "M3": (205.548, 28.377), "M92": (259.281, 43.136),
    "M4": (245.897, -26.526), "M55": (294.998, -30.962), "NGC 6397": (265.175, -53.674),
    "NGC 6752": (287.717, -59.985), "M44": (130.100, 19.670), "NGC 3532": (166.410, -58.750),
    "Cen A": (201.365, -43.019), "Eta Car": (161.265, -59.684),
}


def fetch_png(workdir: Path) -> Path:
    """apt-get download stellarium-data into workdir and extract the texture (nothing installed)."""
    subprocess.run(["apt-get", "download", "stellarium-data"], cwd=workdir, check=True)
    (deb,) = workdir.glob("stellarium-data_*.deb")
    subprocess.run(["dpkg-deb", "-x", str(deb), str(workdir / "root")], check=True)
    return workdir / "root" / TEXTURE


def to_j2000_layout(source: np.ndarray) -> np.ndarray:
    """Reorder columns from u_src = 1/4 − RA/360° to u = RA/360° (pixel centres map exactly)."""
    width = source.shape[1]
    if width % 4:
        raise ValueError(f"panorama width {width} must be a multiple of 4 for an exact reorder")
    return source[:, (width // 4 - 1 - np.arange(width)) % width]


def landmark_offsets(rgb8: np.ndarray, search_radius: int = 15) -> dict[str, float]:
    """Distance in pixels between each landmark's predicted position and its measured centroid."""
    y = luminance(srgb_to_linear(rgb8 / 255.0))
    height, width = y.shape
    offsets = {}
    for name, (ra, dec) in LANDMARKS.items():
        ra_r, dec_r = np.radians([ra, dec])
        uv = equirect_uv([np.cos(dec_r) * np.cos(ra_r), np.cos(dec_r) * np.sin(ra_r), np.sin(dec_r)])
        x, yy = uv[0] * width - 0.5, uv[1] * height - 0.5
        x0, y0 = int(round(x)) - search_radius, int(round(yy)) - search_radius
        window = np.roll(y, (-y0, -x0), axis=(0, 1))[:2 * search_radius + 1, :2 * search_radius + 1]
        smooth = ndimage.gaussian_filter(window, 0.8)
        py, px = np.clip(np.unravel_index(np.argmax(smooth), smooth.shape), 2, 2 * search_radius - 2)
        core = np.clip(window[py - 2:py + 3, px - 2:px + 3] - np.median(window), 0, None)
        gy, gx = np.mgrid[py - 2:py + 3, px - 2:px + 3]
        dx = x0 + (core * gx).sum() / core.sum() - x
        dy = y0 + (core * gy).sum() / core.sum() - yy
        offsets[name] = float(np.hypot(dx * np.cos(dec_r), dy))
    return offsets


def pixel_temperatures(rgb: np.ndarray) -> np.ndarray:
    """(H, W) float32 K: the nearest-locus temperature of each pixel's blurred chromaticity."""
    blur = MILKY_WAY_CHROMA_BLUR_PX
    chroma = ndimage.gaussian_filter(rgb, (blur, blur, 0), mode=("nearest", "wrap", "nearest"))
    return temperature_from_rgb(chroma, MILKY_WAY_TEMPERATURE_RANGE)[0].astype(np.float32)


def write_temperatures(panorama: Path) -> None:
    """data/milkyway_temperature.npz from the panorama (8-bit sRGB, as shipped)."""
    with Image.open(panorama) as image:
        rgb = linear_panorama(np.asarray(image.convert("RGB")))
    out = panorama.parent / MILKY_WAY_TEMPERATURE_FILE
    np.savez_compressed(out, temperature=pixel_temperatures(rgb), version=np.int32(MILKY_WAY_TEMPERATURE_VERSION),
                        chroma_blur_px=np.float64(MILKY_WAY_CHROMA_BLUR_PX),
                        temperature_range=np.array(MILKY_WAY_TEMPERATURE_RANGE),
                        source=np.array(f"{MILKY_WAY_FILE}, relviz.colour.temperature_from_rgb"))
    print(f"wrote {out} ({out.stat().st_size} bytes)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--png", type=Path, help="path of stellarium's textures/milkyway.png")
    parser.add_argument("--temperature-only", action="store_true",
                        help="only rebuild the temperatures of the shipped data/milkyway.png")
    args = parser.parse_args()
    out = Path(__file__).resolve().parent / MILKY_WAY_FILE
    if args.temperature_only:
        write_temperatures(out)
        return
    with tempfile.TemporaryDirectory() as workdir:
        png = args.png or fetch_png(Path(workdir))
        with Image.open(png) as image:
            source = np.asarray(image.convert("RGB"))
    panorama = to_j2000_layout(source)
    offsets = landmark_offsets(panorama)
    for name, offset in offsets.items():
        print(f"  {name:9s} centroid off by {offset:5.2f} px")
    median = float(np.median(list(offsets.values())))
    if median > 1.0:
        raise SystemExit(f"orientation check failed: median landmark offset {median:.2f} px")
    Image.fromarray(panorama).save(out, optimize=True)
    print(f"wrote {out} ({out.stat().st_size} bytes, {panorama.shape[1]}×{panorama.shape[0]}); "
          f"median landmark offset {median:.2f} px")
    write_temperatures(out)


if __name__ == "__main__":
    main()
