"""The figures rendered: panels laid out in the labelled grid (relviz.render.grid) under their
title, each labelled in its top-left corner, and written as ``figNN.png`` with the sidecar
``figNN.json`` (the scenes as ``Scene.to_dict`` and the numbers)."""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Iterable
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from relviz.figures.builders import DEFAULT_PANEL_SIZE, build_figure
from relviz.colour import srgb_to_linear
from relviz.figures.figure import Figure, Panel
from relviz.fonts import label_font
from relviz.render.grid import labelled_grid, wrap_text
from relviz.render.numpy_renderer import encode_display
from relviz.render.sky_style import STYLE
from relviz.scene import Scene

MARK_COLOUR = (255, 214, 90)


def tag_style(text_height: int) -> tuple[int, object]:
    """The gap and font of a panel's corner label for panels of that height."""
    return max(2, text_height // 120), label_font(max(7, text_height // 20))


def tag_box(label: str, text_height: int) -> tuple[float, float, float, float]:
    """The box a panel's corner label covers, relative to the panel's top-left corner."""
    gap, font = tag_style(text_height)
    left, top, right, bottom = font.getbbox(label)
    return left + gap, top + gap, right + 3 * gap, bottom + 3 * gap


def layout(images: list[Image.Image], labels: list[str], columns: int, title: str,
           text_height: int | None = None) -> Image.Image:
    """Panels in a grid (row by row) under a title (wrapped to the width), each labelled in its
    top-left corner; text is sized to ``text_height`` (default: the panels' height)."""
    text_height = text_height or images[0].height
    gap, tag_font = tag_style(text_height)
    canvas, draw, corners = labelled_grid(images, columns, title, title_font(text_height), gap)
    for (x, y), label in zip(corners, labels):
        left, top, right, bottom = tag_box(label, text_height)
        draw.rectangle([x + left, y + top, x + right, y + bottom], fill=(0, 0, 0, 150))
        draw.text((x + 2 * gap, y + 2 * gap), label, font=tag_font, fill="white")
    return canvas


def title_font(text_height: int):
    return label_font(max(8, text_height // 16))


def title_lines(figure: Figure, panel_size: tuple[int, int] = DEFAULT_PANEL_SIZE) -> list[str]:
    """The figure's title as layout wraps it over the figure's width."""
    width = (figure.view_size or panel_size)[0]
    gap = tag_style(panel_size[1])[0]
    return wrap_text(figure_title(figure), title_font(panel_size[1]),
                     figure.columns * width + (figure.columns - 1) * gap)


def figure_title(figure: Figure) -> str:
    return f"Fig. {figure.number} — {figure.title}"


GREEK = {"alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε"}


def mark_text(label: str) -> str:
    """A mark's label as drawn: a leading Greek letter's name as the letter."""
    words = label.split(" ", 1)
    return " ".join([GREEK.get(words[0], words[0])] + words[1:])


def mark_style(text_height: int) -> tuple[int, int, object]:
    """The circle radius, line width and label font of the marks for panels of that height."""
    return max(5, text_height // 36), max(1, text_height // 240), label_font(max(7, text_height // 30))


# where a label may go round its circle (screen angle, 0° right, 90° up), nearest first, then
# farther out: the first place inside the panel that covers no other label, circle or the panel's tag
LABEL_DIRECTIONS = (0.0, 180.0, 30.0, -30.0, 150.0, -150.0, 90.0, -90.0)
LABEL_REACH = (0, 1, 2, 3, 4, 6, 8, 11, 15)  # in circle radii beyond the circle


def place_labels(marks: list[dict], size: tuple[int, int], text_height: int,
                 reserved=()) -> list[tuple[float, float, float, float]]:
    """The box (left, top, right, bottom, px) of each mark's label on a panel of `size`: beside its
    circle where that box is inside the panel and overlaps no other label, circle or `reserved` box,
    else farther out (drawn with a leader line); every mark gets one."""
    radius, _, font = mark_style(text_height)
    width, height = size
    centres = [(m["x"] * width, m["y"] * height) for m in marks]
    obstacles = [(x - radius, y - radius, x + radius, y + radius) for x, y in centres] + list(reserved)
    boxes = []
    for mark, (x, y) in zip(marks, centres):
        left, top, right, bottom = font.getbbox(mark_text(mark["label"]))
        w, h = right - left, bottom - top
        spots = [_beside(x, y, radius + 2 + reach * radius, angle, w, h)
                 for reach in LABEL_REACH for angle in LABEL_DIRECTIONS]
        inside = [s for s in spots if s[0] >= 1 and s[1] >= 1 and s[2] <= width - 1 and s[3] <= height - 1]
        free = [s for s in inside if not any(_overlap(s, o) for o in obstacles + boxes)]
        boxes.append(free[0] if free else min(inside or spots, key=lambda s: sum(
            _overlap(s, o) for o in obstacles + boxes)))
    return boxes


def _beside(x: float, y: float, distance: float, angle_deg: float, w: float, h: float):
    """A w × h box whose nearest side is `distance` from (x, y) toward the screen angle."""
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    cx, cy = x + distance * c, y - distance * s
    left = cx if c > 0.3 else cx - w if c < -0.3 else cx - w / 2
    top = cy - h if s > 0.3 else cy if s < -0.3 else cy - h / 2
    return left, top, left + w, top + h


def _overlap(a, b) -> float:
    """The area two boxes share."""
    return max(0.0, min(a[2], b[2]) - max(a[0], b[0])) * max(0.0, min(a[3], b[3]) - max(a[1], b[1]))


def draw_marks(image: Image.Image, marks: list[dict], text_height: int, reserved=()) -> None:
    """Circles round the marked objects (as the paper's figures circle them), each labelled where
    place_labels puts it, with a line to its circle where the label had to move away."""
    draw = ImageDraw.Draw(image)
    radius, line, font = mark_style(text_height)
    for mark, box in zip(marks, place_labels(marks, image.size, text_height, reserved)):
        x, y = mark["x"] * image.width, mark["y"] * image.height
        if "outline" in mark:  # an extended object: the image of its rim
            rim = [(a * image.width, b * image.height) for a, b in mark["outline"]]
            draw.line(rim + rim[:1], fill=MARK_COLOUR, width=line, joint="curve")
        else:
            draw.ellipse([x - radius, y - radius, x + radius, y + radius], outline=MARK_COLOUR, width=line)
        nearest = (min(max(x, box[0]), box[2]), min(max(y, box[1]), box[3]))
        if math.hypot(nearest[0] - x, nearest[1] - y) > 2 * radius + 2:
            reach = radius / math.hypot(nearest[0] - x, nearest[1] - y)
            draw.line([x + (nearest[0] - x) * reach, y + (nearest[1] - y) * reach, *nearest], fill=MARK_COLOUR,
                      width=line)
        left, top, _, _ = font.getbbox(mark_text(mark["label"]))
        draw.text((box[0] - left, box[1] - top), mark_text(mark["label"]), font=font, fill=MARK_COLOUR,
                  stroke_width=1, stroke_fill=(0, 0, 0))


def render_panel(panel: Panel, render: Callable[[Scene, tuple[int, int]], np.ndarray],
                 size: tuple[int, int]) -> np.ndarray:
    """A panel's sRGB8 image: its scene, or its sky and its stars at their own exposure added."""
    if panel.stars_exposure is None:
        return render(panel.scene, size)
    sky = render(panel.scene.with_changes({"sky.stars": False}), size)
    stars = render(panel.scene.with_changes({"sky.background": "none", "render.exposure": panel.stars_exposure}),
                   size)
    return add_exposures(sky, stars)


def add_exposures(*images: np.ndarray) -> np.ndarray:
    """sRGB8 images added as light: the display's x = −ln(1 − m) of each (m the decoded sRGB,
    encode_display's inverse), summed and displayed again (8-bit rounding aside, the image of the
    summed light)."""
    x = sum(-np.log(np.maximum(1.0 - srgb_to_linear(image / 255.0).astype(float), 1e-6)) for image in images)
    return encode_display(x / STYLE.display_gain, 1.0)


def render_figure(figure: Figure, render: Callable[[Scene, tuple[int, int]], np.ndarray],
                  panel_size: tuple[int, int]) -> Image.Image:
    """The figure's image: its plot, or its panels rendered by ``render(scene, size)`` and laid out."""
    if figure.plot is not None:
        return figure.plot
    size = figure.view_size or panel_size
    images = [Image.fromarray(render_panel(panel, render, size)) for panel in figure.panels]
    for index, (image, panel) in enumerate(zip(images, figure.panels)):
        draw_marks(image, [m for m in figure.marks if m["panel"] == index], panel_size[1],
                   reserved=[tag_box(panel.label, panel_size[1])])
    return layout(images, [p.label for p in figure.panels], figure.columns, figure_title(figure),
                  text_height=panel_size[1])


class SizedRenderer:
    """``render(scene, size)`` → sRGB8 with a GL renderer of that size, one at a time (a Renderer
    does not make its context current, so two alive at once would draw into each other)."""

    def __init__(self):
        self._renderer, self._size = None, None

    def __call__(self, scene: Scene, size: tuple[int, int]) -> np.ndarray:
        if size != self._size:
            from relviz.render.gl import Renderer

            self.close()
            self._renderer, self._size = Renderer(*size), size
        return self._renderer.render(scene)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
        self._renderer, self._size = None, None


def write_figures(numbers: Iterable[int], out: str | Path, panel_size: tuple[int, int] = DEFAULT_PANEL_SIZE,
                  report: Callable[[str], None] = print) -> list[Path]:
    """Render the figures to OUT/figNN.png with their sidecars OUT/figNN.json; returns the PNG paths."""
    from relviz.render.png import write_png

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    render = SizedRenderer()
    try:
        for number in numbers:
            start = time.perf_counter()
            figure = build_figure(number, panel_size)
            image = render_figure(figure, render, panel_size)
            sidecar = json.dumps(figure.sidecar(), indent=1, ensure_ascii=False)
            path = write_png(out / f"fig{number:02d}.png", np.asarray(image),
                             extra={"relviz-figure": json.dumps(figure.sidecar())})
            (out / f"fig{number:02d}.json").write_text(sidecar + "\n", encoding="utf-8")
            written.append(path)
            report(f"wrote {path} ({image.width}×{image.height}, {time.perf_counter() - start:.1f} s)")
    finally:
        render.close()
    return written
