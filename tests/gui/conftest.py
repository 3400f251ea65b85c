"""The GUI tests run with pytest-qt on a real display (xvfb-run); without one they are skipped.

The window is small and its scenes light (checkerboard, no stars, one sample per pixel) so that the
whole suite stays quick on a 2-core machine with software OpenGL.
"""

from __future__ import annotations

import os

import pytest

from gui_helpers import LIGHT_SCENE, central_patch, destroy_now, grab_view, image_array

HAS_DISPLAY = bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
OFFSCREEN = os.environ.get("QT_QPA_PLATFORM", "") in ("offscreen", "minimal")
SKIP_REASON = ("the GUI tests need a display (run them under xvfb-run -a -s '-screen 0 1920x1080x24')"
               if not HAS_DISPLAY else "the view's OpenGL window does not draw with QT_QPA_PLATFORM=offscreen")

if HAS_DISPLAY and not OFFSCREEN:
    from relviz.gui.app import configure_opengl

    configure_opengl()  # before pytest-qt creates the QApplication


def pytest_collection_modifyitems(config, items):
    if HAS_DISPLAY and not OFFSCREEN:
        return
    here = os.path.dirname(__file__)
    for item in items:
        if str(item.fspath).startswith(here):
            item.add_marker(pytest.mark.skip(reason=SKIP_REASON))


@pytest.fixture(autouse=True)
def settings_folder(tmp_path_factory):
    """The window's settings (a student's progress) in a fresh folder of its own for each test."""
    from PySide6.QtCore import QSettings

    folder = tmp_path_factory.mktemp("settings")
    QSettings.setDefaultFormat(QSettings.Format.IniFormat)
    QSettings.setPath(QSettings.Format.IniFormat, QSettings.Scope.UserScope, str(folder))
    return folder


@pytest.fixture
def light_scene():
    from relviz.scene import Scene

    return Scene.from_dict(LIGHT_SCENE)


@pytest.fixture
def window(qtbot, qapp, light_scene):
    """The main window at a small size on a light scene, shown, after its first frame."""
    from relviz.gui.app import style_application
    from relviz.gui.window import MainWindow

    style_application(qapp)
    main = MainWindow(light_scene)
    qtbot.addWidget(main)
    frames = []
    failures = []
    main.viewport.frame_drawn.connect(frames.append)
    main.viewport.gl_failed.connect(failures.append)
    main.resize(1100, 720)
    main.show()
    qtbot.waitExposed(main)
    qtbot.waitUntil(lambda: bool(frames or failures), timeout=60000)
    if failures:
        pytest.skip(failures[0])
    yield main
    destroy_now(main)


@pytest.fixture
def grab():
    return grab_view


@pytest.fixture
def as_array():
    return image_array


@pytest.fixture
def centre():
    return central_patch
