"""Pictures for print that spend little ink (``relviz worksheet --light``): the rendered view with its
lightness turned over, the silhouette hatched inside a dark outline, the Einstein ring dashed, and the
named objects and curves a step labels written in dark ink beside them."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageDraw

from relviz.fonts import label_font
from relviz.i18n import translate
from relviz.scene import Scene
from relviz.sky.labels import einstein_ring, image_labels, silhouette_edge
from relviz.sky.named import RING, sky_objects
from relviz.view import View

INK_OUTLINE = (40, 40, 40)
HATCH_INK = (150, 150, 150)
HATCH_SPACING = 9  # px between the silhouette's hatching lines


def lightness_inverted(image: np.ndarray) -> np.ndarray:
    """The image with its lightness turned over and its hues kept (rgb + 255 − max − min): black sky
    becomes white paper, a star a dark dot, a blue square stays blue, an orange one orange."""
    rgb = image.astype(np.int16)
    shift = 255 - rgb.max(axis=2, keepdims=True) - rgb.min(axis=2, keepdims=True)
    return np.clip(rgb + shift, 0, 255).astype(np.uint8)


def light_picture(image: np.ndarray, scene: Scene, labels: Sequence[str] = (), language: str = "en") -> np.ndarray:
    """A picture for print that spends little ink: lightness inverted (:func:`lightness_inverted`),
    the silhouette hatched inside a dark outline (it would print white), the Einstein ring dashed,
    and the named objects and curves of ``labels`` written in dark ink beside them (in ``language``)."""
    height, width = image.shape[:2]
    view = View.from_scene(scene)
    picture = Image.fromarray(lightness_inverted(image))
    draw = ImageDraw.Draw(picture)
    font = label_font(max(11, round(height * 0.035)))
    edge = silhouette_edge(view, width, height)
    if edge is not None and len(edge.points):
        outline = [tuple(point) for point in edge.points if np.all(np.isfinite(point))]
        if len(outline) > 2:
            mask = Image.new("L", picture.size, 0)
            ImageDraw.Draw(mask).polygon(outline, fill=255)
            hatch = Image.new("RGB", picture.size, (255, 255, 255))
            hatch_draw = ImageDraw.Draw(hatch)
            for offset in range(-height, width, HATCH_SPACING):
                hatch_draw.line([(offset, height), (offset + height, 0)], fill=HATCH_INK, width=1)
            picture.paste(hatch, (0, 0), mask)
            draw.line(outline + outline[:1], fill=INK_OUTLINE, width=2)
    ring = einstein_ring(view, width, height) if RING in labels else None
    if ring is not None and len(ring.points):
        points = [tuple(point) for point in ring.points if np.all(np.isfinite(point))]
        for start in range(0, len(points) - 1, 4):
            draw.line(points[start:start + 3], fill=INK_OUTLINE, width=1)
    for text, box in label_boxes(view, labels, width, height, font, language, edge, ring):
        if box.marker is not None:
            x, y = box.marker
            draw.ellipse([x - 4, y - 4, x + 4, y + 4], outline=(0, 0, 0))
        draw.text(box.corner, text, fill=(0, 0, 0), font=font, stroke_width=2, stroke_fill=(255, 255, 255))
    return np.asarray(picture)


@dataclass(frozen=True)
class Placed:
    """Where a printed label's text goes: its box (left, top, right, bottom), the corner PIL draws the
    text at, and the marker's centre (None for a curve's name)."""

    box: tuple[float, float, float, float]
    corner: tuple[float, float]
    marker: tuple[float, float] | None


def _overlap(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def label_boxes(view: View, labels: Sequence[str], width: int, height: int, font, language: str = "en",
                edge=None, ring=None) -> list[tuple[str, Placed]]:
    """The printed labels' texts and places: a curve's name at its topmost point, each named object's
    beside its marker; each label tries the right of its point, then its left, above and below, and
    takes the first place inside the picture clear of every label placed before it (a label with no
    such place is left out rather than printed over another)."""
    edge = silhouette_edge(view, width, height) if edge is None else edge
    ring = (einstein_ring(view, width, height) if RING in labels else None) if ring is None else ring
    wanted = []  # (text, anchor x, anchor y, marker?)
    for curve in (edge, ring):  # a curve's name at its topmost point
        if curve is not None and curve.name in labels and np.isfinite(curve.points).all(axis=1).any():
            finite = curve.points[np.isfinite(curve.points).all(axis=1)]
            top = finite[np.argmin(finite[:, 1])]
            wanted.append((translate("SkyName", curve.name, language), float(top[0]), float(top[1]), False))
    objects = [o for name, o in sky_objects().items() if name in labels]
    for label in image_labels(view, objects, width, height):
        name = translate("SkyName", label.name, language)
        text = name if label.order == 0 else f"{name} ({label.order + 1})"
        wanted.append((text, float(label.x), float(label.y), True))
    placed: list[tuple[str, Placed]] = []
    taken = [(x - 5, y - 5, x + 5, y + 5) for _, x, y, marker in wanted if marker]  # the markers themselves
    for text, x, y, marker in wanted:
        left, top, right, bottom = font.getbbox(text, stroke_width=2)
        w, h = right - left, bottom - top
        gap = 7 if marker else 3
        for cx, cy in ((x + gap, y - h / 2), (x - gap - w, y - h / 2), (x - w / 2, y - gap - h), (x - w / 2, y + gap)):
            box = (cx, cy, cx + w, cy + h)
            mine = (x - 5, y - 5, x + 5, y + 5)
            clear = all(not _overlap(box, other) for other in taken if other != mine)
            if clear and box[0] >= 0 and box[1] >= 0 and box[2] <= width and box[3] <= height:
                taken.append(box)
                placed.append((text, Placed(box, (cx - left, cy - top), (x, y) if marker else None)))
                break
    return placed
