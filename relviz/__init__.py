"""relviz: see what an observer really sees near a Schwarzschild black hole.

The physics core (:mod:`relviz.physics`) is pure numpy/scipy. Rendering
(:mod:`relviz.render`) turns a :class:`Scene` into pixels with moderngl,
headless or in the window (:mod:`relviz.gui`).

From a notebook::

    import relviz
    image = relviz.Renderer(640, 480).render(relviz.Scene())   # (480, 640, 3) uint8 sRGB

The names below are imported on first use, so ``import relviz.physics`` loads neither Qt nor
OpenGL, and ``import relviz`` stays cheap.
"""

import importlib

__version__ = "0.1.0"

_LAZY = {
    "Scene": "relviz.scene",
    "SceneError": "relviz.scene",
    "Renderer": "relviz.render.gl",
    "View": "relviz.view",
    "Lesson": "relviz.teaching.lessons",
    "load_lesson": "relviz.teaching.lessons",
    "lesson_names": "relviz.teaching.lessons",
    "write_png": "relviz.render.png",
    "read_png_scene": "relviz.render.png",
    "effect_panel": "relviz.render.panel",
    "sky_azimuth": "relviz.physics.rays",
    "critical_look_angles": "relviz.physics.rays",
}
"""Public name -> the module that defines it."""

__all__ = ["__version__", *_LAZY]


def __getattr__(name: str):
    """Import a public name from its module on first use (PEP 562)."""
    if name not in _LAZY:
        raise AttributeError(f"module 'relviz' has no attribute {name!r}")
    value = getattr(importlib.import_module(_LAZY[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
