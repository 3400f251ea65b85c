"""The shipped sky: the star catalogue and the Milky Way panorama (SPEC §5).

Directions are unit vectors in J2000 equatorial Cartesian coordinates: x toward RA 0, Dec 0;
z toward the north celestial pole; y toward RA 90°.

Stars (``data/stars.npz``, from d3-celestial's XHIP-based ``stars.14.json``, see data/README.md):
effective temperature from B−V by Ballesteros (2012, EPL 97, 34008),

    T_eff = 4600 K · (1 / (0.92 (B−V) + 1.7) + 1 / (0.92 (B−V) + 0.62)),

with B−V clipped to [−0.4, 2.0] (3170 K … 21700 K; B−V saturates for hotter stars); apparent
bolometric magnitude m_bol = V + BC_V(T_eff), with the polynomial bolometric correction of
Flower (1996, ApJ 469, 355) in log10 T_eff, coefficients as corrected by Torres (2010, AJ 140,
1158, Table 1). Use M_bol,⊙ = 4.73 with these BC_V (Torres 2010). Stars without B−V get
DEFAULT_BV (a Sun-like colour, near the catalogue median 0.61) and ``has_bv`` False.

Milky Way (``data/milkyway.png``, Mellinger's panorama from Debian's stellarium-data): 8-bit
sRGB, equirectangular in J2000, u = RA/360° growing with RA (column j spans u ∈ [j, j+1]/W),
v = (90° − Dec)/180° (row 0 at the north pole); see :func:`equirect_uv`. The black-body
temperature of each pixel is worked out by the data build (``data/milkyway_temperature.npz``,
``data/build_milkyway.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from functools import cache

import numpy as np
from PIL import Image

from relviz.colour import blackbody_rgb, luminance, srgb_to_linear
from relviz.resources import load_data_arrays, resource_path

STAR_FILE = "stars.npz"
MILKY_WAY_FILE = "milkyway.png"
MILKY_WAY_TEMPERATURE_FILE = "milkyway_temperature.npz"
MILKY_WAY_TEMPERATURE_VERSION = 1
STAR_FILE_VERSION = 1
DEFAULT_BV = 0.65
BV_RANGE = (-0.4, 2.0)
MILKY_WAY_TEMPERATURE_RANGE = (2500.0, 40000.0)   # K: the build's pixel temperatures lie in it
MILKY_WAY_CHROMA_BLUR_PX = 1.5   # the build averages each pixel's chromaticity over this Gaussian
SUN_BOLOMETRIC_ABSOLUTE_MAGNITUDE = 4.73   # consistent with the Flower/Torres BC_V (Torres 2010)

# Torres (2010) Table 1: BC_V = Σ c_k (log10 T_eff)^k on log T < 3.70, 3.70–3.90, > 3.90.
_BC_COEFFICIENTS = (
    (-0.190537291496456e05, 0.155144866764412e05, -0.421278819301717e04, 0.381476328422343e03),
    (-0.370510203809015e05, 0.385672629965804e05, -0.150651486316025e05, 0.261724637119416e04,
     -0.170623810323864e03),
    (-0.118115450538963e06, 0.137145973583929e06, -0.636233812100225e05, 0.147412923562646e05,
     -0.170587278406872e04, 0.788731721804990e02),
)


def effective_temperature_from_bv(bv) -> np.ndarray:
    """T_eff (K) from B−V by Ballesteros (2012), B−V clipped to BV_RANGE."""
    x = 0.92 * np.clip(_finite(bv, "bv"), *BV_RANGE)
    return 4600.0 * (1.0 / (x + 1.7) + 1.0 / (x + 0.62))


def bolometric_correction_v(temperature) -> np.ndarray:
    """BC_V (mag) of Flower (1996) with the Torres (2010) coefficients; m_bol = V + BC_V."""
    t = _finite(temperature, "temperature")
    if np.any(t <= 0):
        raise ValueError("temperature must be > 0 (kelvin)")
    log_t = np.log10(t)
    pieces = [np.polynomial.polynomial.polyval(log_t, c) for c in _BC_COEFFICIENTS]
    return np.where(log_t < 3.70, pieces[0], np.where(log_t < 3.90, pieces[1], pieces[2]))


def _finite(values, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=np.float64)
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite")
    return array


@dataclass(frozen=True)
class StarCatalogue:
    """Stars sorted by V magnitude, brightest first (all arrays of length N)."""

    directions: np.ndarray   # (N, 3) float32 unit vectors, J2000 equatorial
    vmag: np.ndarray         # V magnitude
    bv: np.ndarray           # B−V (DEFAULT_BV where has_bv is False)
    has_bv: np.ndarray       # bool: B−V measured in the source
    temperature: np.ndarray  # T_eff, K
    mbol: np.ndarray         # apparent bolometric magnitude V + BC_V
    hip: np.ndarray          # Hipparcos number

    def __len__(self) -> int:
        return self.vmag.size

    def brighter_than(self, v_limit: float) -> StarCatalogue:
        """The stars with V < v_limit (a prefix, as the catalogue is sorted by V)."""
        if not np.isfinite(v_limit):
            raise ValueError(f"v_limit must be a finite magnitude; got {v_limit!r}")
        count = int(np.searchsorted(self.vmag, v_limit, side="left"))
        return StarCatalogue(**{f.name: getattr(self, f.name)[:count] for f in fields(self)})


@cache
def load_star_catalogue() -> StarCatalogue:
    """The shipped star catalogue (read once)."""
    _, data = load_data_arrays(STAR_FILE, STAR_FILE_VERSION)
    return StarCatalogue(**{f.name: data[f.name] for f in fields(StarCatalogue)})


def equirect_uv(directions) -> np.ndarray:
    """Panorama texture coordinates (..., 2) of J2000 directions: u = RA/360°, v = (90° − Dec)/180°."""
    d = _unit(directions)
    u = np.mod(np.arctan2(d[..., 1], d[..., 0]) / (2 * np.pi), 1.0)
    u = np.where(u >= 1.0, 0.0, u)
    v = np.arccos(np.clip(d[..., 2], -1.0, 1.0)) / np.pi
    return np.stack([u, v], axis=-1)


def equirect_directions(uv) -> np.ndarray:
    """Unit J2000 directions (..., 3) of panorama coordinates: the inverse of :func:`equirect_uv`."""
    uv = _finite(uv, "uv")
    if uv.shape[-1:] != (2,):
        raise ValueError(f"uv must have shape (..., 2); got {uv.shape}")
    ra, polar = 2 * np.pi * uv[..., 0], np.pi * uv[..., 1]
    return np.stack([np.sin(polar) * np.cos(ra), np.sin(polar) * np.sin(ra), np.cos(polar)], axis=-1)


def _unit(directions) -> np.ndarray:
    d = _finite(directions, "directions")
    if d.shape[-1:] != (3,):
        raise ValueError(f"directions must have shape (..., 3); got {d.shape}")
    norm = np.linalg.norm(d, axis=-1, keepdims=True)
    if np.any(norm == 0):
        raise ValueError("directions must be non-zero vectors")
    return d / norm


@dataclass(frozen=True)
class MilkyWay:
    """The panorama in linear light, and the black body standing for each pixel.

    T is the data build's (data/build_milkyway.py): the nearest-locus temperature
    (:func:`relviz.colour.temperature_from_rgb`) of the chromaticity averaged over a Gaussian of
    MILKY_WAY_CHROMA_BLUR_PX (8-bit noise in dark pixels would otherwise scatter T over decades),
    limited to MILKY_WAY_TEMPERATURE_RANGE, the range of stellar photospheres (so that noise and
    emission-line colours cannot claim the huge bolometric flux of a very cool or very hot black
    body). The flux keeps each pixel's own luminance: flux · blackbody_rgb(T) has the pixel's Y.
    """

    rgb: np.ndarray          # (H, W, 3) float32 linear sRGB
    temperature: np.ndarray  # (H, W) float32, K
    flux: np.ndarray         # (H, W) float32 bolometric flux, in the units of the table


def linear_panorama(encoded: np.ndarray) -> np.ndarray:
    """8-bit sRGB pixels (H, W, 3) decoded to linear light, float32."""
    return srgb_to_linear(np.arange(256) / 255.0)[encoded]


@cache
def load_milky_way() -> MilkyWay:
    """The shipped Milky Way panorama in linear light with its pixels' T (from the build) and flux (read once)."""
    with Image.open(resource_path("data", MILKY_WAY_FILE)) as image:
        rgb = linear_panorama(np.asarray(image.convert("RGB")))
    path, data = load_data_arrays(MILKY_WAY_TEMPERATURE_FILE, MILKY_WAY_TEMPERATURE_VERSION)
    temperature = data["temperature"]
    if temperature.shape != rgb.shape[:2]:
        raise ValueError(f"{path}: temperatures of shape {temperature.shape} do not match {MILKY_WAY_FILE} "
                         f"{rgb.shape[:2]}; rebuild with python data/build_milkyway.py --temperature-only")
    y = luminance(rgb)
    flux = np.where(y > 0, y / luminance(blackbody_rgb(temperature)), 0.0)
    return MilkyWay(rgb=rgb, temperature=temperature, flux=flux.astype(np.float32))
