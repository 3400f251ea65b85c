"""The school track's words for what the cursor points at (issue 24, "A track for schools"): the ray
under the cursor said without formulas, for 14–18-year-olds ("this light went once around the hole",
"this light is bluer: you move toward it"), in the reader's language through the one catalogue
(relviz.i18n). The window shows it in place of the readout's numbers while a school lesson is open.
No Qt, no GL: the ray is any object with RayReadout's fields (relviz.gui.readout).
"""

from __future__ import annotations

import math

from relviz.i18n import QT_TRANSLATE_NOOP, number, translate

CONTEXT = "SchoolReadout"
SEPARATOR = "   ·   "
SAME_COLOUR = 0.01  # |1 + z − 1| under this: the light keeps its colour (a shift of 1 %, not seen)
BRIGHTER, FAINTER = 1.5, 1.0 / 1.5  # amplification beyond which the hole visibly brightens or dims an image

PATHS = (  # by how many half-turns round the hole the light went (the image order)
    QT_TRANSLATE_NOOP("SchoolReadout", "this light came the short way, on this side of the hole"),
    QT_TRANSLATE_NOOP("SchoolReadout", "this light went round the far side of the hole: a second picture of the sky"),
    QT_TRANSLATE_NOOP("SchoolReadout", "this light went once around the hole"),
)
MANY_TURNS = QT_TRANSLATE_NOOP("SchoolReadout", "this light went {turns} times around the hole")
FLAT = QT_TRANSLATE_NOOP("SchoolReadout", "no black hole here: this light came straight to you")
ORIGINS = {  # where light comes from other than our sky (relviz.physics.rays.ORIGIN_NAMES)
    "other-sky": QT_TRANSLATE_NOOP("SchoolReadout", "this light comes from another universe, beyond the hole"),
    "white-hole": QT_TRANSLATE_NOOP("SchoolReadout", "this light comes from the white hole"),
}
NO_LIGHT = QT_TRANSLATE_NOOP("SchoolReadout", "no light reaches you from here: this is the black disc")
SAME = QT_TRANSLATE_NOOP("SchoolReadout", "this light keeps its colour")
BLUER_MOVING = QT_TRANSLATE_NOOP("SchoolReadout", "this light is bluer: you move toward it")
BLUER_FALLING = QT_TRANSLATE_NOOP("SchoolReadout", "this light is bluer: it gained energy falling toward the hole")
REDDER_MOVING = QT_TRANSLATE_NOOP("SchoolReadout", "this light is redder: you move away from it")
REDDER_CLIMBING = QT_TRANSLATE_NOOP("SchoolReadout", "this light is redder: it lost energy climbing away from the hole")
BRIGHT = QT_TRANSLATE_NOOP("SchoolReadout", "the hole makes it brighter, as a magnifying glass does")
FAINT = QT_TRANSLATE_NOOP("SchoolReadout", "the hole spreads it out: it is fainter")
FROM_HOLE = QT_TRANSLATE_NOOP("SchoolReadout", "{angle}° from the hole")


def path_words(image_order: int, language: str = "en") -> str:
    """How the light went round the hole, by its image order (k half-turns): "" off the skies."""
    if image_order < 0:
        return ""
    if image_order < len(PATHS):
        return translate(CONTEXT, PATHS[image_order], language)
    turns = number(image_order / 2.0, ".1f" if image_order % 2 else ".0f", language)
    return translate(CONTEXT, MANY_TURNS, language).format(turns=turns)


def colour_words(one_plus_z: float, gravitational: float, kinetic: float, language: str = "en") -> str:
    """Bluer or redder and why: the observer's motion or the hole's pull, whichever shifts it most."""
    if abs(one_plus_z - 1.0) < SAME_COLOUR:
        return translate(CONTEXT, SAME, language)
    moving = abs(math.log(kinetic)) >= abs(math.log(gravitational))
    if one_plus_z < 1.0:
        return translate(CONTEXT, BLUER_MOVING if moving and kinetic < 1.0 or gravitational >= 1.0 else BLUER_FALLING,
                         language)
    return translate(CONTEXT, REDDER_MOVING if moving and kinetic > 1.0 or gravitational <= 1.0 else REDDER_CLIMBING,
                     language)


def school_readout(ray, language: str = "en") -> str:
    """The ray under the cursor in plain words: the way its light came, its colour and why, whether the
    hole brightens it, and its angle from the hole; its first letter a capital."""
    if not math.isfinite(ray.one_plus_z) or ray.one_plus_z <= 0:
        parts = [translate(CONTEXT, NO_LIGHT, language)]
    else:
        way = (translate(CONTEXT, FLAT, language) if ray.flat else
               translate(CONTEXT, ORIGINS[ray.origin], language) if ray.origin in ORIGINS else
               path_words(ray.image_order, language))
        parts = [part for part in (way, colour_words(ray.one_plus_z, ray.one_plus_z_grav, ray.one_plus_z_kin,
                                                     language)) if part]
        if not ray.flat and ray.amplification > BRIGHTER:
            parts.append(translate(CONTEXT, BRIGHT, language))
        elif not ray.flat and ray.amplification < FAINTER:
            parts.append(translate(CONTEXT, FAINT, language))
    if math.isfinite(getattr(ray, "from_hole_deg", math.nan)):
        parts.append(translate(CONTEXT, FROM_HOLE, language).format(angle=number(ray.from_hole_deg, ".1f", language)))
    text = SEPARATOR.join(parts)
    return text[:1].upper() + text[1:]
