"""Every number the lessons' narration quotes, recomputed from the physics for that step's scene.

Each step's text is searched for its claims: a quoted phrase with one number in it, formatted with
the rounding the text states, from a value computed here through relviz.physics (the rays traced for
that step's observer and camera, its trajectory, closed forms where the text gives one). A second
test finds every number in every step's text and fails on any that is neither claimed here nor one
of the step's givens (a scene setting, a definition, a reference to the paper): a number added to
the narration must come with its computation.
"""

from __future__ import annotations

import math
import re
from functools import cache

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from relviz.sky.catalog import load_star_catalogue
from relviz.teaching.lessons import load_lesson, lesson_names
from relviz.physics.images import image_azimuth
from relviz.physics.optics import trace
from relviz.physics.orbits import effective_potential, hyperbolic_threshold_speed, tau_at_radius
from relviz.physics.spacetime import aberrate
from relviz.render.sky_style import STYLE
from relviz.view import View, sky_unit_vector

SUN_GM_OVER_C3_S = 4.925490947e-6  # GM☉/c³ in seconds (IAU nominal solar mass parameter)
SCAN = np.linspace(0.0, 180.0, 1441)  # 0.125° steps from the centre of the view


@cache
def lesson(name):
    return load_lesson(name)


def text(name, number):
    return lesson(name).steps[number - 1].text


def scene(name, number, at="start", **changes):
    """The step's scene at the start of its animation (or "end"), with optional changes."""
    step = lesson(name).steps[number - 1]
    result = step.scene_at(step.animation.seconds if at == "end" and step.animation else 0.0)
    return result.with_changes(changes) if changes else result


class Look:
    """The rays of a step's view, by angle from the centre of the view and direction on the screen
    (toward: 0 right, 90 up, 180 left, 270 down), traced exactly (no table)."""

    def __init__(self, scene_):
        self.scene, self.view = scene_, View.from_scene(scene_)

    def directions(self, angles_deg, toward_deg=0.0):
        right, up, forward = self.view.camera_basis.T
        a, t = np.radians(np.atleast_1d(angles_deg)), math.radians(toward_deg)
        return np.cos(a)[:, None] * forward + np.sin(a)[:, None] * (math.cos(t) * right + math.sin(t) * up)

    def rays(self, angles_deg, toward_deg=0.0):
        return trace(self.view.observer, self.directions(angles_deg, toward_deg), self.scene.effects,
                     self.scene.spacetime.extension)

    def at(self, angle_deg, toward_deg=0.0):
        """(origin, 1 + z, f, φ∞) of one ray."""
        rays = self.rays([angle_deg], toward_deg)
        return (int(rays.origin[0]), float(rays.one_plus_z[0]), float(rays.amplification[0]),
                float(rays.phi_inf[0]))

    def one_plus_z(self, angle_deg=0.0, toward_deg=0.0):
        return self.at(angle_deg, toward_deg)[1]

    def transitions(self, toward_deg=0.0):
        """Angles from the centre along one screen direction where the origin of the rays changes."""
        origins = self.rays(SCAN, toward_deg).origin
        found = []
        for i in np.flatnonzero(origins[1:] != origins[:-1]):
            before = origins[i]
            found.append(brentq(lambda a: float(self.at(a, toward_deg)[0] != before) - 0.5,
                                SCAN[i], SCAN[i + 1], xtol=1e-11))
        return found

    def edge(self, toward_deg=0.0):
        """The first change of origin from the centre: the silhouette's edge seen from inside it."""
        return self.transitions(toward_deg)[0]

    def ring(self, phi_inf, toward_deg=90.0):
        """Angle from the centre, outside the silhouette, where rays come from sky azimuth φ∞ (rad)."""
        edge = self.edge(toward_deg)
        return brentq(lambda a: self.at(a, toward_deg)[3] - phi_inf, edge + 1e-9, 90.0, xtol=1e-13)

    def image_toward(self, star, order):
        """The screen direction of a star's order-k image: the star's side (k even) or the other."""
        local = self.view.to_sky.T @ star
        right, up, _ = self.view.camera_basis.T
        return math.degrees(math.atan2(local @ up, local @ right)) + (0.0 if order % 2 == 0 else 180.0)

    def image(self, star, order):
        """(angle from the centre, f) of a star's order-k image: where φ∞ = kπ + φ★ (k even) or
        (k + 1)π − φ★ (k odd), φ★ the star's angle from e_r (paper section V)."""
        toward = self.image_toward(star, order)
        target = image_azimuth(math.acos((self.view.to_sky.T @ star)[0]), order)
        edge = self.edge(toward)
        angle = brentq(lambda a: self.at(a, toward)[3] - target, edge + 1e-9, 90.0, xtol=1e-12)
        return angle, self.at(angle, toward)[2]


def screen_side(look, star, order):
    """Whether a star's order-k image lies "above" or "below" the centre of the view (or neither)."""
    toward = look.image_toward(star, order) % 360.0
    return "above" if 45.0 < toward < 135.0 else "below" if 225.0 < toward < 315.0 else "beside"


def seen_away_from_hole(look):
    """Angle from the centre, along the screen's right, at which the point of the sky straight away
    from the hole (φ∞ = 0) is seen; the view's right must hold it exactly."""
    found = minimize_scalar(lambda a: look.at(a, 0.0)[3], bounds=(0.0, 90.0), method="bounded",
                            options={"xatol": 1e-9})
    return found.x if found.fun < 1e-6 else "?"


def diameter(look, toward_deg=0.0):
    """The silhouette's extent along one screen line through the centre (edges on both sides)."""
    return look.edge(toward_deg) + look.edge(toward_deg + 180.0)


def offside(look, toward_deg):
    """(near edge, far edge) of a silhouette that lies off the centre toward one side."""
    near, far = look.transitions(toward_deg)[:2]
    return near, far


NUMBER_WORDS = {2.0: "two", 3.0: "three", 4.0: "four", 5.0: "five"}


def ring_outside_edge(scene_, k, toward_deg=90.0):
    """How far outside the silhouette's edge the ring φ∞ = kπ lies (degrees)."""
    look = Look(scene_)
    return look.ring(k * math.pi, toward_deg) - look.edge(toward_deg)


def nearest_edge(look):
    """The silhouette edge nearest the centre of a sideways view (sky at the centre)."""
    return min(look.transitions(toward)[0] for toward in (0.0, 180.0) if look.transitions(toward))


@cache
def marginally_bound():
    """(r, L) of the circular orbit with E = 1: the L whose potential barrier A(1 + L²/r²) peaks at 1."""
    def peak(angular_momentum):
        result = minimize_scalar(lambda r: -effective_potential(r, angular_momentum), bounds=(3.0, 10.0),
                                 method="bounded", options={"xatol": 1e-12})
        return result.x, -result.fun
    angular_momentum = brentq(lambda L: peak(L)[1] - 1.0, 3.5, 5.0, xtol=1e-12)
    return peak(angular_momentum)[0], angular_momentum


def speed(scene_):
    return float(np.linalg.norm(View.from_scene(scene_).observer.velocity_in_effects_frame))


def static(name, number, **changes):
    """The step's scene for a static observer at the same r (what "a static observer there" sees)."""
    s = scene(name, number)
    r = View.from_scene(s).observer.r
    return scene(name, number, **{"observer.motion": "static", "observer.r": r, **changes})


def sky_angle_from_motion(look, angle_deg, toward_deg=0.0):
    """Flat space: the angle from the direction of motion, in the sky's frame, of the light seen there."""
    n_sky = aberrate(look.directions([angle_deg], toward_deg), look.view.observer.velocity)[0][0]
    return math.degrees(math.acos(np.clip(n_sky @ look.view.motion, -1, 1)))


def seen_angle_from_motion(look, sky_angle_deg):
    """Flat space: where light from sky_angle from the motion is seen (the inverse aberration)."""
    return brentq(lambda a: sky_angle_from_motion(look, a) - sky_angle_deg, 0.0, 180.0 - 1e-9, xtol=1e-12)


def star(hip):
    catalogue = load_star_catalogue()
    return np.asarray(catalogue.directions[np.flatnonzero(catalogue.hip == hip)[0]], dtype=float)


def angle_between(a, b):
    return math.degrees(math.acos(np.clip(np.dot(a, b) / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))


def hole_direction(scene_):
    """The direction of the hole on the sky: −e_r."""
    return -View.from_scene(scene_).to_sky[:, 0]


def swept_deg(scene_, tau_from, tau_to):
    trajectory = scene_.trajectory()
    return math.degrees(abs(trajectory.state(tau_to).phi - trajectory.state(tau_from).phi))


def start_tau(name, number):
    return lesson(name).steps[number - 1].animation.start


def end_tau(name, number):
    return lesson(name).steps[number - 1].animation.end


def outside_edge(look, star_, order):
    """How far outside the silhouette's edge a star's image of that order lies (degrees)."""
    return look.image(star_, order)[0] - look.edge(look.image_toward(star_, order))


def circular_periods(scene_):
    """(proper, coordinate) time of one circular orbit: 2π r²/L, times dt/dτ = E/A."""
    state = scene_.trajectory().state(0.0)
    proper = 2 * math.pi * state.r ** 2 / state.L
    return proper, proper * state.ut_cov / (1 - 2 / state.r)


def thousands(x, digits):
    """x rounded to `digits` significant figures, as the text writes it: 1840, 34 900, 130 000."""
    rounded = round(x, digits - 1 - math.floor(math.log10(abs(x))))
    return f"{rounded:,.0f}".replace(",", " ") if rounded >= 10000 else f"{rounded:.0f}"


def magnitude(f):
    return 2.5 * math.log10(f)


def tau_at(name, number, r):
    """The proper time at which the step's falling observer reaches r."""
    return tau_at_radius(scene(name, number).trajectory(), r, direction=1)

def end_value(name, number):
    return lesson(name).steps[number - 1].animation.end


def radius(name, number, at="start"):
    return View.from_scene(scene(name, number, at)).observer.r


def r_is(name, number):
    """The claim that the step's observer is at the r its text names."""
    return lambda: radius(name, number)


UNIVERSITY = sorted(name for name in lesson_names() if load_lesson(name).level == "university")  # school: test_school_lessons.py
L00, L01, L02, L03, L04, L05, L06, L07, L08, L09, L10 = UNIVERSITY

# (lesson, step): [(phrase with one {} or {spec}, value computed for that step's scene)]
CLAIMS = {
    (L00, 1): [("{} times the horizon radius", lambda: NUMBER_WORDS[View.from_scene(scene(L00, 1)).observer.r / 2.0]),
               ("its edge, {:.1f}° from the centre", lambda: Look(scene(L00, 1)).edge())],
    (L00, 2): [("as a ring {:.1f}° from the centre", lambda: Look(scene(L00, 2)).ring(math.pi))],
    (L00, 3): [("1 + z = √(1 − 2/r) = {:.3f}", lambda: Look(scene(L00, 3)).one_plus_z(180.0)),
               ("(1 + z)⁻⁴ = {:.2f}", lambda: Look(scene(L00, 3)).one_plus_z(180.0) ** -4)],
    (L01, 1): [("{:.0f} squares along the equator", lambda: scene(L01, 1).camera.fov / STYLE.square_deg),
               ("squares of {:.0f}° in latitude", lambda: STYLE.square_deg),
               ("as {:.0f} K black bodies", lambda: STYLE.cap_temperature),
               ("The view spans {:.0f}° across", lambda: scene(L01, 1).camera.fov)],
    (L01, 2): [("Moving at {:.1f} c", lambda: scene(L01, 2).observer.speed),
               ("The same {:.0f}° view", lambda: scene(L01, 2).camera.fov),
               ("now holds {:.1f}° of sky", lambda: 2 * sky_angle_from_motion(Look(scene(L01, 2)), 45.0))],
    (L01, 3): [("At {:.1f} c the view", lambda: scene(L01, 3).observer.speed),
               ("holds {:.1f}° of sky", lambda: 2 * sky_angle_from_motion(Look(scene(L01, 3)), 45.0))],
    (L01, 4): [("At {:.1f} c the", lambda: scene(L01, 4).observer.speed),
               ("the {:.0f}° view holds", lambda: scene(L01, 4).camera.fov),
               ("{:.0f}° apart at rest", lambda: angle_between([0, 0, 1], [0, 0, -1])),
               ("view holds {:.1f}° of sky", lambda: 2 * sky_angle_from_motion(Look(scene(L01, 4)), 45.0)),
               ("now only {:.1f}° apart", lambda: 2 * seen_angle_from_motion(Look(scene(L01, 4)), 90.0))],
    (L01, 5): [("√((1 − v)/(1 + v)) = {:.3f}", lambda: Look(scene(L01, 5)).one_plus_z()),
               ("squares look like {} K", lambda: thousands(scene(L01, 5).sky.temperature / Look(scene(L01, 5)).one_plus_z(), 3)),
               ("a {} K black body", lambda: thousands(scene(L01, 5).sky.temperature / Look(scene(L01, 5)).one_plus_z(), 3)),
               ("the {:.0f} K caps", lambda: STYLE.cap_temperature),
               ("the {:.0f} K squares", lambda: scene(L01, 5).sky.temperature),
               ("shifted near {} K", lambda: thousands(
                   STYLE.cap_temperature / Look(scene(L01, 5)).one_plus_z(seen_angle_from_motion(Look(scene(L01, 5)), 90.0), 90.0), 2)),
               ("more than {:.1f}° from the motion is", lambda: brentq(
                   lambda a: Look(scene(L01, 5)).one_plus_z(a) - 1.0, 1.0, 179.0, xtol=1e-10)),
               ("at 90°, 1 + z = γ = {:.2f}", lambda: Look(scene(L01, 5)).one_plus_z(90.0))],
    (L01, 6): [("√((1 + v)/(1 − v)) = {:.2f}", lambda: Look(scene(L01, 6)).one_plus_z()),
               ("look like {} K black bodies", lambda: thousands(scene(L01, 6).sky.temperature / Look(scene(L01, 6)).one_plus_z(), 3))],
    (L01, 7): [("ahead is {:.0f} times brighter", lambda: Look(scene(L01, 7)).one_plus_z() ** -4),
               ("behind {:.0f} times dimmer", lambda: Look(scene(L01, 7, **{"camera.look": "backward"})).one_plus_z() ** 4),
               ("a ratio of {} between", lambda: thousands(
                   (Look(scene(L01, 7, **{"camera.look": "backward"})).one_plus_z()
                    / Look(scene(L01, 7)).one_plus_z()) ** 4, 2))],
    (L01, 8): [("from rest to {:.1f} c", lambda: end_value(L01, 8)),
               ("edges of this {:.0f}° view", lambda: scene(L01, 8).camera.fov),
               ("view, {:.0f}° from the motion, stay blueshifted", lambda: scene(L01, 8).camera.fov / 2
                if Look(scene(L01, 8, "end")).one_plus_z(scene(L01, 8).camera.fov / 2) < 1 else "?"),
               ("more than {:.1f}° from the motion at 0.9 c", lambda: brentq(
                   lambda a: Look(scene(L01, 8, "end")).one_plus_z(a) - 1.0, 1.0, 179.0, xtol=1e-10))],
    (L02, 2): [("appears, {:.1f}° across", lambda: diameter(Look(scene(L02, 2)))),
               ("(Synge), α = {:.1f}°", lambda: Look(scene(L02, 2)).edge()),
               ("Einstein ring, {:.1f}° from the centre", lambda: Look(scene(L02, 2)).ring(math.pi))],
    (L02, 3): [("the south pole, {:.1f}° below", lambda: angle_between(hole_direction(scene(L02, 3)), [0, 0, -1])),
               ("each about {:.0f} times thinner", lambda: (ring_outside_edge(scene(L02, 3), 3)
                                                              / ring_outside_edge(scene(L02, 3), 4)))],
    (L02, 4): [("√(1 − 2/r) = {:.3f}", lambda: Look(scene(L02, 4)).one_plus_z(180.0)),
               ("(z = {:.3f})", lambda: Look(scene(L02, 4)).one_plus_z(180.0) - 1),
               ("The sky is {:.1f} % bluer", lambda: 100 * (1 - Look(scene(L02, 4)).one_plus_z(180.0))),
               ("(1 + z)⁻⁴ = {:.2f} times brighter", lambda: Look(scene(L02, 4)).one_plus_z(180.0) ** -4)],
    (L03, 1): [("The silhouette now spans {:.0f}°", lambda: diameter(Look(scene(L03, 1)))),
               ("its edge is {:.1f}° from the centre", lambda: Look(scene(L03, 1)).edge()),
               ("√(1 − 2/r) = {:.3f}", lambda: Look(scene(L03, 1)).one_plus_z(180.0)),
               ("(z = {:.3f})", lambda: Look(scene(L03, 1)).one_plus_z(180.0) - 1),
               ("(1 + z)⁻⁴ = {:.0f} times brighter", lambda: Look(scene(L03, 1)).one_plus_z(180.0) ** -4)],
    (L03, 2): [("its edge is {:.0f}° from the hole", lambda: Look(scene(L03, 2)).edge()),
               ("1 + z = {:.3f}", lambda: Look(scene(L03, 2)).one_plus_z(180.0)),
               ("(z = {:.3f})", lambda: Look(scene(L03, 2)).one_plus_z(180.0) - 1),
               ("the sky is {:.0f} times brighter", lambda: Look(scene(L03, 2)).one_plus_z(180.0) ** -4)],
    (L03, 3): [("its edge is now {:.1f}°", lambda: Look(scene(L03, 3)).edge()),
               ("in a disc {:.1f}° in radius", lambda: 180.0 - Look(scene(L03, 3)).edge()),
               ("1 + z = {:.3f}", lambda: Look(scene(L03, 3)).one_plus_z(180.0)),
               ("(z = {:.3f})", lambda: Look(scene(L03, 3)).one_plus_z(180.0) - 1),
               ("{:.0f} times brighter", lambda: Look(scene(L03, 3)).one_plus_z(180.0) ** -4)],
    (L03, 4): [("behind you, {:.1f}° in radius at the end", lambda: Look(scene(L03, 4, "end")).edge()),
               ("1 + z = {:.3f} there", lambda: Look(scene(L03, 4, "end")).one_plus_z()),
               ("about {} times the intensity", lambda: thousands(Look(scene(L03, 4, "end")).one_plus_z() ** -4, 2))],
    (L04, 2): [("de-amplified (f = {:.2f})", lambda: Look(scene(L04, 2)).at(180.0)[2]),
               ("Einstein ring, {:.1f}° from the centre", lambda: Look(scene(L04, 2)).ring(math.pi)),
               ("{:.2f} at 18°", lambda: Look(scene(L04, 2)).at(18.0, 90.0)[2]),
               ("{:.2g} at 10°", lambda: Look(scene(L04, 2)).at(10.0, 90.0)[2])],
    (L04, 3): [("(which is {:.2f}° from the hole)", lambda: Look(scene(L04, 3, **{"camera.pitch": 0.0})).edge()),
               ("{:.2f}° outside the edge", lambda: ring_outside_edge(scene(L04, 3, **{"camera.pitch": 0.0}), 2))],
    (L04, 4): [("Sirius lies {:.0f}° from the line of sight", lambda: angle_between(hole_direction(scene(L04, 4)), star(32349))),
               ("ring, {:.1f}° above the centre", lambda: Look(scene(L04, 4)).image(star(32349), 0)[0]
                if screen_side(Look(scene(L04, 4)), star(32349), 0) == "above" else "?"),
               ("and {:.1f}° below it", lambda: Look(scene(L04, 4)).image(star(32349), 1)[0]
                if screen_side(Look(scene(L04, 4)), star(32349), 1) == "below" else "?"),
               ("amplified about {:.0f} times", lambda: math.sqrt(Look(scene(L04, 4)).image(star(32349), 0)[1]
                                                                  * Look(scene(L04, 4)).image(star(32349), 1)[1])),
               ("({:.1f} and", lambda: magnitude(Look(scene(L04, 4)).image(star(32349), 0)[1])),
               ("and {:.1f} magnitudes)", lambda: magnitude(Look(scene(L04, 4)).image(star(32349), 1)[1])),
               ("the silhouette, {:.0f}″ and", lambda: 3600 * outside_edge(Look(scene(L04, 4)), star(32349), 3)),
               ("and {:.0f}″ outside the edge", lambda: 3600 * outside_edge(Look(scene(L04, 4)), star(32349), 2)),
               ("next to the third ring", lambda: ring_outside_edge(scene(L04, 4), 3)
                if abs(outside_edge(Look(scene(L04, 4)), star(32349), 2) - ring_outside_edge(scene(L04, 4), 3)) < 1e-3 else "?"),
               ("{:.1f} and", lambda: -magnitude(Look(scene(L04, 4)).image(star(32349), 2)[1])),
               ("and {:.1f} magnitudes fainter than Sirius", lambda: -magnitude(Look(scene(L04, 4)).image(star(32349), 3)[1]))],
    (L05, 1): [("Einstein ring ({:.1f}° from the centre)", lambda: Look(scene(L05, 1)).ring(math.pi)),
               ("lies only {:.1f}° from the line of sight", lambda: angle_between(hole_direction(scene(L05, 1)), star(32548))),
               ("amplified {:.0f} and", lambda: Look(scene(L05, 1)).image(star(32548), 0)[1]),
               ("and {:.0f} times", lambda: Look(scene(L05, 1)).image(star(32548), 1)[1]),
               ("({:.1f} magnitudes each)", lambda: magnitude(Look(scene(L05, 1)).image(star(32548), 0)[1])),
               ("({:.1f} magnitudes each)", lambda: magnitude(Look(scene(L05, 1)).image(star(32548), 1)[1]))],
    (L05, 2): [("{:.2f}° from the hole (Synge", lambda: Look(scene(L05, 1)).edge()),
               ("It ends {:.2f}° outside the edge", lambda: Look(scene(L05, 1)).ring(2 * math.pi) - Look(scene(L05, 1)).edge(90.0))],
    (L05, 3): [("From {:.2f}° down to", lambda: Look(scene(L05, 1)).ring(2 * math.pi) - Look(scene(L05, 1)).edge(90.0)),
               ("down to {:.2f}° outside", lambda: Look(scene(L05, 1)).ring(3 * math.pi) - Look(scene(L05, 1)).edge(90.0)),
               ("e^π ≈ {:.0f} times thinner", lambda: math.exp(math.pi))],
    (L05, 4): [("reaches down to {:.0f}″", lambda: 3600 * (Look(scene(L05, 1)).ring(3 * math.pi) - Look(scene(L05, 1)).edge(90.0))),
               ("between 37″ and {:.1f}″", lambda: 3600 * (Look(scene(L05, 1)).ring(4 * math.pi) - Look(scene(L05, 1)).edge(90.0))),
               ("between 1.6″ and {:.2f}″", lambda: 3600 * (Look(scene(L05, 1)).ring(5 * math.pi) - Look(scene(L05, 1)).edge(90.0)))],
    (L06, 1): [("v = 1/√(r − 2) = {:.3f} c", lambda: speed(scene(L06, 1)))],
    (L06, 2): [("the sky straight ahead has 1 + z = {:.3f}", lambda: Look(scene(L06, 2)).one_plus_z()),
               ("√(1 − 2/r) = {:.3f} times", lambda: float(Look(scene(L06, 2)).rays([0.0]).one_plus_z_grav[0])),
               ("√((1 − v)/(1 + v)) = {:.3f}", lambda: float(Look(scene(L06, 2)).rays([0.0]).one_plus_z_kin[0]))],
    (L06, 3): [("you move at {} the speed of light", lambda: "half" if abs(speed(scene(L06, 3)) - 0.5) < 1e-12 else "?"),
               ("√(2/3) · √(1/3) = {:.3f}", lambda: Look(scene(L06, 3)).one_plus_z()),
               ("(z = {:.3f})", lambda: Look(scene(L06, 3)).one_plus_z() - 1),
               ("(1 + z)⁻⁴ = {:.0f} times brighter", lambda: Look(scene(L06, 3)).one_plus_z() ** -4),
               ("1 + z = √2 = {:.3f}", lambda: Look(scene(L06, 3)).one_plus_z(180.0)),
               ("(z = +{:.3f})", lambda: Look(scene(L06, 3)).one_plus_z(180.0) - 1)],
    (L06, 4): [("a silhouette {:.0f}° across, centred", lambda: diameter(Look(static(L06, 4)))),
               ("yours has shrunk to {:.0f}°", lambda: diameter(Look(scene(L06, 4)))),
               ("its edge {:.0f}° left of the centre", lambda: Look(scene(L06, 4)).edge(180.0)),
               ("and {:.0f}° right of it", lambda: Look(scene(L06, 4)).edge(0.0)),
               ("1 + z = {:.2f} 10° left", lambda: Look(scene(L06, 4)).one_plus_z(10.0, 180.0)),
               ("and {:.2f} at the left edge", lambda: Look(scene(L06, 4)).one_plus_z(45.0, 180.0))],
    (L06, 5): [("2π r √(r − 3) = {:.1f} M", lambda: circular_periods(scene(L06, 5))[0]),
               ("2π r^(3/2) = {:.1f} M", lambda: circular_periods(scene(L06, 5))[1])],
    (L07, 1): [("now at r = {:.0f} M", lambda: View.from_scene(scene(L07, 1)).observer.r),
               ("the silhouette, {:.0f}° across", lambda: np.subtract(*offside(Look(scene(L07, 1)), 180.0)[::-1])),
               ("{:.0f}° to the side", lambda: np.mean(offside(Look(scene(L07, 1)), 180.0))),
               ("√(2/r) = {:.2f} c", lambda: speed(scene(L07, 1)))],
    (L07, 2): [("close to {:.0f} M", lambda: marginally_bound()[0]),
               ("(rₚ = {:.0f} M is the marginally", lambda: marginally_bound()[0]),
               ("where L = {:.0f} M", lambda: marginally_bound()[1]),
               ("it turns through {:.0f}°", lambda: swept_deg(scene(L07, 1), -179.0, 0.0))],
    (L07, 3): [("√(2/rₚ) = {:.3f} c", lambda: speed(scene(L07, 3))),
               ("grown to {:.0f}° across", lambda: np.subtract(*offside(Look(scene(L07, 3)), 180.0)[::-1])),
               ("within {:.0f}° of straight ahead", lambda: offside(Look(scene(L07, 3)), 180.0)[0]),
               ("1 + z = {:.2f} straight ahead", lambda: Look(scene(L07, 3)).one_plus_z())],
    (L07, 4): [("from {:.0f}° left of", lambda: Look(scene(L07, 4)).edge(180.0)),
               ("to beyond {}", lambda: "the right edge" if Look(scene(L07, 4)).edge(0.0) > 45.0 else "?"),
               ("1 + z = {:.2f} at the left edge", lambda: Look(scene(L07, 4)).one_plus_z(45.0, 180.0))],
    (L07, 5): [("{:.0f} M of proper time", lambda: end_tau(L07, 5) - start_tau(L07, 5)),
               ("from r = {:.0f} M in", lambda: scene(L07, 5).trajectory().state(start_tau(L07, 5)).r),
               ("out again to r = {:.0f} M", lambda: scene(L07, 5).trajectory().state(end_tau(L07, 5)).r),
               ("turns ({:.0f}°)", lambda: swept_deg(scene(L07, 5), start_tau(L07, 5), end_tau(L07, 5))),
               ("{} full turns", lambda: NUMBER_WORDS[swept_deg(scene(L07, 5), start_tau(L07, 5), end_tau(L07, 5)) // 360])],
    (L08, 1): [("√2/3 = {:.4f} c", lambda: hyperbolic_threshold_speed(3.5)),
               ("At r = {:.0f} M", lambda: View.from_scene(scene(L08, 1)).observer.r),
               ("the silhouette is only {:.1f}° across", lambda: np.subtract(*offside(Look(scene(L08, 1)), 180.0)[::-1])),
               ("against {:.1f}° for a static", lambda: diameter(Look(static(L08, 1, **{"camera.look": "hole"}))))],
    (L08, 2): [("{:.0f} M of proper time from", lambda: -start_tau(L08, 2)),
               ("from r = {:.0f} M, turning", lambda: scene(L08, 2).trajectory().state(start_tau(L08, 2)).r),
               ("turning through {:.0f}°", lambda: swept_deg(scene(L08, 2), start_tau(L08, 2), 0.0))],
    (L08, 3): [("you move at {:.3f} c", lambda: speed(scene(L08, 3))),
               ("1/√(rₚ − 2) = {:.3f} c", lambda: 1 / math.sqrt(3.5 - 2)),
               ("The silhouette spans {:.0f}°", lambda: np.subtract(*offside(Look(scene(L08, 3)), 180.0)[::-1])),
               ("edge is {:.0f}° from straight ahead", lambda: offside(Look(scene(L08, 3)), 180.0)[0]),
               ("the sky has 1 + z = {:.2f}", lambda: Look(scene(L08, 3)).one_plus_z())],
    (L08, 4): [("whose threshold is {:.4f} c", lambda: hyperbolic_threshold_speed(3.1)),
               ("At r = {:.0f} M the silhouette", lambda: View.from_scene(scene(L08, 4)).observer.r),
               ("the silhouette is only {:.0f}° across", lambda: np.subtract(*offside(Look(scene(L08, 4)), 180.0)[::-1])),
               ("to 1 + z = {:.2f}", lambda: Look(scene(L08, 4)).one_plus_z())],
    (L08, 5): [("{:.0f} M of proper time from", lambda: -start_tau(L08, 5)),
               ("from r = {:.0f} M, turning", lambda: scene(L08, 5).trajectory().state(start_tau(L08, 5)).r),
               ("turning through {:.0f}°", lambda: swept_deg(scene(L08, 5), start_tau(L08, 5), 0.0))],
    (L08, 6): [("you move at {:.3f} c", lambda: speed(scene(L08, 6))),
               ("The silhouette is now {:.0f}° across", lambda: np.subtract(*offside(Look(scene(L08, 6)), 180.0)[::-1])),
               ("far wider than this {:.0f}° view", lambda: scene(L08, 6).camera.fov
                if np.subtract(*offside(Look(scene(L08, 6)), 180.0)[::-1]) > scene(L08, 6).camera.fov else "?"),
               ("{} a degree left of straight ahead", lambda: "half" if abs(offside(Look(scene(L08, 6)), 180.0)[0] - 0.5) < 0.25 else "?"),
               ("is seen only {:.0f}° from straight ahead", lambda: seen_away_from_hole(Look(scene(L08, 6)))),
               ("1 + z = {:.3f}", lambda: Look(scene(L08, 6)).one_plus_z()),
               ("and {} times brighter", lambda: thousands(Look(scene(L08, 6)).one_plus_z() ** -4, 2))],
    (L09, 1): [("√(2/r) = {:.2f} c", lambda: speed(scene(L09, 1))),
               ("a silhouette {:.1f}° across", lambda: diameter(Look(scene(L09, 1)))),
               ("smaller than the {:.1f}° a static", lambda: diameter(Look(static(L09, 1, **{"camera.look": "hole"}))))],
    (L09, 2): [("you fall at {:.2f} c", lambda: speed(scene(L09, 2))),
               ("a disc {:.0f}° in radius", lambda: Look(static(L09, 2, **{"camera.look": "away"})).edge()),
               ("a silhouette only {:.0f}° across", lambda: diameter(Look(scene(L09, 2))))],
    (L09, 3): [("2 arccos(23/31) = {:.1f}°", lambda: diameter(Look(scene(L09, 3, **{"observer.r": 2.0})))),
               ("now it is {:.1f}°", lambda: diameter(Look(scene(L09, 3)))),
               ("exactly {:.0f} as you cross", lambda: Look(scene(L09, 3, **{"observer.r": 2.0})).one_plus_z(180.0))],
    (L09, 4): [("from r = 6 M: {:.1f} M of proper time", lambda: scene(L09, 4).trajectory().tau_max),
               ("the last {} M of it", lambda: "4/3" if abs(scene(L09, 4).trajectory().tau_max
                                                            - tau_at(L09, 4, 2.0) - 4 / 3) < 2e-5 else "?"),
               # (the fall stops at r = 10⁻³, (2/3)(10⁻³)^(3/2)/√2 = 1.5·10⁻⁵ M short of r = 0)
               ("about {:.0f} seconds", lambda: 4e6 * SUN_GM_OVER_C3_S * (
                   scene(L09, 4).trajectory().tau_max - tau_at(L09, 4, 2.0)))],
    (L09, 5): [("runs {:.0f}° from the centre", lambda: nearest_edge(Look(scene(L09, 5)))),
               ("fills {:.0f}° of the sky", lambda: 2 * (90.0 - nearest_edge(Look(scene(L09, 5))))),
               ("1 + √(2/r) = {:.1f}", lambda: Look(scene(L09, 5, **{"camera.look": "backward"})).one_plus_z())],
    (L10, 1): [("Its silhouette, {:.1f}° across", lambda: diameter(Look(scene(L10, 1))))],
    (L10, 3): [("the black silhouette spans {:.1f}°", lambda: diameter(Look(scene(L10, 3))))],
    (L10, 4): [("in a disc {:.1f}° in radius", lambda: Look(scene(L10, 4)).transitions()[0]),
               ("√2 − 1 = {:.2f} at the centre", lambda: Look(scene(L10, 4)).one_plus_z()),
               ("in a ring out to {:.1f}°", lambda: Look(scene(L10, 4)).transitions()[1]),
               ("as a {} K black body", lambda: thousands(scene(L10, 4).spacetime.white_hole_temperature, 3))],
    (L10, 5): [("{:.2f} at r = 1 M", lambda: Look(scene(L10, 5, **{"observer.tau": tau_at(L10, 5, 1.0)})).one_plus_z()),
               ("{:.2f} at r = 0.1 M", lambda: Look(scene(L10, 5, **{"observer.tau": tau_at(L10, 5, 0.1)})).one_plus_z()),
               ("and {:.1f} at", lambda: Look(scene(L10, 5, "end")).one_plus_z()),
               ("Below r = {} it is redshifted", lambda: "M/2" if abs(unshifted_radius(L10, 5) - 0.5) < 1e-6 else "?")],
}


# the scene settings a step's text names: its r, speed, field of view, temperatures
SETTINGS = {
    (L00, 1): [("at r = {:.0f} M", r_is(L00, 1))],
    (L00, 3): [("down to r = {:.0f}", r_is(L00, 3))],
    (L02, 1): [("at r = {:.0f} M", r_is(L02, 1)), ("latitude {:.1f}°", lambda: -scene(L02, 1).observer.latitude)],
    (L02, 3): [("to a {:.0f}° field", lambda: scene(L02, 3).camera.fov)],
    (L02, 4): [("to r = {:.0f} M", r_is(L02, 4))],
    (L03, 1): [("at r = {:.0f} M", r_is(L03, 1)), ("({:.0f}°) view", lambda: scene(L03, 1).camera.fov)],
    (L03, 2): [("At r = {:.0f} M light", r_is(L03, 2))],
    (L03, 4): [("from r = {:.0f} M", lambda: lesson(L03).steps[3].animation.start),
               ("to {:.2f} M", lambda: end_value(L03, 4))],
    (L04, 1): [("uniform {:.0f} K glow", lambda: scene(L04, 1).sky.temperature), ("from r = {:.0f} M", r_is(L04, 1))],
    (L04, 3): [("Zoom to a {:.0f}° field", lambda: scene(L04, 3).camera.fov)],
    (L05, 1): [("From r = {:.0f} M", r_is(L05, 1)),
               ("The {:.0f}th-magnitude star", lambda: float(load_star_catalogue().vmag[
                   np.flatnonzero(load_star_catalogue().hip == 32548)[0]])),
               ("Large Magellanic Cloud, {:.0f}° from", lambda: angle_between(hole_direction(scene(L05, 1)), LMC))],
    (L05, 4): [("now {:.0f} arcminutes across", lambda: 60 * end_value(L05, 4))],
    (L06, 1): [("at r = {:.0f} M", r_is(L06, 1))],
    (L06, 3): [("At r = {:.0f} M", r_is(L06, 3))],
    (L06, 4): [("at r = {:.0f} M sees", r_is(L06, 4))],
    (L07, 1): [("{:.0f} M of proper time before periastron", lambda: -scene(L07, 1).observer.tau)],
    (L07, 2): [("rₚ = {:.2f} M, close", lambda: scene(L07, 2).observer.r_periastron),
               ("between r = {:.0f} M", lambda: radius(L07, 1))],
    (L08, 1): [("at v∞ = {:.3f} c", lambda: scene(L08, 1).observer.v_infinity),
               ("rₚ = {:.1f} M, they turn", lambda: scene(L08, 1).observer.r_periastron)],
    (L08, 4): [("periastron {:.1f} M", lambda: scene(L08, 4).observer.r_periastron),
               ("come in at {:.3f} c", lambda: scene(L08, 4).observer.v_infinity)],
    (L09, 1): [("now at r = {:.0f} M", r_is(L09, 1))],
    (L09, 2): [("At r = {:.1f} M", r_is(L09, 2))],
    (L09, 4): [("from r = {:.0f} M:", r_is(L09, 4))],
    (L10, 1): [("are at r = {:.0f} M", r_is(L10, 1))],
    (L10, 2): [("at {} K, as measured", lambda: thousands(scene(L10, 2).spacetime.white_hole_temperature, 3))],
    (L10, 3): [("at r = {:.0f} M", r_is(L10, 3))],
    (L10, 5): [("from r = {:.0f} M", r_is(L10, 5))],
}
LMC = sky_unit_vector(80.894, -69.756)  # the Large Magellanic Cloud's centre, RA and Dec (J2000)
for key, settings in SETTINGS.items():
    CLAIMS.setdefault(key, []).extend((phrase, value) for phrase, value in settings if value is not None)


def unshifted_radius(name, number):
    """The r at which the light straight ahead arrives unshifted (1 + z = 1) during the fall."""
    return brentq(lambda r: Look(scene(name, number, **{"observer.tau": tau_at(name, number, r)})).one_plus_z() - 1.0,
                  0.05, 1.5, xtol=1e-10)


CLAIM_CASES = [(key, phrase, value) for key, claims in CLAIMS.items() for phrase, value in claims]


class Number(float):
    """A float that formats its minus sign as the text writes it (U+2212)."""

    def __format__(self, spec):
        return format(float(self), spec).replace("-", "−")


def quoted(phrase, value):
    return phrase.format(Number(value) if isinstance(value, (float, int, np.floating)) else value)


@pytest.mark.parametrize("key, phrase, value", CLAIM_CASES, ids=[f"{k[0][:2]}-{k[1]}-{p[:24]}" for k, p, _ in CLAIM_CASES])
def test_each_quoted_number_is_the_physics_of_its_step(key, phrase, value):
    expected = quoted(phrase, value())
    assert expected in text(*key), f"{key[0]} step {key[1]} should say {expected!r}"


NUMBER = re.compile(r"\d+(?:[ ]\d{3})*(?:\.\d+)?")
REFERENCE = re.compile(r"(?:paper )?(?:Figs?|eqs?)\. \d+(?:[–-]\d+)?|HIP \d+")  # the paper's figures, equations; star names
# formulas and definitions: numbers that are no measurement of a step's scene
GIVEN = ("1 + z", "3√3", "√(1 − 2/r)", "(cos α + v)/(1 + v cos α)", "r → 2", "r → 0", "10⁻³", "√(2/r) − 1",
         "1 + √(2/r)", "photon sphere at r = 3 M", "at r = 2 M the silhouette", "c/√2",
         "√(4 − rₚ)/(rₚ − 2)", "energy E = 1", "an orbit with E = 1",
         "a Newtonian parabola turns less than 180°", "4 million solar masses")


def uncovered_numbers(key, phrases):
    """The numbers in a step's text outside every phrase given (claims and givens)."""
    narration = REFERENCE.sub("", text(*key))
    covered = np.zeros(len(narration), dtype=bool)
    for phrase in phrases:
        for match in re.finditer(re.escape(phrase), narration):
            covered[match.start(): match.end()] = True
    return [m.group() for m in NUMBER.finditer(narration) if not covered[m.start(): m.end()].all()]


@pytest.mark.parametrize("name", UNIVERSITY)
def test_every_number_in_the_narration_is_claimed_or_given(name):
    """A number in a step's text is a claim recomputed above, a scene setting checked above, or one
    of the formulas and definitions in GIVEN: none is left unchecked."""
    unchecked = {}
    for number in range(1, len(lesson(name).steps) + 1):
        phrases = [quoted(phrase, value()) for phrase, value in CLAIMS.get((name, number), [])] + list(GIVEN)
        if left := uncovered_numbers((name, number), phrases):
            unchecked[number] = left
    assert not unchecked, f"{name}: numbers with no claim, by step: {unchecked}"


def test_the_doppler_step_says_why_the_front_darkens_at_unchanged_bolometric_intensity():
    """Lesson 01 step 5: with intensity off, a square's bolometric intensity is kept, so its brightness
    to the eye follows the luminance per unit bolometric flux, lower at 34 900 K than at 8000 K."""
    from relviz.colour import blackbody_rgb, luminance

    assert not scene(L01, 5).effects.intensity and "look darker" in text(L01, 5)
    front = scene(L01, 5).sky.temperature / Look(scene(L01, 5)).one_plus_z()
    assert luminance(blackbody_rgb(front)) < 0.8 * luminance(blackbody_rgb(scene(L01, 5).sky.temperature))


def cap_ghost_box(scene_, pole, size):
    """Pixel box (left, top, right, bottom) of the order-1 image of a checkerboard polar cap (a disc
    of the sky style's cap radius round the pole z = ±1), from 72 points of its rim imaged as the
    star renderer images stars (relviz.physics.images through the view's projection)."""
    from relviz.figures.geometry import screen_fractions, star_images

    view = View.from_scene(scene_)
    lat = 90.0 - STYLE.cap_radius_deg
    rim = [sky_unit_vector(lon, pole * lat) for lon in np.linspace(0.0, 360.0, 72, endpoint=False)]
    points = np.array([star_images(view, n, (1,))[1][0] for n in rim])
    x, y, inside = screen_fractions(view, points, size)
    assert inside.all(), "the whole ghost cap is in the view"
    return x.min() * size[0], y.min() * size[1], x.max() * size[0], y.max() * size[1]


@pytest.mark.parametrize("size", [(1024, 768), (1024, 576)])
def test_the_polar_cap_ghosts_are_framed_by_their_step(size):
    """Lesson 02 step 3 (\"the south pole ... shows up as an orange oval above the silhouette, and the
    north pole below it as a thin orange sliver pressed against the edge\"): the step's own camera
    holds both ghost caps, at 4:3 and 16:9, on the sides the text says, the south one at least
    2 % of the width across and the north one against the edge, within 5 % of the width."""
    from relviz.physics.camera import direction_to_pixel

    s = scene(L02, 3)
    look = Look(s)
    top, bottom = (direction_to_pixel(look.directions([look.edge(toward)], toward) @ look.view.camera_basis,
                                      *size, s.camera.fov, s.camera.projection)[1][0] for toward in (90.0, 270.0))
    south, north = cap_ghost_box(s, -1, size), cap_ghost_box(s, +1, size)
    assert south[3] < top and south[2] - south[0] >= 0.02 * size[0]
    assert north[1] > bottom and north[1] - bottom < 0.05 * size[0]
    assert north[2] - north[0] >= 0.005 * size[0]


def test_the_white_hole_ring_is_unshifted_between_two_blueshifted_skies():
    """Lesson 10 step 4 (the white hole \"unshifted ... a flat, dim grey\" between \"the two blueshifted
    skies\"): across the ring every ray comes from the white hole with 1 + z = 1 (it is painted as
    the free-falling observer measures it), while region III inside and our sky outside it have 1 + z < 1/2."""
    from relviz.physics.rays import WHITE_HOLE

    assert "unshifted" in text(L10, 4) and "glows" not in text(L10, 4)
    look = Look(scene(L10, 4))
    inner, outer = look.transitions()[:2]
    ring = look.rays(np.linspace(inner + 0.1, outer - 0.1, 25), 90.0)
    assert np.all(ring.origin == WHITE_HOLE)
    assert ring.one_plus_z == pytest.approx(1.0, abs=1e-12)
    assert look.one_plus_z(inner - 0.5) < 0.5 and look.one_plus_z(outer + 0.5) < 0.5


def test_the_stars_step_shows_the_ring_its_sirius_images_sit_beside(offscreen_gl):
    """Lesson 04 step 4 ("on either side of the bright ring"): the step's own frame draws the
    Einstein ring (the brightest row along the vertical through the centre, away from Sirius's
    images, within 2 px of the ring's angle by the exact rays) and a silhouette darker than it, and
    the two images are one outside it and one inside."""
    from relviz.physics.camera import direction_to_pixel
    from relviz.render.gl import Renderer

    s, size = scene(L04, 4), (320, 240)
    look = Look(s)
    renderer = Renderer(*size)
    try:
        level = renderer.render(s).astype(float).mean(axis=-1)
    finally:
        renderer.close()
    column = level[:, size[0] // 2 + 8]  # beside the images, which lie on the vertical through the centre
    ring = look.ring(math.pi, 270.0)
    _, ring_y, _ = direction_to_pixel(look.directions([ring], 270.0) @ look.view.camera_basis, *size,
                                      s.camera.fov, s.camera.projection)
    lower = np.arange(size[1] // 2, size[1])
    assert abs(lower[np.argmax(column[lower])] + 0.5 - ring_y[0]) <= 2.0
    assert column[size[1] // 2] < 0.2 * column[lower].max()
    outside, inside = (look.image(star(32349), k)[0] for k in (0, 1))
    assert outside > look.ring(math.pi, look.image_toward(star(32349), 0)) and inside < look.ring(
        math.pi, look.image_toward(star(32349), 1))
