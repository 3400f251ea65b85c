"""What the GUI tests share besides fixtures: the light scene, closing a window at once, and frames as
arrays. A module with a name of its own (``from gui_helpers import …``): tests/render has a conftest
too, and ``from conftest import …`` finds whichever of the two the whole suite loaded last."""

from __future__ import annotations

import numpy as np

LIGHT_SCENE = {
    "observer": {"motion": "static", "r": 10.0},
    "camera": {"look": "hole", "fov": 90.0},
    "sky": {"background": "checkerboard", "stars": False},
    "render": {"supersample": 1},
}


def destroy_now(widget) -> None:
    """Close and delete a window at once, not at the end of the session (its GL context with it)."""
    from PySide6.QtCore import QCoreApplication, QEvent

    widget.close()
    widget.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)


def grab_view(viewport) -> np.ndarray:
    """The view as drawn now: (H, W, 3) uint8 from the view's framebuffer."""
    return image_array(viewport.grabFramebuffer())


def image_array(image) -> np.ndarray:
    """A QImage as an (H, W, 3) uint8 array."""
    from PySide6.QtGui import QImage

    image = image.convertToFormat(QImage.Format.Format_RGB888)
    width, height = image.width(), image.height()
    data = np.frombuffer(image.constBits(), dtype=np.uint8, count=image.bytesPerLine() * height)
    return data.reshape(height, image.bytesPerLine())[:, : width * 3].reshape(height, width, 3).copy()


def central_patch(image: np.ndarray, fraction: float = 0.05) -> np.ndarray:
    """The central square of an image, ``fraction`` of its width on each side of the centre."""
    height, width = image.shape[:2]
    half = max(1, int(width * fraction))
    return image[height // 2 - half: height // 2 + half, width // 2 - half: width // 2 + half]
