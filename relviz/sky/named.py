"""The objects a view can name (relviz.sky.labels places them; a lesson step's ``labels`` lists them):
the brightest stars by their proper names, the stars the lessons and figures name, fixed places on
the sky, and the two curves (the silhouette's edge, the Einstein ring). Directions are J2000 unit
vectors (relviz.sky.catalog). No Qt, no GL."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from relviz.sky.catalog import load_star_catalogue
from relviz.view import sky_unit_vector

# The brightest stars of the shipped catalogue (V < 1.6, data/stars.npz) by Hipparcos number, with
# their IAU proper names (IAU Working Group on Star Names, "IAU Catalog of Star Names", 2016–2022),
# and the stars the lessons and figures name (HD 49359 = HIP 32548: paper Fig. 9; Orion, Taurus,
# Ursa Major: Fig. 12).
NAMED_STARS = (
    (32349, "Sirius"), (30438, "Canopus"), (69673, "Arcturus"), (71683, "Rigil Kentaurus"),
    (91262, "Vega"), (24608, "Capella"), (24436, "Rigel"), (37279, "Procyon"), (7588, "Achernar"),
    (27989, "Betelgeuse"), (68702, "Hadar"), (97649, "Altair"), (60718, "Acrux"), (21421, "Aldebaran"),
    (65474, "Spica"), (80763, "Antares"), (37826, "Pollux"), (113368, "Fomalhaut"), (62434, "Mimosa"),
    (102098, "Deneb"), (71681, "Toliman"), (49669, "Regulus"), (33579, "Adhara"), (36850, "Castor"),
    (61084, "Gacrux"), (32548, "HIP 32548"), (25336, "Bellatrix"), (25428, "Elnath"), (17702, "Alcyone"),
    (54061, "Dubhe"), (53910, "Merak"), (62956, "Alioth"),
)
# Fixed places (J2000 RA, Dec in degrees): the Magellanic Clouds' centres (NED: LMC 05h23m34.6s
# −69°45′22″, SMC 00h52m44.8s −72°49′43″), Sgr A* for the Galactic centre (Reid & Brunthaler 2004),
# and the sky's poles, which the checkerboard paints as caps.
SKY_PLACES = (
    ("LMC", (80.894, -69.756)), ("SMC", (13.187, -72.829)), ("Galactic centre", (266.417, -29.008)),
    ("north pole", (0.0, 90.0)), ("south pole", (0.0, -90.0)),
)
SILHOUETTE, RING = "silhouette", "Einstein ring"
CURVES = (SILHOUETTE, RING)


@dataclass(frozen=True)
class SkyObject:
    """A named direction on the sky (J2000 unit vector); ``hip`` for a catalogue star."""

    name: str
    direction: np.ndarray
    hip: int | None = None


@functools.cache
def sky_objects() -> dict[str, SkyObject]:
    """Every nameable object by name: the named stars (directions from the catalogue) and places
    (read once; do not change the dict)."""
    catalogue = load_star_catalogue()
    objects = {}
    for hip, name in NAMED_STARS:
        index = np.flatnonzero(catalogue.hip == hip)
        if len(index):
            objects[name] = SkyObject(name, np.asarray(catalogue.directions[index[0]], dtype=float), hip)
    for name, (ra, dec) in SKY_PLACES:
        objects[name] = SkyObject(name, sky_unit_vector(ra, dec))
    return objects


def known_names() -> tuple[str, ...]:
    """The names a lesson's ``labels`` may use: the objects, then the curves."""
    return (*sky_objects(), *CURVES)
