"""Issue 24 item 17: a field's refusal in the window's language, whole at 1024×768, the field
keeping what was typed ("1,5" in French, the decimal comma)."""

from __future__ import annotations

import pytest

from relviz.gui.i18n import install_translators

from gui_helpers import destroy_now


@pytest.fixture
def french(qapp):
    problem = install_translators(qapp, "fr")
    assert problem == "", problem
    yield
    install_translators(qapp, "en")


def shown_whole(label) -> bool:
    """Every character of the label laid out inside it and inside the window: its text wrapped at its
    width needs no more height than it has, and no line is wider than the label."""
    from PySide6.QtCore import QRect, Qt

    metrics = label.fontMetrics()
    room = label.contentsRect().width() - 2 * label.margin()
    flags = Qt.TextFlag.TextWordWrap if label.wordWrap() else Qt.TextFlag.TextSingleLine
    needed = metrics.boundingRect(QRect(0, 0, room, 1 << 16), flags, label.text())
    window = label.window()
    right = label.mapTo(window, label.rect().topRight()).x()
    return (needed.width() <= room and needed.height() <= label.contentsRect().height() - 2 * label.margin()
            and right <= window.width())


def test_a_refused_field_speaks_french_whole_at_1024x768_and_keeps_the_comma(qtbot, qapp, french, light_scene):
    from relviz.gui.app import style_application
    from relviz.gui.window import MainWindow

    style_application(qapp)
    window = MainWindow(light_scene)  # a static observer at r = 10
    window.resize(1024, 768)
    window.show()
    qtbot.waitExposed(window)
    control = window.observer_panel.motion.controls["observer.r"]
    control.line_edit.setText("1,5")
    control.line_edit.editingFinished.emit()
    qtbot.wait(100)  # the layout settles
    try:
        assert control.line_edit.text() == "1,5"  # as typed: not "1.5"
        assert window.model.scene.observer.r == 10.0  # refused, the scene kept
        for label in (control.error_label, window.message):
            text = label.text()
            assert "observateur statique" in text and "rien ne peut rester immobile" in text, text
            assert "static observer" not in text and "1,5" in text and "1.5" not in text, text
            assert label.isVisible() and shown_whole(label), (text, label.size())
        assert window.width() <= 1024
    finally:
        destroy_now(window)
