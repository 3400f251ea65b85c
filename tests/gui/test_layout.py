"""The window at projector sizes (1024×768, 1280×800) and at 1920×1080: no text cut off, a view as
large as the panels allow, panels that fold away.

Every visible button, label, group-box title, drop-down list and tab of every panel (each raised
in turn) is measured with its own font against the room its widget has: the text's width and
height for a button (its size hint is the text plus the style's frame), a label (a word-wrapped one
by heightForWidth), a list's shown entry (the lesson chooser ends a long title in "…" by design)
and a tab; the title's advance for a group box. A widget clipped by the widgets
around it counts as cut too, except inside a side panel's own scroll area (the panel scrolls); the
lesson's narration must show whole, with no scrolling, for every step of every lesson. The window
is measured in English and in French (its own words from relviz_fr.ts, lessons 00–03 from lessons/fr;
the other lessons' steps stay English in a French window).
"""

from __future__ import annotations

import pytest
from PySide6.QtCore import QPoint, QRect
from PySide6.QtWidgets import (QAbstractButton, QApplication, QComboBox, QDockWidget, QGroupBox, QLabel, QStyle,
                               QStyleOptionComboBox, QTabBar, QWidget)

from gui_helpers import destroy_now
from relviz.gui.i18n import install_translators
from relviz.gui.lesson_panel import ElidedComboBox, breakable, shipped_lesson, translated_lesson
from relviz.teaching.lessons import lesson_names

SIZES = ((1024, 768), (1280, 800), (1920, 1080))
LANGUAGES = ("en", "fr")


def lesson_in(name: str, language: str):
    """A shipped lesson as the panel shows it in ``language`` (English where it has no translation)."""
    return shipped_lesson(name) if language == "en" else translated_lesson(name, language)


def all_steps(language: str = "en"):
    return [(name, index, step) for name in lesson_names()
            for index, step in enumerate(lesson_in(name, language).steps)]


def longest_narration(language: str = "en") -> tuple[str, int]:
    name, index, _step = max(all_steps(language), key=lambda item: len(item[2].text))
    return name, index


@pytest.fixture
def speaking(qapp):
    """speaking(language): install the window's language for the windows built next; English again
    at the end (the other tests read English)."""
    def install(language: str) -> None:
        assert install_translators(qapp, language) == ""

    yield install
    install_translators(qapp, "en")


@pytest.fixture(params=LANGUAGES)
def language(request, speaking):
    """Each language in turn, installed before the test's windows are built."""
    speaking(request.param)
    return request.param


def clipped(widget: QWidget) -> bool:
    """Whether the widgets around it hide part of it (a side panel's own scroll area excepted)."""
    rect = widget.rect()
    child, parent = widget, widget.parentWidget()
    while parent is not None:
        rect = rect.translated(child.pos()).intersected(parent.rect())
        if parent.objectName() == "qt_scrollarea_viewport" and \
                parent.parentWidget().objectName() == "panelScroll":
            return False
        if rect.size() != widget.size():
            return True
        child, parent = parent, parent.parentWidget()
    return False


def showing(widget: QWidget, window, behind) -> bool:
    """Visible, and not in a panel behind the raised tab of its group."""
    if not widget.isVisible():
        return False
    while widget is not None:
        if widget in behind:
            return False
        widget = widget.parentWidget()
    return True


def cut_texts(window, behind=()) -> list[str]:
    """Each visible text that does not fit its widget, as 'kind "text": needs W×H, has W×H' (the
    panels ``behind`` the raised tabs are not looked at)."""
    found = []
    for widget in window.findChildren(QWidget):
        if not showing(widget, window, behind):
            continue
        fm = widget.fontMetrics()
        need = has = None
        if isinstance(widget, QLabel) and widget.text() and widget.pixmap().isNull():
            has = widget.contentsRect().size()
            if widget.wordWrap():
                need = (0, widget.heightForWidth(widget.width()) - (widget.height() - has.height()))
            else:
                box = fm.boundingRect(QRect(0, 0, 100_000, 100_000), int(widget.alignment()), widget.text())
                need = (box.width(), box.height())
            kind, text = "label", widget.text()
        elif isinstance(widget, QAbstractButton) and widget.text():
            has = widget.size()
            hint = widget.sizeHint()
            need = (min(hint.width(), fm.horizontalAdvance(widget.text()) + hint.width()
                        - fm.horizontalAdvance(widget.text())), fm.height())
            kind, text = type(widget).__name__, widget.text()
        elif isinstance(widget, QGroupBox) and widget.title():
            has = widget.contentsRect().size()
            need = (fm.horizontalAdvance(widget.title()) + 12, 0)
            kind, text = "group title", widget.title()
        elif isinstance(widget, QComboBox) and widget.currentText() and not isinstance(widget, ElidedComboBox):
            option = QStyleOptionComboBox()
            widget.initStyleOption(option)
            field = widget.style().subControlRect(QStyle.ComplexControl.CC_ComboBox, option,
                                                  QStyle.SubControl.SC_ComboBoxEditField, widget)
            has, need = field.size(), (fm.horizontalAdvance(widget.currentText()), fm.height())
            kind, text = "drop-down list", widget.currentText()
        elif isinstance(widget, QTabBar):
            space = widget.style().pixelMetric(QStyle.PixelMetric.PM_TabBarTabHSpace, None, widget)
            for index in range(widget.count()):
                if not widget.isTabVisible(index):  # e.g. the orbit plots, hidden in flat space
                    continue
                tab, text = widget.tabRect(index), widget.tabText(index)
                need = fm.horizontalAdvance(text) + space  # what QTabBar asks for an unelided tab
                if tab.width() < need or tab.left() < 0 or tab.right() >= widget.width():
                    found.append(f'tab "{text}": needs {need} px, has {tab.width()} from {tab.left()} '
                                 f'in {widget.width()}')
            continue
        else:
            continue
        if need[0] > has.width() or need[1] > has.height():
            found.append(f'{kind} "{text[:60]}": needs {need[0]}×{need[1]}, has {has.width()}×{has.height()}')
        elif clipped(widget):
            found.append(f'{kind} "{text[:60]}": clipped by the widgets around it')
    return found


@pytest.fixture
def sized_window(qtbot, qapp, light_scene):
    """A window of a given size (shown), and a way to open a lesson step in it."""
    from relviz.gui.app import style_application
    from relviz.gui.window import MainWindow

    style_application(qapp)
    windows = []

    def make(width: int, height: int):
        main = MainWindow(light_scene)
        qtbot.addWidget(main)
        main.resize(width, height)
        main.show()
        qtbot.waitExposed(main)
        qtbot.wait(200)  # the dock layout settles
        windows.append(main)
        return main

    yield make
    for main in windows:
        destroy_now(main)


def walk_panels(window) -> list[str]:
    """cut_texts with each panel raised in turn (tabbed panels hide each other)."""
    found = []
    for dock in window.findChildren(QDockWidget):
        name = dock.windowTitle()
        dock.raise_()
        QApplication.processEvents()
        behind = set(window.tabifiedDockWidgets(dock))
        found += [f"{name}: {problem}" for problem in cut_texts(window, behind)]
    return sorted(set(found))


@pytest.mark.parametrize("size", SIZES, ids=lambda size: f"{size[0]}x{size[1]}")
def test_no_text_is_cut_at_projector_sizes(language, sized_window, size):
    window = sized_window(*size)
    window.lesson_panel.set_language(language)
    cases = [longest_narration(language), ("01_special_relativity", 4), ("02_light_bending", 1),
             ("10_maximal_extension", 3)]
    for name, index in cases:
        window.lesson_panel.show_lesson(name, index)
        QApplication.processEvents()
        problems = walk_panels(window)
        assert problems == [], f"{name} step {index + 1} at {size}: " + "; ".join(problems)


@pytest.mark.parametrize("size", SIZES[:2], ids=lambda size: f"{size[0]}x{size[1]}")
def test_every_steps_narration_shows_whole_without_scrolling(language, sized_window, size):
    window = sized_window(*size)
    window.docks["Lesson"].raise_()
    panel = window.lesson_panel
    panel.set_language(language)
    panel.show_lesson(*longest_narration(language))
    QApplication.processEvents()
    area = panel.text.parentWidget()  # the scroll area's viewport
    too_long = []
    for name, index, step in all_steps(language):
        count = len(shipped_lesson(name).steps)
        panel.step_title.setText(breakable(panel.step_heading(index, count, step.title)))
        panel.text.setText(breakable(step.text))
        QApplication.processEvents()
        for label, room in ((panel.step_title, panel.step_title.width()), (panel.text, area.width())):
            if label.minimumSizeHint().width() > room:  # a word longer than the panel is wide
                too_long.append(f"{name} step {index + 1}: a word needs {label.minimumSizeHint().width()} px, "
                                f"has {room}")
        if panel.text.heightForWidth(area.width()) > area.height():
            too_long.append(f"{name} step {index + 1}: needs {panel.text.heightForWidth(area.width())} px, "
                            f"has {area.height()}")
    assert too_long == []


def test_the_view_gets_what_the_panels_leave_at_1024x768(sized_window):
    window = sized_window(1024, 768)
    view = window.viewport
    assert view.height() >= 0.8 * window.height()  # the panels take the side, not the height
    assert view.width() * view.height() >= 0.5 * window.width() * window.height()


def test_panels_fold_away_from_the_view_menu_and_the_view_grows(sized_window):
    window = sized_window(1280, 800)
    before = window.viewport.width()
    window.panels_action.trigger()  # F9: all panels away
    QApplication.processEvents()
    assert not any(dock.isVisible() for dock in window.docks.values())
    assert window.viewport.width() > before + 300
    window.panels_action.trigger()  # and back
    QApplication.processEvents()
    assert all(dock.toggleViewAction().isChecked() for dock in window.docks.values())
    assert window.viewport.width() == before
    view_menu = next(action.menu() for action in window.menuBar().actions() if action.text() == "&View")
    panels = next(action.menu() for action in view_menu.actions() if action.text() == "&Panels")
    lesson_toggle = window.docks["Lesson"].toggleViewAction()
    assert lesson_toggle in panels.actions()
    lesson_toggle.trigger()
    assert not window.docks["Lesson"].toggleViewAction().isChecked()


@pytest.mark.parametrize("size", [(1024, 768), (1280, 800)], ids=lambda size: f"{size[0]}x{size[1]}")
def test_the_spacetime_group_title_fits_in_the_effects_panel(language, sized_window, size):
    """The group's bold title, drawn past the group's left margin, ends inside the group and inside
    the part of the panel the dock shows; what the spacetime is goes on a wrapping line under it."""
    from PySide6.QtGui import QFontMetrics

    window = sized_window(*size)
    window.docks["Effects"].raise_()
    QApplication.processEvents()
    panel = window.effects_panel
    group = panel.spacetime
    font = group.font()
    font.setBold(True)
    title_end = group.mapTo(window, QPoint(6 + QFontMetrics(font).horizontalAdvance(group.title()) + 6, 0)).x()
    shown = panel.parentWidget()  # the scroll area's viewport
    assert title_end <= min(group.mapTo(window, QPoint(group.width(), 0)).x(),
                            shown.mapTo(window, QPoint(shown.width(), 0)).x()), group.title()
    assert panel.spacetime_kind.isVisible() and window.model.scene.spacetime.extension == "collapse"
    assert panel.spacetime_kind.text() == {"en": "Black hole from collapse",
                                           "fr": "Trou noir issu d'un effondrement"}[language]
