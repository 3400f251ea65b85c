"""Starting the window: the OpenGL format, the look, and the ``relviz gui`` modes (interactive,
``--present``, ``--screenshot`` and ``--measure-fps``)."""

from __future__ import annotations

import os
import platform
import sys
import time
from pathlib import Path

from PySide6.QtCore import QPoint, QRect, QSize, QTimer
from PySide6.QtGui import (
    QColor,
    QFont,
    QIcon,
    QOffscreenSurface,
    QOpenGLContext,
    QPainter,
    QPalette,
    QPixmap,
    QSurfaceFormat,
)
from PySide6.QtWidgets import QApplication

from relviz.gui.i18n import install_translators, system_language, window_languages
from relviz.gui.lesson_panel import shipped_lesson
from relviz.teaching.lessons import DEFAULT_LESSON, DEFAULT_STEP, Lesson, LessonError, languages, lesson_names
from relviz.outputs import atomic_file, printable_line, to_stdout

FIRST_FRAME_TIMEOUT_MS = 180_000
GL_START_TIMEOUT_MS = 20_000  # the view's OpenGL must have started by then (it takes < 1 s here)
MEASURE_VIEW_SIZE = (800, 600)
APP_ICON = Path(__file__).resolve().parent / "icons" / "relviz.png"  # drawn by packaging/make_icon.py

STYLE_SHEET = """
QWidget { font-size: 11pt; }
QLabel#explanation { color: #a9afbb; font-size: 10pt; }
QLabel#fieldError, QLabel#statusError[error="true"] { color: #ff7070; font-weight: bold; }
QLabel#statusError[error="false"] { color: #9fd49f; }
QLineEdit[refused="true"] { border: 2px solid #ff7070; }
QCheckBox#effectSwitch { font-size: 12pt; font-weight: bold; spacing: 8px; }
QCheckBox#effectSwitch::indicator { width: 22px; height: 22px; }
QLabel#stepTitle { font-size: 14pt; font-weight: bold; color: #ffd24a; }
QLabel#lessonText { font-size: 14pt; }
QLabel#rayReadout { font-size: 11pt; color: #e8eaf0; padding: 4px; background: #1f2229; }
QLabel#readout { font-weight: bold; }
QLabel#presentCaption { color: #f4f5f8; background: rgba(0, 0, 0, 170); padding: 10px 16px; border-radius: 6px; }
QPushButton { padding: 5px 10px; }
QPushButton#primary { background: #2f5d9a; color: white; font-weight: bold; }
QPushButton#primary:disabled { background: #2a2d35; color: #6d727c; }
QGroupBox { font-weight: bold; margin-top: 10px; }
QGroupBox::title { subcontrol-origin: margin; left: 6px; }
"""


def surface_version(system: str | None = None) -> tuple[int, int]:
    """The core-profile version to ask of the window system: 4.1 on macOS (its only core version),
    3.3 elsewhere (drivers then give their newest core version, the floor being relviz's 3.3)."""
    return (4, 1) if (system or platform.system()) == "Darwin" else (3, 3)


def configure_opengl() -> None:
    """Ask for an OpenGL core context every platform grants, for every window (call before the
    QApplication exists)."""
    surface = QSurfaceFormat()
    surface.setVersion(*surface_version())
    surface.setProfile(QSurfaceFormat.OpenGLContextProfile.CoreProfile)
    surface.setSwapInterval(0)  # draw as fast as the frames come: no wait for the display's refresh
    QSurfaceFormat.setDefaultFormat(surface)
    # Where the window system gives no vsync signal Qt delays each QWindow.requestUpdate by 5 ms (a
    # third of the window's own work for a frame here); the view asks for a frame only when the
    # scene changed, so it needs no such throttle.
    os.environ.setdefault("QT_QPA_UPDATE_IDLE_TIME", "0")


def opengl_problem() -> str:
    """Why the window cannot draw ("" if it can): no context of the default format, or one older than
    3.3 core. Checked before the window opens, so that a missing OpenGL is one line at once."""
    context = QOpenGLContext()
    if not context.create():
        return "the window system gives no OpenGL context (OpenGL 3.3 core or newer is needed; update the driver)"
    surface = QOffscreenSurface()
    surface.create()
    try:
        version = context.format().version()
        if version < (3, 3) or context.format().profile() != QSurfaceFormat.OpenGLContextProfile.CoreProfile:
            return (f"the window system offers OpenGL {version[0]}.{version[1]} without a 3.3 core profile "
                    "(update the driver, or use the headless commands: relviz render, panel, figures)")
        if not context.makeCurrent(surface):
            return "the window's OpenGL context cannot be made current"
        context.doneCurrent()
        return ""
    finally:
        surface.destroy()


def style_application(app: QApplication) -> None:
    """The dark Fusion look with large, high-contrast text (projector-friendly), and relviz's icon."""
    app.setStyle("Fusion")
    palette = QPalette()
    for role, colour in ((QPalette.ColorRole.Window, "#23262d"), (QPalette.ColorRole.WindowText, "#e8eaf0"),
                         (QPalette.ColorRole.Base, "#1a1c21"), (QPalette.ColorRole.AlternateBase, "#262a31"),
                         (QPalette.ColorRole.Text, "#e8eaf0"), (QPalette.ColorRole.Button, "#30343c"),
                         (QPalette.ColorRole.ButtonText, "#e8eaf0"), (QPalette.ColorRole.Highlight, "#3d7bd9"),
                         (QPalette.ColorRole.HighlightedText, "#ffffff"), (QPalette.ColorRole.ToolTipBase, "#30343c"),
                         (QPalette.ColorRole.ToolTipText, "#e8eaf0"), (QPalette.ColorRole.PlaceholderText, "#7d828c")):
        palette.setColor(role, QColor(colour))
    palette.setColor(QPalette.ColorGroup.Disabled, QPalette.ColorRole.Text, QColor("#6d727c"))
    palette.setColor(QPalette.ColorGroup.Disabled, QPalette.ColorRole.ButtonText, QColor("#6d727c"))
    app.setPalette(palette)
    app.setFont(QFont("DejaVu Sans", 11))
    app.setStyleSheet(STYLE_SHEET)
    app.setWindowIcon(QIcon(str(APP_ICON)))  # every window's, the task bar's and the dock's
    app.setDesktopFileName("relviz")  # a Wayland desktop matches the window to relviz.desktop by it


def name_settings(app: QApplication) -> None:
    """The window's settings as docs/lessons.md says: ~/.config/relviz/relviz.conf on Linux (the
    registry's Software\\relviz\\relviz on Windows). relviz 0.1.0 had no organisation name and
    kept them in ~/.config/Unknown Organization/relviz.conf: a student's progress there is carried over
    once, where there is none yet."""
    from PySide6.QtCore import QSettings

    app.setApplicationName("relviz")
    old = QSettings(QSettings.defaultFormat(), QSettings.Scope.UserScope, "Unknown Organization", "relviz")
    app.setOrganizationName("relviz")
    new = QSettings()
    if not new.allKeys() and old.allKeys():
        for key in old.allKeys():
            new.setValue(key, old.value(key))
        new.sync()


def application() -> QApplication:
    """The QApplication, created with the OpenGL format and styled (or the existing one)."""
    app = QApplication.instance()
    if app is None:
        configure_opengl()
        app = QApplication(sys.argv[:1])
        name_settings(app)
    style_application(app)
    return app


def when_full_frame(window, callback) -> None:
    """Call ``callback()`` once the view has drawn a full-quality frame at its current size."""
    def on_frame(frame) -> None:
        if frame.full_quality and (frame.width, frame.height) == window.viewport.device_size():
            window.viewport.frame_drawn.disconnect(on_frame)
            QTimer.singleShot(0, callback)

    window.viewport.frame_drawn.connect(on_frame)


def window_image(window) -> QPixmap:
    """The window as shown: its widgets, and the view (a native window, which ``QWidget.grab``
    leaves out) drawn now and painted at its place."""
    image = window.grab()
    view = window.viewport
    painter = QPainter(image)
    painter.drawImage(QRect(view.mapTo(window, QPoint(0, 0)), view.size()), view.grabFramebuffer())
    painter.end()
    return image


def fit_view(window, width: int, height: int) -> None:
    """Resize the window so that its view is width × height (logical pixels)."""
    app = QApplication.instance()
    for _ in range(5):
        delta = QSize(width, height) - window.viewport.size()
        if delta.isNull():
            return
        window.resize(window.size() + delta)
        app.processEvents()


def measure_frame_rate(window, frames: int, report) -> bool:
    """Play the current step (its animation, else τ) and call ``report(fps, drawn)`` after ``frames``
    frames of the real window (timed from the first; ``drawn``: their Frame records); False if
    nothing in the step moves."""
    lesson = window.lesson_panel
    step = lesson.lesson.steps[lesson.step_index] if lesson.lesson is not None else None
    player = window.player
    if step is not None and step.animation is not None:
        def play() -> None:
            player.play_animation(step.animation)
    elif window.observer_panel.time.span is not None:
        def play() -> None:
            player.play_tau(window.observer_panel.time.rate)
    else:
        return False
    times: list[float] = []
    drawn = []

    def on_frame(frame) -> None:
        times.append(time.perf_counter())
        drawn.append(frame)
        if not player.playing:
            QTimer.singleShot(0, play)  # the motion reached its end: from the start again
        if len(times) == frames + 1:
            window.viewport.frame_drawn.disconnect(on_frame)
            player.pause()
            rate = frames / (times[-1] - times[0])
            QTimer.singleShot(0, lambda: report(rate, drawn[1:]))  # after the paint, not inside it

    window.viewport.frame_drawn.connect(on_frame)
    play()
    return True


def frame_rate_report(window, rate: float, drawn) -> str:
    """The line ``--measure-fps`` prints: the rate, the view's and the window's sizes, and what the
    frames drew (their mean drawing time and resolution, the stars' magnitude limit)."""
    paint = sum(frame.milliseconds for frame in drawn) / len(drawn)
    scale = sum(frame.scale for frame in drawn) / len(drawn)
    limits = sorted({frame.star_limit for frame in drawn if frame.star_limit is not None})
    stars = "stars to V " + ", ".join(f"{limit:g}" for limit in limits) if limits else "no stars"
    return (f"{len(drawn)} frames of a {window.viewport.width()}×{window.viewport.height()} view in a "
            f"{window.width()}×{window.height()} window while the scene moves: {rate:.1f} fps (drawing the "
            f"view: {paint:.0f} ms a frame on average, at {scale:.0%} resolution, {stars})")


def is_lesson_path(name: str) -> bool:
    """Whether ``--lesson`` names a file (a path or a name ending in .toml) rather than a shipped lesson."""
    return Path(name).suffix != "" or len(Path(name).parts) > 1


def lesson_problem(name: str, step: int | None) -> str:
    """Why ``--lesson name --step step`` cannot be shown ("" if it can); ``name`` a shipped lesson
    or a lesson file."""
    if is_lesson_path(name):
        try:
            lesson = Lesson.load(Path(name))
        except LessonError as error:
            return f"--lesson: {error}"
    elif name not in lesson_names():
        return f"--lesson: no lesson {name!r}; shipped: {', '.join(lesson_names())}; or give a lesson file"
    else:
        lesson = shipped_lesson(name)
    if isinstance(lesson, LessonError):
        return str(lesson)
    if step is not None and not 1 <= step <= len(lesson.steps):
        return f"--step: {name} has steps 1 to {len(lesson.steps)} (got {step})"
    return ""


OPENING_SIZE = (1440, 900)  # the window's size when the screen has room for it


def opening_size(available) -> tuple[int, int]:
    """The window's first size: OPENING_SIZE, shrunk to the screen's available area (a 1280×800
    laptop or a 1024×768 projector gets a window that fits, not one that runs off the screen)."""
    return min(OPENING_SIZE[0], available.width()), min(OPENING_SIZE[1], available.height())


def run(scene_path: str | None = None, lesson: str | None = None, step: int | None = None,
        size: tuple[int, int] | None = None, screenshot: str | None = None,
        measure_fps: int | None = None, present: bool = False, full_resolution: bool = False,
        divided: bool = False, labels: bool = False, language: str | None = None) -> int:
    """Open the window on a scene file, or a lesson step (``step`` counts from 1; default: the
    default lesson's default step); with ``present``, in the presentation mode (full screen, or at
    ``size`` when one is given, as a projector of that size would show it); with ``screenshot``,
    save the window once its view has drawn a full frame and quit; with ``measure_fps``, print the
    live view's frame rate and quit; with ``full_resolution``, the moving view never lowers its
    resolution (sharper, and slower where the machine cannot draw 15 frames a second); with
    ``divided`` and ``labels``, as if D and L had been pressed; in ``language`` (the window's words and
    the lessons'; default: the system's where relviz has it, else English)."""
    name = lesson or DEFAULT_LESSON
    problem = "" if scene_path is not None else lesson_problem(name, step)
    spoken = sorted(set(languages()) | set(window_languages()))
    if language is not None and language not in spoken:
        problem = f"--language: relviz has no {language!r}; it has: {', '.join(spoken)}"
    if problem:
        print(printable_line(f"relviz gui: error: {problem}"), file=sys.stderr)
        return 2
    app = application()
    language = language or system_language(spoken)
    problem = install_translators(app, language) if language in window_languages() else ""
    if problem:
        print(printable_line(f"relviz gui: warning: {problem}; the window stays in English"), file=sys.stderr)
    problem = opengl_problem()
    if problem:
        print(printable_line(f"relviz gui: error: {problem}"), file=sys.stderr)
        return 2
    from relviz.gui.window import MainWindow

    window = MainWindow()
    if full_resolution:
        window.viewport.lowest_preview_scale = 1.0
    if scene_path is not None:
        if not window.open_scene(scene_path):
            print(printable_line(f"relviz gui: error: {window.message.text()}"), file=sys.stderr)
            return 2
    else:
        window.lesson_panel.ask_predictions = present or not screenshot  # a picture of the step as it is
        window.lesson_panel.set_language(language if language in languages() else "en")
        if is_lesson_path(name):
            window.open_lesson(name, DEFAULT_STEP if step is None else step - 1)
        else:
            window.lesson_panel.show_lesson(name, DEFAULT_STEP if step is None else step - 1)
    failures: list[str] = []
    unprinted: list[OSError] = []  # stdout could not take the result: raised once the window has closed

    def fail(message: str) -> None:
        failures.append(message)
        QTimer.singleShot(0, app.quit)  # also when it comes before the event loop runs (show() draws)

    def say_and_quit(line: str) -> None:
        """Print the result and quit, also where standard output cannot take it (``| true``, ``> /dev/full``):
        an error in a Qt slot would be a traceback, and the window would never quit."""
        try:
            to_stdout(line)
        except OSError as error:
            unprinted.append(error)
        app.quit()

    window.viewport.gl_failed.connect(fail)
    window.resize(*(size or opening_size(app.primaryScreen().availableGeometry().size())))
    window.show()
    if present:
        window.set_presenting(True, full_screen=size is None)
    if divided:
        window.toggle_divided()
    if labels:
        window.show_labels(True)
    if failures:  # the view's context failed while the window opened
        print(printable_line(f"relviz gui: error: {failures[0]}"), file=sys.stderr)
        return 2
    if screenshot is not None:
        def save() -> None:
            try:
                with atomic_file(screenshot) as temporary:
                    if not window_image(window).save(str(temporary)):
                        raise OSError(f"cannot write {screenshot}")
            except OSError as error:
                fail(f"--screenshot: {error}")
                return
            view, area = window.viewport, window.width() * window.height()
            say_and_quit(f"wrote {screenshot} ({window.width()}×{window.height()}; the view "
                         f"{view.width()}×{view.height()}, {view.width() * view.height() / area:.0%} of the window)")

        when_full_frame(window, save)
    elif measure_fps is not None:
        def report(rate: float, drawn) -> None:
            say_and_quit(frame_rate_report(window, rate, drawn))

        def measure() -> None:
            fit_view(window, *MEASURE_VIEW_SIZE)
            if not measure_frame_rate(window, measure_fps, report):
                fail("--measure-fps: nothing moves in this step; pick one with an animation or a moving observer")

        when_full_frame(window, measure)
    if screenshot is not None or measure_fps is not None:
        window.viewport.draw_failed.connect(fail)  # no full frame will come
        QTimer.singleShot(FIRST_FRAME_TIMEOUT_MS, lambda: fail("the view drew no full frame"))
        QTimer.singleShot(GL_START_TIMEOUT_MS, lambda: window.viewport.gl_started
                          or fail("the view's OpenGL context did not start (OpenGL 3.3 core is needed)"))
    code = app.exec()
    if failures:
        print(printable_line(f"relviz gui: error: {failures[0]}"), file=sys.stderr)
        return 2
    if unprinted:
        raise unprinted[0]  # relviz.cli.main ends as every command does (quietly for a closed pipe)
    return code
