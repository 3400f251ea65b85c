"""The headless renderer: ``relviz.Renderer``, a View into an sRGB image in an offscreen context.

It draws with the same passes as the window (relviz.render.passes.SceneRenderer) into its own
framebuffer of a relviz.render.context.standalone_context, and reads the frame back (read_rgb, also
the window's exports). The GLSL sources and profiles are relviz.render.glsl's.
"""

from __future__ import annotations

import dataclasses
import time

import moderngl
import numpy as np

from relviz.render.context import check_size, size_limits, standalone_context
from relviz.render.glsl import GLSLProfile
from relviz.render.passes import STAR_PAD, SceneRenderer
from relviz.scene import Scene
from relviz.view import View


def read_rgb(framebuffer: moderngl.Framebuffer, width: int, height: int) -> np.ndarray:
    """The framebuffer's colour as an (H, W, 3) uint8 image, top row first (GL's rows go up)."""
    data = framebuffer.read(viewport=(0, 0, width, height), components=3, alignment=1)
    return np.frombuffer(data, dtype=np.uint8).reshape(height, width, 3)[::-1].copy()


class Renderer:
    """Headless renderer: ``with Renderer(w, h) as r: image = r.render(scene)`` (H×W×3 uint8 sRGB).

    ``notices`` lists, one line each, what this machine's OpenGL could not draw exactly (print them).
    """

    def __init__(self, width: int, height: int, backend: str | None = None, profile: GLSLProfile | None = None):
        if width < 2 or height < 2 or width > 16384 or height > 16384:
            raise ValueError(f"size: width and height must be in [2, 16384] (got {width}×{height})")
        self.width, self.height = int(width), int(height)
        self.ctx = standalone_context(backend)
        try:
            check_size(size_limits(self.ctx), self.width, self.height, STAR_PAD)  # any scene may have stars
            self.scene_renderer = SceneRenderer(self.ctx, profile)
        except Exception:
            self.ctx.release()
            raise
        self._output = self.ctx.texture((self.width, self.height), 4)
        self._fbo = self.ctx.framebuffer(color_attachments=[self._output])

    def __enter__(self) -> "Renderer":
        return self

    @property
    def device(self) -> str:
        """The GL renderer's name (e.g. llvmpipe), read in this renderer's context."""
        with self.ctx:
            return self.ctx.info.get("GL_RENDERER", "?")

    @property
    def notices(self) -> list[str]:
        """What this context cannot draw exactly, one line each (e.g. float32 deep zooms)."""
        return list(self.scene_renderer.notices)

    def sky_directions(self, view: View, precise: bool | None = None) -> np.ndarray:
        """The shader's sky direction at each pixel centre (see SceneRenderer.sky_directions)."""
        with self.ctx:
            return self.scene_renderer.sky_directions(view, self.width, self.height, precise)

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        self.ctx.release()

    def render_view(self, view: View) -> np.ndarray:
        """The view as an (H, W, 3) uint8 sRGB image; ``last_times`` says where its time went."""
        with self.ctx:  # several renderers may be alive: draw in this one's context
            self.scene_renderer.draw(view, self.width, self.height, self._fbo)
            start = time.perf_counter()
            image = read_rgb(self._fbo, self.width, self.height)
        self.last_times = dataclasses.replace(self.scene_renderer.last_times,
                                              readback_ms=1e3 * (time.perf_counter() - start))
        return image

    def render(self, scene: Scene) -> np.ndarray:
        """The scene as an (H, W, 3) uint8 sRGB image."""
        return self.render_view(View.from_scene(scene))

    def star_images(self, view: View):
        """The star images the GPU draws in this view (see SceneRenderer.star_images)."""
        with self.ctx:
            return self.scene_renderer.star_images(view, self.width, self.height)

    def render_linear(self, view: View) -> np.ndarray:
        """The frame's linear light (H, W, 3) float32, before exposure and tone mapping."""
        with self.ctx:
            self.scene_renderer.draw(view, self.width, self.height, linear=True)
            return self.scene_renderer.linear_light(self.width, self.height)


def render_scenes(scenes, size: tuple[int, int]) -> list[np.ndarray]:
    """The scenes rendered offscreen at ``size`` = (width, height), in one context (a worksheet's
    pictures, a lesson check's steps)."""
    with Renderer(*size) as renderer:
        return [renderer.render(scene) for scene in scenes]
