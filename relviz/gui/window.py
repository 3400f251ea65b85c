"""The main window: the live view with the ray under the cursor, the panels (lesson, effects,
observer, camera, plots) in docks that fold away (View ▸ Panels), the File menu (open a scene from
TOML or a relviz PNG, save it, export the view or an effect panel) and the presentation mode.

Layout: on a screen narrower than WIDE_WINDOW the panels are tabs of one column on the right (the
lesson raised), so that the view keeps the full height; on a wider one the effects and the observer
(with the camera below it) are tabs on the left and the lesson sits above the plots on the right.

Presentation (View ▸ Present, F5, ``relviz gui --present``): the view alone, full screen, with the
step's title and short caption over it (at most a quarter of the view, away from what the step
labels) and the effect strip (C toggles both); PageDown, → and Space go to the next step, PageUp and
← to the previous one; B blanks the screen; Esc leaves. The view's keys (VIEW_KEYS: play, the
effects, divide, labels, text size, restart) and the look keys but B work the same in both modes."""

from __future__ import annotations

import collections
import time
from html import escape
from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QRect, QSize, Qt, QTimer
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import (
    QApplication,
    QDialog,
    QDialogButtonBox,
    QDockWidget,
    QFileDialog,
    QFormLayout,
    QLabel,
    QMainWindow,
    QMessageBox,
    QScrollArea,
    QSpinBox,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from relviz import __version__
from relviz.teaching.glossary import keep_together
from relviz.gui.editor import EditorPanel
from relviz.gui.effects_panel import EFFECT_NAMES, EffectsPanel, active_effects, effect_name
from relviz.gui.i18n import number, refusal_text, translate
from relviz.gui.lesson_panel import LessonPanel
from relviz.gui.model import SceneModel, one_line
from relviz.gui.observer_panel import CameraPanel, ObserverPanel
from relviz.gui.player import Player
from relviz.gui.plots import PlotsPanel
from relviz.gui.readout import RayReadout, heads_up_text
from relviz.gui.viewport import LOOK_SHORTCUTS, LOOK_SIDEWAYS, Frame, Viewport
from relviz.sky.labels import view_labels
from relviz.render.panel import DEFAULT_COLUMNS, compared_effect, effect_panel
from relviz.render.png import read_png_scene, write_png
from relviz.scene import EFFECT_ORDER, Scene, SceneError
from relviz.teaching.lessons import Lesson, LessonError, translated

MESSAGE_MS = 10000
FRAME_RATE_WINDOW_S = 2.0
MIN_FRAMES_FOR_RATE = 5
FRAME_LINE_INTERVAL_S = 0.25
WIDE_WINDOW = 1600  # from this width the panels take both sides of the view
SIDE_FRACTION, SIDE_MIN, SIDE_MAX = 0.33, 330, 440  # a column of panels: a third of the width
CAPTION_MARGIN = 24
CAPTION_MAX_SHARE = 0.25  # of the view's area: the presenting caption never covers more
CAPTION_NARROW = 0.45  # of the view's width: a caption kept off what the step labels at both edges
QUESTION_MAX_SHARE = 0.45  # ... and a prediction's question and choices, which the class reads to vote
TYPED_STEP_MS = 2000  # a step number's digits count toward Enter for this long after the last
MIN_CAPTION_SCALE = 0.5  # the caption's text shrinks to this to keep off what the step labels
CAPTION_POINTS = (22.0, 17.0)  # the caption's title and text at text scale 1
HELP_WIDTH, HELP_MARGIN, HELP_SCREEN_SHARE = 640, 8, 0.85  # Help ▸ Mouse and keys: px, px, of the screen's height
TEXT_SCALES = (0.7, 0.85, 1.0, 1.2, 1.45, 1.75, 2.1)  # Ctrl − / Ctrl + step through these
PANEL_TEXT_STYLE = "QLabel#stepTitle, QLabel#lessonText {{ font-size: {points:.1f}pt; }}"
PANEL_TEXT_POINTS = 14.0  # the lesson panel's text at scale 1 (app.STYLE_SHEET)
# The view's keys, presenting or not: (what it does, keys, MainWindow method, argument); the words
# are translated where shown (key_words), the keys are the same letters in every language
VIEW_KEYS = ((QT_TRANSLATE_NOOP("MainWindow", "Play / pause the step's animation (proper time where it has none)"),
              ("P",), "toggle_play", None),
             *((QT_TRANSLATE_NOOP("MainWindow", "{effect} on / off"), (str(position),), "toggle_effect", name)
               for position, name in enumerate(EFFECT_ORDER, start=1)),
             (QT_TRANSLATE_NOOP("MainWindow", "All effects off"), ("0",), "all_effects_off", None),
             (QT_TRANSLATE_NOOP("MainWindow", "Next effect"), ("N",), "next_effect", None),
             (QT_TRANSLATE_NOOP("MainWindow", "Divide the view: without / with the effect the step compares"), ("D",),
              "toggle_divided", None),
             (QT_TRANSLATE_NOOP("MainWindow", "Labels: names at each image, silhouette, Einstein ring, angle scale"),
              ("L",), "toggle_labels", None),
             (QT_TRANSLATE_NOOP("MainWindow", "Larger caption and panel text"), ("Ctrl++", "Ctrl+="), "scale_text", 1),
             (QT_TRANSLATE_NOOP("MainWindow", "Smaller caption and panel text"), ("Ctrl+-",), "scale_text", -1),
             (QT_TRANSLATE_NOOP("MainWindow", "Restart the step"), ("R",), "restart_step", None),
             (QT_TRANSLATE_NOOP("MainWindow", "Heads-up line on / off: r, proper time τ and speed"), ("I",),
              "toggle_heads_up", None))
PRESENT_KEYS = ((QT_TRANSLATE_NOOP("MainWindow", "Next step (on a prediction: the answer first)"),
                 ("PgDown", "Right", "Space"), "next_step"),
                (QT_TRANSLATE_NOOP("MainWindow", "Previous step"), ("PgUp", "Left"), "previous_step"),
                (QT_TRANSLATE_NOOP("MainWindow", "First step"), ("Home",), "first_step"),
                (QT_TRANSLATE_NOOP("MainWindow", "Last step"), ("End",), "last_step"),
                (QT_TRANSLATE_NOOP("MainWindow", "Go to step N: its number, then Enter"), ("Return", "Enter"),
                 "go_to_typed_step"),
                (QT_TRANSLATE_NOOP("MainWindow", "Caption and effect strip on / off"), ("C",), "toggle_caption"),
                (QT_TRANSLATE_NOOP("MainWindow", "Blank screen"), ("B",), "toggle_blank"),
                (QT_TRANSLATE_NOOP("MainWindow", "Leave the presentation"), ("Esc",), "leave_presenting"))
BLANK_KEY = "B"  # looks backward, except while presenting, where it blanks the screen
WINDOW_KEYS = ((QT_TRANSLATE_NOOP("MainWindow", "Play / pause proper time (while presenting: the next step)"),
                ("Space",)),
               (QT_TRANSLATE_NOOP("MainWindow", "Hide / show the panels"), ("F9",)),
               (QT_TRANSLATE_NOOP("MainWindow", "Present"), ("F5",)),
               (QT_TRANSLATE_NOOP("MainWindow", "Presenter's notes: the step's full text in a window"),
                ("Ctrl+N",)))  # for Help


def key_words(text: str, argument=None) -> str:
    """A key table's words in the window's language; an effect's key names the effect."""
    words = translate("MainWindow", text)
    return words.format(effect=effect_name(argument)) if argument in EFFECT_NAMES else words


def key_name(key: str) -> str:
    """A key as the window's language names it ("Space" → "Espace"; letters stay letters)."""
    return QKeySequence(key).toString(QKeySequence.SequenceFormat.NativeText)


def keys_help() -> str:
    """Help ▸ Mouse and keys: the mouse, the look keys, the view's keys and the presenting keys, from
    the tables the window's shortcuts are made of, in the window's language."""
    def rows(entries) -> str:
        return "".join(f"<tr><td><b>{' / '.join(escape(key_name(key)) for key in keys)}</b></td>"
                       f"<td>{escape(text)}</td></tr>" for text, keys in entries)

    looks = [(translate("Viewport", text), (key,)) for key, text in (*(s[:2] for s in LOOK_SHORTCUTS), LOOK_SIDEWAYS)]
    mouse = translate("MainWindow", "<b>Mouse</b>: drag the view to look around; the wheel zooms (field of view). "
                                    "The line under the view tells where the ray under the cursor comes from.")
    presenting = translate("MainWindow", "<b>Presenting</b> (F5); the keys above still work, but B:")
    return (f"<p>{mouse}</p><table cellpadding='2'>{rows(looks)}"
            f"{rows((key_words(text), keys) for text, keys in WINDOW_KEYS)}"
            f"{rows((key_words(text, argument), keys) for text, keys, _slot, argument in VIEW_KEYS)}</table>"
            f"<p>{presenting}</p>"
            f"<table cellpadding='2'>{rows((key_words(text), keys) for text, keys, _slot in PRESENT_KEYS)}</table>")


def read_scene(path: str | Path) -> Scene:
    """A scene from a TOML file or from a PNG that relviz wrote."""
    return read_png_scene(path) if Path(path).suffix.lower() == ".png" else Scene.from_toml(path)


def is_lesson_file(path: str | Path) -> bool:
    """Whether a file reads as a lesson (TOML with [[step]] tables) rather than a scene."""
    from relviz.scene import io as scene_io

    if Path(path).suffix.lower() != ".toml":
        return False
    try:
        return "step" in scene_io.parse_toml(scene_io.read_text(path))
    except SceneError:
        return False


class FrameRate:
    """Frames per second over the last FRAME_RATE_WINDOW_S seconds of paints."""

    def __init__(self):
        self._times: collections.deque[float] = collections.deque()

    def add(self, when: float) -> float | None:
        """Count a frame drawn at ``when``; the rate, or None while too few frames came to tell."""
        self._times.append(when)
        while self._times[0] < when - FRAME_RATE_WINDOW_S:
            self._times.popleft()
        span = self._times[-1] - self._times[0]
        return (len(self._times) - 1) / span if len(self._times) >= MIN_FRAMES_FOR_RATE else None


class PanelExportDialog(QDialog):
    """Asks the size of each view and the number of columns of an effect panel."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Export effect panel"))
        self.view_width, self.view_height, self.columns = QSpinBox(), QSpinBox(), QSpinBox()
        for box, low, high, value in ((self.view_width, 16, 4096, 480), (self.view_height, 16, 4096, 360),
                                      (self.columns, 1, 7, DEFAULT_COLUMNS)):
            box.setRange(low, high)
            box.setValue(value)
        form = QFormLayout(self)
        explanation = QLabel(self.tr("The view with the effects added one at a time, in teaching order."))
        explanation.setWordWrap(True)
        form.addRow(explanation)
        form.addRow(self.tr("width of each view (px)"), self.view_width)
        form.addRow(self.tr("height of each view (px)"), self.view_height)
        form.addRow(self.tr("columns"), self.columns)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)


class KeysHelp(QDialog):
    """Help ▸ Mouse and keys (keys_help) in a window no taller than the screen leaves: it scrolls
    where the list is longer (a 1024×768 projector)."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Mouse and keys"))
        self.text = QLabel(keys_help())
        self.text.setTextFormat(Qt.TextFormat.RichText)
        self.text.setWordWrap(True)
        self.text.setContentsMargins(*(HELP_MARGIN,) * 4)
        self.area = QScrollArea()
        self.area.setWidgetResizable(True)
        self.area.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self.area.setFrameShape(QScrollArea.Shape.NoFrame)
        self.area.setWidget(self.text)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(self.area, stretch=1)
        layout.addWidget(buttons)
        screen = (parent.screen() if parent is not None else QApplication.primaryScreen()).availableGeometry()
        self.resize(self.fitting_size(screen.size()))

    def fitting_size(self, screen: QSize) -> QSize:
        """HELP_WIDTH wide (or the screen's width) and as high as the text, at most HELP_SCREEN_SHARE
        of the screen's height."""
        width = min(HELP_WIDTH, screen.width())
        scroll_bar = self.area.verticalScrollBar().sizeHint().width()
        chrome = self.sizeHint().height() - self.area.sizeHint().height()
        height = self.text.heightForWidth(width - scroll_bar - 2 * self.layout().contentsMargins().left()) + chrome
        return QSize(width, min(height, int(HELP_SCREEN_SHARE * screen.height())))


class PresenterNotes(QDialog):
    """The presenter's notes (View ▸ Presenter's notes, Ctrl+N): the step's title, full narration and
    teacher note in a window of their own, for a second screen or a laptop while the projector shows
    the view (the teacher note never reaches the projected view or the student's text)."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Presenter's notes"))
        self.setModal(False)
        self.title, self.text, self.teacher = QLabel(), QLabel(), QLabel()
        self.title.setObjectName("stepTitle")
        self.text.setObjectName("lessonText")
        self.teacher.setObjectName("teacherNote")
        for label in (self.title, self.text, self.teacher):
            label.setTextFormat(Qt.TextFormat.PlainText)  # lesson text is not markup
            label.setWordWrap(True)
        self.text.setAlignment(Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignLeft)
        layout = QVBoxLayout(self)
        layout.addWidget(self.title)
        layout.addWidget(self.text, stretch=1)
        layout.addWidget(self.teacher)
        self.resize(560, 420)

    def show_step(self, title: str, text: str, teacher: str = "") -> None:
        self.title.setText(title)
        self.text.setText(text)
        self.teacher.setText(self.tr("Teacher: {note}").format(note=teacher) if teacher else "")


def _dock(name: str, title: str, widget: QWidget, parent: QWidget, scrolling: bool = False) -> QDockWidget:
    """A panel's dock: ``name`` (English, its object name: saved layouts and tests find it by it) and
    ``title`` (in the window's language)."""
    dock = QDockWidget(title, parent)
    dock.setObjectName(name)
    dock.setFeatures(QDockWidget.DockWidgetFeature.DockWidgetMovable
                     | QDockWidget.DockWidgetFeature.DockWidgetFloatable
                     | QDockWidget.DockWidgetFeature.DockWidgetClosable)
    if scrolling:
        area = QScrollArea()
        area.setObjectName("panelScroll")  # a panel taller than its dock scrolls
        area.setWidgetResizable(True)
        area.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        area.setFrameShape(QScrollArea.Shape.NoFrame)
        area.setWidget(widget)
        area.setMinimumWidth(widget.minimumSizeHint().width() + area.verticalScrollBar().sizeHint().width() + 2)
        widget = area
    dock.setWidget(widget)
    return dock


LONGEST_READOUT = RayReadout("sky", 12, 10.0, 10.0, 10.0, 1000.0, 180.0, 360.0, 10.0, False,
                             180.0, 180.0).text()  # every field there, each at its widest


class ViewArea(QWidget):
    """The view with the ray line under it, and the presentation's caption and blank screen over it."""

    def __init__(self, viewport: Viewport, readout: QLabel, parent=None):
        super().__init__(parent)
        self.viewport, self.readout = viewport, readout
        self.layout_ = QVBoxLayout(self)
        self.layout_.setContentsMargins(4, 4, 4, 4)
        self.layout_.addWidget(viewport, stretch=1)
        self.layout_.addWidget(readout)
        self.caption = QLabel(self)
        self.caption.setObjectName("presentCaption")
        self.caption.setWordWrap(True)
        self.caption.setTextFormat(Qt.TextFormat.RichText)
        self.caption.hide()
        self._caption_parts = ("", "", 1.0)
        self._caption_lines: tuple[str, ...] = ()
        self.avoid: list[tuple[float, float]] = []  # what the step labels: the caption keeps off it
        self.refresh = None  # called on a resize to set avoid again and place the caption (or none)
        self.blank = QWidget(self)
        self.blank.setObjectName("presentBlank")
        self.blank.setStyleSheet("background: black;")
        self.blank.hide()

    def set_presenting(self, presenting: bool) -> None:
        """No margins and no ray line while presenting: the view fills the area."""
        margin = 0 if presenting else 4
        self.layout_.setContentsMargins(margin, margin, margin, margin)
        self.readout.setVisible(not presenting)

    def set_caption(self, title: str, text: str, scale: float, lines: tuple[str, ...] = ()) -> None:
        """The caption's title and text, at a text scale (1: CAPTION_POINTS); ``lines`` below them
        (a prediction's choices) let it cover up to QUESTION_MAX_SHARE of the view."""
        self._caption_parts = (title, text, scale)
        self._caption_lines = lines

    def _caption_html(self, scale: float) -> str:
        title, text, _ = self._caption_parts
        title_points, text_points = (points * scale for points in CAPTION_POINTS)
        # kept together as the narration is: "1 + z", "3.1 M" and French "mot :" never break
        html = (f"<p style='font-size:{title_points:.1f}pt; font-weight:bold; color:#ffd24a'>"
                f"{keep_together(escape(title))}</p>")
        html += f"<p style='font-size:{text_points:.1f}pt'>{keep_together(escape(text))}</p>" if text else ""
        return html + "".join(f"<p style='font-size:{text_points:.1f}pt; margin-left:12px'>"
                              f"{keep_together(escape(line))}</p>" for line in self._caption_lines)

    def place_overlays(self) -> None:
        """The caption along the bottom of the view, or its top where the bottom would cover one of
        the points ``avoid`` (view's logical px), as high as its text; where both would, a narrower
        caption (CAPTION_NARROW of the width) at the left or right of either edge; its text at the
        chosen scale, or smaller where it would cover more than CAPTION_MAX_SHARE of the view or,
        everywhere, one of the points (down to MIN_CAPTION_SCALE; then the full-width side covering
        fewer). The blank over everything."""
        self.blank.setGeometry(self.rect())
        view = self.viewport.geometry()
        full = max(1, view.width() - 2 * CAPTION_MARGIN)
        narrow = max(1, round(CAPTION_NARROW * full))
        spans = ((CAPTION_MARGIN, full), (CAPTION_MARGIN, narrow), (view.width() - CAPTION_MARGIN - narrow, narrow))
        scale = self._caption_parts[2]
        share = QUESTION_MAX_SHARE if self._caption_lines else CAPTION_MAX_SHARE
        while True:
            self.caption.setText(self._caption_html(scale))
            places = []  # (box, at top, points covered, fits)
            for left, width in spans:
                needed, room = self.caption.heightForWidth(width), view.height() - 2 * CAPTION_MARGIN
                height = max(1, min(needed, room))
                fits = needed <= room and width * height <= share * view.width() * view.height()
                for at_top, top in ((False, view.height() - CAPTION_MARGIN - height), (True, CAPTION_MARGIN)):
                    box = QRect(left, top, width, height)
                    places.append((box, at_top, sum(box.contains(round(x), round(y)) for x, y in self.avoid), fits))
            clear = [place for place in places if place[3] and place[2] == 0]
            if clear:
                box, at_top = clear[0][:2]
                break
            if (places[0][3] and scale < MIN_CAPTION_SCALE) or scale < 0.1:
                box, at_top = min(places[:2], key=lambda place: place[2])[:2]  # full width, the side covering fewer
                break
            scale *= 0.9
        self.caption.setGeometry(box.translated(view.topLeft()))
        self.caption.raise_()
        self.blank.raise_()
        # the view is a native window over these widgets: it paints what they would show over it
        caption = (self.caption.pos() - view.topLeft(), self.caption.grab().toImage()) \
            if not self.caption.isHidden() else None
        self.viewport.set_overlay(caption, not self.blank.isHidden(), at_top)

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        self._fit_readout()
        if self.refresh is not None:  # what the step labels moved with the view's size: the caption follows
            self.refresh()
        else:
            self.place_overlays()

    def _fit_readout(self) -> None:
        """The ray line as high as the longest readout needs at this width, whatever it shows now: the
        view must not change size under the cursor (a click would land off where it was aimed)."""
        margins = self.layout_.contentsMargins()
        width = max(self.width() - margins.left() - margins.right(), 1)
        text = self.readout.fontMetrics().boundingRect(QRect(0, 0, width, 1 << 16), Qt.TextFlag.TextWordWrap,
                                                       LONGEST_READOUT)
        padding = self.readout.contentsMargins()
        self.readout.setFixedHeight(text.height() + 2 * self.readout.margin() + padding.top() + padding.bottom())


class MainWindow(QMainWindow):
    """The relviz window around one SceneModel."""

    def __init__(self, scene: Scene | None = None, parent=None):
        super().__init__(parent)
        self.model = SceneModel(scene)
        self.player = Player(self.model, self)
        self.viewport = Viewport(self.model)
        self.readout = QLabel(self.tr("Move the mouse over the view to read where its light comes from."))
        self.readout.setObjectName("rayReadout")
        self.readout.setWordWrap(True)
        self.view_area = ViewArea(self.viewport, self.readout)
        self.view_area.refresh = lambda: self._show_caption() if self.presenting else self.view_area.place_overlays()
        self.setCentralWidget(self.view_area)

        self.lesson_panel = LessonPanel(self.model, self.player)
        self.effects_panel = EffectsPanel(self.model)
        self.observer_panel = ObserverPanel(self.model, self.player)
        self.camera_panel = CameraPanel(self.model)
        self.plots = PlotsPanel(self.model)
        self.setTabPosition(Qt.DockWidgetArea.AllDockWidgetAreas, QTabWidget.TabPosition.North)
        observer_and_camera = QWidget()
        column = QVBoxLayout(observer_and_camera)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self.observer_panel)
        column.addWidget(self.camera_panel)
        self.docks = {"Lesson": _dock("Lesson", self.tr("Lesson"), self.lesson_panel, self),
                      "Effects": _dock("Effects", self.tr("Effects"), self.effects_panel, self, scrolling=True),
                      "Observer": _dock("Observer", self.tr("Observer"), observer_and_camera, self, scrolling=True),
                      "Plots": _dock("Plots", self.tr("Plots"), self.plots, self)}
        self._arranged_for: bool | None = None  # wide or not, once arranged
        self._docks_sized = False
        self._normal_geometry = QRect()
        self._panels_before: dict[str, bool] | None = None  # which panels showed before presenting
        self.presenting = False
        self.caption_on = True
        self.text_scale = 1.0
        self.labels_chosen = False  # L's state where a step asks for no labels
        self.last_effect_on: str | None = None  # the effect switched on last: what D compares where the step says not
        self.heads_up_chosen: bool | None = None  # I's choice; None: on while the step's animation moves the observer
        self._typed_step = ""  # the digits typed while presenting, for Enter (go_to_typed_step)
        self._typed_step_timer = QTimer(self, singleShot=True)
        self._typed_step_timer.setInterval(TYPED_STEP_MS)
        self._typed_step_timer.timeout.connect(lambda: setattr(self, "_typed_step", ""))
        self.notes = PresenterNotes(self)
        self.arrange_docks(wide=False)
        self.editor_panel = EditorPanel(self)
        self.editor_dock = _dock("Editor", self.tr("Write a lesson"), self.editor_panel, self, scrolling=True)
        self.addDockWidget(Qt.DockWidgetArea.LeftDockWidgetArea, self.editor_dock)
        self.editor_dock.hide()
        self.setAcceptDrops(True)  # a lesson file dropped on the window opens

        self.message = QLabel()
        self.message.setObjectName("statusError")
        self.message.setTextFormat(Qt.TextFormat.PlainText)  # it quotes files: their text is never markup
        self.message.setWordWrap(True)  # a long refusal (French at 1024×768) wraps, never cut at the border
        self.frame_rate_label = QLabel()
        self.frame_rate_label.setMinimumWidth(self.frame_rate_label.fontMetrics().horizontalAdvance(
            self._frame_line(8888, 8888, False, 1.0, 888.0, 88.8)))
        self.statusBar().addWidget(self.message, stretch=1)
        self.statusBar().addPermanentWidget(self.frame_rate_label)
        self._message_timer = QTimer(self, singleShot=True)
        self._message_timer.setInterval(MESSAGE_MS)  # interval= fails in a Turkish locale (PySide6 upper-cases its i)
        self._message_timer.timeout.connect(self.message.clear)
        self._frame_rate = FrameRate()
        self._frame_line_shown = float("-inf")
        self._build_menus()

        self.viewport.ray_probed.connect(self._show_ray)
        self.viewport.clicked.connect(self._view_clicked)
        self.lesson_panel.open_file.connect(self.open_lesson)
        self.viewport.frame_drawn.connect(self._show_frame)
        self.viewport.gl_failed.connect(self.show_message)
        self.viewport.gl_notice.connect(self.show_message)
        self.viewport.draw_failed.connect(self.show_message)
        self.model.refused.connect(lambda error: self.show_message(refusal_text(error)))
        self.model.changed.connect(self._on_model_changed)
        self.lesson_panel.step_shown.connect(lambda _name, _index: self._on_step_shown())
        self.lesson_panel.step_spoken.connect(self.viewport.set_step_words)  # the view's screen-reader description
        self.lesson_panel.task_found.connect(self._show_labels_of_step)
        self.viewport.set_text_scale(self.text_scale, CAPTION_POINTS[1])
        self._on_model_changed(frozenset({"title"}))
        self.lesson_panel.show_no_lesson(self.tr("Choose a lesson above, or open a scene from the File menu."))

    def arrange_docks(self, wide: bool) -> None:
        """Narrow: every panel a tab of the right column, the lesson raised. Wide: the effects and the
        observer (with the camera) tabs on the left; the lesson above the plots on the right."""
        if wide == self._arranged_for:
            return
        self._arranged_for = wide
        left, right = Qt.DockWidgetArea.LeftDockWidgetArea, Qt.DockWidgetArea.RightDockWidgetArea
        docks = self.docks
        for dock in docks.values():
            self.removeDockWidget(dock)
        if wide:
            for name in ("Effects", "Observer"):
                self.addDockWidget(left, docks[name])
            self.addDockWidget(right, docks["Lesson"])
            self.addDockWidget(right, docks["Plots"])
            self.tabifyDockWidget(docks["Effects"], docks["Observer"])
            docks["Effects"].raise_()
        else:
            for name, dock in docks.items():
                self.addDockWidget(right, dock)
            names = list(docks)
            for first, then in zip(names, names[1:]):
                self.tabifyDockWidget(docks[first], docks[then])
        for dock in docks.values():
            dock.show()
        docks["Lesson"].raise_()

    def size_docks(self) -> None:
        """The columns of panels a third of the window each (SIDE_MIN to SIDE_MAX): the view gets the
        rest; in the wide layout the lesson takes 55 % of the right column's height."""
        side = max(SIDE_MIN, min(SIDE_MAX, round(self.width() * SIDE_FRACTION)))
        docks = self.docks
        if self._arranged_for:
            self.resizeDocks([docks["Effects"], docks["Lesson"]], [side, side], Qt.Orientation.Horizontal)
            self.resizeDocks([docks["Lesson"], docks["Plots"]], [self.height() * 55 // 100, self.height() * 45 // 100],
                             Qt.Orientation.Vertical)
        else:
            self.resizeDocks([docks["Lesson"]], [side], Qt.Orientation.Horizontal)

    def showEvent(self, event) -> None:
        """On first show, lay the panels out for the window's width."""
        super().showEvent(event)
        if not self._docks_sized:
            self._docks_sized = True
            self.arrange_docks(self.width() >= WIDE_WINDOW)
            self.size_docks()

    # -- presenting --------------------------------------------------------------------------
    def set_presenting(self, presenting: bool, full_screen: bool = True) -> None:
        """Show the view alone (full screen unless told not to) with the step's caption, or go back."""
        if presenting == self.presenting:
            return
        self.presenting = presenting
        self.lesson_panel.predict_always = presenting  # the class votes on each prediction, answered before or not
        step = self.current_step()
        if presenting and step is not None and step.predicting():  # the question first, then the answer
            self.lesson_panel.show_step(self.lesson_panel.step_index)
        if presenting:
            self._panels_before = {name: dock.isVisible() for name, dock in self.docks.items()}
            for dock in self.docks.values():
                dock.hide()
            self.editor_dock.hide()
        else:
            for name, dock in self.docks.items():
                dock.setVisible((self._panels_before or {}).get(name, True))
        self.menuBar().setVisible(not presenting)
        self.statusBar().setVisible(not presenting)
        self.view_area.set_presenting(presenting)
        backward = next(action for action in self.viewport.look_actions if action.shortcut() == QKeySequence(BLANK_KEY))
        for action in (backward, self.play_action, self.panels_action):
            action.setEnabled(not presenting)  # their keys step the lesson or blank the screen now
        for action in self.present_key_actions:
            action.setEnabled(presenting)
        self.present_action.blockSignals(True)
        self.present_action.setChecked(presenting)
        self.present_action.blockSignals(False)
        self.view_area.blank.hide()
        self._show_caption()
        self._show_strip()
        if presenting:
            if full_screen:
                self._normal_geometry = self.geometry()
                self.setGeometry(self.screen().geometry())  # also where no window manager takes the hint
                self.showFullScreen()
            self.viewport.setFocus()
        elif self.isFullScreen():
            self.showNormal()
            self.setGeometry(self._normal_geometry)

    def leave_presenting(self) -> None:
        self.set_presenting(False)

    def next_step(self) -> None:
        """The next step; on a prediction still asked, its answer (the step's switches) first."""
        if self.lesson_panel.waiting:
            self.lesson_panel.reveal()
        else:
            self.lesson_panel.show_step(self.lesson_panel.step_index + 1)

    def first_step(self) -> None:
        self.lesson_panel.show_step(0)

    def last_step(self) -> None:
        if self.lesson_panel.lesson is not None:
            self.lesson_panel.show_step(len(self.lesson_panel.lesson.steps) - 1)

    def type_step_digit(self, digit: int) -> None:
        """A digit typed while presenting: part of the step number Enter goes to."""
        if self.presenting:
            self._typed_step = (self._typed_step + str(digit))[-3:]
            self._typed_step_timer.start()

    def go_to_typed_step(self) -> None:
        """Enter: the step whose number was typed just before (counted from 1)."""
        typed, self._typed_step = self._typed_step, ""
        if typed:
            self.lesson_panel.show_step(int(typed) - 1)

    def previous_step(self) -> None:
        self.lesson_panel.show_step(self.lesson_panel.step_index - 1)

    def toggle_caption(self) -> None:
        self.caption_on = not self.caption_on
        self._show_caption()
        self._show_strip()

    def toggle_blank(self) -> None:
        self.view_area.blank.setVisible(not self.view_area.blank.isVisible())
        self.view_area.place_overlays()

    def current_step(self):
        """The lesson step shown, or None."""
        panel = self.lesson_panel
        if panel.lesson is None or not 0 <= panel.step_index < len(panel.lesson.steps):
            return None  # (between a lesson's loading and its step's showing)
        return panel.lesson.steps[panel.step_index]

    def _show_caption(self) -> None:
        """The caption: the step's title and short caption, while presenting with the caption on,
        kept off the images the step labels."""
        step = self.current_step()
        title = self.lesson_panel.caption()[0]
        question = self.lesson_panel.prediction()
        if question is not None:  # the class votes first: the question and its choices, the answer on the next key
            lines = tuple(f"{chr(ord('A') + index)}.  {choice}" for index, choice in enumerate(question.choices))
            self.view_area.set_caption(title, question.prompt, self.text_scale, lines)
        else:
            self.view_area.set_caption(title, step.caption if step is not None else "", self.text_scale)
        self.view_area.caption.setVisible(self.presenting and self.caption_on and bool(title))
        self.view_area.avoid = self._labelled_points(step)
        self.view_area.place_overlays()

    def _labelled_points(self, step) -> list[tuple[float, float]]:
        """Where (view's logical px) the step's labelled images are (not its curves: a silhouette or a
        ring may span the view, and the caption may cross them)."""
        if step is None or not step.labels:
            return []
        ratio = self.viewport.devicePixelRatioF()
        points = []
        for view, left, width in self.viewport.drawn_views():
            found = view_labels(view, width, self.viewport.device_size()[1], step.labels)
            points += [((label.x + left) / ratio, label.y / ratio) for label in found.images]
        return points

    def _show_strip(self) -> None:
        """The effect strip while presenting with the caption on: each effect lit when on."""
        if not (self.presenting and self.caption_on):
            self.viewport.set_strip(None)
            return
        scene = self.model.scene
        active = active_effects(scene.spacetime.mass == 0)
        self.viewport.set_strip([(f"{number} {effect_name(name)}", getattr(scene.effects, name), name in active)
                                 for number, name in enumerate(EFFECT_ORDER, start=1)])

    def _on_step_shown(self) -> None:
        """A step's labels come on with it; a step without keeps L's choice. A divided view compares
        what the step says it compares (Step.compared_effect)."""
        if self.viewport.divided is not None:
            self.viewport.set_divided(self.compared_effect())
        self.notes.show_step(*self.lesson_panel.caption(), self.lesson_panel.teacher_note())
        self._show_labels_of_step()
        self._show_heads_up()
        self._show_caption()

    def _show_labels_of_step(self) -> None:
        """The step's labels (or L's choice where it names none), without the targets of its find-it
        tasks not yet done."""
        step = self.current_step()
        hidden = self.lesson_panel.open_targets()
        self.viewport.set_finding(any(not box.found for box in self.lesson_panel.tasks))
        if step is not None and step.labels:
            self.viewport.set_labels(True, step.labels, hidden)
        else:
            self.viewport.set_labels(self.labels_chosen, None, hidden)

    def compared_effect(self) -> str:
        """What D compares: the step's own choice, else the effect switched on last, else the last on."""
        step = self.current_step()
        chosen = step.compared_effect() if step is not None else None
        return compared_effect(self.model.scene, chosen or self.last_effect_on)

    def show_notes(self) -> None:
        """The presenter's notes window, on the step shown."""
        self.notes.show_step(*self.lesson_panel.caption(), self.lesson_panel.teacher_note())
        self.notes.show()
        self.notes.raise_()

    # -- the view's keys (VIEW_KEYS) ---------------------------------------------------------
    def toggle_play(self) -> None:
        """Play or pause the step's animation; where the step has none (or no lesson is open), τ."""
        step = self.current_step()
        if step is not None and step.animation is not None:
            self.lesson_panel.toggle_animation()
        else:
            self.observer_panel.time.toggle_play()

    def toggle_effect(self, name: str) -> None:
        self.type_step_digit(EFFECT_ORDER.index(name) + 1)
        self.effects_panel.switches[name].submit(not getattr(self.model.scene.effects, name))

    def all_effects_off(self) -> None:
        self.type_step_digit(0)
        self.effects_panel.all_off()

    def next_effect(self) -> None:
        self.effects_panel.next_effect()

    def toggle_divided(self) -> None:
        """Divide the view (D): without and with the effect switched on last (or the last on), or
        back to one view."""
        if self.viewport.divided is not None:
            self.viewport.set_divided(None)
        else:
            self.viewport.set_divided(self.compared_effect())
        self._show_caption()

    def toggle_labels(self) -> None:
        self.show_labels(not self.viewport.labels_on)

    def show_labels(self, on: bool) -> None:
        """Labels on or off: the step's own, or (where it names none) of everything in view."""
        step = self.current_step()
        self.labels_chosen = on
        self.viewport.set_labels(on, step.labels if step is not None and step.labels else None,
                                 self.lesson_panel.open_targets())
        self._show_caption()

    def scale_text(self, direction: int) -> None:
        """Ctrl + / Ctrl −: the caption's and the lesson panel's text one step larger or smaller."""
        index = min(range(len(TEXT_SCALES)), key=lambda i: abs(TEXT_SCALES[i] - self.text_scale))
        self.text_scale = TEXT_SCALES[min(max(index + direction, 0), len(TEXT_SCALES) - 1)]
        self.docks["Lesson"].setStyleSheet(PANEL_TEXT_STYLE.format(points=PANEL_TEXT_POINTS * self.text_scale))
        self.viewport.set_text_scale(self.text_scale, CAPTION_POINTS[1] * self.text_scale)
        self._show_caption()

    def toggle_heads_up(self) -> None:
        """I: the heads-up line on or off."""
        self.heads_up_chosen = not bool(self.viewport.overlay.heads_up)
        self._show_heads_up()

    def _show_heads_up(self) -> None:
        """The heads-up line (r, τ, speed relative to the static observer), on I's choice, or by
        default while the step's animation moves the observer."""
        step = self.current_step()
        moving = step is not None and step.animation is not None and step.animation.key.startswith("observer.")
        on = moving if self.heads_up_chosen is None else self.heads_up_chosen
        self.viewport.set_heads_up(heads_up_text(self.model.view) if on else "")

    def restart_step(self) -> None:
        """R: the step from its start, playing its animation if it has one."""
        step = self.current_step()
        if step is None:
            return
        self.lesson_panel.show_step(self.lesson_panel.step_index)
        if step.animation is not None:
            self.lesson_panel.toggle_animation()

    def toggle_panels(self) -> None:
        """Hide every panel (the view alone), or show them all again."""
        shown = any(dock.toggleViewAction().isChecked() for dock in self.docks.values())
        for dock in self.docks.values():
            dock.setVisible(not shown)

    # -- menus -------------------------------------------------------------------------------
    def _build_menus(self) -> None:
        file_menu = self.menuBar().addMenu(self.tr("&File"))
        file_menu.setObjectName("fileMenu")
        file_actions = ((self.tr("&Open scene (TOML or PNG)..."), QKeySequence.StandardKey.Open, self._ask_open),
                        (self.tr("Open &lesson..."), "Ctrl+Shift+O", self._ask_open_lesson),
                        (self.tr("&Save scene..."), QKeySequence.StandardKey.Save, self._ask_save),
                        (self.tr("&Export view (PNG)..."), "Ctrl+E", self._ask_export_view),
                        (self.tr("Export effect &panel (PNG)..."), "Ctrl+Shift+E", self._ask_export_panel))
        for text, shortcut, slot in file_actions:
            action = file_menu.addAction(text)
            action.setShortcut(QKeySequence(shortcut))
            action.triggered.connect(slot)
        file_menu.addSeparator()
        quit_action = file_menu.addAction(self.tr("&Quit"))
        quit_action.setShortcut(QKeySequence.StandardKey.Quit)
        quit_action.triggered.connect(self.close)
        view_menu = self.menuBar().addMenu(self.tr("&View"))
        view_menu.setObjectName("viewMenu")
        for action in self.viewport.look_actions:
            view_menu.addAction(action)
        view_menu.addSeparator()
        play = self.play_action = QAction(self.tr("Play / pause proper time"), self)
        play.setShortcut(QKeySequence(Qt.Key.Key_Space))
        play.triggered.connect(self.observer_panel.time.toggle_play)
        self.addAction(play)
        view_menu.addAction(play)
        view_menu.addSeparator()
        panels_menu = view_menu.addMenu(self.tr("&Panels"))
        panels_menu.setObjectName("panelsMenu")
        for dock in self.docks.values():
            panels_menu.addAction(dock.toggleViewAction())
        self.panels_action = QAction(self.tr("Hide / show all panels"), self)
        self.panels_action.setShortcut(QKeySequence("F9"))
        self.panels_action.triggered.connect(self.toggle_panels)
        self.addAction(self.panels_action)
        panels_menu.addSeparator()
        panels_menu.addAction(self.panels_action)
        notes = QAction(self.tr("Presenter's &notes (the step's full text in a window)"), self)
        notes.setShortcut(QKeySequence("Ctrl+N"))
        notes.triggered.connect(self.show_notes)
        self.addAction(notes)
        view_menu.addAction(notes)
        self.editor_action = self.editor_dock.toggleViewAction()
        self.editor_action.setText(self.tr("&Write a lesson (record steps from the view)"))
        self.editor_action.setShortcut(QKeySequence("Ctrl+Shift+L"))
        view_menu.addAction(self.editor_action)
        self.addAction(self.editor_panel.add_action)  # its key works wherever the focus is
        self.editor_dock.visibilityChanged.connect(self.editor_panel.add_action.setEnabled)
        self.editor_panel.add_action.setEnabled(False)
        self.present_action = QAction(self.tr("&Present (view full screen, caption)"), self, checkable=True)
        self.present_action.setShortcut(QKeySequence("F5"))
        self.present_action.toggled.connect(self.set_presenting)
        self.addAction(self.present_action)
        view_menu.addAction(self.present_action)
        self.present_key_actions = []
        for text, keys, slot in PRESENT_KEYS:
            action = QAction(key_words(text), self)
            action.setShortcuts([QKeySequence(key) for key in keys])
            action.triggered.connect(getattr(self, slot))
            action.setEnabled(False)
            self.addAction(action)
            self.present_key_actions.append(action)
        for digit in range(len(EFFECT_ORDER) + 1, 10):  # the effects' digits count too (toggle_effect)
            action = QAction(self)
            action.setShortcut(QKeySequence(str(digit)))
            action.triggered.connect(lambda _checked=False, digit=digit: self.type_step_digit(digit))
            action.setEnabled(False)
            self.addAction(action)
            self.present_key_actions.append(action)
        effects_menu = self.menuBar().addMenu(self.tr("E&ffects"))
        effects_menu.setObjectName("effectsMenu")
        self.view_key_actions = {}
        for text, keys, slot, argument in VIEW_KEYS:
            action = QAction(key_words(text, argument), self)
            action.setShortcuts([QKeySequence(key) for key in keys])
            method = getattr(self, slot)
            action.triggered.connect(lambda _checked=False, method=method, argument=argument:
                                     method() if argument is None else method(argument))
            self.addAction(action)
            effects_menu.addAction(action)
            self.view_key_actions[keys[0]] = action
        help_menu = self.menuBar().addMenu(self.tr("&Help"))
        help_menu.setObjectName("helpMenu")
        help_menu.addAction(self.tr("Mouse and keys")).triggered.connect(lambda: KeysHelp(self).exec())
        help_menu.addAction(self.tr("About relviz")).triggered.connect(lambda: self.about_box().exec())

    def about_box(self) -> QMessageBox:
        """Help ▸ About relviz: the version and the paper; its details, the third-party notices."""
        from relviz.resources import notices_text

        box = QMessageBox(QMessageBox.Icon.Information, self.tr("About relviz"), self.about_text(),
                          QMessageBox.StandardButton.Ok, self)
        box.setDetailedText(notices_text())
        return box

    def about_text(self) -> str:
        """Help ▸ About relviz: the version and what relviz shows, after which paper."""
        return self.tr("relviz {version}: what an observer really sees near a Schwarzschild black hole, after "
                       "A. Riazuelo, Seeing relativity I (arXiv:1511.06025).").format(version=__version__)

    # -- files (the dialogs ask, these do; tests call these) ---------------------------------
    def open_scene(self, path: str | Path) -> bool:
        """Show the scene of a TOML file or a relviz PNG; on any refusal say why in one line naming
        the file, and keep the scene shown."""
        try:
            scene = read_scene(path)
            self.player.pause()
            self.model.replace(scene)
        except SceneError as error:
            self.show_message(str(error) if error.source else f"{path}: {error}")
            return False
        except Exception as error:  # the last line of defence: no file takes the window down
            self.show_message(self.tr("{path}: cannot open: {error}").format(path=path, error=one_line(error)))
            return False
        self.lesson_panel.show_no_lesson(self.tr("This scene comes from {file}. Choose a lesson above to start one.")
                                         .format(file=Path(path).name))
        self.show_message(self.tr("Opened {path}").format(path=path), error=False)
        return True

    def open_lesson(self, path: str | Path, step_index: int = 0) -> bool:
        """Show a lesson file (any folder) in the lesson panel, in the panel's language where a
        translation lies beside it; on any refusal say why in one line naming the file, the step and
        the field, and keep the lesson shown."""
        try:
            lesson = Lesson.load(Path(path))
            if self.lesson_panel.language != "en":
                lesson = translated(lesson, self.lesson_panel.language)
            self.player.pause()
            self.lesson_panel.show_lesson_file(lesson, step_index)
        except LessonError as error:
            self.show_message(str(error))
            return False
        except Exception as error:  # the last line of defence: no file takes the window down
            self.show_message(self.tr("{path}: cannot open: {error}").format(path=path, error=one_line(error)))
            return False
        self.show_message(self.tr("Opened {path}").format(path=path), error=False)
        return True

    def _view_clicked(self, x: float, y: float, width: int, height: int) -> None:
        """A click on the view: the lesson editor's pick while it waits for one, else a find-it answer."""
        if self.editor_panel.picking:
            self.editor_panel.picked(x, y, width, height)
        else:
            self.lesson_panel.judge_click(x, y, width, height)

    def dragEnterEvent(self, event) -> None:
        if any(url.isLocalFile() for url in event.mimeData().urls()):
            event.acceptProposedAction()

    def dropEvent(self, event) -> None:
        """A file dropped on the window: a lesson (a TOML file with steps) or a scene (TOML or PNG)."""
        paths = [url.toLocalFile() for url in event.mimeData().urls() if url.isLocalFile()]
        if paths:
            event.acceptProposedAction()
            self.open_dropped(paths[0])

    def open_dropped(self, path: str | Path) -> bool:
        """Open a dropped file: a lesson where it has [[step]] tables, else a scene."""
        return self.open_lesson(path) if is_lesson_file(path) else self.open_scene(path)

    def save_scene(self, path: str | Path) -> None:
        self.model.scene.write_toml(path)
        self.show_message(self.tr("Saved the scene to {path}").format(path=path), error=False)

    def export_view(self, path: str | Path) -> None:
        """The current view at the view's size and the scene's quality, as a PNG carrying the scene."""
        width, height = self.viewport.device_size()
        write_png(path, self.viewport.render_image(width, height), self.model.scene)
        self.show_message(self.tr("Exported the view to {path}").format(path=path), error=False)

    def export_effect_panel(self, path: str | Path, size: tuple[int, int] = (480, 360),
                            columns: int = DEFAULT_COLUMNS) -> None:
        """The effect panel of the current scene (relviz.render.panel), drawn by this window's view."""
        def draw(scene: Scene, width: int, height: int):
            return self.viewport.render_image(width, height, scene)

        QApplication.setOverrideCursor(Qt.CursorShape.WaitCursor)
        try:
            image = effect_panel(self.model.scene, size, columns=columns, render=draw)
        finally:
            QApplication.restoreOverrideCursor()
        write_png(path, image, self.model.scene)
        self.show_message(self.tr("Exported the effect panel to {path}").format(path=path), error=False)

    def _ask_open(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Open scene"), "",
                                              self.tr("Scenes (*.toml *.png);;All files (*)"))
        if path:
            self.open_scene(path)

    def _ask_open_lesson(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Open lesson"), "", self.tr("Lessons (*.toml);;All files (*)"))
        if path:
            self.open_lesson(path)

    def _ask_save(self) -> None:
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Save scene"), "scene.toml", self.tr("Scenes (*.toml)"))
        if path:
            self._report_os_errors(self.save_scene, path)

    def _ask_export_view(self) -> None:
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Export view"), "view.png", self.tr("PNG images (*.png)"))
        if path:
            self._report_os_errors(self.export_view, path)

    def _ask_export_panel(self) -> None:
        dialog = PanelExportDialog(self)
        if dialog.exec() != QDialog.DialogCode.Accepted:
            return
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Export effect panel"), "panel.png",
                                              self.tr("PNG images (*.png)"))
        if path:
            size = (dialog.view_width.value(), dialog.view_height.value())
            self._report_os_errors(self.export_effect_panel, path, size, dialog.columns.value())

    def _report_os_errors(self, action, *args) -> None:
        try:
            action(*args)
        except (OSError, RuntimeError, ValueError) as error:
            self.show_message(self.tr("Could not write {path}: {error}").format(path=args[0], error=error))

    # -- status ------------------------------------------------------------------------------
    def show_message(self, text: str, error: bool = True) -> None:
        """A message in the status bar (red for an error) for MESSAGE_MS."""
        self.message.setProperty("error", error)
        self.message.style().polish(self.message)
        self.message.setText(text)
        self._message_timer.start()

    def _show_ray(self, readout: RayReadout) -> None:
        lesson = self.lesson_panel.lesson  # a school lesson's readout speaks without formulas
        self.readout.setText(readout.school_text() if lesson is not None and lesson.level == "school" else readout.text())
        self.plots.deflection.mark_ray(readout)

    def _show_frame(self, frame: Frame) -> None:
        """The frame's size, quality, time and the frame rate in the status bar, at most every
        FRAME_LINE_INTERVAL_S while the view moves (more is unreadable, and each costs a repaint)."""
        now = time.perf_counter()
        rate = self._frame_rate.add(now)
        if not frame.full_quality and now - self._frame_line_shown < FRAME_LINE_INTERVAL_S:
            return
        self._frame_line_shown = now
        self.frame_rate_label.setText(self._frame_line(frame.width, frame.height, frame.full_quality, frame.scale,
                                                       frame.milliseconds, rate))

    def _frame_line(self, width: int, height: int, full_quality: bool, scale: float, milliseconds: float,
                    rate: float | None) -> str:
        """The status bar's frame line: "1024×768  full quality  35 ms  28.5 fps"."""
        quality = self.tr("full quality") if full_quality else self.tr("preview at {percent}% resolution").format(
            percent=number(100 * scale, ".0f"))
        text = self.tr("{width}×{height}  {quality}  {milliseconds} ms").format(
            width=width, height=height, quality=quality, milliseconds=number(milliseconds, ".0f"))
        return text if rate is None else self.tr("{line}  {rate} fps").format(line=text, rate=number(rate, ".1f"))

    def _on_model_changed(self, keys) -> None:
        switched_on = [name for name in EFFECT_ORDER if f"effects.{name}" in keys and getattr(self.model.scene.effects, name)]
        if switched_on:
            self.last_effect_on = switched_on[-1]
            if self.viewport.divided is not None:
                self.viewport.set_divided(self.last_effect_on)
        if any(key.startswith(("effects.", "spacetime.")) for key in keys):
            self._show_strip()
        if any(key.startswith(("observer.", "spacetime.")) for key in keys):
            self._show_heads_up()
        if "title" in keys:
            title = self.model.scene.title
            self.setWindowTitle(f"relviz — {title}" if title else "relviz")
