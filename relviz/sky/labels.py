"""What a view can point at: named sky objects at each of their images, the silhouette's edge and the
Einstein ring as curves, an angle scale from the view's centre, and the two angles the narration
quotes (from the view's centre, from the hole). Pure numpy, from relviz.physics and the scene's View;
the window's labels (L) and the lessons' ``labels`` key use it, headless tests check it.

Images: a star at angle φ★ from e_r has its order-k image where φ∞ = kπ + φ★ (k even) or
(k + 1)π − φ★ (k odd) (paper section V, :mod:`relviz.physics.images`); with lensing off (or in flat
spacetime) only the direct image, at the star's direction in the effects frame. Each direction in the
free-fall frame P is then aberrated to the observer's (as the switches say) and projected, exactly as
relviz.render.stars places the star sprites, so a label sits on its star's blob.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from relviz.physics.camera import direction_to_pixel
from relviz.physics.images import (
    from_observer,
    image_directions,
    in_radial_plane,
    seen_velocity,
    to_observer,
)
from relviz.physics.optics import E_R, trace
from relviz.physics.rays import SKY, critical_look_angles
from relviz.render.stars import image_orders
from relviz.sky.catalog import load_star_catalogue
from relviz.sky.named import RING, SILHOUETTE, sky_objects
from relviz.view import View

LABEL_ORDERS = 4  # images k = 0 … 3: the direct one and three ghosts (the next lie within ~0.1″ of the edge)
CURVE_POINTS = 241
SCALE_STEPS_DEG = (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 45.0)
SCALE_RINGS = 4  # the scale's step: the smallest that draws at most this many rings inside the view


@dataclass(frozen=True)
class ImageLabel:
    """One image of a named object: where it is in the view (px from the top-left corner) and its order."""

    name: str
    x: float
    y: float
    order: int
    hip: int | None = None

    @property
    def text(self) -> str:
        """The name, and for a ghost its image number (k + 1), as the figures' marks say it."""
        return self.name if self.order == 0 else f"{self.name} ({self.order + 1})"


@dataclass(frozen=True)
class Curve:
    """A curve of the view (px, nan where it leaves the view), named, at an angle it stands for."""

    name: str
    points: np.ndarray  # (N, 2)
    angle_deg: float | tuple[float, float]  # a scale ring's angle, or a curve's range of angles from the hole

    def angle_text(self, written=lambda value: f"{value:.1f}") -> str:
        """Its angle from the hole, "4.2°", or its range where it varies by 0.1° or more (the
        numbers ``written`` as given: with a decimal point by default)."""
        low, high = self.angle_deg if isinstance(self.angle_deg, tuple) else (self.angle_deg, self.angle_deg)
        return f"{written(low)}°" if high - low < 0.1 else f"{written(low)}–{written(high)}°"

    @property
    def text(self) -> str:
        """The curve's name and its angle from the hole."""
        return f"{self.name}, {self.angle_text()} from the hole"


def _pixels(view: View, n_p, width: int, height: int):
    """Directions in the free-fall frame P as pixels of the view (the observer's aberration, then the
    projection), and whether each is in the view."""
    n_obs = to_observer(np.atleast_2d(n_p), seen_velocity(view.observer, view.scene.effects.aberration))
    camera = view.scene.camera
    px, py, ahead = direction_to_pixel(n_obs @ view.camera_basis, width, height, camera.fov, camera.projection)
    inside = ahead & np.isfinite(px) & np.isfinite(py) & (px >= 0) & (px <= width) & (py >= 0) & (py <= height)
    return px, py, inside, n_obs


def image_labels(view: View, objects, width: int, height: int, orders: int = LABEL_ORDERS) -> list[ImageLabel]:
    """The images of the orders 0 … orders − 1 of each object that lie in the view and whose ray comes
    from our sky (with lensing off: the direct image only), up to the highest order the star renderer
    draws at this width (relviz.render.stars.image_orders: a band of look angles at least half a
    pixel wide)."""
    objects = list(objects)
    if not objects:
        return []
    local = np.array([o.direction for o in objects]) @ view.to_sky  # sky → local axes
    if view.table is None:
        candidates = [(0, from_observer(local, view.observer.effects_frame_velocity))]
    else:
        branch = view.table.branch(SKY)
        drawn = min(orders, image_orders(view, width) + 1)
        candidates = [(k, image_directions(branch, local, k)[0]) for k in range(drawn)]
    labels = []
    for order, n_p in candidates:
        px, py, inside, n_obs = _pixels(view, n_p, width, height)
        inside &= np.all(np.isfinite(n_obs), axis=1)
        if not inside.any():
            continue
        origin = np.full(len(objects), -1)
        origin[inside] = trace(view.observer, n_obs[inside], view.scene.effects, view.scene.spacetime.extension,
                               view.table).origin
        for i in np.flatnonzero(inside & (origin == SKY)):
            labels.append(ImageLabel(objects[i].name, float(px[i]), float(py[i]), order, objects[i].hip))
    return labels


def _cone(view: View, psi: float, width: int, height: int, name: str) -> Curve:
    """The directions at look angle ψ from e_r in P, all around e_r, as a curve of the view; its
    angles from the hole as the observer sees them (one value for a static observer, a range for a
    moving one, whose aberration shifts the curve off the hole's image)."""
    around = np.linspace(0.0, 2.0 * np.pi, CURVE_POINTS)
    across = np.stack([np.zeros_like(around), np.cos(around), np.sin(around)], axis=1)
    px, py, inside, n_obs = _pixels(view, in_radial_plane(np.full(len(around), psi), across), width, height)
    ahead = np.isfinite(px) & np.isfinite(py)
    points = np.where(ahead[:, None], np.stack([px, py], axis=1), np.nan)
    from_hole = [angle_from_hole(view, n) for n in n_obs[:: max(1, CURVE_POINTS // 24)]]
    return Curve(name, points if inside.any() else points[:0], (min(from_hole), max(from_hole)))


def silhouette_edge(view: View, width: int, height: int) -> Curve | None:
    """The silhouette's edge: the rays of impact parameter 3√3 M, at look angle ψ_a in P
    (rays.critical_look_angles). None without lensing."""
    if view.table is None:
        return None
    return _cone(view, float(critical_look_angles(view.observer.r)[0]), width, height, SILHOUETTE)


def einstein_ring(view: View, width: int, height: int) -> Curve | None:
    """The Einstein ring: the rays from the point of the sky straight behind the hole, φ∞ = π (the
    table's inverse). None without lensing."""
    if view.table is None:
        return None
    psi = float(view.table.branch(SKY).look_angles(np.array([math.pi]))[0])
    if not math.isfinite(psi):
        return None
    return _cone(view, psi, width, height, RING)


def scale_step(fov_deg: float) -> float:
    """The angle scale's step: the smallest of SCALE_STEPS_DEG with at most SCALE_RINGS rings within
    half the field of view."""
    half = min(fov_deg, 180.0) / 2.0
    return next((step for step in SCALE_STEPS_DEG if half / step <= SCALE_RINGS), SCALE_STEPS_DEG[-1])


def angle_scale(view: View, width: int, height: int) -> list[Curve]:
    """Rings at multiples of scale_step from the view's centre (angles in the camera's frame)."""
    camera = view.scene.camera
    step = scale_step(camera.fov)
    around = np.linspace(0.0, 2.0 * np.pi, CURVE_POINTS)
    rings = []
    for count in range(1, int(min(camera.fov, 359.0) / 2.0 / step) + 1):
        angle = math.radians(count * step)
        d = np.stack([math.sin(angle) * np.cos(around), math.sin(angle) * np.sin(around),
                      np.full(len(around), math.cos(angle))], axis=1)
        px, py, ahead = direction_to_pixel(d, width, height, camera.fov, camera.projection)
        points = np.where(ahead[:, None], np.stack([px, py], axis=1), np.nan)
        rings.append(Curve(f"{count * step:g}°", points, count * step))
    return rings


def angle_from_centre(camera_direction) -> float:
    """Angle (deg) between a direction in the camera's frame (x right, y up, z forward) and the
    view's centre."""
    x, y, z = np.asarray(camera_direction, dtype=float).reshape(3)
    return math.degrees(math.atan2(math.hypot(x, y), z))


def angle_from_hole(view: View, local_direction) -> float:
    """Angle (deg) between a direction the observer sees (local axes) and where the observer sees
    the hole's centre −e_r (its aberration as the switches say); nan in flat spacetime."""
    if view.observer.flat:
        return math.nan
    hole = to_observer(-E_R, seen_velocity(view.observer, view.scene.effects.aberration)).reshape(3)
    d = np.asarray(local_direction, dtype=float).reshape(3)
    return math.degrees(math.atan2(np.linalg.norm(np.cross(d, hole)), float(d @ hole)))


@dataclass(frozen=True)
class ViewLabels:
    """Everything the labels draw on one view: the images, the circles and the angle scale."""

    images: list[ImageLabel]
    curves: list[Curve]
    scale: list[Curve]


# Which background draws each fixed place (relviz.sky.named.SKY_PLACES): the Magellanic Clouds and the
# Galactic centre are in the Milky Way panorama, the poles are the checkerboard's caps
PLACE_BACKGROUNDS = {"LMC": "milky-way", "SMC": "milky-way", "Galactic centre": "milky-way",
                     "north pole": "checkerboard", "south pole": "checkerboard"}


def drawn(sky, obj) -> bool:
    """Whether a scene's sky draws the object: a star when stars are drawn down to its magnitude, a
    place when the background that shows it is the one drawn."""
    if obj.hip is None:
        return PLACE_BACKGROUNDS[obj.name] == sky.background
    catalogue = load_star_catalogue()
    index = np.flatnonzero(catalogue.hip == obj.hip)
    return sky.stars and bool(len(index)) and float(catalogue.vmag[index[0]]) <= sky.star_magnitude_limit


def view_labels(view: View, width: int, height: int, names=None, hidden=()) -> ViewLabels:
    """The labels of a view of width × height: every image of the objects whose direct image is in
    the view, or of the objects ``names`` lists (a lesson step's ``labels``), with the curves it
    lists (default: both); the angle scale always. Only what the scene draws is named (no star
    without stars, no Magellanic Cloud on the checkerboard); ``hidden`` holds what a find-it task
    still asks for: curve names, or (name, order) of an image."""
    chosen = None if names is None else set(names)
    objects = [o for name, o in sky_objects().items()
               if (chosen is None or name in chosen) and drawn(view.scene.sky, o)]
    if chosen is None:
        seen = {label.name for label in image_labels(view, objects, width, height, orders=1)}
        objects = [o for o in objects if o.name in seen]
    curves = [curve for name, make in ((SILHOUETTE, silhouette_edge), (RING, einstein_ring))
              if (chosen is None or name in chosen) and name not in hidden
              for curve in [make(view, width, height)] if curve is not None and len(curve.points)]
    images = [image for image in image_labels(view, objects, width, height) if (image.name, image.order) not in hidden]
    return ViewLabels(images, curves, angle_scale(view, width, height))
