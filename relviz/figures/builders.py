"""The paper's figures 1–16 (arXiv:1511.06025): one small function per figure returning its scenes
and the key numbers it illustrates, computed with relviz.physics from those scenes (never typed in).
Angles in the numbers are in degrees unless named ``_arcsec``."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.optimize import brentq

from relviz.sky.catalog import load_star_catalogue
from relviz.figures.figure import Figure, Panel, scene
from relviz.figures.geometry import (
    aimed,
    angle_between,
    image_marks,
    images_of,
    one_plus_z,
    outline_marks,
    ring_look_angles,
    seen_from_hole,
    shown,
    silhouette_diameter,
    silhouette_width_fraction,
    sky_across_view,
    speed_relative_to_static,
    star_images,
    toward,
)
from relviz.figures.plot import plot_deflection
from relviz.physics.optics import E_R, trace
from relviz.physics.orbits import hyperbolic_threshold_speed, parabolic_sweep_from, tau_at_radius
from relviz.physics.rays import critical_look_angles
from relviz.scene import Scene
from relviz.view import View, sky_unit_vector

FIGURES = tuple(range(1, 17))
DEFAULT_PANEL_SIZE = (480, 360)
ARCSEC_PER_RAD = 180.0 * 3600.0 / math.pi

# Where the observers are on the sky (docs/figures.md):
CHECKER_HOLE = {"longitude": 2.5, "latitude": 32.4}  # e_r at latitude 32.4°: the hole toward −32.4° (Fig. 6)
SOUTHERN_HOLE = {"longitude": 281.870, "latitude": 76.552}  # the hole 0.3° from HIP 32548 = HD 49359 (Fig. 9)
GALACTIC_FALL = {"longitude": 86.417, "latitude": 29.008}  # the hole toward Sgr A* (RA 266.417°, Dec −29.008°)
MILKY_WAY = {"background": "milky-way", "stars": True, "star_magnitude_limit": 8.0}
SPECIAL_RELATIVITY_ONLY = {"lensing": False, "gravitational_shift": False, "amplification": False}



# -- Fig. 1: the deflection function -------------------------------------------------------------

def figure_1(panel_size):
    """φ∞(δ) of the free-falling observer at r = 30: the silhouette edge where it diverges."""
    r = 30.0
    view = View.from_scene(scene(observer={"motion": "free-fall", "r": r}))
    edge = float(critical_look_angles(r)[0])
    ring = float(ring_look_angles(view, [math.pi])[0])
    reach = 5.5 * math.pi  # the paper: "values of abs(φ∞) slightly larger than 5π"
    numbers = {"r": r, "silhouette_angular_radius_deg": math.degrees(math.pi - edge),
               "edge_look_angle_deg": math.degrees(edge),
               "einstein_ring_delta_deg": math.degrees(math.pi - ring),
               "plotted_phi_inf_up_to_pi": round(reach / math.pi, 12)}
    size = (2 * panel_size[0], 2 * panel_size[1])
    return Figure(1, "The deflection function φ∞(δ), free fall at r = 30 M", numbers,
                  plot=plot_deflection(r, size, reach))


# -- Figs. 2–5: special relativity ---------------------------------------------------------------

def _uniform(speed: float, look: str, effects: dict) -> Scene:
    return scene(spacetime={"mass": 0.0}, observer={"motion": "uniform", "speed": speed},
                 camera={"look": look, "fov": 90.0}, effects={**SPECIAL_RELATIVITY_ONLY, **effects})


def figure_2(panel_size):
    """Aberration alone at v = 0, 0.3, 0.6, 0.9: the sky between the 90° view's edges, and the poles."""
    effects = {"doppler": False, "intensity": False}
    speeds = (0.0, 0.3, 0.6, 0.9)
    panels = tuple(Panel(f"v = {v:g} c", _uniform(v, "forward", effects)) for v in speeds)
    fastest = View.from_scene(panels[-1].scene)
    poles = shown(fastest, np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]]) @ fastest.to_sky)
    numbers = {"speeds": list(speeds),
               "sky_between_vertical_edges_deg": [sky_across_view(View.from_scene(p.scene)) for p in panels],
               "poles_separation_at_fastest_deg": math.degrees(angle_between(*poles))}
    return Figure(2, "Aberration alone, looking forward, 90° field", numbers, panels)


def _special_relativity(number: int, title: str, effects: dict) -> Figure:
    """Figs. 3–5: v = 0.5 front, right, rear, and at rest; the shifts ahead and behind (all on)."""
    v = 0.5
    panels = tuple(Panel(label, _uniform(speed, look, effects)) for label, speed, look in
                   (("front", v, "forward"), ("right", v, "right"), ("rear", v, "backward"),
                    ("at rest", 0.0, "forward")))
    shifted = View.from_scene(_uniform(v, "forward", {"doppler": True, "intensity": True}))
    front, rear = one_plus_z(shifted, [shifted.motion, -shifted.motion])
    side = one_plus_z(shifted, [shifted.camera_basis[:, 0]])[0]  # the right view's centre
    numbers = {"speed": v,
               "sky_across_front_view_deg": sky_across_view(View.from_scene(panels[0].scene)),
               "sky_across_rear_view_deg": sky_across_view(View.from_scene(panels[2].scene)),
               "one_plus_z_front": float(front), "one_plus_z_side": float(side), "one_plus_z_rear": float(rear),
               "intensity_factor_front": float(front) ** -4, "intensity_factor_rear": float(rear) ** -4}
    return Figure(number, title, numbers, panels)


def figure_3(panel_size):
    return _special_relativity(3, "v = 0.5 c: aberration only", {"doppler": False, "intensity": False})


def figure_4(panel_size):
    return _special_relativity(4, "v = 0.5 c: aberration and Doppler colour (intensity kept)",
                               {"doppler": True, "intensity": False})


def figure_5(panel_size):
    return _special_relativity(5, "v = 0.5 c: aberration, Doppler colour and intensity (1 + z)⁻⁴",
                               {"doppler": True, "intensity": True})


# -- Figs. 6–8: a static observer ------------------------------------------------------------------

def _static(r: float, fov: float = 90.0, pitch: float = 0.0, **tables) -> Scene:
    return scene(observer={"motion": "static", "r": r, **CHECKER_HOLE},
                 camera={"look": "hole", "fov": fov, "pitch": pitch}, **tables)


def _static_numbers(view: View) -> dict[str, float]:
    """z of the sky straight away from the hole (the same everywhere for a static observer: it is
    gravitational only) and the silhouette's radius."""
    return {"z": float(one_plus_z(view, [E_R])[0]) - 1.0,
            "silhouette_angular_radius_deg": silhouette_diameter(view) / 2.0}


def figure_6(panel_size):
    """Static at r = 30 without and with the hole: the silhouette (Synge), the ring, the blueshift."""
    with_hole = _static(30.0)
    view = View.from_scene(with_hole)
    numbers = {"r": 30.0, **_static_numbers(view),
               "einstein_ring_deg": math.degrees(seen_from_hole(view, ring_look_angles(view, [math.pi])[0]))}
    panels = (Panel("no black hole", _static(30.0, effects={"lensing": False, "gravitational_shift": False})),
              Panel("r = 30 M, with the black hole", with_hole))
    return Figure(6, "Static observer at r = 30 M looking at the hole, without and with it", numbers, panels,
                  columns=1)


# Fig. 7 looks 90° away from the hole (the hole straight below the view): the silhouette's edge, a
# circle of the Synge radius α round the hole, passes α − 90° above the centre. In a stereographic
# view (circles stay circles) it is convex round the hole for α < 90° (r > 3), the straight line
# through the centre for α = 90° (r = 3: the silhouette is half the sky) and bends round the sky
# beyond (r < 3): the black region turns concave, as the caption says. A view centred on the hole
# would draw every silhouette as a circle.
FIG7_RADII = (4.0, 3.0, 2.5)
FIG7_PITCH, FIG7_FOV = 90.0, 180.0
FIG7_EDGE_WORDS = {1: "convex", 0: "straight", -1: "concave"}


def figure_7(panel_size):
    """Static at r = 4, 3, 2.5, looking perpendicular to the hole: z_grav = √(1 − 2/r) − 1 and the
    silhouette's edge convex, straight (half the sky) and concave."""
    numbers: dict[str, Any] = {"r": list(FIG7_RADII), "view_from_hole_deg": FIG7_PITCH, "fov_deg": FIG7_FOV}
    views = [View.from_scene(_static(r, fov=FIG7_FOV, pitch=FIG7_PITCH)) for r in FIG7_RADII]
    for key in ("z", "silhouette_angular_radius_deg"):
        numbers[key] = [_static_numbers(view)[key] for view in views]
    numbers["silhouette_diameter_deg"] = [2.0 * x for x in numbers["silhouette_angular_radius_deg"]]
    # the edge crosses the view's vertical centre line α − 90° above the centre (below if negative)
    numbers["edge_above_view_centre_deg"] = [a - FIG7_PITCH for a in numbers["silhouette_angular_radius_deg"]]
    shapes = [FIG7_EDGE_WORDS[int(np.sign(round(90.0 - a, 9)))] for a in numbers["silhouette_angular_radius_deg"]]
    numbers["edge_shape"] = shapes
    panels = tuple(Panel(f"r = {r:g} M: edge {shape}", view.scene) for r, shape, view in zip(FIG7_RADII, shapes, views))
    return Figure(7, "Static observers at r = 4, 3, 2.5 M, looking 90° from the hole", numbers, panels, columns=1)


SECOND_RING_FIELD_ARCSEC = 20.0  # f > 1 next to the ring φ∞ = 2π over about 1″ (docs/figures.md)


def figure_8(panel_size):
    """Fig. 6's checkerboard modulated by the amplification f at r = 30, the upper-left quadrant of
    the silhouette (as the paper's zoom) and a 20″ field across the ring φ∞ = 2π, where the second,
    thin region of amplification is resolved: the two rings φ∞ = π, 2π."""
    base = _static(30.0, render={"amplification_map": True})
    view = View.from_scene(base)
    edge_deg = silhouette_diameter(view) / 2.0
    rings = np.degrees(seen_from_hole(view, ring_look_angles(view, [math.pi, 2 * math.pi])))
    quadrant = toward(base.with_changes({"camera.fov": 1.5 * edge_deg, "render.supersample": 4}),
                      edge_deg / math.sqrt(2.0), 135.0)
    field = SECOND_RING_FIELD_ARCSEC / 3600.0
    ring = toward(base.with_changes({"camera.fov": field, "render.supersample": 4}), float(rings[1]), 135.0)
    numbers = {"r": 30.0, "silhouette_angular_radius_deg": edge_deg, "einstein_ring_deg": float(rings[0]),
               "second_ring_deg": float(rings[1]),
               "second_ring_outside_edge_arcsec": float(rings[1] - edge_deg) * 3600.0,
               "second_ring_field_arcsec": SECOND_RING_FIELD_ARCSEC}
    panels = (Panel("f × checkerboard, r = 30 M", base),
              Panel("upper-left quadrant of the silhouette", quadrant),
              Panel(f"{SECOND_RING_FIELD_ARCSEC:g}″ across the ring φ∞ = 2π (upper left)", ring))
    return Figure(8, "Lensing amplification f on Fig. 6's checkerboard, r = 30 M", numbers, panels, columns=1)


# -- Figs. 9–11: the Milky Way, multiple and ghost images ----------------------------------------

def _southern(fov: float = 90.0, roll: float = 0.0, **render) -> Scene:
    return scene(observer={"motion": "static", "r": 30.0, **SOUTHERN_HOLE},
                 camera={"look": "hole", "fov": fov, "roll": roll}, sky=MILKY_WAY, render=render)


HIP_BEHIND_HOLE = 32548  # HD 49359, the paper's mag-7 star almost exactly behind the hole


def _behind_the_hole(view: View, orders):
    """φ★ of HD 49359 and the observer-frame directions of its images of the given orders."""
    catalogue = load_star_catalogue()
    return star_images(view, catalogue.directions[np.flatnonzero(catalogue.hip == HIP_BEHIND_HOLE)[0]], orders)


def _star_image_numbers(view: View, orders) -> dict[str, Any]:
    phi_star, images = _behind_the_hole(view, orders)
    rays = trace(view.observer, images, view.scene.effects, view.scene.spacetime.extension, view.table)
    hole = shown(view, -E_R)
    star = np.flatnonzero(load_star_catalogue().hip == HIP_BEHIND_HOLE)[0]
    return {"star_hip": HIP_BEHIND_HOLE, "star_from_behind_the_hole_deg": math.degrees(math.pi - phi_star),
            "star_bolometric_magnitude": float(load_star_catalogue().mbol[star]),
            "image_orders": list(orders),
            "image_from_hole_deg": np.degrees(angle_between(images, hole)).tolist(),
            "image_amplification": np.asarray(rays.amplification).tolist(),
            "image_magnitude_change": (-2.5 * np.log10(rays.amplification)
                                       + 10.0 * np.log10(rays.one_plus_z)).tolist()}


# Fig. 9's caption circles these, placing α and β Cen and γ Cru in the upper left quadrant, the SMC
# in the lower left and α Car on the right: the view is rolled by 90° to put them there.
SOUTHERN_ROLL = 90.0
SOUTHERN_NAMED = (("alpha Cen", 71683), ("beta Cen", 68702), ("gamma Cru", 61084), ("alpha Car", 30438),
                  ("Sirius", 32349), ("HD 49359", HIP_BEHIND_HOLE))
# The Magellanic clouds' centres (J2000 RA, Dec in degrees)
MAGELLANIC = (("SMC", (13.187, -72.829)), ("LMC", (80.894, -69.756)))
# The LMC spans about 10.75° × 9.17° of sky (NED): Fig. 9 outlines its images as those of a disc 5°
# in radius; 9° from the point behind the hole, it is imaged into the caption's "very large U-shaped
# structure": an arc outside the Einstein ring below the hole and one inside it above.
LMC_RADIUS_DEG = 5.0


def named_stars(names) -> list:
    """(label, J2000 direction, HIP) of catalogue stars given as (label, HIP)."""
    catalogue = load_star_catalogue()
    return [(label, catalogue.directions[np.flatnonzero(catalogue.hip == hip)[0]], hip) for label, hip in names]


def named_places(places) -> list:
    """(label, direction, None) of places given as (label, (longitude, latitude))."""
    return [(label, sky_unit_vector(*where), None) for label, where in places]


def figure_9(panel_size):
    """The southern Milky Way past the hole from r = 30, rolled as the paper's: every star twice,
    HD 49359 on the ring; the caption's stars and clouds marked (both images where in view)."""
    base = _southern(roll=SOUTHERN_ROLL)
    view = View.from_scene(base)
    size = (2 * panel_size[1], 2 * panel_size[1])  # a square view, as the paper's
    numbers = {"r": 30.0, "silhouette_angular_radius_deg": silhouette_diameter(view) / 2.0,
               "einstein_ring_deg": math.degrees(seen_from_hole(view, ring_look_angles(view, [math.pi])[0])),
               **_star_image_numbers(view, (0, 1))}
    clouds = named_places(MAGELLANIC)
    marks = (image_marks(view, named_stars(SOUTHERN_NAMED) + clouds[:1], size)
             + outline_marks(view, clouds[1:], LMC_RADIUS_DEG, size))
    return Figure(9, "Multiple images: the southern Milky Way past the hole, static at r = 30 M", numbers,
                  (Panel("r = 30 M, 90° field", base),), columns=1, view_size=size, marks=tuple(marks))


def figure_10(panel_size):
    """Zooms between the silhouette and the ring onto HD 49359's third and fourth images (φ∞ ≈ 3π),
    rolled as Fig. 9 so that the segment joining its first two images runs level through both:
    the sky at exposure 1 with the stars added at an exposure that shows the fainter ghost as a
    magnitude-0 star is at exposure 1 (a star keeps its light per pixel at any zoom, while the sky's
    light per pixel is its radiance: at exposure 1 a 12th-magnitude ghost is invisible)."""
    fov = 0.05
    view = View.from_scene(_southern(fov=fov, roll=SOUTHERN_ROLL))  # rolled as Fig. 9: the images' segment level
    numbers = _star_image_numbers(view, (2, 3))
    edge = silhouette_diameter(view) / 2.0
    numbers["image_outside_edge_arcsec"] = [(a - edge) * 3600.0 for a in numbers["image_from_hole_deg"]]
    faintest = numbers["star_bolometric_magnitude"] + max(numbers["image_magnitude_change"])
    exposure = 10.0 ** (0.4 * faintest)
    numbers.update({"fov_deg": fov, "faintest_image_magnitude": faintest, "stars_exposure": exposure})
    _, images = _behind_the_hole(view, (2, 3))
    panels, marks = [], []
    for i, (k, direction) in enumerate(zip((2, 3), images)):
        pointed = aimed(view.scene, direction)
        panels.append(Panel(f"image {k + 1} of HD 49359, {fov * 3600:.0f}″ field, stars ×{exposure:.2g}", pointed,
                            stars_exposure=exposure))
        marks += image_marks(View.from_scene(pointed), named_stars([("HD 49359", HIP_BEHIND_HOLE)]), panel_size, i,
                             orders=(2, 3))
    return Figure(10, "Ghost images of HD 49359 on both sides of the silhouette", numbers, tuple(panels),
                  columns=1, marks=tuple(marks))


FIG11_LAST_FIELD_DEG = 0.160 / 3600.0  # the paper's last view: "a field of view around 160 mas"


def figure_11(panel_size):
    """Nine views from 90° down to 160 mas (the paper's), each zoomed by the same factor (×6.2)
    toward the top edge: the rings φ∞ = kπ close in on the edge by e^−π each; the shader's float32
    look angle (its spacing at ψ_a, mapped to the view) bounds the orders a float32 chain resolves.
    The observer's axes are turned about e_r so that the zooms go where the Galactic disc's first
    ghost image (order 1) comes closest to the edge, 0.41° outside it: the 3rd view shows it as a
    large band, as the paper's ("In the 3rd view, one sees the first ghost image as a large band");
    the LMC's images are marked where they fall."""
    level = View.from_scene(_southern())
    lmc = named_places([m for m in MAGELLANIC if m[0] == "LMC"])
    azimuth, _ = disc_ghost_closest_to_edge(level)
    # turning e_t by a heading H about e_r turns the sky shown round the hole by −H
    base = _southern().with_changes({"observer.heading": level.scene.observer.heading + azimuth - 90.0})
    view = View.from_scene(base)
    edge_psi = float(critical_look_angles(view.observer.r)[0])
    edge = float(seen_from_hole(view, edge_psi))
    orders = np.arange(8)
    rings = seen_from_hole(view, ring_look_angles(view, (orders + 1) * math.pi))
    step = float(np.spacing(np.float32(edge_psi)))
    scale = abs(float(seen_from_hole(view, edge_psi - 1e-6)) - edge) / 1e-6  # dα/dψ at the edge
    outside = (rings - edge) * ARCSEC_PER_RAD
    bands = outside[:-1] - outside[1:]  # order k ≥ 1 lies between the rings φ∞ = kπ and (k + 1)π
    resolution = step * scale * ARCSEC_PER_RAD
    fovs = [90.0 * (FIG11_LAST_FIELD_DEG / 90.0) ** (i / 8.0) for i in range(9)]
    aspect = panel_size[1] / panel_size[0]
    panels = [Panel("90°", base)] + [
        Panel(_angle_label(f), toward(base.with_changes({"camera.fov": f}),
                                       math.degrees(edge) + 0.25 * f * aspect, 90.0)) for f in fovs[1:]]
    numbers = {"r": 30.0, "fov_deg": fovs, "silhouette_angular_radius_deg": math.degrees(edge),
               "ring_phi_inf_over_pi": (orders + 1).tolist(), "ring_from_hole_deg": np.degrees(rings).tolist(),
               "ring_outside_edge_arcsec": outside.tolist(),
               "ring_ratio_to_previous": (outside[1:] / outside[:-1]).tolist(),
               "image_order_band_arcsec": dict(zip(map(str, orders[1:]), bands.tolist())),
               "float32_look_angle_ulp_arcsec": resolution,
               "orders_wider_than_4_ulp": [int(k) for k, w in zip(orders[1:], bands) if w > 4 * resolution]}
    marks = [m for i, panel in enumerate(panels)
             for m in image_marks(View.from_scene(panel.scene), lmc, panel_size, i, orders=(0, 1, 2))]
    return Figure(11, f"Zooming ×{fovs[0] / fovs[1]:.2g} at a time toward the silhouette's edge, static at r = 30 M",
                  numbers, tuple(panels), columns=3, marks=tuple(marks))


def disc_ghost_closest_to_edge(view: View, step_deg: float = 0.05) -> tuple[float, float]:
    """Where the order-1 image of the Galactic equator comes closest to the silhouette's edge: its
    screen azimuth round the hole's image (deg, 0° right, 90° up) and its angle from the hole (deg).
    It is the image of the equator's point farthest from behind the hole, on the side of its nearest."""
    plane = np.array([galactic(longitude, 0.0) for longitude in np.arange(0.0, 360.0, step_deg)])
    ghosts = images_of(view, plane, 1)
    from_hole = np.degrees(angle_between(ghosts, shown(view, -E_R)))
    right, up, _ = view.camera_basis.T @ ghosts[np.nanargmin(from_hole)]
    return math.degrees(math.atan2(up, right)), float(np.nanmin(from_hole))


def _angle_label(fov_deg: float) -> str:
    if fov_deg >= 1.0:
        return f"{fov_deg:.3g}°"
    if fov_deg * 60.0 >= 1.0:
        return f"{fov_deg * 60.0:.3g}′"
    return f"{fov_deg * 3600.0:.3g}″"


# -- Figs. 12–16: moving observers -----------------------------------------------------------------

# J2000 equatorial from Galactic axes: the transpose of the IAU equatorial → Galactic rotation
GALACTIC_TO_J2000 = np.array([[-0.0548755604, -0.8734370902, -0.4838350155],
                              [0.4941094279, -0.4448296300, 0.7469822445],
                              [-0.8676661490, -0.1980763734, 0.4559837762]]).T


def galactic(longitude: float, latitude: float) -> np.ndarray:
    """J2000 unit vector at Galactic longitude and latitude (degrees)."""
    return GALACTIC_TO_J2000 @ sky_unit_vector(longitude, latitude)


def galactic_orbit(e_r: tuple[float, float], e_t: tuple[float, float]) -> dict:
    """The placement of an observer whose e_r and e_t at τ = 0 point to the given (perpendicular)
    Galactic (longitude, latitude) in degrees: the scene's longitude, latitude and heading of e_t
    (relviz.view.local_to_sky)."""
    radial, ahead = galactic(*e_r), galactic(*e_t)
    ra = math.atan2(radial[1], radial[0])
    east = np.array([-math.sin(ra), math.cos(ra), 0.0])
    north = np.cross(radial, east)
    return {"longitude": math.degrees(ra) % 360.0, "latitude": math.degrees(math.asin(radial[2])),
            "heading": math.degrees(math.atan2(ahead @ north, ahead @ east))}


# The paper's Fig. 12 sees, at r = 30 M, Orion in the lower left and Taurus at the bottom centre round
# the hole, and at r = 6 M looking ahead Ursa Major in the upper right: the orbits turn toward
# increasing Galactic longitude, the first in the Galactic plane with the hole 5° from the
# anticentre, the second heading 25° above the plane toward longitude 165°.
HOLE_LONGITUDE = 175.0
AHEAD_BELOW_URSA_MAJOR = galactic_orbit((75.0, 0.0), (165.0, 25.0))


def _moving(observer: dict, look: str, fov: float = 90.0, place=None) -> Scene:
    place = place or _in_galactic_plane(HOLE_LONGITUDE)
    return scene(observer={**observer, **place}, camera={"look": look, "fov": fov}, sky=MILKY_WAY)


def _front_rear(view: View) -> tuple[float, float]:
    front, rear = one_plus_z(view, [view.motion, -view.motion])
    return float(front), float(rear)


ORION = (("Betelgeuse (Ori)", 27989), ("Rigel (Ori)", 24436), ("Bellatrix (Ori)", 25336),
         ("Alnilam (Ori)", 26311))
TAURUS = (("Aldebaran (Tau)", 21421), ("Elnath (Tau)", 25428), ("Pleiades (Tau)", 17702))
URSA_MAJOR = (("Dubhe (UMa)", 54061), ("Merak (UMa)", 53910), ("Alioth (UMa)", 62956),
              ("Mizar (UMa)", 65378), ("Alkaid (UMa)", 67301))


def figure_12(panel_size):
    """Circular orbits: r = 30 looking at the hole, r = 6 looking ahead; speeds and shifts; Orion and
    Taurus marked at r = 30, Ursa Major at r = 6 (their primary images)."""
    outer = _moving({"motion": "circular", "r": 30.0}, "hole")
    inner = _moving({"motion": "circular", "r": 6.0}, "forward", place=AHEAD_BELOW_URSA_MAJOR)
    views = [View.from_scene(s) for s in (outer, inner)]
    front, rear = _front_rear(views[1])
    numbers = {"r": [30.0, 6.0], "speed_relative_to_static": [speed_relative_to_static(v) for v in views],
               "z_front_at_6": front - 1.0, "z_rear_at_6": rear - 1.0,
               "silhouette_diameter_at_30_deg": silhouette_diameter(views[0])}
    panels = (Panel("circular r = 30 M, looking at the hole", outer), Panel("circular r = 6 M, ahead", inner))
    marks = (image_marks(views[0], named_stars(ORION + TAURUS), panel_size, 0, orders=(0,))
             + image_marks(views[1], named_stars(URSA_MAJOR), panel_size, 1, orders=(0,)))
    return Figure(12, "Circular orbits, r = 30 M and 6 M", numbers, panels, columns=1, marks=tuple(marks))


def _in_galactic_plane(hole_longitude: float, turn: int = 1) -> dict:
    """An orbit in the Galactic plane turning toward increasing longitude (turn = 1, the orbit normal
    toward the north Galactic pole) or decreasing (−1, toward the south pole), whose observer sees
    the hole toward Galactic `hole_longitude` at τ = 0."""
    return galactic_orbit((hole_longitude - 180.0, 0.0), (hole_longitude - 180.0 + 90.0 * turn, 0.0))


def _seeing_hole_toward(observer: dict, hole_longitude: float, turn: int = 1) -> dict:
    """The orbit of _in_galactic_plane turned about the Galactic pole so that the observer at its τ
    (not at τ = 0) sees the hole toward Galactic `hole_longitude`."""
    place = _in_galactic_plane(hole_longitude, turn)
    e_r = View.from_scene(_moving(observer, "forward", place=place)).to_sky[:, 0]
    x, y, _ = GALACTIC_TO_J2000.T @ e_r
    seen = math.degrees(math.atan2(-y, -x))  # the hole is toward −e_r
    return _in_galactic_plane(2.0 * hole_longitude - seen, turn)


# Fig. 14's far view shows the hole "barely visible (below the brightest central, orange star)":
# the fly-bys turn toward decreasing Galactic longitude (the south Galactic pole up in their views)
# and their far views see the hole toward l = 200° in the plane, 9° below Betelgeuse (b = −9°),
# 20° from the anticentre; Betelgeuse is marked in Figs. 14 and 15.
FLY_BY_HOLE_LONGITUDE = 200.0
BETELGEUSE = (("Betelgeuse", 27989),)


def _fly_by(number: int, title: str, observer: dict, far_tau: float, extra: dict, marked=(),
            panel_size=DEFAULT_PANEL_SIZE) -> Figure:
    """Far and periastron views (τ = 0) of an orbit from infinity, looking ahead: speeds relative to
    the static observer and to a distant one, silhouette sizes, 1 + z ahead, the azimuth swept; the
    primary images of the `marked` stars in the far view."""
    far_place = _seeing_hole_toward({**observer, "tau": far_tau}, FLY_BY_HOLE_LONGITUDE, turn=-1)
    base = _moving({**observer, "tau": 0.0}, "forward", place=far_place)
    far = base.with_changes({"observer.tau": far_tau})
    views = [View.from_scene(s) for s in (far, base)]
    front, _ = _front_rear(views[1])
    periastron = views[1].state
    numbers = {**extra, "far_tau": far_tau, "far_r": views[0].state.r,
               "speed_relative_to_static": [speed_relative_to_static(v) for v in views],
               # r dφ/dt = (L/r²)(A/E) r: the speed a distant observer measures (paper, Fig. 13)
               "distant_observer_speed_at_periastron":
                   periastron.L * (1.0 - 2.0 / periastron.r) / (periastron.r * periastron.ut_cov),
               "silhouette_diameter_deg": [silhouette_diameter(v) for v in views],
               "far_silhouette_width_fraction": silhouette_width_fraction(views[0], panel_size),
               "one_plus_z_ahead_at_periastron": front,
               "azimuth_swept_deg": math.degrees(views[1].state.phi - views[0].state.phi)}
    panels = (Panel(f"far: r = {views[0].state.r:.1f} M", far),
              Panel(f"periastron: r = {views[1].state.r:g} M", base))
    marks = image_marks(views[0], named_stars(marked), panel_size, 0, orders=(0,)) if marked else []
    return Figure(number, title, numbers, panels, columns=1, marks=tuple(marks))


PARABOLIC_PERIASTRON = 4.02
PARABOLIC_FAR_RADIUS = 40.0


def _parabolic_far_tau() -> float:
    incoming = _moving({"motion": "parabolic", "r_periastron": PARABOLIC_PERIASTRON}, "forward")
    return tau_at_radius(incoming.trajectory(), PARABOLIC_FAR_RADIUS, direction=-1)


def figure_13(panel_size):
    """Pseudo-parabolic orbit, periastron 4.02: v_per = √(2/r_p), the distant observer's v_per √(1 − 2/r_p)."""
    r_p = PARABOLIC_PERIASTRON
    far_tau = _parabolic_far_tau()
    sweeps = {f"{r:g}": parabolic_sweep_from(r_p, r) for r in (20.0, PARABOLIC_FAR_RADIUS, 100.0, 1000.0, math.inf)}
    paper_periastron = brentq(lambda rp: parabolic_sweep_from(rp) - 831.0, 4.0 + 1e-9, r_p)
    return _fly_by(13, f"Pseudo-parabolic orbit, periastron {r_p:g} M", {"motion": "parabolic", "r_periastron": r_p},
                   far_tau, {"r_periastron": r_p, "azimuth_swept_from_r_deg": sweeps,
                             "periastron_for_831_deg_from_infinity": paper_periastron}, panel_size=panel_size)


def _hyperbolic(number: int, r_p: float, panel_size) -> Figure:
    threshold = hyperbolic_threshold_speed(r_p)
    v_inf = math.ceil(threshold * 1000.0) / 1000.0  # the next 0.001 c above the threshold
    return _fly_by(number, f"Pseudo-hyperbolic orbit, periastron {r_p:g} M, v∞ = {v_inf:.3f} c",
                   {"motion": "hyperbolic", "r_periastron": r_p, "v_infinity": v_inf}, _parabolic_far_tau(),
                   {"r_periastron": r_p, "threshold_v_infinity": threshold, "v_infinity": v_inf}, BETELGEUSE,
                   panel_size)


def figure_14(panel_size):
    """Just above the threshold for r_p = 3.5; the far view is as long before periastron as Fig. 13's."""
    return _hyperbolic(14, 3.5, panel_size)


def figure_15(panel_size):
    return _hyperbolic(15, 3.1, panel_size)


def figure_16(panel_size):
    """Radial plunge: ahead just before and after the horizon, sideways near r = 0; the silhouette
    is 2 arccos(23/31) across at r = 2 and tends to 180°; 1 + z at most 2 at the horizon."""
    plunge = {"motion": "free-fall"}
    panels = (Panel("r = 2.05 M, ahead", _moving({**plunge, "r": 2.05}, "forward", 120.0, GALACTIC_FALL)),
              Panel("r = 1.95 M, ahead", _moving({**plunge, "r": 1.95}, "forward", 120.0, GALACTIC_FALL)),
              Panel("r = 0.01 M, sideways", _moving({**plunge, "r": 0.01}, "right", 120.0, GALACTIC_FALL)))
    at_horizon = View.from_scene(_moving({**plunge, "r": 2.0}, "forward", 120.0, GALACTIC_FALL))
    sky_look_angles = np.linspace(0.0, float(critical_look_angles(2.0)[0]), 721)[:-1]  # the edge excluded
    looks = np.stack([np.cos(sky_look_angles), np.sin(sky_look_angles), 0 * sky_look_angles], axis=-1)
    toward_singularity = (1e-3, 1e-6, 1e-9)  # the reference observer itself: the silhouette is 2(π − ψ_a)
    diameters = [2.0 * math.degrees(math.pi - float(critical_look_angles(r)[0])) for r in toward_singularity]
    numbers = {"r": [p.scene.observer.r for p in panels],
               "silhouette_diameter_deg": [silhouette_diameter(View.from_scene(p.scene)) for p in panels],
               "silhouette_diameter_at_horizon_deg": silhouette_diameter(at_horizon),
               "silhouette_diameter_toward_r0_deg": {f"{r:g}": d for r, d in zip(toward_singularity, diameters)},
               "max_one_plus_z_at_horizon": float(np.max(one_plus_z(at_horizon, looks)))}
    return Figure(16, "Radial plunge from rest at infinity, through the horizon", numbers, panels, columns=1)


FIGURE_BUILDERS: dict[int, Callable[[tuple[int, int]], Figure]] = {
    1: figure_1, 2: figure_2, 3: figure_3, 4: figure_4, 5: figure_5, 6: figure_6, 7: figure_7, 8: figure_8,
    9: figure_9, 10: figure_10, 11: figure_11, 12: figure_12, 13: figure_13, 14: figure_14, 15: figure_15,
    16: figure_16}


def build_figure(number: int, panel_size: tuple[int, int] = DEFAULT_PANEL_SIZE) -> Figure:
    """Figure `number` (1–16): its scenes and numbers (and Fig. 1's plot), not yet rendered."""
    if number not in FIGURE_BUILDERS:
        raise ValueError(f"only: figures are numbered 1–16 (got {number})")
    return FIGURE_BUILDERS[number](panel_size)
