"""What the observer measures, and what the ray under the cursor is: where it comes from, which
image, how shifted, how amplified.

The numbers come from relviz.physics.optics.trace, the same function behind ``relviz probe``. In
flat spacetime (mass 0) there is no r, no region, no lensing and no gravitational shift: the
readouts name only what exists there, and speeds are relative to the sky's rest frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP

from relviz.gui.i18n import number, translate
from relviz.sky.labels import angle_from_centre, angle_from_hole
from relviz.physics.camera import pixel_to_direction
from relviz.physics.optics import trace
from relviz.physics.rays import ORIGIN_NAMES
from relviz.view import View

ORIGIN_WORDS = {  # "from …": where a ray comes from (relviz.physics.rays.ORIGIN_NAMES)
    "sky": QT_TRANSLATE_NOOP("RayReadout", "from our sky"),
    "other-sky": QT_TRANSLATE_NOOP("RayReadout", "from the other universe (region III)"),
    "white-hole": QT_TRANSLATE_NOOP("RayReadout", "from the white hole"),
    "horizon": QT_TRANSLATE_NOOP("RayReadout", "from the horizon (the star that collapsed)"),
}
SEPARATOR = "   ·   "



@dataclass(frozen=True)
class RayReadout:
    """One ray seen by the observer; angles in degrees, ψ and φ∞ in the reference frame."""

    origin: str  # one of relviz.physics.rays.ORIGIN_NAMES
    image_order: int  # 0 direct, k the k-th ghost image, -1 off the skies
    one_plus_z: float
    one_plus_z_grav: float
    one_plus_z_kin: float
    amplification: float
    look_angle_deg: float
    phi_inf_deg: float  # nan off the skies
    impact_parameter: float
    flat: bool = False  # flat spacetime: one sky, straight rays, a kinetic shift only
    from_centre_deg: float = math.nan  # the ray's angle from the view's centre (camera frame)
    from_hole_deg: float = math.nan  # ... and from where the observer sees the hole (nan: flat)

    def angles(self) -> list[str]:
        """The angles the narration quotes: from the view's centre, and from the hole."""
        parts = []
        if math.isfinite(self.from_centre_deg):
            parts.append(translate("RayReadout", "{angle}° from the centre").format(
                angle=number(self.from_centre_deg, ".2f")))
        if math.isfinite(self.from_hole_deg):
            parts.append(translate("RayReadout", "{angle}° from the hole").format(
                angle=number(self.from_hole_deg, ".2f")))
        return parts

    def text(self) -> str:
        """The readout in one line, as the window shows it (in its language, numbers with its decimal sign)."""
        shift, amplification = number(self.one_plus_z, ".4g"), number(self.amplification, ".4g")
        if self.flat:  # one sky, straight rays: no image order, no gravitational part, φ∞ = ψ
            return SEPARATOR.join([translate("RayReadout", "from the sky (flat spacetime: straight rays)"),
                                   translate("RayReadout", "1 + z = {shift} (Doppler)").format(shift=shift),
                                   f"f = {amplification}", *self.angles()])
        parts = [translate("RayReadout", ORIGIN_WORDS[self.origin])]
        if self.image_order >= 0:
            parts.append(translate("RayReadout", "direct image") if self.image_order == 0 else
                         translate("RayReadout", "ghost image of order {order}").format(order=self.image_order))
        if math.isfinite(self.one_plus_z):
            parts.append(translate("RayReadout", "1 + z = {shift} (gravitational {gravitational} × kinetic {kinetic})")
                         .format(shift=shift, gravitational=number(self.one_plus_z_grav, ".4g"),
                                 kinetic=number(self.one_plus_z_kin, ".4g")))
            parts.append(f"f = {amplification}")
        else:
            parts.append(translate("RayReadout", "no light arrives"))
        parts += self.angles()
        parts.append(translate("RayReadout", "look angle ψ = {angle}° (free fall)").format(
            angle=number(self.look_angle_deg, ".2f")))
        if math.isfinite(self.phi_inf_deg):
            parts.append(f"φ∞ = {number(self.phi_inf_deg, '.2f')}°")
        return SEPARATOR.join(parts)

    def school_text(self) -> str:
        """The readout in plain words, for a school lesson (relviz.teaching.school), in the window's language."""
        from PySide6.QtCore import QLocale

        from relviz.teaching.school import school_readout

        return school_readout(self, QLocale().name().split("_")[0])


def observer_readouts(view: View) -> dict[str, str]:
    """What the observer measures, in words: its r, speed and γ relative to the effects frame (the
    static observer outside the horizon, the free-falling one inside) and its region. In flat
    spacetime only the speed and γ, relative to the sky's rest frame: there is no r and no region.
    In the window's language, numbers with its decimal sign."""
    observer = view.observer
    speed = number(float(np.linalg.norm(observer.velocity_in_effects_frame)), ".4f")
    gamma = number(observer.gamma_in_effects_frame, ".4f")
    if observer.flat:
        return {"speed": translate("ObserverReadout", "{speed} c relative to the sky's rest frame").format(speed=speed),
                "γ": gamma}
    region = view.state.region if view.state is not None else "I"
    inside = region == "II"
    return {
        "r": f"{number(observer.r, '.4g')} M",
        "speed": (translate("ObserverReadout", "{speed} c relative to the free-falling observer") if inside else
                  translate("ObserverReadout", "{speed} c relative to the static observer")).format(speed=speed),
        "γ": gamma,
        "region": (translate("ObserverReadout", "{region} (inside the horizon)") if inside else
                   translate("ObserverReadout", "{region} (outside the horizon)")).format(region=region),
    }


def probe_pixel(view: View, x: float, y: float, width: int, height: int) -> RayReadout:
    """The ray through the point (x, y) of a width × height view (pixels from the top-left corner)."""
    camera = view.scene.camera
    direction = pixel_to_direction(x, y, width, height, camera.fov, camera.projection)
    local = view.camera_basis @ direction
    scene = view.scene
    rays = trace(view.observer, local[None, :], scene.effects, scene.spacetime.extension, view.table)

    def first(values) -> float:
        return float(np.asarray(values).reshape(-1)[0])

    return RayReadout(
        origin=ORIGIN_NAMES[int(rays.origin[0])],
        image_order=int(rays.image_order[0]),
        one_plus_z=first(rays.one_plus_z),
        one_plus_z_grav=first(rays.one_plus_z_grav),
        one_plus_z_kin=first(rays.one_plus_z_kin),
        amplification=first(rays.amplification),
        look_angle_deg=math.degrees(first(rays.psi)),
        phi_inf_deg=math.degrees(first(rays.phi_inf)),
        impact_parameter=first(rays.impact_parameter),
        flat=view.observer.flat,
        from_centre_deg=angle_from_centre(direction),
        from_hole_deg=angle_from_hole(view, local),
    )


def heads_up_text(view: View) -> str:
    """The heads-up line while the observer moves: its r and proper time τ and its speed relative to
    the static observer (from observer_readouts); inside the horizon, where no static observer is,
    the region instead of a speed; in flat spacetime the speed only."""
    readouts = observer_readouts(view)
    parts = [f"r = {readouts['r']}"] if "r" in readouts else []
    if view.state is not None:
        parts.append(f"τ = {number(view.scene.observer.tau, '.4g')} M")
    inside = view.state is not None and view.state.region == "II"
    parts.append(readouts["region"] if inside else readouts["speed"])
    return SEPARATOR.join(parts)
