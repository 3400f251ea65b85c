"""Pictures for print that spend little ink (``relviz worksheet --light``): the rendered view with its
lightness turned over, the silhouette hatched inside a dark outline, the Einstein ring dashed, and the
named objects and curves a step labels written in dark ink beside them."""

from __future__ import annotations

from collections.abc import Sequence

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
    for curve in (edge, ring):  # a curve's name at its topmost point
        if curve is not None and curve.name in labels and np.isfinite(curve.points).all(axis=1).any():
            finite = curve.points[np.isfinite(curve.points).all(axis=1)]
            top = finite[np.argmin(finite[:, 1])]
            draw.text((top[0] + 4, top[1] + 2), translate("SkyName", curve.name, language), fill=(0, 0, 0), font=font)
    objects = [o for name, o in sky_objects().items() if name in labels]
    for label in image_labels(view, objects, width, height):
        draw.ellipse([label.x - 4, label.y - 4, label.x + 4, label.y + 4], outline=(0, 0, 0))
        name = translate("SkyName", label.name, language)
        text = name if label.order == 0 else f"{name} ({label.order + 1})"
        draw.text((label.x + 6, label.y - 6), text, fill=(0, 0, 0), font=font)
    return np.asarray(picture)
