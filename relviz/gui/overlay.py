"""What the view paints over its picture with a QPainter (the view is a native window: no widget can
be drawn over it): the labels (L: names at each image, the silhouette's edge and the Einstein ring as
curves, the angle scale from the centre), the divided view's divider and the titles of its halves
(D), the presentation's effect strip, caption and blank screen. Positions come from relviz.sky.labels
(device pixels); the painter works in logical pixels. The names are drawn in the window's language
(relviz.sky.labels and relviz.sky.named keep English ones for the headless figures; star names are the
IAU's in every language)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QPoint, QPointF, QRectF, QSizeF, Qt
from PySide6.QtGui import QColor, QFont, QFontMetricsF, QImage, QPainter, QPainterPath, QPen

from relviz.gui.i18n import number, translate
from relviz.sky.labels import Curve, ImageLabel, ViewLabels
from relviz.sky.named import RING, SILHOUETTE
from relviz.render.panel import effects_on

CURVE_NAME_POINTS = 9  # the curves' and the angle scale's names
STRIP_HEIGHT = 34  # logical px of the effect strip, margins included
STRIP_MARGIN = 8
STRIP_POINTS = 12
LABEL_RADIUS = 7.0  # px: the circle round each labelled image
CURVE_COLOURS = {SILHOUETTE: "#ff6a5a", RING: "#5ad2ff"}
LABEL_COLOUR, SCALE_COLOUR = "#ffe066", "#c8ccd6"
ON_COLOUR, OFF_COLOUR, INERT_COLOUR = "#3d7bd9", "#2a2d35", "#1d1f24"
# The names drawn on the sky that are not a star's (relviz.sky.named.SKY_PLACES and CURVES)
SKY_NAMES = (
    QT_TRANSLATE_NOOP("SkyName", "LMC"), QT_TRANSLATE_NOOP("SkyName", "SMC"),
    QT_TRANSLATE_NOOP("SkyName", "Galactic centre"), QT_TRANSLATE_NOOP("SkyName", "north pole"),
    QT_TRANSLATE_NOOP("SkyName", "south pole"), QT_TRANSLATE_NOOP("SkyName", "silhouette"),
    QT_TRANSLATE_NOOP("SkyName", "Einstein ring"),
)
# The effects in running text ("without light bending": relviz.render.panel.EFFECT_LABELS)
EFFECT_WORDS = {
    "aberration": QT_TRANSLATE_NOOP("EffectInText", "aberration"),
    "doppler": QT_TRANSLATE_NOOP("EffectInText", "Doppler shift"),
    "intensity": QT_TRANSLATE_NOOP("EffectInText", "intensity"),
    "lensing": QT_TRANSLATE_NOOP("EffectInText", "light bending"),
    "gravitational_shift": QT_TRANSLATE_NOOP("EffectInText", "gravitational shift"),
    "amplification": QT_TRANSLATE_NOOP("EffectInText", "amplification"),
}


def sky_name(name: str) -> str:
    """A name drawn on the sky in the window's language (a star's IAU name as it is)."""
    return translate("SkyName", name) if name in SKY_NAMES else name


def effect_words(name: str) -> str:
    """An effect named inside a sentence ("light bending"), in the window's language."""
    return translate("EffectInText", EFFECT_WORDS[name])


def image_text(image: ImageLabel) -> str:
    """An image's label: the name, and for a ghost its image number (k + 1) (ImageLabel.text)."""
    return sky_name(image.name) if image.order == 0 else f"{sky_name(image.name)} ({image.order + 1})"


def curve_text(curve: Curve) -> str:
    """A curve's label: its name and its angle from the hole (Curve.text), in the window's language."""
    return translate("Overlay", "{name}, {angle} from the hole").format(
        name=sky_name(curve.name), angle=curve.angle_text(lambda value: number(value, ".1f")))


def scale_text(ring: Curve) -> str:
    """An angle-scale ring's angle from the view's centre ("15°")."""
    return f"{number(ring.angle_deg, 'g')}°"


def half_titles(scene, effect: str) -> list[tuple[str, str]]:
    """(title, detail) of the divided view's halves, in the window's language
    (relviz.render.panel.divided_labels): "without light bending" / "with light bending", and the
    other effects both halves have on."""
    others = [effect_words(name) for name in effects_on(scene) if name != effect]
    detail = translate("Overlay", "also on: {effects}").format(effects=", ".join(others)) if others else \
        translate("Overlay", "no other effect on")
    return [(translate("Overlay", "without {effect}").format(effect=effect_words(effect)), detail),
            (translate("Overlay", "with {effect}").format(effect=effect_words(effect)), detail)]


@dataclass
class Overlay:
    """What to paint over the picture: set by the window, read by the view's paint."""

    caption: tuple[QPoint, QImage] | None = None  # the caption's image at its place (logical px)
    caption_at_top: bool = False
    blank: bool = False
    strip: list[tuple[str, bool, bool]] | None = None  # (badge text, on, can act) per effect, or no strip
    halves: list[tuple[str, str]] = field(default_factory=list)  # the divided view's (title, detail)


def _font(points: float, bold: bool = False) -> QFont:
    font = QFont("DejaVu Sans")
    font.setPointSizeF(points)
    font.setBold(bold)
    return font


def _box_size(text: str, font: QFont) -> QSizeF:
    """The size of _boxed_text's box: the text with 4 px each side and 2 px above and below."""
    metrics = QFontMetricsF(font)
    return QSizeF(metrics.horizontalAdvance(text) + 8, metrics.height() + 4)


def _boxed_text(painter: QPainter, x: float, y: float, text: str, font: QFont, colour: str) -> QRectF:
    """Text with its top-left at (x, y) on a dark box (readable over any sky); the box."""
    box = QRectF(QPointF(x, y), _box_size(text, font))
    painter.setPen(Qt.PenStyle.NoPen)
    painter.setBrush(QColor(0, 0, 0, 160))
    painter.drawRoundedRect(box, 3, 3)
    painter.setFont(font)
    painter.setPen(QColor(colour))
    painter.drawText(box.adjusted(4, 2, -4, -2), Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter, text)
    return box


def _path(points: np.ndarray, ratio: float, dx: float) -> QPainterPath:
    """A polyline through the finite points (device px), broken where they are nan."""
    path = QPainterPath()
    pen_down = False
    for x, y in points:
        if not (math.isfinite(x) and math.isfinite(y)):
            pen_down = False
            continue
        point = QPointF(x / ratio + dx, y / ratio)
        if pen_down:
            path.lineTo(point)
        else:
            path.moveTo(point)
            pen_down = True
    return path


def covered(overlay: Overlay, width: float, height: float) -> list[QRectF]:
    """Where the presentation's strip and caption will cover the view (logical px): no curve's name
    goes there."""
    rects = []
    if overlay.strip:
        rects.append(QRectF(0, height - STRIP_HEIGHT if overlay.caption_at_top else 0.0, width, STRIP_HEIGHT))
    if overlay.caption is not None:
        place, image = overlay.caption
        rects.append(QRectF(QPointF(place), image.deviceIndependentSize()))
    return rects


def curve_name_box(curve: Curve, ratio: float, dx: float, width: float,
                   avoid: list[QRectF] = ()) -> QRectF | None:
    """Where a curve's name goes (logical px; None if the curve is off the view): beside its point
    nearest the upper right (the silhouette) or the lower right (the ring), so the two stay apart,
    or beside the nearest point to that corner whose name none of ``avoid`` covers."""
    where = curve.points[np.isfinite(curve.points).all(axis=1)]
    if not len(where):
        return None
    size = _box_size(curve_text(curve), _font(CURVE_NAME_POINTS))
    preference = where[:, 0] + (1 if curve.name == RING else -1) * where[:, 1]
    boxes = (QRectF(QPointF(min(x / ratio + dx + 4, dx + width / ratio - size.width()), y / ratio + 4), size)
             for x, y in where[np.argsort(-preference, kind="stable")])
    first = next(boxes)
    return next((box for box in (first, *boxes) if not any(box.intersects(rect) for rect in avoid)), first)


def paint_labels(painter: QPainter, labels: ViewLabels, ratio: float, dx: float, width: float,
                 avoid: list[QRectF] = ()) -> None:
    """The angle scale (dotted rings, their angles at the top), the curves and the images' names, on
    a view ``width`` device px wide whose left edge is at ``dx`` (logical px); a curve's name goes
    where none of ``avoid`` covers it (the strip, the caption) when the curve has such a place; an
    image whose name they would cover keeps its circle only."""
    painter.setBrush(Qt.BrushStyle.NoBrush)
    small = _font(CURVE_NAME_POINTS)
    for ring in labels.scale:
        painter.setPen(QPen(QColor(SCALE_COLOUR), 1, Qt.PenStyle.DotLine))
        painter.drawPath(_path(ring.points, ratio, dx))
        top = ring.points[np.nanargmin(ring.points[:, 1])] if np.isfinite(ring.points[:, 1]).any() else None
        if top is not None and top[1] >= 0:
            _boxed_text(painter, top[0] / ratio + dx + 2, top[1] / ratio, scale_text(ring), small, SCALE_COLOUR)
            painter.setBrush(Qt.BrushStyle.NoBrush)
    for curve in labels.curves:
        colour = CURVE_COLOURS[curve.name]
        painter.setPen(QPen(QColor(colour), 2, Qt.PenStyle.DashLine))
        painter.setBrush(Qt.BrushStyle.NoBrush)
        path = _path(curve.points, ratio, dx)
        painter.drawPath(path)
        box = curve_name_box(curve, ratio, dx, width, avoid)
        if box is not None:
            _boxed_text(painter, box.x(), box.y(), curve_text(curve), small, colour)
    name_font = _font(10, bold=True)
    taken: list[QRectF] = list(avoid)  # no name under the strip or the caption: the circle stays
    for image in sorted(labels.images, key=lambda label: label.order):  # the direct images named first
        x, y = image.x / ratio + dx, image.y / ratio
        painter.setPen(QPen(QColor(LABEL_COLOUR), 1.5))
        painter.setBrush(Qt.BrushStyle.NoBrush)
        painter.drawEllipse(QPointF(x, y), LABEL_RADIUS, LABEL_RADIUS)
        text = image_text(image)
        where = QRectF(QPointF(x + LABEL_RADIUS + 2, y - LABEL_RADIUS - 8), _box_size(text, name_font))
        if not any(where.intersects(box) for box in taken):  # a crowded image keeps its circle only
            taken.append(_boxed_text(painter, where.x(), where.y(), text, name_font, LABEL_COLOUR))


def paint_halves(painter: QPainter, halves: list[tuple[str, str]], width: float, height: float,
                 top: float) -> None:
    """The divider down the middle and each half's title and detail at its top (the detail in as
    many lines as the half's width needs)."""
    painter.setPen(QPen(QColor("#ffffff"), 2))
    painter.drawLine(QPointF(width / 2, 0), QPointF(width / 2, height))
    small = _font(10)
    for index, (title, detail) in enumerate(halves):
        x = index * width / 2 + STRIP_MARGIN
        box = _boxed_text(painter, x, top, title, _font(15, bold=True), "#ffffff")
        for line in wrapped(detail, small, width / 2 - 2 * STRIP_MARGIN - 8):
            box = _boxed_text(painter, x, box.bottom() + 2, line, small, "#c8ccd6")


def wrapped(text: str, font: QFont, width: float) -> list[str]:
    """The text in lines no wider than ``width`` (broken between words; a word wider stays whole)."""
    metrics = QFontMetricsF(font)
    lines: list[str] = []
    for word in text.split(" "):
        if lines and metrics.horizontalAdvance(f"{lines[-1]} {word}") <= width:
            lines[-1] = f"{lines[-1]} {word}"
        else:
            lines.append(word)
    return lines


def strip_font(texts, width: float, struck: bool = False) -> QFont:
    """The badges' bold font: STRIP_POINTS, smaller where the row would be wider than the view
    (longer names in another language), down to half that."""
    gap_and_padding = 6.0 * (len(texts) - 1) + 18.0 * len(texts) + 2 * STRIP_MARGIN
    advance = sum(QFontMetricsF(_font(STRIP_POINTS, bold=True)).horizontalAdvance(text) for text in texts)
    room = max(width - gap_and_padding, 1.0)
    font = _font(STRIP_POINTS * float(np.clip(room / max(advance, 1.0), 0.5, 1.0)), bold=True)
    font.setStrikeOut(struck)
    return font


def strip_badges(texts, width: float, y: float) -> list[QRectF]:
    """Where the effect strip's badges go (logical px): one row, centred across the view at height y."""
    metrics = QFontMetricsF(strip_font(texts, width))
    gap = 6.0
    widths = [metrics.horizontalAdvance(text) + 18 for text in texts]
    x = max(STRIP_MARGIN, (width - sum(widths) - gap * (len(widths) - 1)) / 2)
    boxes = []
    for badge_width in widths:
        boxes.append(QRectF(x, y + 4, badge_width, STRIP_HEIGHT - 8))
        x += badge_width + gap
    return boxes


def paint_strip(painter: QPainter, badges: list[tuple[str, bool, bool]], width: float, y: float) -> None:
    """The effects as badges in one row across the view at height y: lit when on, dim where they
    cannot act (flat spacetime); an effect that is off is struck through (not told by colour alone)."""
    texts = [badge[0] for badge in badges]
    lit, struck = strip_font(texts, width), strip_font(texts, width, struck=True)
    for (text, on, active), box in zip(badges, strip_badges(texts, width, y)):
        painter.setPen(QPen(QColor("#9cc2ff" if on else "#5a606c"), 1.5))
        painter.setBrush(QColor(ON_COLOUR if on else OFF_COLOUR if active else INERT_COLOUR))
        painter.drawRoundedRect(box, 5, 5)
        painter.setFont(lit if on else struck)
        painter.setPen(QColor("#ffffff" if on else "#8d929c" if active else "#555a63"))
        painter.drawText(box, Qt.AlignmentFlag.AlignCenter, text)


def paint_overlay(painter: QPainter, overlay: Overlay, width: float, height: float) -> None:
    """Strip, halves' titles, caption, then the blank screen over everything (logical px)."""
    strip_top = height - STRIP_HEIGHT if overlay.caption_at_top else 0.0
    if overlay.strip:
        painter.setPen(Qt.PenStyle.NoPen)
        painter.setBrush(QColor(0, 0, 0, 150))
        painter.drawRect(QRectF(0, strip_top, width, STRIP_HEIGHT))
        paint_strip(painter, overlay.strip, width, strip_top)
    if overlay.halves:
        below_strip = STRIP_HEIGHT if overlay.strip and not overlay.caption_at_top else 0.0
        paint_halves(painter, overlay.halves, width, height, below_strip + STRIP_MARGIN)
    if overlay.caption is not None:
        painter.drawImage(*overlay.caption)
    if overlay.blank:
        painter.fillRect(QRectF(0, 0, width, height), QColor("black"))
