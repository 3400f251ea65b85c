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
    """The step's narration as written: its {placeholders} unresolved (PLACED checks them)."""
    return lesson(name).steps[number - 1].template.text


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
            found.append(brentq(lambda a, before=before: float(self.at(a, toward_deg)[0] != before) - 0.5,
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


# the school lessons: test_school_lessons.py
UNIVERSITY = sorted(name for name in lesson_names() if load_lesson(name).level == "university")
L00, L01, L02, L03, L04, L05, L06, L07, L08, L09, L10 = UNIVERSITY

# (lesson, step): [(phrase with one {} or {spec}, value computed for that step's scene)]: the numbers
# written by hand, which no placeholder gives (a literal placeholder in a phrase is written {{name}})
CLAIMS = {
    (L00, 1): [("{} times the horizon radius", lambda: NUMBER_WORDS[View.from_scene(scene(L00, 1)).observer.r / 2.0])],
    (L01, 1): [("{:.0f} squares along the equator", lambda: scene(L01, 1).camera.fov / STYLE.square_deg),
               ("squares of {:.0f}° in latitude", lambda: STYLE.square_deg),
               ("as {:.0f} K black bodies", lambda: STYLE.cap_temperature)],
    (L01, 2): [("now holds {:.1f}° of sky", lambda: 2 * sky_angle_from_motion(Look(scene(L01, 2)), 45.0))],
    (L01, 3): [("holds {:.1f}° of sky", lambda: 2 * sky_angle_from_motion(Look(scene(L01, 3)), 45.0))],
    (L01, 4): [("{:.0f}° apart at rest", lambda: angle_between([0, 0, 1], [0, 0, -1])),
               ("view holds {:.1f}° of sky", lambda: 2 * sky_angle_from_motion(Look(scene(L01, 4)), 45.0)),
               ("now only {:.1f}° apart", lambda: 2 * seen_angle_from_motion(Look(scene(L01, 4)), 90.0))],
    (L01, 5): [("squares look like {} K",
                lambda: thousands(scene(L01, 5).sky.temperature / Look(scene(L01, 5)).one_plus_z(), 3)),
               ("a {} K black body",
                lambda: thousands(scene(L01, 5).sky.temperature / Look(scene(L01, 5)).one_plus_z(), 3)),
               ("the {:.0f} K caps", lambda: STYLE.cap_temperature),
               ("the {:.0f} K squares", lambda: scene(L01, 5).sky.temperature),
               ("shifted near {} K", lambda: thousands(
                   STYLE.cap_temperature
                   / Look(scene(L01, 5)).one_plus_z(seen_angle_from_motion(Look(scene(L01, 5)), 90.0), 90.0), 2)),
               ("more than {:.1f}° from the motion is", lambda: brentq(
                   lambda a: Look(scene(L01, 5)).one_plus_z(a) - 1.0, 1.0, 179.0, xtol=1e-10)),
               ("at 90°, 1 + z = γ = {:.2f}", lambda: Look(scene(L01, 5)).one_plus_z(90.0))],
    (L01, 6): [("look like {} K black bodies",
                lambda: thousands(scene(L01, 6).sky.temperature / Look(scene(L01, 6)).one_plus_z(), 3))],
    (L01, 7): [("behind {:.0f} times dimmer",
                lambda: Look(scene(L01, 7, **{"camera.look": "backward"})).one_plus_z() ** 4),
               ("a ratio of {} between", lambda: thousands(
                   (Look(scene(L01, 7, **{"camera.look": "backward"})).one_plus_z()
                    / Look(scene(L01, 7)).one_plus_z()) ** 4, 2))],
    (L01, 8): [("{{fov}} view, {:.0f}° from the motion, stay blueshifted", lambda: scene(L01, 8).camera.fov / 2
                if Look(scene(L01, 8, "end")).one_plus_z(scene(L01, 8).camera.fov / 2) < 1 else "?"),
               ("more than {:.1f}° from the motion at {{speed@end:1}}", lambda: brentq(
                   lambda a: Look(scene(L01, 8, "end")).one_plus_z(a) - 1.0, 1.0, 179.0, xtol=1e-10))],
    (L02, 1): [("latitude {:.1f}°", lambda: -scene(L02, 1).observer.latitude)],
    (L02, 3): [("the south pole, {:.1f}° below", lambda: angle_between(hole_direction(scene(L02, 3)), [0, 0, -1])),
               ("each about {:.0f} times thinner", lambda: (ring_outside_edge(scene(L02, 3), 3)
                                                              / ring_outside_edge(scene(L02, 3), 4)))],
    (L02, 4): [("The sky is {:.1f} % bluer", lambda: 100 * (1 - Look(scene(L02, 4)).one_plus_z(180.0)))],
    (L03, 2): [("At r = {:.0f} M light", r_is(L03, 2)),
               ("its edge is {:.0f}° from the hole", lambda: Look(scene(L03, 2)).edge())],
    (L03, 3): [("in a disc {:.1f}° in radius", lambda: 180.0 - Look(scene(L03, 3)).edge())],
    (L03, 4): [("about {} times the intensity", lambda: thousands(Look(scene(L03, 4, "end")).one_plus_z() ** -4, 2))],
    (L04, 1): [("uniform {:.0f} K glow", lambda: scene(L04, 1).sky.temperature)],
    (L04, 2): [("de-amplified (f = {:.2f})", lambda: Look(scene(L04, 2)).at(180.0)[2]),
               ("{:.2f} at 18°", lambda: Look(scene(L04, 2)).at(18.0, 90.0)[2]),
               ("{:.2g} at 10°", lambda: Look(scene(L04, 2)).at(10.0, 90.0)[2])],
    (L04, 4): [("Sirius lies {:.0f}° from the line of sight",
                lambda: angle_between(hole_direction(scene(L04, 4)), star(32349))),
               ("{{image.Sirius.0}} {} the centre", lambda: screen_side(Look(scene(L04, 4)), star(32349), 0)),
               ("{{image.Sirius.1}} {} it", lambda: screen_side(Look(scene(L04, 4)), star(32349), 1)),
               ("amplified about {:.0f} times", lambda: math.sqrt(Look(scene(L04, 4)).image(star(32349), 0)[1]
                                                                  * Look(scene(L04, 4)).image(star(32349), 1)[1])),
               ("next to the {} ring", lambda: "third" if abs(outside_edge(Look(scene(L04, 4)), star(32349), 2)
                                                              - ring_outside_edge(scene(L04, 4), 3)) < 1e-3 else "?")],
    (L05, 1): [("lies only {:.1f}° from the line of sight",
                lambda: angle_between(hole_direction(scene(L05, 1)), star(32548))),
               ("({:.1f} magnitudes each)", lambda: magnitude(Look(scene(L05, 1)).image(star(32548), 0)[1])),
               ("({:.1f} magnitudes each)", lambda: magnitude(Look(scene(L05, 1)).image(star(32548), 1)[1])),
               ("The {:.0f}th-magnitude star", lambda: float(load_star_catalogue().vmag[
                   np.flatnonzero(load_star_catalogue().hip == 32548)[0]])),
               ("Large Magellanic Cloud, {:.0f}° from", lambda: angle_between(hole_direction(scene(L05, 1)), LMC))],
    (L05, 3): [("e^π ≈ {:.0f} times thinner", lambda: math.exp(math.pi))],
    (L05, 4): [("now {:.0f} arcminutes across", lambda: 60 * end_value(L05, 4))],
    (L06, 2): [("√(1 − 2/r) = {:.3f} times", lambda: float(Look(scene(L06, 2)).rays([0.0]).one_plus_z_grav[0])),
               ("√((1 − v)/(1 + v)) = {:.3f}", lambda: float(Look(scene(L06, 2)).rays([0.0]).one_plus_z_kin[0]))],
    (L06, 3): [("you move at {} the speed of light",
                lambda: "half" if abs(speed(scene(L06, 3)) - 0.5) < 1e-12 else "?"),
               ("At r = {:.0f} M", r_is(L06, 3))],
    (L06, 4): [("a silhouette {:.0f}° across, centred", lambda: diameter(Look(static(L06, 4)))),
               ("at r = {:.0f} M sees", r_is(L06, 4)),
               ("and {:.0f}° right of it", lambda: Look(scene(L06, 4)).edge(0.0)),
               ("1 + z = {:.2f} 10° left", lambda: Look(scene(L06, 4)).one_plus_z(10.0, 180.0)),
               ("and {:.2f} at the left edge", lambda: Look(scene(L06, 4)).one_plus_z(45.0, 180.0))],
    (L07, 1): [("{:.0f}° to the side", lambda: np.mean(offside(Look(scene(L07, 1)), 180.0))),
               ("{:.0f} M of proper time before periastron", lambda: -scene(L07, 1).observer.tau)],
    (L07, 2): [("close to {:.0f} M", lambda: marginally_bound()[0]),
               ("(rₚ = {:.0f} M is the marginally", lambda: marginally_bound()[0]),
               ("where L = {:.0f} M", lambda: marginally_bound()[1]),
               ("it turns through {:.0f}°", lambda: swept_deg(scene(L07, 1), -179.0, 0.0))],
    (L07, 4): [("to beyond {}", lambda: "the right edge" if Look(scene(L07, 4)).edge(0.0) > 45.0 else "?"),
               ("1 + z = {:.2f} at the left edge", lambda: Look(scene(L07, 4)).one_plus_z(45.0, 180.0))],
    (L07, 5): [("{:.0f} M of proper time", lambda: end_tau(L07, 5) - start_tau(L07, 5)),
               ("turns ({:.0f}°)", lambda: swept_deg(scene(L07, 5), start_tau(L07, 5), end_tau(L07, 5))),
               ("{} full turns",
                lambda: NUMBER_WORDS[swept_deg(scene(L07, 5), start_tau(L07, 5), end_tau(L07, 5)) // 360])],
    (L08, 1): [("√2/3 = {:.4f} c", lambda: hyperbolic_threshold_speed(3.5)),
               ("against {:.1f}° for a static", lambda: diameter(Look(static(L08, 1, **{"camera.look": "hole"}))))],
    (L08, 2): [("{:.0f} M of proper time from", lambda: -start_tau(L08, 2)),
               ("turning through {:.0f}°", lambda: swept_deg(scene(L08, 2), start_tau(L08, 2), 0.0))],
    (L08, 3): [("1/√(rₚ − 2) = {:.3f} c", lambda: 1 / math.sqrt(3.5 - 2))],
    (L08, 4): [("whose threshold is {:.4f} c", lambda: hyperbolic_threshold_speed(3.1))],
    (L08, 5): [("{:.0f} M of proper time from", lambda: -start_tau(L08, 5)),
               ("turning through {:.0f}°", lambda: swept_deg(scene(L08, 5), start_tau(L08, 5), 0.0))],
    (L08, 6): [("far {} than this {{fov}} view", lambda: "wider"
                if np.subtract(*offside(Look(scene(L08, 6)), 180.0)[::-1]) > scene(L08, 6).camera.fov else "?"),
               ("{} a degree left of straight ahead",
                lambda: "half" if abs(offside(Look(scene(L08, 6)), 180.0)[0] - 0.5) < 0.25 else "?"),
               ("is seen only {:.0f}° from straight ahead", lambda: seen_away_from_hole(Look(scene(L08, 6)))),
               ("and {} times brighter", lambda: thousands(Look(scene(L08, 6)).one_plus_z() ** -4, 2))],
    (L09, 1): [("smaller than the {:.1f}° a static",
                lambda: diameter(Look(static(L09, 1, **{"camera.look": "hole"}))))],
    (L09, 2): [("a disc {:.0f}° in radius", lambda: Look(static(L09, 2, **{"camera.look": "away"})).edge())],
    (L09, 3): [("2 arccos(23/31) = {:.1f}°", lambda: diameter(Look(scene(L09, 3, **{"observer.r": 2.0})))),
               ("exactly {:.0f} as you cross", lambda: Look(scene(L09, 3, **{"observer.r": 2.0})).one_plus_z(180.0))],
    (L09, 4): [("the last {} M of it", lambda: "4/3" if abs(scene(L09, 4).trajectory().tau_max
                                                            - tau_at(L09, 4, 2.0) - 4 / 3) < 2e-5 else "?"),
               # (the fall stops at r = 10⁻³, (2/3)(10⁻³)^(3/2)/√2 = 1.5·10⁻⁵ M short of r = 0)
               ("about {:.0f} seconds", lambda: 4e6 * SUN_GM_OVER_C3_S * (
                   scene(L09, 4).trajectory().tau_max - tau_at(L09, 4, 2.0)))],
    (L10, 2): [("at {} K, as measured", lambda: thousands(scene(L10, 2).spacetime.white_hole_temperature, 3))],
    (L10, 4): [("in a disc {:.1f}° in radius", lambda: Look(scene(L10, 4)).transitions()[0]),
               ("as a {} K black body", lambda: thousands(scene(L10, 4).spacetime.white_hole_temperature, 3))],
    (L10, 5): [("{:.2f} at r = 1 M", lambda: Look(scene(L10, 5, **{"observer.tau": tau_at(L10, 5, 1.0)})).one_plus_z()),
               ("{:.2f} at r = 0.1 M",
                lambda: Look(scene(L10, 5, **{"observer.tau": tau_at(L10, 5, 0.1)})).one_plus_z()),
               ("Below r = {} it is redshifted", lambda: "M/2" if abs(unshifted_radius(L10, 5) - 0.5) < 1e-6 else "?")],
}
LMC = sky_unit_vector(80.894, -69.756)  # the Large Magellanic Cloud's centre, RA and Dec (J2000)


def static_shift(name, number):
    """1 + z of a static observer's light from far away, the same in every direction: √(1 − 2/r)."""
    return math.sqrt(1.0 - 2.0 / radius(name, number))


def flat_shift(name, number, sign, at="start"):
    """Flat space, an observer moving at v: 1 + z = √((1 ∓ v)/(1 ± v)) ahead (sign −1) or behind (+1)."""
    v = scene(name, number, at).observer.speed
    return math.sqrt((1.0 + sign * v) / (1.0 - sign * v))


def local_speed(name, number, at="start"):
    """Closed forms of the speed relative to the static observer there: √(1 − (1 − 2/r)/E²) for an
    orbit of energy E (E = 1 from rest at infinity, γ∞ for a hyperbolic one), 1/√(r − 2) on a
    circular orbit, the setting in flat space."""
    s = scene(name, number, at)
    motion, r = s.observer.motion, radius(name, number, at)
    if motion == "uniform":
        return s.observer.speed
    if motion == "circular":
        return 1.0 / math.sqrt(r - 2.0)
    energy = 1.0 if motion in ("free-fall", "parabolic") else 1.0 / math.sqrt(1.0 - s.observer.v_infinity ** 2)
    return math.sqrt(1.0 - (1.0 - 2.0 / r) / energy ** 2)


def width(look):
    """The silhouette's width along the screen's horizontal line, for a view whose centre is off it."""
    return float(np.subtract(*offside(look, 180.0)[::-1]))


def image_magnitude(name, number, hip, order):
    """A static observer's image of a star against the star seen from far away: −2.5 log₁₀(f (1 + z)⁻⁴),
    1 + z = √(1 − 2/r) (the scene's intensity effect is on)."""
    assert scene(name, number).effects.intensity
    f = Look(scene(name, number)).image(star(hip), order)[1]
    return -magnitude(f) + 10.0 * math.log10(static_shift(name, number))


def edge_width_at(name, number, k, at_step=None):
    """How far outside the silhouette's edge the ring φ∞ = kπ lies, from the step's observer (degrees)."""
    look = Look(scene(name, at_step or number))
    return look.ring(k * math.pi) - look.edge(90.0)


# (lesson, step): {placeholder name (with @end where the text takes the animation's end): its value
# computed here, in the placeholder's unit} for every placeholder the step's texts use; the text's
# rounding of each must be that of this value (test_each_placeholder_is_the_physics_of_its_step)
PLACED = {
    (L00, 1): {"r": r_is(L00, 1), "silhouette": lambda: Look(scene(L00, 1)).edge()},
    (L00, 2): {"ring": lambda: Look(scene(L00, 2)).ring(math.pi)},
    (L00, 3): {"r": r_is(L00, 3), "one_plus_z.away": lambda: Look(scene(L00, 3)).one_plus_z(180.0),
               "intensity.away": lambda: static_shift(L00, 3) ** -4},
    (L01, 1): {"fov": lambda: scene(L01, 1).camera.fov},
    (L01, 2): {"fov": lambda: scene(L01, 2).camera.fov, "speed": lambda: local_speed(L01, 2)},
    (L01, 3): {"speed": lambda: local_speed(L01, 3)},
    (L01, 4): {"fov": lambda: scene(L01, 4).camera.fov, "speed": lambda: local_speed(L01, 4)},
    (L01, 5): {"speed": lambda: local_speed(L01, 5), "one_plus_z.ahead": lambda: flat_shift(L01, 5, -1)},
    (L01, 6): {"speed": lambda: local_speed(L01, 6), "one_plus_z.behind": lambda: flat_shift(L01, 6, +1)},
    (L01, 7): {"one_plus_z.ahead": lambda: flat_shift(L01, 7, -1), "one_plus_z.behind": lambda: flat_shift(L01, 7, +1),
               "intensity.ahead": lambda: flat_shift(L01, 7, -1) ** -4},
    (L01, 8): {"fov": lambda: scene(L01, 8).camera.fov, "speed@end": lambda: end_value(L01, 8)},
    (L02, 1): {"r": r_is(L02, 1)},
    (L02, 2): {"r": r_is(L02, 2), "silhouette": lambda: Look(scene(L02, 2)).edge(),
               "silhouette.across": lambda: diameter(Look(scene(L02, 2))),
               "ring": lambda: Look(scene(L02, 2)).ring(math.pi)},
    (L02, 3): {"fov": lambda: scene(L02, 3).camera.fov},
    (L02, 4): {"r": r_is(L02, 4), "one_plus_z.away": lambda: static_shift(L02, 4),
               "z.away": lambda: static_shift(L02, 4) - 1.0, "intensity.away": lambda: static_shift(L02, 4) ** -4},
    (L03, 1): {"r": r_is(L03, 1), "fov": lambda: scene(L03, 1).camera.fov,
               "silhouette": lambda: Look(scene(L03, 1)).edge(),
               "silhouette.across": lambda: diameter(Look(scene(L03, 1))),
               "one_plus_z.away": lambda: static_shift(L03, 1), "z.away": lambda: static_shift(L03, 1) - 1.0,
               "intensity.away": lambda: static_shift(L03, 1) ** -4},
    (L03, 2): {"one_plus_z.away": lambda: static_shift(L03, 2), "z.away": lambda: static_shift(L03, 2) - 1.0,
               "intensity.away": lambda: static_shift(L03, 2) ** -4},
    (L03, 3): {"r": r_is(L03, 3), "silhouette": lambda: Look(scene(L03, 3)).edge(),
               "one_plus_z.away": lambda: static_shift(L03, 3), "z.away": lambda: static_shift(L03, 3) - 1.0,
               "intensity.away": lambda: static_shift(L03, 3) ** -4},
    (L03, 4): {"r": lambda: lesson(L03).steps[3].animation.start, "r@end": lambda: end_value(L03, 4),
               "edge.from_centre@end": lambda: Look(scene(L03, 4, "end")).edge(),
               "one_plus_z.centre@end": lambda: math.sqrt(1.0 - 2.0 / end_value(L03, 4))},
    (L04, 1): {"r": r_is(L04, 1)},
    (L04, 2): {"ring": lambda: Look(scene(L04, 2)).ring(math.pi)},
    (L04, 3): {"fov": lambda: scene(L04, 3).camera.fov,
               "silhouette": lambda: Look(scene(L04, 3, **{"camera.pitch": 0.0})).edge(),
               "ring.2.from_edge": lambda: ring_outside_edge(scene(L04, 3, **{"camera.pitch": 0.0}), 2)},
    (L04, 4): {"r": r_is(L04, 4), "intensity.away": lambda: static_shift(L04, 4) ** -4,
               **{f"image.Sirius.{k}": (lambda k=k: Look(scene(L04, 4)).image(star(32349), k)[0]) for k in (0, 1)},
               **{f"image.Sirius.{k}.f": (lambda k=k: Look(scene(L04, 4)).image(star(32349), k)[1]) for k in (0, 1)},
               **{f"image.Sirius.{k}.from_edge": (lambda k=k: outside_edge(Look(scene(L04, 4)), star(32349), k))
                  for k in (2, 3)},
               **{f"image.Sirius.{k}.mag": (lambda k=k: image_magnitude(L04, 4, 32349, k)) for k in (2, 3)}},
    (L05, 1): {"r": r_is(L05, 1), "ring": lambda: Look(scene(L05, 1)).ring(math.pi),
               **{f"image.HIP 32548.{k}": (lambda k=k: Look(scene(L05, 1)).image(star(32548), k)[0]) for k in (0, 1)},
               **{f"image.HIP 32548.{k}.f": (lambda k=k: Look(scene(L05, 1)).image(star(32548), k)[1])
                  for k in (0, 1)}},
    (L05, 2): {"silhouette": lambda: Look(scene(L05, 1)).edge(),
               "ring.2.from_edge": lambda: edge_width_at(L05, 2, 2, 1)},
    (L05, 3): {f"ring.{k}.from_edge": (lambda k=k: edge_width_at(L05, 3, k, 1)) for k in (2, 3, 4)},
    (L05, 4): {"fov@end": lambda: end_value(L05, 4), **{f"ring.{k}.from_edge": (lambda k=k: edge_width_at(L05, 4, k, 1))
                                                          for k in (3, 4, 5)}},
    (L06, 1): {"r": r_is(L06, 1), "speed": lambda: local_speed(L06, 1)},
    (L06, 2): {"r": r_is(L06, 2), "one_plus_z.ahead": lambda: Look(scene(L06, 2)).one_plus_z()},
    (L06, 3): {"one_plus_z.ahead": lambda: math.sqrt(2 / 3) * math.sqrt(1 / 3), "z.ahead": lambda: math.sqrt(2 / 9) - 1,
               "intensity.ahead": lambda: Look(scene(L06, 3)).one_plus_z() ** -4,
               "one_plus_z.behind": lambda: math.sqrt(2.0), "z.behind": lambda: math.sqrt(2.0) - 1},
    (L06, 4): {"silhouette.across": lambda: diameter(Look(scene(L06, 4))),
               "edge.from_centre": lambda: Look(scene(L06, 4)).edge(180.0)},
    (L06, 5): {"period": lambda: 2 * math.pi * radius(L06, 5) * math.sqrt(radius(L06, 5) - 3),
               "period.far": lambda: 2 * math.pi * radius(L06, 5) ** 1.5},
    (L07, 1): {"r": r_is(L07, 1), "speed": lambda: local_speed(L07, 1),
               "silhouette.across": lambda: width(Look(scene(L07, 1)))},
    (L07, 2): {"r": r_is(L07, 2), "periastron": lambda: scene(L07, 2).observer.r_periastron},
    (L07, 3): {"speed": lambda: local_speed(L07, 3), "silhouette.across": lambda: width(Look(scene(L07, 3))),
               "edge.from_centre": lambda: offside(Look(scene(L07, 3)), 180.0)[0],
               "one_plus_z.ahead": lambda: Look(scene(L07, 3)).one_plus_z()},
    (L07, 4): {"edge.from_centre": lambda: Look(scene(L07, 4)).edge(180.0)},
    (L07, 5): {"r": lambda: scene(L07, 5).trajectory().state(start_tau(L07, 5)).r,
               "r@end": lambda: scene(L07, 5).trajectory().state(end_tau(L07, 5)).r},
    (L08, 1): {"r": r_is(L08, 1), "periastron": lambda: scene(L08, 1).observer.r_periastron,
               "v_infinity": lambda: scene(L08, 1).observer.v_infinity,
               "silhouette.across": lambda: width(Look(scene(L08, 1)))},
    (L08, 2): {"r": lambda: scene(L08, 2).trajectory().state(start_tau(L08, 2)).r},
    (L08, 3): {"r": r_is(L08, 3), "speed": lambda: local_speed(L08, 3),
               "silhouette.across": lambda: width(Look(scene(L08, 3))),
               "edge.from_centre": lambda: offside(Look(scene(L08, 3)), 180.0)[0],
               "one_plus_z.ahead": lambda: Look(scene(L08, 3)).one_plus_z()},
    (L08, 4): {"r": r_is(L08, 4), "periastron": lambda: scene(L08, 4).observer.r_periastron,
               "v_infinity": lambda: scene(L08, 4).observer.v_infinity,
               "silhouette.across": lambda: width(Look(scene(L08, 4))),
               "one_plus_z.ahead": lambda: Look(scene(L08, 4)).one_plus_z()},
    (L08, 5): {"r": lambda: scene(L08, 5).trajectory().state(start_tau(L08, 5)).r},
    (L08, 6): {"r": r_is(L08, 6), "fov": lambda: scene(L08, 6).camera.fov, "speed": lambda: local_speed(L08, 6),
               "silhouette.across": lambda: width(Look(scene(L08, 6))),
               "one_plus_z.ahead": lambda: Look(scene(L08, 6)).one_plus_z()},
    (L09, 1): {"r": r_is(L09, 1), "speed": lambda: local_speed(L09, 1),
               "silhouette.across": lambda: diameter(Look(scene(L09, 1)))},
    (L09, 2): {"r": r_is(L09, 2), "speed": lambda: local_speed(L09, 2),
               "silhouette.across": lambda: diameter(Look(scene(L09, 2)))},
    (L09, 3): {"silhouette.across": lambda: diameter(Look(scene(L09, 3)))},
    (L09, 4): {"r": r_is(L09, 4), "tau@end": lambda: scene(L09, 4).trajectory().tau_max},
    (L09, 5): {"edge.from_centre": lambda: nearest_edge(Look(scene(L09, 5))),
               "silhouette.across": lambda: 2 * (90.0 - nearest_edge(Look(scene(L09, 5)))),
               "one_plus_z.behind": lambda: 1 + math.sqrt(2 / radius(L09, 5))},
    (L10, 1): {"r": r_is(L10, 1), "silhouette.across": lambda: diameter(Look(scene(L10, 1)))},
    (L10, 3): {"r": r_is(L10, 3), "silhouette.across": lambda: diameter(Look(scene(L10, 3)))},
    (L10, 4): {"one_plus_z.centre": lambda: math.sqrt(2.0) - 1.0,
               "silhouette": lambda: Look(scene(L10, 4)).transitions()[1]},
    (L10, 5): {"r": r_is(L10, 5), "one_plus_z.centre@end": lambda: Look(scene(L10, 5, "end")).one_plus_z()},
}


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


@pytest.mark.parametrize("key, phrase, value", CLAIM_CASES,
                         ids=[f"{k[0][:2]}-{k[1]}-{p[:24]}" for k, p, _ in CLAIM_CASES])
def test_each_quoted_number_is_the_physics_of_its_step(key, phrase, value):
    expected = quoted(phrase, value())
    assert expected in text(*key), f"{key[0]} step {key[1]} should say {expected!r}"


PLACEHOLDER_SPAN = re.compile(r"\{\{|\}\}|\{[^{}]*\}")
SPEC = re.compile(r"^(?P<name>[^{}:@]+?)(?P<end>@end)?(?::(?P<decimals>\d)(?P<unit>[°′″])?)?$")


def written_texts(step):
    """Every text of a step as written (placeholders unresolved): title, caption, narration, teacher
    note, each question's prompt, choices, answer and explanations, each task's prompt, hint and
    explanation."""
    written = step.template
    yield from (written.title, written.caption, written.text, written.teacher)
    for question in written.questions:
        yield from (question.prompt, *question.choices, *question.explain)
        if question.answer_placeholder:
            yield "{" + question.answer_placeholder + "}"
    for task in written.tasks:
        yield from (task.prompt, task.hint, task.explain)


def specs_used(key):
    """The placeholders ("ring:2", "r@end" …) a step's texts use, each once."""
    step = lesson(key[0]).steps[key[1] - 1]
    found = [match.group()[1:-1] for text_ in written_texts(step) if text_
             for match in PLACEHOLDER_SPAN.finditer(text_) if match.group() not in ("{{", "}}")]
    return list(dict.fromkeys(found))


PLACED_CASES = [((name, number), spec) for name in UNIVERSITY for number in range(1, len(lesson(name).steps) + 1)
                for spec in specs_used((name, number))]


@pytest.mark.parametrize("key, spec", PLACED_CASES, ids=[f"{k[0][:2]}-{k[1]}-{s}" for k, s in PLACED_CASES])
def test_each_placeholder_is_the_physics_of_its_step(key, spec):
    """Each placeholder a shipped lesson uses, resolved for its step's scene, is the number computed
    here (exact rays, trajectories, closed forms) rounded as the placeholder says: a placeholder
    whose value leaves its stated rounding fails here. A numeric answer written as a placeholder is
    that rounded number."""
    from relviz.teaching.placeholders import PLACEHOLDERS, number_text, resolve, with_unit, _lookup

    parts = SPEC.match(spec)
    name = parts.group("name") + (parts.group("end") or "")
    assert name in PLACED.get(key, {}), f"{key[0]} step {key[1]} uses {{{spec}}}: PLACED needs its computation"
    placeholder, _ = _lookup(parts.group("name"))
    decimals = placeholder.decimals if parts.group("decimals") is None else int(parts.group("decimals"))
    trim = placeholder.trim and parts.group("decimals") is None
    unit = parts.group("unit") or placeholder.unit
    scale = {"′": 60.0, "″": 3600.0}.get(parts.group("unit"), 1.0)
    expected = PLACED[key][name]() * scale
    step = lesson(key[0]).steps[key[1] - 1]
    end = step.scene_at(step.animation.seconds) if step.animation else None
    written = with_unit(number_text(expected, decimals, trim=trim), unit)
    assert resolve("{" + spec + "}", step.scene_at(0.0), end=end) == written
    for question in step.questions:
        if question.answer_placeholder == spec:
            assert question.answer == round(expected, decimals)
    assert placeholder in PLACEHOLDERS.values()


NUMBER = re.compile(r"\d+(?:[ ]\d{3})*(?:\.\d+)?")
# the paper's figures and equations; star names
REFERENCE = re.compile(r"(?:paper )?(?:Figs?|eqs?)\. \d+(?:[–-]\d+)?|HIP \d+")
# formulas and definitions: numbers that are no measurement of a step's scene
GIVEN = ("1 + z", "3√3", "√(1 − 2/r)", "(cos α + v)/(1 + v cos α)", "r → 2", "r → 0", "10⁻³", "√(2/r) − 1",
         "1 + √(2/r)", "photon sphere at r = 3 M", "at r = 2 M the silhouette", "c/√2",
         "√(4 − rₚ)/(rₚ − 2)", "energy E = 1", "an orbit with E = 1",
         "a Newtonian parabola turns less than 180°", "4 million solar masses",
         "√((1 − v)/(1 + v))", "√((1 + v)/(1 − v))", "1/√(r − 2)", "√(2/3) · √(1/3)", "1 + z = √2", "2π r √(r − 3)",
         "2π r^(3/2)", "√(2/r)", "√(2/rₚ)", "√2 − 1")


def uncovered_numbers(key, phrases):
    """The numbers in a step's text outside every phrase given (claims and givens) and its placeholders."""
    narration = REFERENCE.sub("", text(*key))
    covered = np.zeros(len(narration), dtype=bool)
    for match in PLACEHOLDER_SPAN.finditer(narration):
        covered[match.start(): match.end()] = True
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
