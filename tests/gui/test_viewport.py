"""The live view: switches change the picture as they should, the mouse and keys move the camera,
the readout under the cursor names where the light comes from, and resizing redraws at the new size."""

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtGui import QWheelEvent
from PySide6.QtWidgets import QApplication


def mean_brightness(patch):
    return float(patch.astype(float).mean())


def test_lensing_off_removes_the_black_silhouette(window, grab, centre):
    with_hole = centre(grab(window.viewport))
    window.effects_panel.switches["lensing"].check_box.click()
    assert window.model.scene.effects.lensing is False
    without = centre(grab(window.viewport))
    assert mean_brightness(with_hole) < 3.0 < 40.0 < mean_brightness(without)


def test_doppler_on_turns_the_sky_ahead_blue(window, grab, centre):
    window.model.update({"spacetime.mass": 0.0, "observer.motion": "uniform", "observer.speed": 0.6,
                         "camera.look": "forward", "effects.doppler": False, "effects.intensity": False})
    unshifted = centre(grab(window.viewport)).astype(float).mean(axis=(0, 1))
    window.effects_panel.switches["doppler"].check_box.click()
    shifted = centre(grab(window.viewport)).astype(float).mean(axis=(0, 1))
    blueness = lambda rgb: rgb[2] - rgb[0]  # noqa: E731
    assert blueness(shifted) > blueness(unshifted) + 20.0


def test_drag_looks_around_and_clamps_the_pitch(qtbot, window, grab):
    viewport = window.viewport
    before = grab(viewport)
    fov, width = window.model.scene.camera.fov, viewport.width()
    qtbot.mousePress(viewport, Qt.MouseButton.LeftButton, pos=QPoint(100, 100))
    qtbot.mouseMove(viewport, QPoint(140, 100))
    qtbot.mouseRelease(viewport, Qt.MouseButton.LeftButton, pos=QPoint(140, 100))
    camera = window.model.scene.camera
    assert camera.yaw == pytest.approx(-40 * fov / width) and camera.pitch == 0.0
    assert np.abs(grab(viewport).astype(int) - before).mean() > 5.0
    qtbot.mousePress(viewport, Qt.MouseButton.LeftButton, pos=QPoint(100, 10))
    qtbot.mouseMove(viewport, QPoint(100, 10 + 50 * width))  # far past straight up
    qtbot.mouseRelease(viewport, Qt.MouseButton.LeftButton, pos=QPoint(100, 10 + 50 * width))
    assert window.model.scene.camera.pitch == 90.0


def wheel(widget, steps):
    centre = QPointF(widget.width() / 2, widget.height() / 2)
    event = QWheelEvent(centre, widget.mapToGlobal(centre), QPoint(0, 0), QPoint(0, 120 * steps),
                        Qt.MouseButton.NoButton, Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase,
                        False)
    QApplication.sendEvent(widget, event)


def test_wheel_zooms_and_the_silhouette_grows(window, grab):
    dark = lambda image: float((image.max(axis=2) < 8).mean())  # noqa: E731
    wide = dark(grab(window.viewport))
    wheel(window.viewport, 3)
    assert window.model.scene.camera.fov == pytest.approx(90.0 / 1.15 ** 3)
    assert dark(grab(window.viewport)) > 1.3 * wide
    wheel(window.viewport, -100)
    assert window.model.scene.camera.fov == 359.0  # the stereographic limit, not beyond


def test_keys_choose_the_named_views(qtbot, window):
    window.model.update({"observer.motion": "circular", "observer.r": 8.0, "camera.yaw": 30.0})
    window.activateWindow()
    for key, look in ((Qt.Key.Key_F, "forward"), (Qt.Key.Key_B, "backward"), (Qt.Key.Key_A, "away"),
                      (Qt.Key.Key_S, "up"), (Qt.Key.Key_S, "down"), (Qt.Key.Key_H, "hole")):  # S: across the orbit
        qtbot.keyClick(window.viewport, key)
        assert (window.model.scene.camera.look, window.model.scene.camera.yaw) == (look, 0.0)
    window.model.update({"observer.motion": "free-fall", "observer.r": 8.0, "camera.yaw": 30.0})
    for key, look in ((Qt.Key.Key_S, "right"), (Qt.Key.Key_S, "left")):  # falling in: the motion's right
        qtbot.keyClick(window.viewport, key)
        assert (window.model.scene.camera.look, window.model.scene.camera.yaw) == (look, 0.0)


def test_readout_names_the_origin_of_the_ray_under_the_cursor(qtbot, window):
    viewport = window.viewport
    at_centre = viewport.probe(viewport.width() / 2, viewport.height() / 2)
    assert at_centre.origin == "horizon" and at_centre.image_order == -1
    qtbot.mouseMove(viewport, QPoint(3, 3))
    assert "from our sky" in window.readout.text() and "1 + z = 0.8944" in window.readout.text()
    corner = viewport.probe(3, 3)
    assert corner.origin == "sky" and corner.image_order == 0
    assert corner.one_plus_z == pytest.approx(np.sqrt(1 - 2 / 10))  # static at r = 10: gravitational only
    assert window.plots.deflection.cursor_line.value() == pytest.approx(corner.look_angle_deg)
    window.model.update({"spacetime.extension": "maximal", "observer.motion": "free-fall", "observer.r": 1.0})
    qtbot.mouseMove(viewport, QPoint(viewport.width() // 2, viewport.height() // 2))
    assert window.readout.text().startswith("from the other universe")  # inside, looking down: region III


def test_a_change_draws_a_preview_then_the_full_quality(qtbot, window):
    frames = []
    window.viewport.frame_drawn.connect(frames.append)
    window.model.update({"render.supersample": 2, "camera.yaw": 10.0})
    qtbot.waitUntil(lambda: bool(frames) and frames[-1].full_quality, timeout=30000)
    assert not frames[0].full_quality


def test_resizing_redraws_at_the_new_size(qtbot, window, grab):
    window.resize(window.width() + 160, window.height() + 90)
    qtbot.waitUntil(lambda: grab(window.viewport).shape[:2] == window.viewport.device_size()[::-1],
                    timeout=30000)
    image = grab(window.viewport)
    assert image.shape[1] == window.viewport.device_size()[0] and image.max() > 100
    edges = np.concatenate([image[0], image[-1], image[:, 0], image[:, -1]])  # the sky all round the hole
    assert (edges.max(axis=1) > 0).all()  # drawn over the whole new size, not the old one


def test_preview_resolution_follows_the_time_budget():
    from relviz.gui.viewport import MIN_PREVIEW_SCALE, PREVIEW_BUDGET_MS, adapted_scale

    assert adapted_scale(1.0, PREVIEW_BUDGET_MS) == 1.0
    assert adapted_scale(1.0, 4 * PREVIEW_BUDGET_MS) == pytest.approx(0.5 ** 0.5)  # halfway to 1/2
    assert adapted_scale(0.6, 100 * PREVIEW_BUDGET_MS) == MIN_PREVIEW_SCALE
    assert adapted_scale(0.6, 0.01 * PREVIEW_BUDGET_MS) == 1.0


def test_a_scaled_preview_is_the_same_view_coarser(qtbot, window, grab):
    full = grab(window.viewport).astype(float)
    frames = []
    window.viewport.frame_drawn.connect(frames.append)
    window.viewport.preview_scale = 0.5
    window.model.set("camera.roll", 0.0001)  # a change: the next frame is a preview
    preview = grab(window.viewport).astype(float)
    assert frames[0].scale == 0.5 and not frames[0].full_quality
    assert preview.shape == full.shape and 0.0 < np.abs(preview - full).mean() < 12.0


def test_the_native_view_window_takes_the_drag_the_wheel_and_the_look_keys(qtbot, window):
    """The view is a native OpenGL window inside the Viewport widget: the mouse and the keys reach
    that window from the window system, not the widget, and must move the camera all the same."""
    surface = window.viewport.surface
    window.model.update({"observer.motion": "circular", "observer.r": 8.0})
    fov, width = window.model.scene.camera.fov, window.viewport.width()
    qtbot.mousePress(surface, Qt.MouseButton.LeftButton, pos=QPoint(100, 100))
    qtbot.mouseMove(surface, QPoint(140, 100))
    qtbot.mouseRelease(surface, Qt.MouseButton.LeftButton, pos=QPoint(140, 100))
    assert window.model.scene.camera.yaw == pytest.approx(-40 * fov / width)
    wheel(surface, 2)
    assert window.model.scene.camera.fov == pytest.approx(fov / 1.15 ** 2)
    window.activateWindow()
    window.viewport.setFocus()
    qtbot.waitUntil(lambda: QApplication.focusWindow() is surface, timeout=5000)
    for key, look in ((Qt.Key.Key_F, "forward"), (Qt.Key.Key_S, "up"), (Qt.Key.Key_H, "hole")):
        qtbot.keyClick(surface, key)
        assert (window.model.scene.camera.look, window.model.scene.camera.yaw) == (look, 0.0)


def test_the_preview_draws_the_scenes_own_stars_at_one_sample(qtbot, window):
    """Issue 9: the moving preview cut the stars to V 5; it keeps the scene's own stars now and only
    drops the supersampling (the resolution drops only on a machine too slow for the budget)."""
    from relviz.gui.viewport import preview_scene

    window.model.update({"sky.stars": True, "sky.star_magnitude_limit": 7.5, "render.supersample": 3})
    preview = preview_scene(window.model.scene)
    assert (preview.sky.stars, preview.sky.star_magnitude_limit, preview.render.supersample) == (True, 7.5, 1)
    frames = []
    window.viewport.frame_drawn.connect(frames.append)
    window.model.set("camera.yaw", 5.0)
    qtbot.waitUntil(lambda: bool(frames) and frames[-1].full_quality, timeout=60000)
    assert not frames[0].full_quality and frames[0].star_limit == 7.5 == frames[-1].star_limit
    window.model.set("sky.stars", False)
    qtbot.waitUntil(lambda: frames[-1].star_limit is None, timeout=60000)
