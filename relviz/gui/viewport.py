"""The live view: the scene drawn by the same SceneRenderer as headless renders, in a native OpenGL
window (a QOpenGLWindow inside the Viewport widget, through ``QWidget.createWindowContainer``).

A QOpenGLWidget draws into a framebuffer that Qt then composes with the whole window's widgets on
every frame: on software OpenGL (llvmpipe) an 800×600 view that only clears costs 5–12 ms a frame
that way, growing with the window's size, against 0.7 ms in a native window. The native window
stacks over the widgets, so what is shown over the view (the presentation's caption, the blank
screen) is painted by the view itself (``set_overlay``), and ``QWidget.grab`` does not see the view:
``grabFramebuffer`` draws and reads it.

Mouse: drag to look around (the sky follows the cursor; yaw about the view's up axis, then pitch,
clamped at ±90°, so the horizon never rolls), wheel to zoom (the field of view). Keys: H at the hole,
F forward, B backward, A away, S sideways (again: the other side). While the scene keeps changing
(dragging, playing) frames are drawn at preview quality — one sample per pixel, the scene's own
stars, at full resolution as long as a frame takes at most ``PREVIEW_BUDGET_MS``; only where the
machine is slower, at a lower resolution that is scaled up (down to ``MIN_PREVIEW_SCALE``, adapted
frame by frame, as 3D editors do while the view moves) — and the scene's own quality follows once it
has been still for ``REFINE_DELAY_MS``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import moderngl
import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QPoint, QPointF, Qt, QTimer, Signal
from PySide6.QtGui import QAction, QImage, QKeyEvent, QKeySequence, QMouseEvent, QPainter, QWheelEvent
from PySide6.QtOpenGL import QOpenGLWindow
from PySide6.QtWidgets import QVBoxLayout, QWidget

from relviz.gui.i18n import number, translate
from relviz.gui.model import SceneModel, one_line
from relviz.gui.overlay import (
    LabelLayout,
    Overlay,
    covered,
    effect_words,
    half_titles,
    layout_labels,
    paint_labels,
    paint_overlay,
    sky_name,
)
from relviz.gui.readout import RayReadout, probe_pixel
from relviz.sky.labels import ViewLabels, einstein_ring, silhouette_edge, view_labels
from relviz.physics.camera import MAX_FOV, look_basis, pixel_to_direction
from relviz.physics.optics import trace
from relviz.physics.rays import OTHER_SKY, SKY
from relviz.render.context import GL_FLOOR
from relviz.render.gl import read_rgb
from relviz.render.passes import SceneRenderer
from relviz.render.panel import divided_scenes, effects_on
from relviz.scene import EFFECT_ORDER, Scene, SceneError
from relviz.view import View

REFINE_DELAY_MS = 250
PREVIEW_BUDGET_MS = 60.0  # full resolution down to 15 frames a second: 1000/15 ms less the window's own ≈ 7 ms
MIN_PREVIEW_SCALE = 0.5
ZOOM_PER_WHEEL_STEP = 1.15
CLICK_SLOP = 3  # pixels a press may move and still be a click (a find-it answer), not a drag
MIN_FOV = 1.0
LOOK_SHORTCUTS = (("H", QT_TRANSLATE_NOOP("Viewport", "Look at the hole"), "hole"),
                  ("F", QT_TRANSLATE_NOOP("Viewport", "Look forward"), "forward"),
                  ("B", QT_TRANSLATE_NOOP("Viewport", "Look backward"), "backward"),
                  ("A", QT_TRANSLATE_NOOP("Viewport", "Look away from the hole"), "away"))
SIDE_LOOKS = ("right", "left")
ACROSS_LOOKS = ("up", "down")  # ±e_n: sideways where the motion's right is the hole's line (at rest, in a circle)
CROSSHAIR_STEP = 0.02  # of the view's width: an arrow key's move of the find-it cross-hair (Shift: 5 times)
DESCRIBED_NAMES = 8  # the named objects the view's description lists at most
SHIFT_GRID = (9, 7)  # rays across and down the view whose 1 + z the description quotes
LOOK_SIDEWAYS = ("S", QT_TRANSLATE_NOOP("Viewport", "Look sideways (again: the other side)"))  # (key, words)


def preview_scene(scene: Scene) -> Scene:
    """The scene at preview quality: one sample per pixel (its stars as they are)."""
    return scene if scene.render.supersample == 1 else scene.with_changes({"render.supersample": 1})


def star_limit(scene: Scene) -> float | None:
    """The faintest V magnitude of the stars a scene draws; None without stars."""
    return scene.sky.star_magnitude_limit if scene.sky.stars else None


def effects_description(scene: Scene) -> str:
    """The effect switches in words, for a screen reader: "Effects on: aberration, Doppler shift;
    off: intensity, …" in the window's language."""
    on = effects_on(scene)
    if not on:
        return translate("Viewport", "Every effect is off.")
    if len(on) == len(EFFECT_ORDER):
        return translate("Viewport", "Every effect is on.")
    return translate("Viewport", "Effects on: {on}; off: {off}.").format(
        on=", ".join(effect_words(name) for name in on),
        off=", ".join(effect_words(name) for name in EFFECT_ORDER if name not in on))


def picture_description(view: View, width: int, height: int) -> str:
    """What a sighted student sees in a view, for a screen reader: the silhouette's size, the
    Einstein ring, the named objects in view and the colours of the shifts (1 + z over the view),
    in the window's language."""
    parts = []
    edge, ring = silhouette_edge(view, width, height), einstein_ring(view, width, height)
    if edge is not None and len(edge.points):
        low, high = edge.angle_deg
        parts.append(translate("Viewport", "The black silhouette of the hole is {angle}° across.").format(
            angle=number(low + high, ".1f")))
    if ring is not None and len(ring.points):
        parts.append(translate("Viewport", "The Einstein ring is {angle}° from the hole.").format(
            angle=number(sum(ring.angle_deg) / 2, ".1f")))
    labels = view_labels(view, width, height)
    names = list(dict.fromkeys(sky_name(image.name) for image in labels.images if image.order == 0))
    if names:
        parts.append(translate("Viewport", "In view: {names}.").format(names=", ".join(names[:DESCRIBED_NAMES])))
    shift = shift_range(view, width, height)
    if shift is not None:
        parts.append(shift_words(*shift))
    return " ".join(part for part in parts if part)


def shift_range(view: View, width: int, height: int) -> tuple[float, float] | None:
    """The least and greatest 1 + z of the light from the skies over a grid of the view's pixels;
    None where no sky is seen or no shift is on."""
    effects = view.scene.effects
    if not (effects.doppler or effects.gravitational_shift):
        return None
    camera = view.scene.camera
    xs, ys = (np.linspace(0.5, size - 0.5, count) for size, count in zip((width, height), SHIFT_GRID))
    x, y = (grid.ravel() for grid in np.meshgrid(xs, ys))
    local = pixel_to_direction(x, y, width, height, camera.fov, camera.projection) @ view.camera_basis.T
    rays = trace(view.observer, local, effects, view.scene.spacetime.extension, view.table)
    shifts = np.asarray(rays.one_plus_z, dtype=float)[np.isin(rays.origin, (SKY, OTHER_SKY))]
    shifts = shifts[np.isfinite(shifts)]
    return (float(shifts.min()), float(shifts.max())) if len(shifts) else None


def shift_words(low: float, high: float) -> str:
    """The shifts' colours in words: bluer where 1 + z < 1, redder where it is above 1."""
    low_text, high_text = number(low, ".2f"), number(high, ".2f")
    if low_text == high_text:  # one shift over the whole view (a static observer's gravitational one)
        words = (QT_TRANSLATE_NOOP("Viewport", "All the light is bluer than at its source: 1 + z = {value}.")
                 if high < 1.0 else
                 QT_TRANSLATE_NOOP("Viewport", "All the light is redder than at its source: 1 + z = {value}."))
        return translate("Viewport", words).format(value=low_text) if low_text != number(1.0, ".2f") else ""
    if high < 1.0:
        return translate("Viewport", "All the light is bluer than at its source: 1 + z from {low} to {high}.").format(
            low=low_text, high=high_text)
    if low > 1.0:
        return translate("Viewport", "All the light is redder than at its source: 1 + z from {low} to {high}.").format(
            low=low_text, high=high_text)
    return translate("Viewport", "The light is bluer where 1 + z is below 1 (down to {low}) and redder where it is "
                                 "above (up to {high}).").format(low=low_text, high=high_text)


def wrap_degrees(angle: float) -> float:
    """An angle in degrees brought into [−180, 180)."""
    return (angle + 180.0) % 360.0 - 180.0


def adapted_scale(scale: float, milliseconds: float, lowest: float = MIN_PREVIEW_SCALE) -> float:
    """The next preview resolution scale after a preview frame took ``milliseconds`` at ``scale``:
    the pixel count follows the budget, halfway in logarithm (no oscillation), within [lowest, 1]."""
    wanted = scale * (PREVIEW_BUDGET_MS / max(milliseconds, 1e-3)) ** 0.5
    return float(np.clip((scale * wanted) ** 0.5, lowest, 1.0))


@dataclass(frozen=True)
class Frame:
    """What one paint drew: its size in device pixels, whether at full quality, at what resolution
    scale, with the stars to what magnitude (None: no stars), and its time."""

    width: int
    height: int
    full_quality: bool
    milliseconds: float
    scale: float = 1.0
    star_limit: float | None = None


class Upscaler:
    """A small framebuffer to draw a preview into, and the pass that stretches it (bilinear) over a
    larger one."""

    def __init__(self, renderer: SceneRenderer):
        self.renderer = renderer
        self.ctx = renderer.ctx
        self._texture = self._framebuffer = None

    def target(self, width: int, height: int) -> moderngl.Framebuffer:
        if self._texture is None or self._texture.size != (width, height):
            if self._texture is not None:
                self._framebuffer.release()
                self._texture.release()
            self._texture = self.ctx.texture((width, height), 4)
            self._texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
            self._framebuffer = self.ctx.framebuffer(color_attachments=[self._texture])
        return self._framebuffer

    def present(self, destination: moderngl.Framebuffer) -> None:
        """Stretch the small frame over the destination's viewport (the whole view, or one half)."""
        destination.use()
        self.ctx.disable(moderngl.BLEND)
        self._texture.use(0)
        program = self.renderer.program("upscale.glsl", {})  # from the renderer's (bounded) cache
        program["u_image"] = 0
        self.renderer.draw_fullscreen(program)


class OverlayLayer:
    """A texture for what is painted over the view, and the pass that blends it over a framebuffer
    (premultiplied alpha: shaders/upscale.glsl with OVERLAY)."""

    def __init__(self, renderer: SceneRenderer):
        self.renderer = renderer
        self._texture = None

    def blend(self, image: QImage, destination: moderngl.Framebuffer) -> None:
        ctx = self.renderer.ctx
        image = image.convertToFormat(QImage.Format.Format_RGBA8888_Premultiplied)
        size = (image.width(), image.height())
        if self._texture is None or self._texture.size != size:
            if self._texture is not None:
                self._texture.release()
            self._texture = ctx.texture(size, 4)
        self._texture.write(_packed_rows(image))
        destination.use()
        ctx.enable(moderngl.BLEND)
        ctx.blend_func = moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA
        self._texture.use(0)
        program = self.renderer.program("upscale.glsl", {"OVERLAY": True})
        program["u_image"] = 0
        self.renderer.draw_fullscreen(program)
        ctx.disable(moderngl.BLEND)


def _packed_rows(image: QImage) -> bytes:
    """An RGBA image's pixels without the padding at the end of its rows."""
    rows = np.frombuffer(image.constBits(), dtype=np.uint8).reshape(image.height(), image.bytesPerLine())
    return rows[:, : 4 * image.width()].tobytes()


class _Surface(QOpenGLWindow):
    """The native OpenGL window inside a Viewport: its OpenGL calls and its input go to the Viewport."""

    def __init__(self, viewport: Viewport):
        super().__init__()
        self.viewport = viewport

    def initializeGL(self) -> None:
        self.viewport.initializeGL()

    def paintGL(self) -> None:
        self.viewport.paintGL()

    def resizeGL(self, width: int, height: int) -> None:
        self.viewport.resizeGL(width, height)

    def mousePressEvent(self, event: QMouseEvent) -> None:
        self.viewport.mousePressEvent(event)

    def mouseReleaseEvent(self, event: QMouseEvent) -> None:
        self.viewport.mouseReleaseEvent(event)

    def mouseMoveEvent(self, event: QMouseEvent) -> None:
        self.viewport.mouseMoveEvent(event)

    def wheelEvent(self, event: QWheelEvent) -> None:
        self.viewport.wheelEvent(event)

    def keyPressEvent(self, event: QKeyEvent) -> None:
        self.viewport.keyPressEvent(event)


class Viewport(QWidget):
    """Draws the model's view; ``ray_probed`` reports the ray under the cursor after each move.

    ``look_actions`` carry the keys (window-wide shortcuts; the window lists them in its menu).
    """

    frame_drawn = Signal(object)  # Frame
    ray_probed = Signal(object)  # RayReadout
    clicked = Signal(float, float, int, int)  # a click, not a drag: x, y (logical pixels) in a width × height view
    gl_failed = Signal(str)
    gl_notice = Signal(str)  # a line about what this OpenGL cannot draw exactly (e.g. float32 deep zooms)
    draw_failed = Signal(str)  # a frame that could not be drawn, said once per distinct failure

    def __init__(self, model: SceneModel, parent=None):
        super().__init__(parent)
        self.model = model
        self.setMinimumSize(160, 120)
        self.surface = _Surface(self)  # the native window that shows the view (and takes its input)
        container = QWidget.createWindowContainer(self.surface, self)
        container.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(container)
        self.setFocusProxy(container)  # focus on the view goes to its window (its keys, above)
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.container = container
        self.step_words = ""  # the lesson step shown, for the screen reader (set_step_words)
        for widget in (self, container):  # the container takes the focus: a screen reader names it
            widget.setAccessibleName(self.tr("View of the sky"))
        self._set_cursor(Qt.CursorShape.OpenHandCursor)
        self._ctx: moderngl.Context | None = None
        self._renderer: SceneRenderer | None = None
        self._upscaler: Upscaler | None = None
        self._half_targets: tuple[Upscaler, Upscaler] | None = None  # the divided view draws each half here
        self._overlay_layer: OverlayLayer | None = None
        self._notices_shown = 0  # how many of the renderer's notices gl_notice has announced
        self._preview = False
        self._draw_failure = ""
        self.overlay = Overlay()
        self.divided: str | None = None  # the effect the divided view (D) compares, or None: one view
        self._halves: tuple[View, list[tuple[Scene, ...]]] | None = None  # the halves' scenes, for a View
        self.labels_on = False
        self.finding = False  # a find-it task is open: the keyboard's cross-hair (set_finding)
        self.picture_words = ""  # what the picture shows, for the screen reader (describe_picture)
        self.label_names: tuple[str, ...] | None = None  # None: every object in view
        self.label_hidden: frozenset = frozenset()  # what a find-it task still asks for (view_labels' hidden)
        self._labels_cache: dict[tuple, ViewLabels] = {}
        self.preview_scale = 1.0
        self.lowest_preview_scale = MIN_PREVIEW_SCALE  # 1: the moving view keeps its full resolution
        self._drag_start: tuple[QPointF, float, float] | None = None
        self._cursor = None  # last probed point (logical pixels)
        self._refine = QTimer(self, singleShot=True)
        self._refine.setInterval(REFINE_DELAY_MS)  # not interval=: see MainWindow._message_timer
        self._refine.timeout.connect(self._draw_full_quality)
        self.look_actions: list[QAction] = []
        for key, text, look in LOOK_SHORTCUTS:
            self._add_look_action(key, text, lambda look=look: self.look(look))
        self._add_look_action(*LOOK_SIDEWAYS, self.look_sideways)
        model.changed.connect(self._on_scene_changed)
        self._describe()

    def _add_look_action(self, key: str, text: str, slot) -> None:
        action = QAction(translate("Viewport", text), self)
        action.setShortcut(QKeySequence(key))
        action.triggered.connect(lambda _checked=False: slot())
        self.addAction(action)
        self.look_actions.append(action)

    def _set_cursor(self, shape: Qt.CursorShape) -> None:
        self.setCursor(shape)
        self.surface.setCursor(shape)  # the native window shows its own

    # -- drawing ---------------------------------------------------------------------------
    def initializeGL(self) -> None:
        try:
            self._ctx = moderngl.create_context(require=GL_FLOOR)
            self._renderer = SceneRenderer(self._ctx)
            self._upscaler = Upscaler(self._renderer)
            self._half_targets = (Upscaler(self._renderer), Upscaler(self._renderer))
            self._overlay_layer = OverlayLayer(self._renderer)
        except Exception as error:  # no GL 3.3: say so in the window instead of crashing
            self._ctx = self._renderer = self._upscaler = self._half_targets = self._overlay_layer = None
            self.gl_failed.emit(f"OpenGL 3.3 core is not available: {error}")

    @property
    def gl_started(self) -> bool:
        """Whether initializeGL has run and made a renderer."""
        return self._renderer is not None

    def update(self) -> None:
        """Draw a new frame soon (the native window's update)."""
        self.surface.update()

    def makeCurrent(self) -> None:
        self.surface.makeCurrent()

    def doneCurrent(self) -> None:
        self.surface.doneCurrent()

    def set_step_words(self, words: str) -> None:
        """The lesson step shown, in words ("" without one): the start of the view's description."""
        self.step_words = words
        self._describe()

    def _describe(self) -> None:
        """The view's accessible description (a screen reader speaks it; Qt sends its event when it
        changes): the step shown, what the picture shows and the effect switches."""
        description = " ".join(part for part in (self.step_words, self.picture_words,
                                                 effects_description(self.model.scene)) if part)
        for widget in (self, self.container):
            widget.setAccessibleDescription(description)

    def set_overlay(self, caption: tuple[QPoint, QImage] | None, blank: bool, caption_at_top: bool = False) -> None:
        """What the view paints over the scene: a caption image at a point (logical pixels), or
        nothing; and, when ``blank``, black over everything."""
        self.overlay.caption, self.overlay.blank, self.overlay.caption_at_top = caption, blank, caption_at_top
        self.update()

    def set_strip(self, badges: list[tuple[str, bool, bool]] | None) -> None:
        """The effect strip's badges (text, on, can act), or None for no strip."""
        self.overlay.strip = badges
        self.update()

    def set_divided(self, effect: str | None) -> None:
        """Divide the view: the scene without ``effect`` on the left, with it on the right (the
        effects of ``relviz panel --divided``'s halves), each the central half of the undivided
        view at its scale (render.panel.divided_scenes); None: one view."""
        self.divided = effect
        self._halves = None
        self.overlay.halves = []  # the halves' titles come with their scenes (drawn_views)
        self._start_preview()
        self.update()
        self._probe_again()

    def set_labels(self, on: bool, names: tuple[str, ...] | None = None, hidden=frozenset()) -> None:
        """Labels over the view (relviz.sky.labels): of ``names`` only, or (None) of every object in
        view; none of ``hidden`` (a find-it task's targets, until found)."""
        self.labels_on, self.label_names, self.label_hidden = on, names, frozenset(hidden)
        self.update()

    def set_text_scale(self, scale: float, points: float) -> None:
        """The room's text size: the labels' and the halves' titles' scale, the heads-up line's points."""
        self.overlay.text_scale, self.overlay.text_points = scale, points
        self.update()

    def set_heads_up(self, text: str) -> None:
        """The heads-up line over the view (r, τ, speed), or "" for none."""
        if text != self.overlay.heads_up:
            self.overlay.heads_up = text
            self.update()

    def drawn_views(self, view: View | None = None) -> list[tuple[View, int, int]]:
        """What the view draws: (View, left edge, width) in device pixels, once, or per half."""
        view = self.model.view if view is None else view
        width, _ = self.device_size()
        if self.divided is None:
            return [(view, 0, width)]
        if self._halves is None or self._halves[0] is not view:
            self._halves = (view, [View.from_scene(scene) for scene in divided_scenes(view.scene, self.divided)])
            self.overlay.halves = half_titles(view.scene, self.divided)
        half = width // 2
        left, right = self._halves[1]
        return [(left, 0, half), (right, half, width - half)]

    def view_labels(self, view: View, width: int, height: int) -> ViewLabels:
        """The labels of one drawn view (cached for the last views drawn)."""
        key = (id(view), width, height, self.label_names, self.label_hidden)
        if key not in self._labels_cache:
            if len(self._labels_cache) > 8:
                self._labels_cache.clear()
            self._labels_cache[key] = view_labels(view, width, height, self.label_names, self.label_hidden)
        return self._labels_cache[key]

    def label_layouts(self, drawn: list[tuple[View, int, int]] | None = None) -> list[LabelLayout]:
        """Where the labels of each drawn view go (logical px), clear of what the overlay covers and
        of each other, each half's inside its half; none with the labels off."""
        if not self.labels_on:
            return []
        ratio = self.devicePixelRatioF()
        height = self.device_size()[1]
        drawn = self.drawn_views() if drawn is None else drawn  # (which sets the halves' titles)
        taken = covered(self.overlay, self.width(), self.height())
        return [layout_labels(self.view_labels(view, part_width, height), ratio, left / ratio, part_width,
                              height / ratio, taken, self.overlay.text_scale)
                for view, left, part_width in drawn]

    def paintGL(self) -> None:
        """Draw a frame; never raises (Qt would call it again each frame): a failure is announced
        once on ``draw_failed`` and the framebuffer keeps the last frame drawn."""
        if self._renderer is None:
            return
        try:
            self._paint()
        except Exception as error:  # the last line of defence: a frame that fails never freezes the view
            message = f"cannot draw this view: {one_line(error)}"
            if message != self._draw_failure:
                self._draw_failure = message
                self.draw_failed.emit(message)
        else:
            self._draw_failure = ""

    def _paint(self) -> None:
        start = time.perf_counter()
        preview = self._preview
        view = View.from_scene(preview_scene(self.model.scene)) if preview else self.model.view
        width, height = self.device_size()
        target = self._window_framebuffer(width, height)
        scale = self.preview_scale if preview else 1.0
        drawn = self.drawn_views(view)
        if len(drawn) == 1 and scale >= 1.0:
            self._renderer.draw(view, width, height, target)
        else:  # into a framebuffer of its own, then stretched over the window's (or its half of it)
            upscalers = (self._upscaler,) if len(drawn) == 1 else self._half_targets
            for (part, left, part_width), upscaler in zip(drawn, upscalers):
                small = upscaler.target(max(2, round(part_width * scale)), max(2, round(height * scale)))
                self._renderer.draw(part, small.width, small.height, small)
                target.viewport = (left, 0, part_width, height)
                upscaler.present(target)
            target.viewport = (0, 0, width, height)
        self._paint_overlay(target, drawn)
        milliseconds = 1e3 * (time.perf_counter() - start)
        for notice in self._renderer.notices[self._notices_shown:]:
            self.gl_notice.emit(notice)
        self._notices_shown = len(self._renderer.notices)
        if preview:
            self.preview_scale = adapted_scale(scale, milliseconds, self.lowest_preview_scale)
        self.frame_drawn.emit(Frame(width, height, not preview, milliseconds, scale, star_limit(view.scene)))

    def _window_framebuffer(self, width: int, height: int) -> moderngl.Framebuffer:
        """The native window's framebuffer, its viewport the whole window (moderngl would keep the
        one it found current, which Qt does not set for a QOpenGLWindow)."""
        framebuffer = self._ctx.detect_framebuffer(self.surface.defaultFramebufferObject())
        framebuffer.viewport = (0, 0, width, height)
        return framebuffer

    def _paint_overlay(self, target: moderngl.Framebuffer, drawn: list[tuple[View, int, int]]) -> None:
        """The overlay over the frame in ``target``, with a QPainter of the window's size now (the
        window's own paint device keeps the size of Qt's last paint, stale after a resize)."""
        overlay = self.overlay
        if not (self.labels_on or overlay.caption or overlay.blank or overlay.strip or self.divided
                or overlay.heads_up or overlay.crosshair is not None):
            return
        ratio = self.devicePixelRatioF()
        width, height = target.viewport[2:]
        # painted in software, then blended by a GL pass: Qt's GL paint engine garbles text and can
        # blank the frame on llvmpipe
        image = QImage(width, height, QImage.Format.Format_ARGB32_Premultiplied)
        image.setDevicePixelRatio(ratio)
        image.fill(0)
        painter = QPainter(image)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        try:
            for layout in self.label_layouts(drawn):
                paint_labels(painter, layout)
            paint_overlay(painter, overlay, self.width(), self.height())
        finally:
            painter.end()
        self._overlay_layer.blend(image, target)

    def grabFramebuffer(self) -> QImage:
        """The view drawn now (the current scene and quality, with its overlay) and read back."""
        if self._renderer is None:
            raise RuntimeError("the view has no OpenGL context")
        self.makeCurrent()
        try:
            self.paintGL()
            width, height = self.device_size()
            pixels = read_rgb(self._window_framebuffer(width, height), width, height)
        finally:
            self.doneCurrent()
        image = QImage(pixels.data, width, height, 3 * width, QImage.Format.Format_RGB888).copy()
        image.setDevicePixelRatio(self.devicePixelRatioF())
        return image

    def device_size(self) -> tuple[int, int]:
        """The drawing size in device pixels (the widget's size times its device pixel ratio)."""
        ratio = self.devicePixelRatioF()
        return max(2, round(self.width() * ratio)), max(2, round(self.height() * ratio))

    def render_image(self, width: int, height: int, scene: Scene | None = None) -> np.ndarray:
        """A full-quality (H, W, 3) uint8 image of the scene (default: the current one) at any size,
        drawn offscreen in this widget's context."""
        if self._renderer is None:
            raise RuntimeError("the view has no OpenGL context")
        view = self.model.view if scene is None else View.from_scene(scene)
        self.makeCurrent()
        try:
            texture = self._ctx.texture((width, height), 4)
            framebuffer = self._ctx.framebuffer(color_attachments=[texture])
            self._renderer.draw(view, width, height, framebuffer)
            image = read_rgb(framebuffer, width, height)
            framebuffer.release()
            texture.release()
        finally:
            self.doneCurrent()
        return image

    def resizeGL(self, _width: int, _height: int) -> None:
        self._start_preview()

    def _on_scene_changed(self, keys) -> None:
        if any(key.startswith("effects.") for key in keys):
            self._describe()
        self._start_preview()
        self.update()
        self._probe_again()

    def _start_preview(self) -> None:
        """Draw at preview quality until nothing has changed for REFINE_DELAY_MS."""
        self._preview = True
        self._refine.start()

    def _draw_full_quality(self) -> None:
        self._preview = False
        self.update()
        self.describe_picture()

    def describe_picture(self) -> None:
        """Say what the still picture shows (picture_description) in the view's description."""
        width, height = self.device_size()
        self.picture_words = picture_description(self.model.view, width, height)
        self._describe()

    # -- looking around --------------------------------------------------------------------
    def mousePressEvent(self, event: QMouseEvent) -> None:
        if event.button() == Qt.MouseButton.LeftButton:
            camera = self.model.scene.camera
            self._drag_start = (event.position(), camera.yaw, camera.pitch)
            self._set_cursor(Qt.CursorShape.ClosedHandCursor)

    def mouseReleaseEvent(self, event: QMouseEvent) -> None:
        if event.button() == Qt.MouseButton.LeftButton:
            if self._drag_start is not None and (event.position() - self._drag_start[0]).manhattanLength() <= CLICK_SLOP:
                self.clicked.emit(event.position().x(), event.position().y(), max(self.width(), 1),
                                  max(self.height(), 1))
            self._drag_start = None
            self._set_cursor(Qt.CursorShape.OpenHandCursor)

    def mouseMoveEvent(self, event: QMouseEvent) -> None:
        if self._drag_start is not None:
            start, yaw, pitch = self._drag_start
            degrees_per_pixel = self.model.scene.camera.fov / max(self.width(), 1)
            delta = event.position() - start
            self._try_update({
                "camera.yaw": wrap_degrees(yaw - delta.x() * degrees_per_pixel),
                "camera.pitch": float(np.clip(pitch + delta.y() * degrees_per_pixel, -90.0, 90.0)),
            })
        self.probe(event.position().x(), event.position().y())

    def wheelEvent(self, event: QWheelEvent) -> None:
        steps = event.angleDelta().y() / 120.0
        camera = self.model.scene.camera
        fov = camera.fov / ZOOM_PER_WHEEL_STEP ** steps
        self._try_update({"camera.fov": float(np.clip(fov, MIN_FOV, MAX_FOV[camera.projection]))})

    def keyPressEvent(self, event: QKeyEvent) -> None:
        """The look keys reach here when the window is not active, so its shortcuts did not fire; with
        a find-it task open the arrow keys move a cross-hair and Enter clicks where it is."""
        if self.finding and self._crosshair_key(event):
            return
        pressed = QKeySequence(event.keyCombination())
        for action in self.look_actions:
            if action.shortcut() == pressed:
                action.trigger()
                return
        super().keyPressEvent(event)

    ARROWS = {Qt.Key.Key_Left: (-1, 0), Qt.Key.Key_Right: (1, 0), Qt.Key.Key_Up: (0, -1), Qt.Key.Key_Down: (0, 1)}

    def _crosshair_key(self, event: QKeyEvent) -> bool:
        """Move the find-it cross-hair (arrows; Shift: further) or click where it is (Enter); whether
        the key was one of those."""
        width, height = max(self.width(), 1), max(self.height(), 1)
        if event.key() in self.ARROWS:
            step = CROSSHAIR_STEP * width * (5 if event.modifiers() & Qt.KeyboardModifier.ShiftModifier else 1)
            dx, dy = self.ARROWS[event.key()]
            at = self.overlay.crosshair or QPointF(width / 2, height / 2)
            self.overlay.crosshair = QPointF(float(np.clip(at.x() + dx * step, 0, width - 1)),
                                             float(np.clip(at.y() + dy * step, 0, height - 1)))
            self.probe(self.overlay.crosshair.x(), self.overlay.crosshair.y())
            self.update()
            return True
        if event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter) and self.overlay.crosshair is not None:
            self.clicked.emit(self.overlay.crosshair.x(), self.overlay.crosshair.y(), width, height)
            return True
        return False

    def set_finding(self, finding: bool) -> None:
        """Whether a find-it task is open: the arrow keys then move a cross-hair, Enter clicks there."""
        self.finding = finding
        if not finding and self.overlay.crosshair is not None:
            self.overlay.crosshair = None
            self.update()

    def look(self, look: str) -> None:
        """Turn to a named view, with the drag offsets reset."""
        self._try_update({"camera.look": look, "camera.yaw": 0.0, "camera.pitch": 0.0})

    def look_sideways(self) -> None:
        """Look to the right of the motion, or, when already looking sideways, to the other side;
        where the motion's right is straight away from the hole (a static observer, whose "motion"
        is e_t, or a circular orbit) that would be A's view and then H's: it looks across the
        orbit's plane instead (±e_n), square to both the hole and the motion."""
        view = self.model.view
        right = look_basis("right", motion=view.motion)[:, 2]  # where "right" of the motion looks
        sides = ACROSS_LOOKS if abs(right[0]) > 0.99 else SIDE_LOOKS  # right would be A (and left H)
        current = self.model.scene.camera.look
        self.look(sides[(sides.index(current) + 1) % 2] if current in sides else sides[0])

    def _try_update(self, changes) -> None:
        try:
            self.model.update(changes)
        except SceneError:
            pass  # the model announced the refusal; the view stays as it was

    # -- the ray under the cursor ----------------------------------------------------------
    def probe(self, x: float, y: float) -> RayReadout:
        """Read the ray through the point (x, y) in logical pixels (in the half under it when the
        view is divided), and announce it."""
        self._cursor = (x, y)
        ratio = self.devicePixelRatioF()
        view, left, width = next((part for part in reversed(self.drawn_views()) if part[1] <= x * ratio),
                                 self.drawn_views()[0])
        readout = probe_pixel(view, x - left / ratio, y, max(round(width / ratio), 1), max(self.height(), 1))
        self.ray_probed.emit(readout)
        return readout

    def _probe_again(self) -> None:
        if self._cursor is not None:
            self.probe(*self._cursor)
