"""Star catalogue and Milky Way panorama (relviz.sky.catalog, data/stars.npz, data/milkyway.png)."""

import numpy as np
import pytest

from relviz.sky.catalog import (DEFAULT_BV, MILKY_WAY_TEMPERATURE_RANGE, SUN_BOLOMETRIC_ABSOLUTE_MAGNITUDE,
                            bolometric_correction_v, effective_temperature_from_bv, equirect_directions,
                            equirect_uv, load_milky_way, load_star_catalogue)
from relviz.colour import blackbody_rgb, luminance

RNG = np.random.default_rng(1511)


def radec_to_vector(ra_deg, dec_deg):
    ra, dec = np.radians(ra_deg), np.radians(dec_deg)
    return np.stack([np.cos(dec) * np.cos(ra), np.cos(dec) * np.sin(ra), np.sin(dec)], axis=-1)


def angle_deg(a, b):
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=-1), -1, 1)))


# Galactic → J2000 equatorial rotation (galactic pole RA 192.85948°, Dec 27.12825°; the north
# celestial pole at l = 122.93192°), columns = galactic x (toward l = 0), y, z.
def galactic_to_equatorial():
    pole = radec_to_vector(192.85948, 27.12825)
    centre = radec_to_vector(266.40500, -28.93617)
    centre = centre - pole * (pole @ centre)
    centre /= np.linalg.norm(centre)
    return np.stack([centre, np.cross(pole, centre), pole], axis=1)


# --- stars -------------------------------------------------------------------------------

def test_catalogue_size_order_and_unit_vectors():
    stars = load_star_catalogue()
    assert len(stars) >= 100_000
    assert np.all(np.diff(stars.vmag) >= 0)
    assert stars.directions.dtype == np.float32 and stars.directions.shape == (len(stars), 3)
    np.testing.assert_allclose(np.linalg.norm(stars.directions.astype(np.float64), axis=1), 1, atol=1e-6)
    assert all(len(getattr(stars, name)) == len(stars) for name in ("bv", "temperature", "mbol", "hip"))


def test_sirius_is_brightest_at_its_position():
    stars = load_star_catalogue()
    assert stars.hip[0] == 32349
    assert angle_deg(stars.directions[0].astype(np.float64), radec_to_vector(101.287, -16.716)) < 0.1
    canopus = np.flatnonzero(stars.hip == 30438)[0]
    assert canopus == 1 and angle_deg(stars.directions[1], radec_to_vector(95.988, -52.696)) < 0.1


def test_brighter_than_is_the_prefix_below_the_limit():
    stars = load_star_catalogue()
    bright = stars.brighter_than(6.0)
    assert 3000 < len(bright) < 10000 and np.all(bright.vmag < 6.0)
    assert np.all(stars.vmag[len(bright):] >= 6.0)
    assert np.array_equal(bright.directions, stars.directions[:len(bright)])
    with pytest.raises(ValueError, match="v_limit"):
        stars.brighter_than(np.nan)


def test_ballesteros_gives_the_sun_for_solar_colour():
    assert effective_temperature_from_bv(0.65) == pytest.approx(5800, abs=100)
    bv = np.linspace(-0.4, 2.0, 50)
    assert np.all(np.diff(effective_temperature_from_bv(bv)) < 0)      # redder is cooler


def test_flower_torres_bolometric_correction_of_the_sun():
    """Torres (2010): V☉ = −26.76 and M_bol,☉ = 4.73 go with these BC_V, so BC_V(T☉) = M_bol − M_V."""
    distance_modulus_1au = 5 * np.log10(10 * 648000 / np.pi)          # 10 pc in astronomical units
    sun_absolute_v = -26.76 + distance_modulus_1au
    expected = SUN_BOLOMETRIC_ABSOLUTE_MAGNITUDE - sun_absolute_v      # −0.08
    assert bolometric_correction_v(5772.0) == pytest.approx(expected, abs=0.01)
    # Bolometric corrections grow toward both hot and cool stars (flux leaves the V band).
    assert bolometric_correction_v(3500.0) < -1 and bolometric_correction_v(30000.0) < -2


def test_stored_derived_columns_follow_the_formulas():
    stars = load_star_catalogue()
    np.testing.assert_allclose(stars.temperature, effective_temperature_from_bv(stars.bv), rtol=1e-6)
    np.testing.assert_allclose(stars.mbol, stars.vmag + bolometric_correction_v(stars.temperature),
                               atol=1e-4)
    assert 0 < np.count_nonzero(~stars.has_bv) < len(stars) // 50
    assert np.all(stars.bv[~stars.has_bv] == np.float32(DEFAULT_BV))


def test_formula_input_is_checked():
    with pytest.raises(ValueError, match="bv"):
        effective_temperature_from_bv([0.5, np.nan])
    with pytest.raises(ValueError, match="temperature"):
        bolometric_correction_v(-5.0)


# --- Milky Way panorama ------------------------------------------------------------------

def sample_luminance(y, directions):
    """Nearest-pixel luminance of the panorama in J2000 directions (the renderer's lookup)."""
    height, width = y.shape
    uv = equirect_uv(directions)
    col = np.clip((uv[..., 0] * width).astype(int), 0, width - 1)
    row = np.clip((uv[..., 1] * height).astype(int), 0, height - 1)
    return y[row, col]


def test_galactic_centre_and_magellanic_cloud_land_on_bright_features():
    y = luminance(load_milky_way().rgb)
    gc = radec_to_vector(266.4, -28.9)
    assert sample_luminance(y, gc) > np.percentile(y, 99)
    lmc = radec_to_vector(80.9, -69.8)
    ring = radec_to_vector(80.9 + 25 * np.cos(np.linspace(0, 2 * np.pi, 36)) / np.cos(np.radians(70)),
                           -69.8 + 5 * np.sin(np.linspace(0, 2 * np.pi, 36)))
    assert sample_luminance(y, lmc) > 5 * np.median(sample_luminance(y, ring))


def test_galactic_plane_is_the_bright_band_and_the_poles_are_dark():
    y = luminance(load_milky_way().rgb)
    rotation = galactic_to_equatorial()
    longitude = np.radians(np.arange(0.0, 360.0, 1.0))

    def band(latitude_deg, sky_transform=np.eye(3)):  # noqa: B008 (never changed in place)
        """Panorama along a galactic latitude circle, optionally with the sky mis-oriented."""
        b = np.radians(latitude_deg)
        galactic = np.stack([np.cos(b) * np.cos(longitude), np.cos(b) * np.sin(longitude),
                             np.full_like(longitude, np.sin(b))], axis=-1)
        return sample_luminance(y, galactic @ rotation.T @ sky_transform.T)

    plane = np.median(band(0.0))
    assert plane > 10 * np.mean(band(60.0)) and plane > 10 * np.mean(band(-60.0))
    # Wrong orientations (RA mirrored; RA off by 90°, the source file's own offset) miss the band.
    mirrored = np.diag([1.0, -1.0, 1.0])
    quarter_turn = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    assert plane > 3 * np.median(band(0.0, mirrored)) and plane > 3 * np.median(band(0.0, quarter_turn))


def test_uv_round_trip_and_conventions():
    directions = RNG.standard_normal((5000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    uv = equirect_uv(directions)
    assert np.all((uv >= 0) & (uv < 1))
    np.testing.assert_allclose(equirect_directions(uv), directions, atol=1e-12)
    uv = RNG.uniform([0, 0.01], [1, 0.99], (5000, 2))
    np.testing.assert_allclose(equirect_uv(equirect_directions(uv)), uv, atol=1e-12)
    np.testing.assert_allclose(equirect_uv([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, -1]]),
                               [[0, 0.5], [0.25, 0.5], [0, 0], [0, 1]], atol=1e-15)
    with pytest.raises(ValueError, match="directions"):
        equirect_uv([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="uv"):
        equirect_directions([[0.5, 0.5, 0.5]])


def test_panorama_wraps_without_a_seam():
    rgb = load_milky_way().rgb
    seam = np.abs(rgb[:, 0] - rgb[:, -1]).mean()
    neighbours = np.mean([np.abs(rgb[:, j] - rgb[:, j + 1]).mean() for j in range(8, rgb.shape[1] - 8, 64)])
    assert seam < 1.5 * neighbours


def test_panorama_black_bodies_reproduce_pixel_luminance():
    sky = load_milky_way()
    assert sky.rgb.dtype == sky.temperature.dtype == sky.flux.dtype == np.float32
    assert sky.rgb.shape[:2] == sky.temperature.shape == sky.flux.shape and sky.rgb.shape[1] == 2 * sky.rgb.shape[0]
    assert np.all(np.isfinite(sky.flux)) and np.all(sky.flux >= 0)
    lit = sky.flux > 0
    t_min, t_max = MILKY_WAY_TEMPERATURE_RANGE
    assert np.all((sky.temperature[lit] >= t_min) & (sky.temperature[lit] <= t_max))
    rows, cols = RNG.integers(0, sky.flux.shape[0], 4000), RNG.integers(0, sky.flux.shape[1], 4000)
    reproduced = sky.flux[rows, cols] * luminance(blackbody_rgb(sky.temperature[rows, cols]))
    np.testing.assert_allclose(reproduced, luminance(sky.rgb[rows, cols]), rtol=1e-4, atol=1e-7)
