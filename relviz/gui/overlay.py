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

LABEL_SHARE = 0.026  # a label's text (its font's pixel size) as a share of the view's height, at text scale 1
HALF_TITLE_POINTS = 15
CROSSHAIR = 14  # px: half the keyboard cross-hair's span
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
    text_scale: float = 1.0  # the room's text size (Ctrl + / Ctrl −): the labels and titles follow it
    text_points: float = 17.0  # the caption's running text at that size: the heads-up line's
    heads_up: str = ""  # the heads-up line (r, τ, speed), or none
    crosshair: QPointF | None = None  # the keyboard's find-it cross-hair (logical px), or none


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


def label_font(height: float, scale: float = 1.0, bold: bool = False) -> QFont:
    """The labels' font: LABEL_SHARE of the view's height (logical px) at text scale 1, growing with
    the room's text size (Ctrl +) and never below it (Ctrl − leaves them readable from the back)."""
    font = QFont("DejaVu Sans")
    font.setPixelSize(max(1, math.ceil(LABEL_SHARE * height * max(scale, 1.0))))
    font.setBold(bold)
    return font


def covered(overlay: Overlay, width: float, height: float) -> list[QRectF]:
    """Where the presentation's strip, the halves' titles, the heads-up line and the caption will
    cover the view (logical px): no label goes there."""
    rects = []
    if overlay.strip:
        rects.append(QRectF(0, strip_top(overlay, height), width, STRIP_HEIGHT))
    rects += [box for box, _text, _font, _colour in halves_boxes(overlay, width, height)]
    if overlay.heads_up:
        rects.append(heads_up_box(overlay, width, height)[0])
    if overlay.caption is not None:
        place, image = overlay.caption
        rects.append(QRectF(QPointF(place), image.deviceIndependentSize()))
    return rects


@dataclass(frozen=True)
class PlacedText:
    """A label's text in its box (logical px)."""

    text: str
    box: QRectF
    font: QFont
    colour: str


@dataclass
class LabelLayout:
    """What the labels of one view (or one half) draw, in logical px, inside ``clip``: the dashed
    curves and dotted scale rings, the circles round the images, and the names, none over another
    or over what the overlay covers."""

    clip: QRectF
    curves: list[tuple[QPainterPath, str]] = field(default_factory=list)  # (path, colour)
    rings: list[QPainterPath] = field(default_factory=list)
    circles: list[QPointF] = field(default_factory=list)
    texts: list[PlacedText] = field(default_factory=list)


def _place(candidates, size: QSizeF, inside: QRectF, taken: list[QRectF]) -> QRectF | None:
    """The first of the candidate top-left corners whose box of ``size``, moved inside ``inside``
    if it sticks out, lies within it and meets none of ``taken``; None where none does."""
    for x, y in candidates:
        box = QRectF(QPointF(min(max(x, inside.left()), inside.right() - size.width()),
                             min(max(y, inside.top()), inside.bottom() - size.height())), size)
        if inside.contains(box) and not any(box.intersects(other) for other in taken):
            return box
    return None


def layout_labels(labels: ViewLabels, ratio: float, dx: float, width: float, height: float,
                  taken: list[QRectF], scale: float = 1.0) -> LabelLayout:
    """Place the labels of a view ``width`` device px wide whose left edge is at ``dx`` and whose
    height is ``height`` (logical px): the curves' names beside their point nearest the upper right
    (the silhouette) or the lower right (the ring), else further along; then the images' names
    beside their circles (the direct images first); then the scale's angles at the rings' tops. A
    name that fits nowhere clear of ``taken`` and of every image's circle is left out (its curve or
    circle stays); each placed box (and each circle) is added to ``taken``."""
    inside = QRectF(dx, 0.0, width / ratio, height)
    layout = LabelLayout(inside)
    plain, bold = label_font(height, scale), label_font(height, scale, bold=True)

    def add(text: str, candidates, font: QFont, colour: str) -> None:
        size = _box_size(text, font)
        box = _place(candidates, size, inside, taken)
        if box is not None:
            taken.append(box)
            layout.texts.append(PlacedText(text, box, font, colour))

    images = sorted(labels.images, key=lambda label: label.order)  # the direct images named first
    for image in images:  # no name over another image's circle
        centre = QPointF(image.x / ratio + dx, image.y / ratio)
        taken.append(QRectF(centre - QPointF(LABEL_RADIUS, LABEL_RADIUS), QSizeF(2 * LABEL_RADIUS, 2 * LABEL_RADIUS)))
    for curve in labels.curves:
        layout.curves.append((_path(curve.points, ratio, dx), CURVE_COLOURS[curve.name]))
        where = curve.points[np.isfinite(curve.points).all(axis=1)] / ratio
        preference = where[:, 0] + (1 if curve.name == RING else -1) * where[:, 1]
        add(curve_text(curve), ((x + dx + 4, y + 4) for x, y in where[np.argsort(-preference, kind="stable")]),
            plain, CURVE_COLOURS[curve.name])
    for image in images:
        x, y = image.x / ratio + dx, image.y / ratio
        layout.circles.append(QPointF(x, y))
        text = image_text(image)
        size = _box_size(text, bold)
        gap = LABEL_RADIUS + 2
        add(text, ((x + gap, y - size.height() / 2), (x - gap - size.width(), y - size.height() / 2),
                   (x - size.width() / 2, y - gap - size.height()), (x - size.width() / 2, y + gap)),
            bold, LABEL_COLOUR)
    for ring in labels.scale:
        layout.rings.append(_path(ring.points, ratio, dx))
        finite = np.isfinite(ring.points).all(axis=1)
        if finite.any():
            top = ring.points[finite][np.argmin(ring.points[finite][:, 1])] / ratio
            if top[1] >= 0:
                add(scale_text(ring), [(top[0] + dx + 2, top[1])], plain, SCALE_COLOUR)
    return layout


def paint_labels(painter: QPainter, layout: LabelLayout) -> None:
    """The labels of one view or one half, clipped to it: the scale's dotted rings, the dashed
    curves, the circles round the images and every name on its dark box."""
    painter.save()
    painter.setClipRect(layout.clip)
    painter.setBrush(Qt.BrushStyle.NoBrush)
    painter.setPen(QPen(QColor(SCALE_COLOUR), 1, Qt.PenStyle.DotLine))
    for ring in layout.rings:
        painter.drawPath(ring)
    for path, colour in layout.curves:
        painter.setPen(QPen(QColor(colour), 2, Qt.PenStyle.DashLine))
        painter.drawPath(path)
    painter.setPen(QPen(QColor(LABEL_COLOUR), 1.5))
    for centre in layout.circles:
        painter.drawEllipse(centre, LABEL_RADIUS, LABEL_RADIUS)
    for placed in layout.texts:
        _boxed_text(painter, placed.box.x(), placed.box.y(), placed.text, placed.font, placed.colour)
    painter.restore()


def strip_top(overlay: Overlay, height: float) -> float:
    """The effect strip's top: the view's top, or above the bottom when the caption is at the top."""
    return height - STRIP_HEIGHT if overlay.caption_at_top else 0.0


def _below_strip(overlay: Overlay) -> float:
    return (STRIP_HEIGHT if overlay.strip and not overlay.caption_at_top else 0.0) + STRIP_MARGIN


def halves_boxes(overlay: Overlay, width: float, height: float) -> list[tuple[QRectF, str, QFont, str]]:
    """The divided view's titles and details, each half's at its top left below the strip (the detail
    in as many lines as the half's width needs), at the room's text size: (box, text, font, colour)."""
    boxes = []
    title_font, small = _font(HALF_TITLE_POINTS * overlay.text_scale, bold=True), _font(10 * overlay.text_scale)
    for index, (title, detail) in enumerate(overlay.halves):
        x, top = index * width / 2 + STRIP_MARGIN, _below_strip(overlay)
        box = QRectF(QPointF(x, top), _box_size(title, title_font))
        boxes.append((box, title, title_font, "#ffffff"))
        for line in wrapped(detail, small, width / 2 - 2 * STRIP_MARGIN - 8):
            box = QRectF(QPointF(x, box.bottom() + 2), _box_size(line, small))
            boxes.append((box, line, small, "#c8ccd6"))
    return boxes


def heads_up_box(overlay: Overlay, width: float, height: float) -> tuple[QRectF, QFont]:
    """Where the heads-up line goes: at the top right, below the strip and the halves' titles, or
    above the bottom strip when the caption is at the top; its font the caption's text size."""
    font = _font(overlay.text_points)
    size = _box_size(overlay.heads_up, font)
    if overlay.caption_at_top:
        top = height - (STRIP_HEIGHT if overlay.strip else 0.0) - STRIP_MARGIN - size.height()
    else:
        titles = [box.bottom() for box, *_ in halves_boxes(overlay, width, height)]
        top = max([_below_strip(overlay) - STRIP_MARGIN, *titles]) + STRIP_MARGIN
    return QRectF(QPointF(max(0.0, width - STRIP_MARGIN - size.width()), top), size), font


def paint_crosshair(painter: QPainter, centre: QPointF) -> None:
    """The keyboard's find-it cross-hair: a white cross on a dark outline, readable on any sky."""
    for colour, pen_width in (("#000000", 4.0), ("#ffffff", 2.0)):
        painter.setPen(QPen(QColor(colour), pen_width))
        for dx, dy in ((1, 0), (0, 1)):
            painter.drawLine(centre - QPointF(CROSSHAIR * dx, CROSSHAIR * dy), centre - QPointF(4 * dx, 4 * dy))
            painter.drawLine(centre + QPointF(4 * dx, 4 * dy), centre + QPointF(CROSSHAIR * dx, CROSSHAIR * dy))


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
    """Strip, halves' divider and titles, heads-up line, cross-hair, caption, then the blank screen
    over everything (logical px)."""
    top = strip_top(overlay, height)
    if overlay.strip:
        painter.setPen(Qt.PenStyle.NoPen)
        painter.setBrush(QColor(0, 0, 0, 150))
        painter.drawRect(QRectF(0, top, width, STRIP_HEIGHT))
        paint_strip(painter, overlay.strip, width, top)
    if overlay.halves:
        painter.setPen(QPen(QColor("#ffffff"), 2))
        painter.drawLine(QPointF(width / 2, 0), QPointF(width / 2, height))
        for box, text, font, colour in halves_boxes(overlay, width, height):
            _boxed_text(painter, box.x(), box.y(), text, font, colour)
    if overlay.heads_up:
        box, font = heads_up_box(overlay, width, height)
        _boxed_text(painter, box.x(), box.y(), overlay.heads_up, font, "#ffffff")
    if overlay.crosshair is not None:
        paint_crosshair(painter, overlay.crosshair)
    if overlay.caption is not None:
        painter.drawImage(*overlay.caption)
    if overlay.blank:
        painter.fillRect(QRectF(0, 0, width, height), QColor("black"))
