"""Help ▸ About relviz: the version, and the third-party notices relviz ships as its details."""

from __future__ import annotations

from relviz import __version__
from relviz.resources import NOTICES, notices_text


def test_about_shows_the_version_and_the_third_party_notices(window):
    box = window.about_box()
    assert __version__ in box.text()
    assert box.detailedText() == notices_text() == NOTICES.read_text(encoding="utf-8")
    assert "d3-celestial" in box.detailedText() and "Mellinger" in box.detailedText()
    box.deleteLater()


def test_the_window_has_relvizs_icon(window):
    from relviz.gui.app import APP_ICON

    assert APP_ICON.is_file()
    icon = window.windowIcon()
    assert not icon.isNull()
    assert not icon.pixmap(16, 16).isNull() and icon.pixmap(256, 256).width() == 256
    assert __version__ in window.about_text()
