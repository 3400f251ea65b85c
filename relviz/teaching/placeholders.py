"""Placeholders in lesson text: ``{ring}``, ``{silhouette}``, ``{image.Sirius.1}`` … replaced by the
number the step's own scene gives, computed by the physics core, so that no number in a lesson can
go stale when its scene changes.

Syntax: ``{name}``, ``{name:N}`` (N decimals instead of the name's default), ``{name:N″}`` (an angle
in arcseconds, ``′`` arcminutes, ``°`` degrees) and ``{name@end}`` (the scene at the end of the
step's animation, not its start); literal braces are written ``{{`` and ``}}``. The list of names
is :data:`PLACEHOLDERS` (documented in docs/lessons.md). Angles are what the observer sees, measured
from where it sees the hole's centre (the silhouette and the rings are circles around it for an
observer at rest or moving radially); ``edge.from_centre`` and ``one_plus_z.centre`` are the view's.
Numbers are written in the reader's language (a decimal comma in French, U+2212 for minus) with
the unit kept whole (a no-break space before "M" or "c", the degree sign joined). No Qt, no GL.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cached_property
from types import MappingProxyType

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from relviz.physics.images import angle_from_radial, image_azimuth, in_radial_plane, seen_velocity, to_observer
from relviz.physics.optics import E_R, tangential_unit, trace
from relviz.physics.orbits import CircularOrbit
from relviz.physics.rays import critical_look_angles, sky_azimuth
from relviz.scene import Scene
from relviz.view import View

NO_BREAK = "\u00a0"  # between a number and a unit written as a word or a letter ("10 M", "0.45 c")
MINUS = "\u2212"
DECIMAL_SIGN = {"fr": ","}  # every other language: "."
ANGLE_UNITS = {"°": 1.0, "′": 60.0, "″": 3600.0}  # a {name:N″} spec: the angle in that unit
CIRCLE_POINTS = 24  # directions round the hole at which a ring's (or the edge's) angle is taken
ROUND_HOLE = 1e-6  # degrees: how much a "circle around the hole" may vary before it is no circle
_SPEC = re.compile(r"^(?P<name>[^{}:@]+?)(?:@(?P<when>start|end))?(?::(?P<decimals>\d)(?P<unit>[°′″])?)?$")
_BRACES = re.compile(r"\{\{|\}\}|\{([^{}]*)\}|[{}]")


class PlaceholderError(ValueError):
    """An unknown placeholder, or one this scene does not define; the message names it."""

    def __init__(self, name: str, message: str):
        self.name = name
        self.message = message
        super().__init__(f"{{{name}}}: {message}")


@dataclass(frozen=True)
class Placeholder:
    """One entry of the list: its name pattern (``<k>`` an integer, ``<Name>`` a sky object's name),
    what it means, its unit and its rounding (decimals; ``trim``: trailing zeros dropped)."""

    pattern: str
    meaning: str
    unit: str
    decimals: int
    compute: Callable[..., float]
    trim: bool = False

    @cached_property
    def regex(self) -> re.Pattern:
        parts = re.split(r"(<k>|<Name>|<where>)", self.pattern)
        groups = {"<k>": r"(\d+)", "<Name>": r"(.+?)", "<where>": r"(centre|ahead|behind|away)"}
        return re.compile("".join(groups.get(part, re.escape(part)) for part in parts) + "$")

    @property
    def rounding(self) -> str:
        """The default rounding in words, for the documented list."""
        if self.trim:
            return f"at most {self.decimals} decimal{'s' if self.decimals != 1 else ''}, trailing zeros dropped"
        return f"{self.decimals} decimal{'s' if self.decimals != 1 else ''}" if self.decimals else "whole number"


class _Sight:
    """What one scene shows, computed once per resolve: its view and the look angles of its curves."""

    def __init__(self, scene: Scene):
        self.scene = scene
        self.view = View.from_scene(scene)

    def lensed(self, name: str) -> None:
        if self.view.observer.flat:
            raise PlaceholderError(name, "flat spacetime (spacetime.mass = 0) has no hole")
        if not self.scene.effects.lensing:
            raise PlaceholderError(name, "with lensing off the view has no silhouette and no ring")

    @property
    def r(self) -> float:
        return float(self.view.observer.r)

    def seen(self, n_p) -> np.ndarray:
        """Directions in the free-fall frame P as the observer sees them (its aberration, as switched)."""
        velocity = seen_velocity(self.view.observer, self.scene.effects.aberration)
        return np.atleast_2d(to_observer(np.atleast_2d(n_p), velocity))

    def from_hole(self, seen_direction) -> float:
        """Angle (deg) between a seen direction and where the observer sees the hole's centre −e_r."""
        return _angle_between(seen_direction, self.seen(-E_R)[0])

    def edge_psi(self) -> float:
        """The silhouette's edge: look angle ψ_a in P of the rays of impact parameter 3√3 M."""
        return float(critical_look_angles(self.r)[0])

    def azimuth_psi(self, phi_inf: float, name: str) -> float:
        """The look angle ψ in P (0 … ψ_a) of the ray from sky azimuth φ∞ (exact: rays.sky_azimuth)."""
        edge = self.edge_psi()
        gap = 1e-2 * edge
        while float(sky_azimuth(self.r, edge - gap)) < phi_inf:
            gap *= 1e-3
            if gap < 1e-15:
                raise PlaceholderError(name, "lies closer to the silhouette's edge than a number can tell")
        return brentq(lambda psi: float(sky_azimuth(self.r, psi)) - phi_inf, 0.0, edge - gap,
                      xtol=1e-15, rtol=4 * np.finfo(float).eps)

    def circle(self, psi: float, name: str) -> float:
        """The angle from the hole of the cone at look angle ψ round e_r in P, as seen; an error if
        the observer's motion makes it no circle around the hole."""
        around = np.linspace(0.0, 2.0 * np.pi, CIRCLE_POINTS, endpoint=False)
        across = np.stack([np.zeros_like(around), np.cos(around), np.sin(around)], axis=1)
        angles = [self.from_hole(n) for n in self.seen(in_radial_plane(np.full(len(around), psi),
                                                                                    across))]
        if max(angles) - min(angles) > ROUND_HOLE:
            raise PlaceholderError(name, f"no circle around the hole for an observer moving sideways "
                                         f"(from {min(angles):.1f}° to {max(angles):.1f}° from it)")
        return float(np.mean(angles))

    def across_motion_plane(self) -> np.ndarray:
        """The unit direction across e_r in the plane of the motion (e_t when the motion is radial)."""
        motion = np.asarray(self.view.motion, dtype=float)
        if np.linalg.norm(motion[1:]) < 1e-9:
            return np.array([0.0, 1.0, 0.0])
        return tangential_unit(motion)

    def edge_directions(self, around) -> np.ndarray:
        """Seen directions of the silhouette's edge at angles ``around`` e_r (0: in the motion's plane)."""
        t = self.across_motion_plane()
        n = np.cross(E_R, t)
        across = np.cos(around)[:, None] * t + np.sin(around)[:, None] * n
        return self.seen(in_radial_plane(np.full(len(around), self.edge_psi()), across))

    def light(self, direction, name: str) -> float:
        """1 + z of the light seen along a direction of the observer's axes (the scene's switches)."""
        rays = trace(self.view.observer, np.atleast_2d(direction), self.scene.effects,
                     self.scene.spacetime.extension)
        one_plus_z = float(rays.one_plus_z[0])
        if not math.isfinite(one_plus_z) or one_plus_z <= 0:
            raise PlaceholderError(name, "no light arrives from there (its rays end on the horizon)")
        return one_plus_z

    def direction(self, where: str) -> np.ndarray:
        """The view's centre, the direction of motion, against it, or straight away from the hole."""
        if where == "centre":
            return self.view.camera_basis[:, 2]
        if where == "away":
            return self.seen(E_R)[0]
        return self.view.motion if where == "ahead" else -self.view.motion

    def star_image(self, object_name: str, order: int, name: str) -> np.ndarray:
        """The seen direction of a named object's order-k image (paper section V: φ∞ = kπ + φ★ for
        k even, (k + 1)π − φ★ for k odd; on the star's side of e_r for k even, the other for k odd)."""
        from relviz.sky.named import sky_objects  # the star catalogue, read only when an image is named

        objects = sky_objects()
        if object_name not in objects:
            raise PlaceholderError(name, f"{object_name!r} is no named object; known: {', '.join(objects)}")
        self.lensed(name)
        local = self.view.to_sky.T @ objects[object_name].direction
        psi = self.azimuth_psi(float(image_azimuth(float(angle_from_radial(local)), order)), name)
        side = tangential_unit(local) * (1.0 if order % 2 == 0 else -1.0)
        return self.seen(in_radial_plane(psi, side))[0]


def _angle_between(a, b) -> float:
    """Angle (deg) between two directions, precise near 0 and 180° (atan2 of |a × b| and a · b)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return math.degrees(math.atan2(np.linalg.norm(np.cross(a, b)), float(a @ b)))


def _silhouette(sight: _Sight, name: str) -> float:
    sight.lensed(name)
    return sight.circle(sight.edge_psi(), name)


def _silhouette_across(sight: _Sight, name: str) -> float:
    """The silhouette's width in the plane of the motion: the angles from the hole of its two edges."""
    sight.lensed(name)
    ends = sight.edge_directions(np.array([0.0, np.pi]))
    return sum(sight.from_hole(end) for end in ends)


def _ring(sight: _Sight, name: str, k: str = "1") -> float:
    sight.lensed(name)
    if int(k) < 1:
        raise PlaceholderError(name, "rings are counted from 1 (the Einstein ring, φ∞ = π)")
    return sight.circle(sight.azimuth_psi(int(k) * math.pi, name), name)


def _ring_from_edge(sight: _Sight, name: str, k: str) -> float:
    return _ring(sight, name, k) - _silhouette(sight, name)


def _edge_from_centre(sight: _Sight, name: str) -> float:
    """The least angle between the view's centre and the silhouette's edge."""
    sight.lensed(name)
    centre = sight.view.camera_basis[:, 2]

    def angle(around: float) -> float:
        return _angle_between(sight.edge_directions(np.array([around]))[0], centre)

    grid = np.linspace(0.0, 2.0 * np.pi, 361)
    best = grid[int(np.argmin([angle(a) for a in grid]))]
    step = grid[1] - grid[0]
    found = minimize_scalar(angle, bounds=(best - step, best + step), method="bounded", options={"xatol": 1e-12})
    return float(min(found.fun, angle(best)))


def _speed(sight: _Sight, name: str) -> float:
    return float(np.linalg.norm(sight.view.observer.velocity_in_effects_frame))


def _tau(sight: _Sight, name: str) -> float:
    return float(sight.scene.observer.tau)


def _period(sight: _Sight, name: str, far: bool = False) -> float:
    """One circular orbit: 2π r²/L of proper time; times dt/dτ = E/(1 − 2/r) as seen from far away."""
    trajectory = sight.scene.trajectory()
    if not isinstance(trajectory, CircularOrbit):
        raise PlaceholderError(name, "only a circular orbit (observer.motion = \"circular\") has a period")
    state = trajectory.state(0.0)
    proper = 2.0 * math.pi * state.r ** 2 / abs(state.L)
    return proper * state.ut_cov / (1.0 - 2.0 / state.r) if far else proper


def _orbit_setting(sight: _Sight, name: str, field: str) -> float:
    """A parameter of the observer's orbit as the scene sets it (rₚ, v∞), where its motion has one."""
    from relviz.scene.model import TRAJECTORY_PARAMETERS

    motion = sight.scene.observer.motion
    if field not in TRAJECTORY_PARAMETERS.get(motion, ()):
        having = [key for key, fields in TRAJECTORY_PARAMETERS.items() if field in fields]
        raise PlaceholderError(name, f"only a {' or '.join(having)} orbit has observer.{field} (this is {motion})")
    return float(getattr(sight.scene.observer, field))


def _one_plus_z(sight: _Sight, name: str, where: str) -> float:
    return sight.light(sight.direction(where), name)


def _intensity(sight: _Sight, name: str, where: str) -> float:
    """(1 + z)⁻⁴: the bolometric intensity of that light over what a distant observer at rest sees."""
    return _one_plus_z(sight, name, where) ** -4


def _image(sight: _Sight, name: str, object_name: str, k: str) -> float:
    return sight.from_hole(sight.star_image(object_name, int(k), name))


def _image_from_edge(sight: _Sight, name: str, object_name: str, k: str) -> float:
    return _image(sight, name, object_name, k) - _silhouette(sight, name)


def _image_magnitude(sight: _Sight, name: str, object_name: str, k: str) -> float:
    """The image's magnitude minus the star's as seen unlensed from far away, at rest:
    −2.5 log₁₀(f (1 + z)⁻⁴), the blueshift counted where the scene's intensity effect is on."""
    direction = sight.star_image(object_name, int(k), name)
    rays = trace(sight.view.observer, direction[None], sight.scene.effects, sight.scene.spacetime.extension)
    flux = float(rays.amplification[0])
    if sight.scene.effects.intensity:
        flux *= float(rays.one_plus_z[0]) ** -4
    return -2.5 * math.log10(flux)


def _image_amplification(sight: _Sight, name: str, object_name: str, k: str) -> float:
    direction = sight.star_image(object_name, int(k), name)
    return float(trace(sight.view.observer, direction[None], sight.scene.effects,
                       sight.scene.spacetime.extension).amplification[0])


_MEANINGS = (
    ("r", "the observer's Schwarzschild radius r", "M", 3, lambda s, n: s.r, True),
    ("tau", "the observer's proper time τ on its trajectory", "M", 1, _tau, True),
    ("fov", "the camera's field of view: the view's full horizontal opening angle", "°", 1,
     lambda s, n: float(s.scene.camera.fov), True),
    ("speed", "the observer's speed relative to the static observer there (inside the horizon: to the "
              "free fall from rest at infinity)", "c", 2, _speed, False),
    ("silhouette", "the silhouette's angular radius, from the hole's centre (Synge: sin α = 3√3 √(1 − 2/r)/r "
                   "for the static observer)", "°", 1, _silhouette, False),
    ("silhouette.across", "the silhouette's width in the plane of the motion (twice its radius for an "
                          "observer at rest or moving radially)", "°", 1, _silhouette_across, False),
    ("edge.from_centre", "the least angle between the view's centre and the silhouette's edge", "°", 1,
     _edge_from_centre, False),
    ("ring", "the Einstein ring's angle from the hole's centre: the image of the point straight behind "
             "the hole (φ∞ = π)", "°", 1, _ring, False),
    ("ring.<k>", "the k-th ring's angle from the hole's centre (φ∞ = kπ; ring.1 is the Einstein ring)", "°",
     1, _ring, False),
    ("ring.<k>.from_edge", "how far outside the silhouette's edge the k-th ring lies", "°", 2,
     _ring_from_edge, False),
    ("one_plus_z.<where>", "1 + z of the light seen at the view's centre, ahead along the motion, behind, "
                           "or from straight away from the hole (where: centre, ahead, behind, away)", "", 3,
     _one_plus_z, False),
    ("z.<where>", "the redshift z = (1 + z) − 1 of that light (negative: a blueshift)", "", 3,
     lambda s, n, where: _one_plus_z(s, n, where) - 1.0, False),
    ("intensity.<where>", "(1 + z)⁻⁴ of that light: its bolometric intensity over what a distant observer at "
                          "rest sees (where: centre, ahead, behind, away)", "", 2, _intensity, False),
    ("periastron", "the periastron rₚ of a parabolic or hyperbolic orbit (observer.r_periastron)", "M", 3,
     lambda s, n: _orbit_setting(s, n, "r_periastron"), True),
    ("v_infinity", "the speed at infinity v∞ of a hyperbolic orbit (observer.v_infinity)", "c", 3,
     lambda s, n: _orbit_setting(s, n, "v_infinity"), False),
    ("period", "one circular orbit's proper time 2π r²/L", "M", 1, _period, False),
    ("period.far", "one circular orbit as timed from far away (the coordinate time 2π r^(3/2))", "M", 1,
     lambda s, n: _period(s, n, far=True), False),
    ("image.<Name>.<k>", "the angle from the hole's centre of the order-k image of a named star or place "
                         "(k = 0 the direct image, 1 the first ghost on the other side …)", "°", 1, _image, False),
    ("image.<Name>.<k>.f", "the lensing amplification f of that image (its solid-angle ratio)", "", 2,
     _image_amplification, False),
    ("image.<Name>.<k>.from_edge", "how far outside the silhouette's edge that image lies", "°", 2,
     _image_from_edge, False),
    ("image.<Name>.<k>.mag", "the image's magnitude minus the star's seen unlensed from far away at rest: "
                             "−2.5 log₁₀(f (1 + z)⁻⁴), the blueshift counted where the intensity effect is on "
                             "(negative: brighter)", "", 2, _image_magnitude, False),
)
PLACEHOLDERS: Mapping[str, Placeholder] = MappingProxyType({
    pattern: Placeholder(pattern, meaning, unit, decimals, compute, trim)
    for pattern, meaning, unit, decimals, compute, trim in _MEANINGS})
"""The documented placeholders by name pattern (docs/lessons.md lists them)."""


def _lookup(name: str) -> tuple[Placeholder, tuple[str, ...]]:
    """The placeholder a name means and the parts its pattern captured (k, a star's name …)."""
    if name in PLACEHOLDERS:
        return PLACEHOLDERS[name], ()
    for placeholder in PLACEHOLDERS.values():
        match = placeholder.regex.match(name)
        if match:
            return placeholder, match.groups()
    raise PlaceholderError(name, f"no such placeholder; known: {', '.join(PLACEHOLDERS)}")


def _parsed(spec: str) -> re.Match:
    match = _SPEC.match(spec.strip())
    if not match:
        raise PlaceholderError(spec, "write {name}, {name:N} (N decimals), {name:N″} or {name@end}")
    return match


def check_placeholder(spec: str) -> None:
    """A PlaceholderError unless ``spec`` ("ring", "ring:2", "silhouette@end") names a placeholder."""
    match = _parsed(spec)
    placeholder, _ = _lookup(match.group("name"))
    if match.group("unit") and placeholder.unit != "°":
        raise PlaceholderError(spec, f"{match.group('unit')} is for angles; this is in {placeholder.unit or 'no unit'}")


def placeholder_names(text: str) -> list[str]:
    """The names a text uses, in order (without their rounding or time); an error for a stray brace."""
    names = []
    for match in _BRACES.finditer(text):
        token = match.group(0)
        if token in ("{{", "}}"):
            continue
        if match.group(1) is None:
            raise PlaceholderError(token, "a lone brace: write {{ or }} for a brace in the text")
        names.append(_parsed(match.group(1)).group("name"))
    return names


def _computed(name: str, sight: _Sight) -> tuple[float, Placeholder]:
    placeholder, parts = _lookup(name)
    number = float(placeholder.compute(sight, name, *parts))
    if not math.isfinite(number):
        raise PlaceholderError(name, "not defined for this scene")
    return number, placeholder


def value(name: str, scene: Scene) -> float:
    """The number a placeholder stands for in this scene, in its unit (degrees, M, c, or none)."""
    return _computed(name, _Sight(scene))[0]


def number_text(number: float, decimals: int, language: str = "en", trim: bool = False) -> str:
    """A number as the reader writes it: its decimals, the language's decimal sign, U+2212 for minus,
    digits grouped by threes with no-break spaces from 10 000."""
    text = f"{abs(number):.{decimals}f}"
    if trim and "." in text:
        text = text.rstrip("0").rstrip(".")
    whole, _, fraction = text.partition(".")
    if len(whole) > 4:
        whole = f"{int(whole):,}".replace(",", NO_BREAK)
    sign = MINUS if number < 0 and float(text) != 0.0 else ""
    return sign + whole + (DECIMAL_SIGN.get(language, ".") + fraction if fraction else "")


def with_unit(number_text_: str, unit: str) -> str:
    """A number and its unit kept whole: "27.7°" joined, "10 M" with a no-break space."""
    if not unit:
        return number_text_
    return number_text_ + ("" if unit in ANGLE_UNITS else NO_BREAK) + unit


def _quantity(spec: str, sight: _Sight, end: _Sight | None, language: str) -> str:
    match = _parsed(spec)
    name = match.group("name")
    if match.group("when") == "end":
        if end is None:
            raise PlaceholderError(spec, "@end: the step has no animation")
        sight = end
    number, placeholder = _computed(name, sight)
    unit = placeholder.unit
    decimals, trim = placeholder.decimals, placeholder.trim
    if match.group("decimals") is not None:
        decimals, trim = int(match.group("decimals")), False
    if match.group("unit"):
        check_placeholder(spec)
        unit = match.group("unit")
        number *= ANGLE_UNITS[unit]
    return with_unit(number_text(number, decimals, language, trim), unit)


def quantity(name: str, scene: Scene, language: str = "en") -> str:
    """The placeholder's number in this scene, formatted for ``language`` with its unit kept whole
    ("27.7°", "27,7°", "10 M"); ``name`` may carry a rounding ({ring:2}'s "ring:2")."""
    return _quantity(name, _Sight(scene), None, language)


def resolve(text: str, scene: Scene, language: str = "en", end: Scene | None = None) -> str:
    """The text with every {name} replaced by its quantity in ``scene`` ({name@end}: in ``end``, the
    scene at the end of the step's animation) and {{ }} by braces."""
    if "{" not in text and "}" not in text:
        return text
    sights: dict[str, _Sight] = {}

    def sight(which: str) -> _Sight | None:
        if which not in sights:
            chosen = scene if which == "start" else end
            sights[which] = None if chosen is None else _Sight(chosen)
        return sights[which]

    def replace(match: re.Match) -> str:
        token = match.group(0)
        if token in ("{{", "}}"):
            return token[0]
        if match.group(1) is None:
            raise PlaceholderError(token, "a lone brace: write {{ or }} for a brace in the text")
        return _quantity(match.group(1), sight("start"), sight("end") if "@end" in token else None, language)

    return _BRACES.sub(replace, text)


def answer_placeholder(answer: str) -> str | None:
    """The spec of a numeric answer written as one placeholder ("{ring}" → "ring"), else None."""
    match = re.fullmatch(r"\s*\{([^{}]+)\}\s*", answer)
    return match.group(1).strip() if match else None


def answer_value(spec: str, scene: Scene, end: Scene | None = None) -> float:
    """The number of an answer placeholder, rounded as it is written ({ring:1} → 44.9: the answer the
    student can read off the view)."""
    match = _parsed(spec)
    chosen = end if match.group("when") == "end" else scene
    if chosen is None:
        raise PlaceholderError(spec, "@end: the step has no animation")
    check_placeholder(spec)
    number, placeholder = _computed(match.group("name"), _Sight(chosen))
    if match.group("unit"):
        number *= ANGLE_UNITS[match.group("unit")]
    decimals = placeholder.decimals if match.group("decimals") is None else int(match.group("decimals"))
    return round(number, decimals)
