"""Text that comes from a file (a scene key in a shared PNG, a typed value) shows in the window as
the characters it is: Qt labels would read `<img …>` and `<h1>…</h1><!--` as markup, drawing a
local image that pushes the window off the screen, or hiding the real error behind a heading."""

import json

import numpy as np
import pytest
from PIL import Image, PngImagePlugin

from relviz.render.png import SCENE_KEY


def shared_png(path, scene, key: str) -> None:
    """A PNG whose scene carries a key someone chose: relviz refuses it, quoting the key."""
    scene = json.loads(scene.to_json())
    scene["observer"][key] = 1.0
    info = PngImagePlugin.PngInfo()
    info.add_itxt(SCENE_KEY, json.dumps(scene))
    Image.new("RGB", (8, 8)).save(path, pnginfo=info)


def plain_twin(label):
    """A plain-text label with the same text, font and margin, measured as Qt measures ``label``
    (a Turkish locale shapes "fi" without its ligature, so a bare horizontalAdvance can differ by a pixel)."""
    from PySide6.QtCore import Qt
    from PySide6.QtWidgets import QLabel

    twin = QLabel(label.text())
    twin.setTextFormat(Qt.TextFormat.PlainText)
    twin.setFont(label.font())
    twin.setMargin(label.margin())
    twin.setStyleSheet(label.styleSheet())
    twin.setWordWrap(label.wordWrap())
    return twin


@pytest.mark.parametrize("markup", ["<img src='{picture}' width=3000 height=3000>", "<h1>Opened fine.</h1><!--"])
def test_a_key_from_a_shared_png_shows_as_its_characters_in_the_status_bar(window, qtbot, tmp_path, light_scene,
                                                                             markup):
    picture = tmp_path / "local.png"
    Image.fromarray(np.full((64, 64, 3), 255, np.uint8)).save(picture)
    key = markup.format(picture=picture)
    shared_png(tmp_path / "shared.png", light_scene, key)
    size = window.size()
    assert window.open_scene(tmp_path / "shared.png") is False
    qtbot.wait(50)  # the layout settles
    label = window.message
    assert key in label.text() and "unknown key" in label.text()
    line, width = label.fontMetrics().height(), label.width()
    high = label.heightForWidth(width)  # the status line wraps a long message (issue 24 item 17): never cut
    assert high < 8 * line  # lines of text: no 3000-pixel image, no heading
    assert high == plain_twin(label).heightForWidth(width)  # laid out as its characters, all of them
    assert window.size() == size


def test_a_refused_typed_value_shows_as_its_characters_under_its_control(window):
    control = window.observer_panel.motion.controls["observer.r"]
    control.line_edit.setText("<h1>12</h1>")
    control.line_edit.editingFinished.emit()
    assert "<h1>12</h1>" in control.error_label.text()
    assert control.error_label.sizeHint().height() < 3 * control.error_label.fontMetrics().height()
