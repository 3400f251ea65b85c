"""The editor's screenshots in docs/lessons.md ("Writing your own lesson"), taken from the window:

    xvfb-run -a -s "-screen 0 1920x1080x24" python docs/images/editor_screenshots.py

writes docs/images/editor_window.png (the window with a three-step lesson being written and the
check's report), editor_numbers.png (the "Insert a number" menu over the panel), editor_check.png
(the check's report below the buttons), editor_question.png (a number question whose answer is the
scene's {ring}) and editor_presented.png (the saved lesson presented, its numbers filled in); each quantised to 128
colours so that it stays under 150 kB. Settings and the user's data go to a temporary folder."""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
LIMIT = 150_000  # bytes


def save(image, name: str, width: int | None = None) -> None:
    """A QImage/QPixmap as a quantised PNG in docs/images (scaled to ``width`` when given)."""
    from PIL import Image
    from PySide6.QtCore import QBuffer, QIODevice

    buffer = QBuffer()
    buffer.open(QIODevice.OpenModeFlag.WriteOnly)
    image.save(buffer, "PNG")
    import io

    picture = Image.open(io.BytesIO(bytes(buffer.data()))).convert("RGB")
    if width is not None and picture.width > width:
        picture = picture.resize((width, round(picture.height * width / picture.width)), Image.Resampling.LANCZOS)
    path = HERE / name
    for colours in (128, 64, 32):
        picture.quantize(colors=colours, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)
        if path.stat().st_size < LIMIT:
            break
    print(f"wrote {path} ({picture.width}×{picture.height}, {path.stat().st_size // 1000} kB)")


def main() -> int:
    home = tempfile.mkdtemp(prefix="relviz-shots-")
    os.environ["XDG_DATA_HOME"] = str(Path(home) / "data")
    os.environ["XDG_CONFIG_HOME"] = str(Path(home) / "config")
    from PySide6.QtCore import QPoint, QSettings
    from PySide6.QtWidgets import QApplication

    from relviz.gui.app import configure_opengl, style_application, window_image
    from relviz.gui.window import MainWindow

    configure_opengl()
    app = QApplication(sys.argv[:1])
    QSettings.setDefaultFormat(QSettings.Format.IniFormat)
    QSettings.setPath(QSettings.Format.IniFormat, QSettings.Scope.UserScope, str(Path(home) / "settings"))
    style_application(app)
    window = MainWindow()
    window.resize(1500, 1000)
    window.show()
    frames = []
    window.viewport.frame_drawn.connect(frames.append)

    def settle(count: int = 1) -> None:
        frames.clear()
        window.viewport.update()
        while len(frames) < count:
            app.processEvents()

    settle()
    window.editor_action.trigger()
    window.lesson_panel.show_lesson("04_amplification", 3)
    editor = window.editor_panel
    editor.editor.set_lesson(title="Sirius behind the hole", summary="Fly in and find Sirius's second image.")
    scene = window.model.scene
    for r, fov, title, text in ((40.0, 90.0, "From afar", "The Einstein ring is {ring} from the centre."),
                                (25.0, 90.0, "Closer", "Closer in, the ring is wider: 26.3° now."),  # by hand: warned
                                (25.0, 120.0, "Sirius twice", "Sirius's second image is {image.Sirius.1} from the "
                                                              "centre, on the far side of the hole.")):
        window.model.replace(scene.with_changes({"observer.r": r, "camera.fov": fov}))
        editor.add_view()
        editor.editor.set_words(editor.current, title=title, text=text)
    editor.editor.add_question(1, {"prompt": "How far from the centre is the Einstein ring, in degrees?",
                                   "answer": "{ring}", "tolerance": 0.2, "unit": "°",
                                   "explain": "The ring is where φ∞ = 180°: {ring} here."})
    editor.editor.add_task(2, {"prompt": "Click on image 2 of Sirius.", "find": "image", "star": 32349, "order": 1,
                               "hint": "It is on the far side of the hole.",
                               "explain": "Light that passed on the other side of the hole."})
    editor.steps.setCurrentRow(2)
    editor.check()
    settle(2)
    save(window_image(window), "editor_window.png", width=1200)

    editor.numbers_menu.aboutToShow.emit()
    editor.numbers_menu.popup(editor.numbers_button.mapToGlobal(QPoint(0, editor.numbers_button.height())))
    for _ in range(20):
        app.processEvents()
    panel = editor.grab()
    menu = editor.numbers_menu.grab()
    from PySide6.QtGui import QPainter

    painter = QPainter(panel)
    painter.drawPixmap(editor.numbers_button.mapTo(editor, QPoint(0, editor.numbers_button.height())), menu)
    painter.end()
    editor.numbers_menu.hide()
    save(panel, "editor_numbers.png")
    whole = editor.grab()
    top = editor.check_button.mapTo(editor, QPoint(0, 0)).y() - 8
    save(whole.copy(0, top, whole.width(), whole.height() - top), "editor_check.png")

    editor.steps.setCurrentRow(1)
    dialog = editor.ask_number_question()
    dialog.prompt.setText("How far from the centre is the Einstein ring, in degrees?")
    index = dialog.offers.findData("{ring}")
    dialog.offers.setCurrentIndex(index)
    dialog.offers.activated.emit(index)
    dialog.tolerance.setText("0.2")
    dialog.explain.setText("The ring is where φ∞ = 180°: {ring} here.")
    dialog.resize(720, dialog.sizeHint().height())
    for _ in range(20):
        app.processEvents()
    save(dialog.grab(), "editor_question.png")
    dialog.reject()

    lesson = Path(home) / "sirius_behind_the_hole.toml"
    editor.save(lesson)
    window.open_lesson(lesson, 2)
    settle(2)
    save(window_image(window), "editor_presented.png", width=1200)
    window.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
